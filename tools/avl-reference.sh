#!/usr/bin/env bash
# Regenerates the AVL reference results in tests/data/avl_reference/ from the
# decks (*.avl) and AVL command scripts (*.run) there (ST, FT and SB outputs:
# *.st, *.ft, *.sb).
#
#   tools/avl-reference.sh /path/to/avl
#
# The argument is an AVL 3.x executable built as described in
# tests/data/avl_reference/README.md (double precision, stock array limits).
# This script does not download or build AVL, and CI never runs it.
#
# Every *.st / *.ft / *.sb file in the folder is deleted first (AVL asks "Append/
# Overwrite/Cancel" when an output file exists, which would derail the command
# script), then each deck's script is fed to AVL on stdin, from inside the folder
# so the file names in the scripts are relative.  AVL's screen output goes to
# <deck>.log in a temporary folder, which is kept if something fails.
set -euo pipefail

if [[ $# -ne 1 ]]; then
  echo "usage: $0 /path/to/avl" >&2
  exit 2
fi
avl=$1
if [[ $avl != /* ]]; then avl="$(cd "$(dirname "$avl")" && pwd)/$(basename "$avl")"; fi
if [[ ! -x $avl ]]; then
  echo "$0: $avl is not an executable" >&2
  exit 2
fi

dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/tests/data/avl_reference"
cd "$dir"
logs=$(mktemp -d "${TMPDIR:-/tmp}/avl-reference.XXXXXX")

rm -f -- *.st *.ft *.sb

status=0
for run in *.run; do
  deck=${run%.run}
  # the output files the script asks for: the argument of every ST / FT / SB line
  expected=$(awk '$1 == "ST" || $1 == "FT" || $1 == "SB" { print $2 }' "$run")
  if ! "$avl" < "$run" > "$logs/$deck.log" 2>&1; then
    echo "$deck: avl exited with an error (log: $logs/$deck.log)" >&2
    status=1
  fi
  for f in $expected; do
    if [[ ! -s $f ]]; then
      echo "$deck: $f was not written (log: $logs/$deck.log)" >&2
      status=1
    fi
  done
  if grep -q -i "overflow\|not recognized\|Invalid command\|Execute flow calculation first" "$logs/$deck.log"; then
    echo "$deck: AVL reported a problem (log: $logs/$deck.log)" >&2
    status=1
  fi
  echo "$deck: $(echo $expected | wc -w) files"
done

if [[ $status -eq 0 ]]; then
  rm -rf -- "$logs"
  echo "done: $(ls *.st *.ft *.sb | wc -l) files in $dir"
else
  echo "some runs failed; logs kept in $logs" >&2
fi
exit $status
