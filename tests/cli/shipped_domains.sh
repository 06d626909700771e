#!/usr/bin/env bash
# `hymesh check` accepts every shipped domain; `hymesh steps` narrates; usage errors exit 2.
set -eu
hymesh=$1; src=$2
for f in "$src"/lessons/domains/*.json; do
  out=$("$hymesh" check "$f")
  [[ "$out" == *"is valid"* ]] || { echo "FAIL check $f: $out"; exit 1; }
done
lines=$("$hymesh" steps "$src/lessons/domains/naca0012.json" --from 5 --count 7 | wc -l)
[[ $lines -eq 7 ]] || { echo "FAIL steps printed $lines lines"; exit 1; }
first=$("$hymesh" steps "$src/lessons/domains/naca0012.json" --from 5 --count 1)
[[ "$first" == *"       5 sample"*"point"* ]] || { echo "FAIL steps numbering: $first"; exit 1; }
set +e
"$hymesh" steps "$src/lessons/domains/naca0012.json" --stage nope >/dev/null 2>&1; rc=$?
[[ $rc -eq 2 ]] || { echo "FAIL unknown stage rc=$rc"; exit 1; }
"$hymesh" check >/dev/null 2>&1; rc=$?
[[ $rc -eq 2 ]] || { echo "FAIL missing argument rc=$rc"; exit 1; }
"$hymesh" --version | grep -q '^hymesh ' || { echo "FAIL --version"; exit 1; }
echo "shipped domains ok"
