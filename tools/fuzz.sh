#!/usr/bin/env bash
# The readers under clang with ASan + UBSan: each libFuzzer target first replays its seeds
# (its valid inputs in tests/fuzz/corpus/<target>/ and every file of the bad-input corpus
# tests/inputs/ it reads), then mutates them, on a scratch copy.
#   tools/fuzz.sh --runs N   N mutations per target from libFuzzer seed 1: a bounded search
#                            for the test suite (N = FLEXSTAB_FUZZ_RUNS, default 20000).
#                            Repeatable for one build; any code change shifts the coverage
#                            features and so the path (a reader's old bug can surface on an
#                            unrelated commit: its artifact reproduces it).
#   tools/fuzz.sh SECONDS    a search for SECONDS per target from a random seed (a longer one:
#                            `tools/fuzz.sh 3600`); run it when a reader changes.
# A crash, a sanitizer report, a leak or an escaping exception stops the script with the
# reproducer in build-fuzz/fuzz-artifacts/; make it a test (tests/inputs/) before fixing
# it. The whole suite under the sanitizers is tools/sanitize.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--runs" ]; then
  budget=(-runs="${2:?--runs needs a count}" -seed=1)
  what="${2} runs from seed 1"
else
  budget=(-max_total_time="${1:-60}")
  what="${1:-60} s"
fi
source tools/sanitizer-env.sh
cmake --preset fuzz >/dev/null
targets=(fuzz_avl_reader fuzz_case_reader fuzz_nastran_bulk fuzz_op4_reader)
cmake --build --preset fuzz -j "$(nproc)" --target "${targets[@]}"
declare -A inputs=([fuzz_avl_reader]=avl [fuzz_case_reader]="case derivatives" [fuzz_nastran_bulk]=nastran [fuzz_op4_reader]=op4)
mkdir -p build-fuzz/fuzz-artifacts
for t in "${targets[@]}"; do
  work="build-fuzz/fuzz-corpus/$t"
  rm -rf "$work"
  mkdir -p "$work"
  cp tests/fuzz/corpus/"$t"/* "$work"/
  for d in ${inputs[$t]}; do
    for f in tests/inputs/"$d"/*; do cp "$f" "$work/inputs_${d}_$(basename "$f")"; done
  done
  echo "fuzz: $t, $(ls "$work" | wc -l) seeds, $what"
  # -rss_limit_mb well above the 512 MiB the targets allow themselves (FLEXSTAB_MEMORY_LIMIT).
  build-fuzz/bin/"$t" "${budget[@]}" -rss_limit_mb=3072 -timeout=20 -print_final_stats=1 \
    -artifact_prefix=build-fuzz/fuzz-artifacts/"$t"- "$work" > build-fuzz/fuzz-"$t".log 2>&1 || {
    tail -n 60 build-fuzz/fuzz-"$t".log
    echo "fuzz: $t found a failure (reproducer in build-fuzz/fuzz-artifacts/)"
    exit 1
  }
  grep -E "^(Done|stat::number_of_executed_units|stat::peak_rss_mb)" build-fuzz/fuzz-"$t".log || true
done
