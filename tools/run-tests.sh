#!/usr/bin/env bash
# The whole test suite on a fresh Debian 12 machine: install what is missing, configure,
# build, run ctest (unit, validation and 2-rank MPI tests); then the readers under ASan +
# UBSan (the bad-input corpus) and each libFuzzer target for FLEXSTAB_FUZZ_SECONDS (default
# 60) with tools/fuzz.sh. FLEXSTAB_FUZZ_SECONDS=0 leaves the sanitizer stage out.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake --preset release
cmake --build --preset release -j "$(nproc)"
ctest --preset release
if [ "${FLEXSTAB_FUZZ_SECONDS:-60}" != "0" ]; then
  tools/fuzz.sh "${FLEXSTAB_FUZZ_SECONDS:-60}"
fi
