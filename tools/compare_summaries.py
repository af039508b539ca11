"""Largest relative differences |a - b| / max(|a|, |b|, 1) between the numbers of two JSON
files of the same layout (flexstab summary.json or aero --json); the count last. Mode and
root entries are left out unless MODES=1 (slow roots' times amplify round-off)."""
import json, os, sys

a = json.load(open(sys.argv[1]))
b = json.load(open(sys.argv[2]))
diffs = []


def walk(x, y, path):
    if isinstance(x, dict):
        for k in x:
            if k in y:
                walk(x[k], y[k], path + '/' + k)
    elif isinstance(x, list):
        for i, (p, q) in enumerate(zip(x, y)):
            walk(p, q, path + '[%d]' % i)
    elif isinstance(x, (int, float)) and not isinstance(x, bool) and isinstance(y, (int, float)):
        diffs.append((abs(x - y) / max(abs(x), abs(y), 1.0), path, x, y))


walk(a, b, '')
if os.environ.get('MODES') != '1':
    diffs = [d for d in diffs if 'modes' not in d[1] and 'roots' not in d[1]]
diffs.sort(key=lambda t: -t[0])
for d in diffs[:3]:
    print('%.3g %s %r %r' % d)
print('%d numbers compared' % len(diffs))
