#!/usr/bin/env bash
# Predict-the-next-step exercises in the real hymesh-view window under Xvfb at 1024x768, driven by
# scripts. (1) Lesson 6's exercise beat: `guess X Y` on the point the next step accepts (as
# `hymesh steps` prints it), `reveal`, then an exercise asked by hand (`exercise cavity`, revealed
# with no guess), written by `export-scores`: the CSV has the header, the lesson's row (its beat,
# next-point, the step revealed, a score near 1) and the free row (cavity, score 0), and is the
# same byte for byte in a second run; the layout holds (--check-layout). (2) A real click in the
# view is the guess: its coordinates (in the CSV's details) lie in the view's world box. (3)
# Lesson 7's cavity beat: a guess at the centre of the view, where the beat frames the point to
# insert, takes the triangle it lies in, which is in its cavity: found, none extra. (4) `guess`
# with no exercise asking fails naming the line (exit 1).
# Usage: viewer_exercise.sh HYMESH SOURCE_DIR (run from the build directory).
set -u
hymesh=$1; src=$2
viewer="$(dirname "$hymesh")/hymesh-view"
out=viewer_exercise.out; rm -rf "$out"; mkdir -p "$out"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
run() { xvfb-run -a -s "-screen 0 1600x1000x24" "$viewer" "$@"; }
py=/usr/bin/python3
beats() { $py -c "import json,sys; print(len(json.load(open(sys.argv[1]))['beats']))" "$1"; }
l6="$src/lessons/06-advancing-front.json"; l7="$src/lessons/07-delaunay-insertion.json"
b6=$(beats "$l6"); b7=$(beats "$l7")

# (1) The point the step after lesson 6's exercise beat accepts: "(X, Y) x1.0 accepted".
"$hymesh" lesson "$l6" --check >/dev/null || fail "lesson 6 --check"
line=$("$hymesh" steps "$src/lessons/domains/square-hole.json" --stage front 2>/dev/null | grep -m1 -A0 'x1.0 accepted; point 152 added')
read -r gx gy < <(echo "$line" | sed -E 's/.*\(([-0-9.e]+), ([-0-9.e]+)\) x1\.0 accepted; point 152 added.*/\1 \2/')
[[ -n "${gx:-}" && -n "${gy:-}" ]] || fail "no accepted point found in: $line"
cat > "$out/one.txt" <<S
beat $b6
frames 2
guess $gx $gy
frames 2
reveal
frames 2
exercise cavity
frames 2
reveal
export-scores $out/one.csv
S
log=$(run --lesson "$l6" --size 1024x768 --check-layout --script "$out/one.txt" --screenshot "$out/one.png" 2>&1); rc=$?
[[ $rc -eq 0 ]] || fail "script one: exit $rc: $log"
[[ "$log" == *"exercise cavity revealed, score 0.000"* ]] || fail "script one: summary: $log"
$py - "$out/one.csv" "$l6" "$b6" <<'PY' || fail "script one: the CSV"
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline='')))
assert rows[0] == ['lesson', 'beat', 'kind', 'step', 'score', 'details'], rows[0]
assert len(rows) == 3, rows
lesson, beat, kind, step, score, details = rows[1]
assert (lesson, beat, kind, step) == (sys.argv[2], sys.argv[3], 'next-point', '167'), rows[1]
assert 0.99 <= float(score) <= 1.0 and len(score.split('.')[1]) == 3, score
assert details.startswith('guess (3.1, 2.067), point 152 at (') and ' h (h = 0.1202' in details, details
lesson, beat, kind, step, score, details = rows[2]
assert (lesson, beat, kind, score) == ('', '', 'cavity', '0.000') and int(step) > 167, rows[2]
assert details.startswith('0 of the ') and details.endswith(' missed, 0 extra'), details
PY
run --lesson "$l6" --size 1024x768 --script "$out/one.txt" >/dev/null 2>&1 && cp "$out/one.csv" "$out/one-again.csv"
run --lesson "$l6" --size 1024x768 --script "$out/one.txt" >/dev/null 2>&1
cmp -s "$out/one.csv" "$out/one-again.csv" || fail "script one: the CSV differs between two runs"

# (2) A real click in the middle of the view (window 1024 wide: left panel 250, right 260).
printf 'beat %s\nframes 2\nreport\nclick 507 200\nframes 2\nreveal\nexport-scores %s\n' "$b6" "$out/two.csv" > "$out/two.txt"
log=$(run --lesson "$l6" --size 1024x768 --script "$out/two.txt" 2>&1); rc=$?
[[ $rc -eq 0 ]] || fail "script two: exit $rc: $log"
box=$(echo "$log" | sed -nE 's/.*view \[([^]]*)\].*/\1/p' | head -1)
$py - "$out/two.csv" "$box" <<'PY' || fail "script two: a click is the guess ($box)"
import csv, re, sys
row = list(csv.reader(open(sys.argv[1], newline='')))[1]
x0, y0, x1, y1 = map(float, sys.argv[2].split())
m = re.match(r'guess \(([-0-9.e]+), ([-0-9.e]+)\)', row[5])
assert m, row
x, y = float(m.group(1)), float(m.group(2))
assert x0 < x < x1 and y0 < y < y1 and abs(x - (x0 + x1) / 2) < 0.01 * (x1 - x0), (x, y, x0, y0, x1, y1)
PY

# (3) Lesson 7's cavity beat: a guess at the centre of the view (the point to insert).
printf 'beat %s\nframes 2\nreport\n' "$b7" > "$out/three-a.txt"
log=$(run --lesson "$l7" --size 1024x768 --script "$out/three-a.txt" 2>&1)
read -r x0 y0 x1 y1 < <(echo "$log" | sed -nE 's/.*view \[([^]]*)\].*/\1/p' | head -1)
cx=$($py -c "print(repr(($x0 + $x1) / 2))"); cy=$($py -c "print(repr(($y0 + $y1) / 2))")
printf 'beat %s\nframes 2\nguess %s %s\nframes 2\nreveal\nexport-scores %s\n' "$b7" "$cx" "$cy" "$out/three.csv" > "$out/three.txt"
log=$(run --lesson "$l7" --size 1024x768 --check-layout --script "$out/three.txt" --screenshot "$out/three.png" 2>&1); rc=$?
[[ $rc -eq 0 ]] || fail "script three: exit $rc: $log"
$py - "$out/three.csv" "$l7" "$b7" <<'PY' || fail "script three: the CSV"
import csv, re, sys
row = list(csv.reader(open(sys.argv[1], newline='')))[1]
assert row[:3] == [sys.argv[2], sys.argv[3], 'cavity'], row
m = re.match(r'1 of the (\d+) cavity triangles found, (\d+) missed, 0 extra$', row[5])
assert m and int(m.group(2)) == int(m.group(1)) - 1, row
assert abs(float(row[4]) - 1 / int(m.group(1))) < 1e-3, row
PY

# (4) A guess with no exercise asking is an error of the script.
printf 'guess 1 1\n' > "$out/four.txt"
err=$(run "$src/lessons/domains/square-hole.json" --script "$out/four.txt" 2>&1 >/dev/null); rc=$?
[[ $rc -eq 1 && "$err" == *"line 1: guess: no exercise asking"* ]] || fail "guess without an exercise: exit $rc, $err"

[[ $fails -eq 0 ]] && echo "viewer_exercise: ok"
exit $((fails > 0))
