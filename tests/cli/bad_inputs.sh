#!/usr/bin/env bash
# Every broken file of tests/data/bad/ makes `hymesh check` print one line naming the file and
# the reason, exit with status 2, and write nothing. Usage: bad_inputs.sh HYMESH SOURCE_DIR
set -u
hymesh=$1; src=$2; fails=0; n=0
while IFS=$'\t' read -r file fragment; do
  [[ -z "$file" || "$file" == \#* ]] && continue
  n=$((n + 1))
  err=$("$hymesh" check "$src/tests/data/bad/$file" 2>&1 >/dev/null); rc=$?
  lines=$(printf '%s\n' "$err" | wc -l)
  if [[ $rc -ne 2 || $lines -ne 1 || "$err" != *"$fragment"* || "$err" != "hymesh: $src/tests/data/bad/$file"* ]]; then
    echo "FAIL $file: rc=$rc lines=$lines: $err (expected: $fragment)"; fails=$((fails + 1))
  fi
done < "$src/tests/data/bad/expected.txt"
echo "$n bad files checked, $fails failed"
[[ $n -ge 20 && $fails -eq 0 ]]
