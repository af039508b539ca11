#!/usr/bin/env bash
# Before/after speed of the influence kernels on a noisy machine: runs two bench_kernels
# binaries at the same time, one per core (swapped every round), so that the machine's slow
# and fast phases hit both alike, and prints per figure the median over rounds of the
# after/before ratio of each round (and its range). Needs 2 cores and /usr/bin/python3.
#   bench/compare_kernels.sh BEFORE_BINARY AFTER_BINARY [ROUNDS=6]
# e.g. copy build/bin/bench_kernels aside, change the kernels, rebuild, then
#   bench/compare_kernels.sh /tmp/bench_kernels_before build/bin/bench_kernels
set -euo pipefail
before=$1 after=$2 rounds=${3:-6}
out=$(mktemp -d)
export OMP_NUM_THREADS=1
for r in $(seq 1 "$rounds"); do
  if (( r % 2 )); then cb=0 ca=1; else cb=1 ca=0; fi
  taskset -c $cb "$before" > "$out/before_$r.txt" &
  taskset -c $ca "$after" > "$out/after_$r.txt" &
  wait
done
/usr/bin/python3 - "$out" "$rounds" <<'PY'
import re, statistics, sys
out, n = sys.argv[1], int(sys.argv[2])
def load(tag):
    runs = []
    for r in range(1, n + 1):
        d = {}
        for line in open(f"{out}/{tag}_{r}.txt"):
            m = re.match(r"(\S+) = (\S+)", line)
            if m: d[m.group(1)] = float(m.group(2))
        runs.append(d)
    return runs
b, a = load("before"), load("after")
print(f"{'figure':48s} {'median before':>13s} {'median after':>13s} {'median round ratio':>18s} {'range':>14s}")
for k in b[0]:
    if k.endswith("speedup"): continue
    rr = [a[i][k] / b[i][k] for i in range(n)]
    print(f"{k:48s} {statistics.median(x[k] for x in b):13.4g} {statistics.median(x[k] for x in a):13.4g} "
          f"{statistics.median(rr):18.3f} {min(rr):6.3f}..{max(rr):.3f}")
PY
rm -rf "$out"
