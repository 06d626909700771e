#!/usr/bin/env bash
# Generated hostile inputs, too large or too special for tests/data/bad/: a 100000-byte loop name,
# 2·10^5 levels of JSON nesting (in a domain, a lesson and a --set value), a FIFO, /dev/zero, a
# directory and a file over the 64 MiB input limit (as a domain and as an airfoil file), --set
# indices and numbers that do not parse, an airfoil path naming a file of secrets, and `mesh` of
# the out-of-range, touching and bad-ring files of tests/data/bad/ (listed in expected.txt). Each must
# give one line on stderr naming the file (or --set) and the reason, exit status 2, no output file,
# no crash, and no hang (every run under `timeout`). Usage: hostile_inputs.sh HYMESH SOURCE_DIR
set -u
hymesh=$1; src=$2; fails=0; n=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/out"
# expect FRAGMENT CMD...: runs CMD, checks exit 2, one stderr line containing FRAGMENT, no output.
expect() {
  local fragment=$1; shift; n=$((n + 1))
  timeout 20 "$@" 2>"$tmp/err" >/dev/null; local rc=$?
  local err; err=$(grep -av '^hymesh: warning: ' "$tmp/err"); local lines; lines=$(printf '%s\n' "$err" | wc -l)
  if [[ $rc -ne 2 || $lines -ne 1 || "$err" != *"$fragment"* ]]; then
    echo "FAIL ($*): rc=$rc lines=$lines: ${err:0:300} (expected: $fragment)"; fails=$((fails + 1))
  fi
  if [[ -n "$(ls -A "$tmp/out")" ]]; then
    echo "FAIL ($*): left output behind: $(ls -A "$tmp/out")"; fails=$((fails + 1)); rm -rf "${tmp:?}/out/"*
  fi
}
circle='"curves": [{"type": "circle", "center": [0, 0], "radius": 1}]'
square='"curves": [{"type": "segment", "from": [-1, -1], "to": [2, -1]}, {"type": "segment", "from": [2, -1], "to": [2, 1]}, {"type": "segment", "from": [2, 1], "to": [-1, 1]}, {"type": "segment", "from": [-1, 1], "to": [-1, -1]}]'
with_airfoil() { echo "{\"loops\": [{\"name\": \"box\", \"kind\": \"outer\", $square}, {\"name\": \"wing\", \"kind\": \"hole\", \"airfoil\": {\"file\": \"$1\"}}], \"density\": {\"h\": 0.1}}"; }

# A 100000-byte name.
long=$(head -c 100000 /dev/zero | tr '\0' x)
echo "{\"loops\": [{\"name\": \"$long\", \"kind\": \"outer\", $circle}], \"density\": {\"h\": 0.1}}" > "$tmp/long.json"
expect "long.json: loops[0].name: the name is 100000 bytes long, more than 127" "$hymesh" check "$tmp/long.json"
expect "long.json: loops[0].name: the name is 100000 bytes long" "$hymesh" mesh "$tmp/long.json" -o "$tmp/out/m.msh"

# 2·10^5 levels of nesting in an ignored field, in a lesson, and in a --set value.
deep_open=$(head -c 200000 /dev/zero | tr '\0' '['); deep_close=$(head -c 200000 /dev/zero | tr '\0' ']')
echo "{\"description\": $deep_open$deep_close, \"loops\": [{\"name\": \"c\", \"kind\": \"outer\", $circle}], \"density\": {\"h\": 0.1}}" > "$tmp/deep.json"
expect "deep.json: nesting deeper than 64 levels at byte 80" "$hymesh" check "$tmp/deep.json"
expect "deep.json: nesting deeper than 64 levels" "$hymesh" mesh "$tmp/deep.json" -o "$tmp/out/m.msh"
echo "{\"title\": \"t\", \"domain\": \"$src/lessons/domains/four-curves.json\", \"description\": $deep_open$deep_close, \"beats\": []}" > "$tmp/deep-lesson.json"
expect "deep-lesson.json: nesting deeper than 64 levels" "$hymesh" lesson "$tmp/deep-lesson.json" --check
expect "--set density.h: nesting deeper than 64 levels at byte 65" \
  "$hymesh" mesh "$src/lessons/domains/four-curves.json" --set "density.h=${deep_open:0:60000}${deep_close:0:60000}" -o "$tmp/out/m.msh"

