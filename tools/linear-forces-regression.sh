#!/bin/bash
# The linear force model against the project before the vortex model (commit 8e3be38, the
# last one whose only force model was FLEXSTAB's linear one): builds that commit in a
# temporary worktree, runs `aero --json` on four AVL reference decks and `run` on the flexible
# transport with its twist and camber taken out (AVL lofting of both changed after 8e3be38, on
# purpose), and prints the largest relative difference of every number (|a - b| / max(|a|,
# |b|, 1)). Not run in CI (it builds a second tree). Usage: tools/linear-forces-regression.sh
# [BUILD_DIR of this checkout, default build].
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
new="$here/${1:-build}/bin/flexstab"
work=$(mktemp -d)
trap 'git -C "$here" worktree remove --force "$work/old" >/dev/null 2>&1 || true; rm -rf "$work"' EXIT
git -C "$here" worktree add -q "$work/old" 8e3be38
cmake -S "$work/old" -B "$work/old/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/old/build" -j"$(nproc)" --target flexstab >/dev/null
old="$work/old/build/bin/flexstab"
py=/usr/bin/python3
cd "$work"
for g in rect_a10 swept_a8 canard_wing wing_ttail_fin; do
  d="$here/tests/data/avl_reference/$g.avl"
  "$old" aero "$d" --alpha 4 --beta 2 --p 0.01 --r 0.02 --json >"old_$g.json"
  "$new" aero "$d" --alpha 4 --beta 2 --p 0.01 --r 0.02 --json --forces linear --no-strip-matching >"new_$g.json"
  echo "aero $g:"; $py "$here/tools/compare_summaries.py" "old_$g.json" "new_$g.json" | tail -n 2
done
# The transport flat: Ainc 0 and no NACA camber on every section.
$py - "$here/examples/transport/transport.avl" flat.avl <<'PY'
import sys
lines = open(sys.argv[1]).read().split('\n'); out = []; i = 0
while i < len(lines):
    l = lines[i]
    if l.strip() == 'NACA': i += 2; continue
    f = l.split()
    if len(f) >= 5 and out and (out[-1].startswith('SECTION') or out[-1].startswith('#Xle')):
        try: [float(x) for x in f[:5]]; f[4] = '0.0'; l = '  '.join(f)
        except ValueError: pass
    out.append(l); i += 1
open(sys.argv[2], 'w').write('\n'.join(out))
PY
sed -e 's|geometry: transport.avl|geometry: flat.avl|' -e 's|directory: results-flexible|directory: old|' \
  "$here/examples/transport/flexible.yaml" >old.yaml
sed -e 's|geometry: transport.avl|geometry: flat.avl|' -e 's|directory: results-flexible|directory: new|' \
  "$here/examples/transport/flexible.yaml" >new.yaml
printf 'solution:\n  forces: linear\npaneling:\n  strip_matching: false\n' >>new.yaml
"$old" run old.yaml >/dev/null
"$new" run new.yaml >/dev/null
echo "run flexible transport (flat), modes and roots excluded, then all:"
$py "$here/tools/compare_summaries.py" old/summary.json new/summary.json | tail -n 2
MODES=1 $py "$here/tools/compare_summaries.py" old/summary.json new/summary.json | tail -n 2
