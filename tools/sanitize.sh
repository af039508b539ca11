#!/usr/bin/env bash
# The whole test suite with ASan + UBSan (GCC, the `debug` preset). Not run by CI (it takes
# about three times the release suite on two cores); CI runs the readers' subset under clang
# instead (tools/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
source tools/sanitizer-env.sh
cmake --preset debug >/dev/null
cmake --build --preset debug -j "$(nproc)"
ctest --preset debug "$@"