# Files that are not regular files, or too large: as a domain and as an airfoil file.
mkfifo "$tmp/fifo"; mkdir "$tmp/dir"; truncate -s 65M "$tmp/huge.dat"
expect "fifo: is a FIFO, not a JSON file" "$hymesh" check "$tmp/fifo"
expect "dir: is a directory, not a JSON file" "$hymesh" check "$tmp/dir"
expect "/dev/zero: is a character device, not a JSON file" "$hymesh" check /dev/zero
expect "huge.dat: the JSON file is 68157440 bytes, more than the limit of 64 MiB" "$hymesh" check "$tmp/huge.dat"
for f in fifo dir /dev/zero huge.dat; do
  path=$f; [[ $f == /* ]] || path="$tmp/$f"
  with_airfoil "$path" > "$tmp/af.json"
  case $f in fifo) why="is a FIFO";; dir) why="is a directory";; /dev/zero) why="is a character device";; *) why="the airfoil file is 68157440 bytes, more than the limit of 64 MiB";; esac
  expect "$path: $why" "$hymesh" mesh "$tmp/af.json" -o "$tmp/out/m.msh"
done

# --set: indices must be whole decimal numbers; a number a double cannot hold is not a string.
dom="$src/lessons/domains/four-curves.json"
expect "--set loops[0x1].name=a: bad index '0x1'" "$hymesh" mesh "$dom" --set "loops[0x1].name=a" -o "$tmp/out/m.msh"
expect "--set loops[1abc].name=a: bad index '1abc'" "$hymesh" mesh "$dom" --set "loops[1abc].name=a" -o "$tmp/out/m.msh"
expect "--set loops[].name=a: bad index ''" "$hymesh" mesh "$dom" --set "loops[].name=a" -o "$tmp/out/m.msh"
expect "density.h: 1e999 is out of the range of a double" "$hymesh" mesh "$dom" --set "density.h=1e999" -o "$tmp/out/m.msh"

# An airfoil path naming a file of secrets: the message says where, and quotes nothing of it.
printf 'root:x:0:0\nroot:$6$SECRETHASH:19000:0:99999:7:::\n' > "$tmp/shadow"
with_airfoil "$tmp/shadow" > "$tmp/af.json"
expect "shadow:2: non-numeric text in the coordinates" "$hymesh" mesh "$tmp/af.json" -o "$tmp/out/m.msh"
grep -q SECRET "$tmp/err" && { echo "FAIL: the message quotes the file: $(cat "$tmp/err")"; fails=$((fails + 1)); }

# Geometry at any scale (README "Robustness", coordinate range): squares of side 1e-45 and 1e155
# never finished meshing, 1e-170 and denormal ones failed in recovery, one near 1e308 hung; a hole
# tangent to the outer loop gave a sliver; a ring offset of 1e6 and two rings on one hole ended in
# an internal error. `mesh` (not only `check`, which tests/cli/bad_inputs.sh runs) must refuse each
# within the timeout.
bad="$src/tests/data/bad"
while IFS=$'\t' read -r file fragment; do
  expect "$file: $fragment" "$hymesh" mesh "$bad/$file" -o "$tmp/out/m.msh"
done < <(grep -E '^(scale-|circle-radius-too-large|density-h-too-large|airfoil-placed-far|hole-touches-outer|holes-touch-between|ring-offset-too-large|two-rings-one-hole)' "$bad/expected.txt")

echo "$n hostile inputs, $fails failed"
[[ $fails -eq 0 ]]
