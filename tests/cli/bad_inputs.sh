#!/usr/bin/env bash
# Every broken file of tests/data/bad/ is answered with one line naming the file and the reason,
# exit status 2, no output file, and no crash or hang (each run under `timeout`).
#  - expected.txt: `hymesh check FILE`; the message starts with the file's name.
#  - expected-mesh.txt: `hymesh mesh FILE -o OUT.msh` (errors only meshing finds: the structured
#    stage, the element budget; and airfoil files, whose messages name the .dat file); OUT.msh
#    must not be left behind, and `hymesh check FILE` must accept the file or say the same (and
#    must say the same when the structured stage refused it: check builds the rings).
# Warning lines ("hymesh: warning: ...") may come before the error. Usage: bad_inputs.sh HYMESH SOURCE_DIR
set -u
hymesh=$1; src=$2; bad="$src/tests/data/bad"; fails=0; n=0; m=0
out_dir=$(mktemp -d); trap 'rm -rf "$out_dir"' EXIT
# run CMD...: sets rc and err (stderr without warning lines)
run() { timeout 60 "$@" 2>"$out_dir/stderr" >/dev/null; rc=$?; err=$(grep -av '^hymesh: warning: ' "$out_dir/stderr"); rm -f "$out_dir/stderr"; }
while IFS=$'\t' read -r file fragment; do
  [[ -z "$file" || "$file" == \#* ]] && continue
  n=$((n + 1))
  run "$hymesh" check "$bad/$file"
  lines=$(printf '%s\n' "$err" | wc -l)
  if [[ $rc -ne 2 || $lines -ne 1 || "$err" != *"$fragment"* || "$err" != "hymesh: $bad/$file"* ]]; then
    echo "FAIL check $file: rc=$rc lines=$lines: $err (expected: $fragment)"; fails=$((fails + 1))
  fi
done < "$bad/expected.txt"
while IFS=$'\t' read -r file fragment; do
  [[ -z "$file" || "$file" == \#* ]] && continue
  m=$((m + 1))
  run "$hymesh" mesh "$bad/$file" -o "$out_dir/${file%.json}.msh"
  lines=$(printf '%s\n' "$err" | wc -l)
  if [[ $rc -ne 2 || $lines -ne 1 || "$err" != *"$fragment"* || "$err" != "hymesh: $bad/"* ]]; then
    echo "FAIL mesh $file: rc=$rc lines=$lines: $err (expected: $fragment)"; fails=$((fails + 1))
  fi
  if [[ -n "$(ls -A "$out_dir")" ]]; then
    echo "FAIL mesh $file: left output behind: $(ls -A "$out_dir")"; fails=$((fails + 1)); rm -rf "${out_dir:?}"/*
  fi
  mesh_err=$err
  run "$hymesh" check "$bad/$file"
  # What the structured stage refuses (zones[...]), check refuses too, with the same line.
  if [[ "$mesh_err" == *": zones["* && ( $rc -ne 2 || "$err" != "$mesh_err" ) ]]; then
    echo "FAIL check $file accepts a ring mesh refuses: rc=$rc: $err (mesh said: $mesh_err)"; fails=$((fails + 1))
  elif [[ !( $rc -eq 0 || ( $rc -eq 2 && "$err" == "$mesh_err" ) ) ]]; then
    echo "FAIL check $file: rc=$rc: $err (mesh said: $mesh_err)"; fails=$((fails + 1))
  fi
done < "$bad/expected-mesh.txt"
echo "$n bad files checked, $m meshed, $fails failed"
[[ $n -ge 20 && $m -ge 10 && $fails -eq 0 ]]
