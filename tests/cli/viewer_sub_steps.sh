#!/usr/bin/env bash
# The viewer's granularity control under Xvfb (script mode): in "sub-step" granularity `step`
# and `back` (the Step and Back buttons) move by sub-steps of a Bowyer-Watson insertion, the
# report says which, the view exported at a sub-step holds the pixels `hymesh render --at
# delaunay:N.K` draws, back by sub-steps returns to the whole step, and "operation" granularity
# steps whole operations again; a bad granularity is a script error naming its line.
# Usage: viewer_sub_steps.sh HYMESH SOURCE_DIR (run from the build directory).
set -u
hymesh=$1; src=$2
viewer="$(dirname "$hymesh")/hymesh-view"
py=/usr/bin/python3
out=viewer_sub_steps.out; rm -rf "$out"; mkdir -p "$out"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
run() { xvfb-run -a -s "-screen 0 1600x1000x24" "$viewer" "$@"; }
domain="$src/lessons/domains/square-hole.json"
# PNG helper (tests/png_util.py): info, stats, diff, ink.
png="$src/tests/png_util.py"

first=$("$hymesh" steps "$domain" --stage delaunay --count 1 | awk '{print $1}')  # the stage's set-up step
n=$((first + 200))  # global step of delaunay:201
cat > "$out/sub.txt" <<S
stage delaunay
step 200
report
granularity sub-step
step 3
report
palette light
export $out/sub.png
back 2
report
back 1
report
step 1
granularity operation
report
step 1
report
granularity sub-step
step 4
S
log=$(run "$domain" --size 1024x768 --script "$out/sub.txt" --screenshot "$out/sub-1024x768.png"); rc=$?
[[ $rc -eq 0 ]] || fail "script: exit $rc: $log"
mapfile -t reports < <(printf '%s\n' "$log" | grep "report:")
[[ ${#reports[@]} -eq 6 ]] || fail "expected 6 reports, got ${#reports[@]}: $log"
expect() {  # report index, step, granularity, sub-step
  [[ "${reports[$1]}" == *"step $2, granularity $3, sub-step $4"* ]] || fail "report $1: expected step $2, $3, sub-step $4: ${reports[$1]}"
}
expect 0 $((n - 1)) operation 0
expect 1 $((n - 1)) sub-step 3
expect 2 $((n - 1)) sub-step 1
expect 3 $((n - 1)) sub-step 0
expect 4 $((n - 1)) operation 0   # leaving sub-step granularity goes back to the whole step under it
expect 5 "$n" operation 0
read -r vw vh < <($py "$png" info "$out/sub.png")
"$hymesh" render "$domain" --at "delaunay:201.3" --size "${vw}x${vh}" --palette light -o "$out/cli.png" >/dev/null \
  || fail "hymesh render --at delaunay:201.3 failed"
# The verdict's text is a label, in the viewer's labels layer (off by default; the narration
# panel says it): the pictures differ by that text only, less than from the step before.
"$hymesh" render "$domain" --at "delaunay:200" --size "${vw}x${vh}" --palette light -o "$out/before.png" >/dev/null
frac=$($py "$png" diff "$out/sub.png" "$out/cli.png")
before=$($py "$png" diff "$out/sub.png" "$out/before.png")
$py -c "import sys; sys.exit(0 if float('$frac') < 0.01 and float('$before') > float('$frac') else 1)" \
  || fail "viewer export at a sub-step and hymesh render differ in a fraction $frac of the pixels (from the step before: $before)"
read -r w h colours red < <($py "$png" stats "$out/sub-1024x768.png")
[[ "$w $h" == "1024 768" ]] || fail "screenshot is ${w}x${h}"
[[ ${colours:-0} -gt 100 ]] || fail "screenshot looks blank ($colours colours)"

printf 'granularity fine\n' > "$out/bad.txt"
log=$(run "$domain" --script "$out/bad.txt" 2>&1); rc=$?
[[ $rc -eq 2 && "$log" == *"bad.txt:1: granularity: expected operation or sub-step"* ]] || fail "bad granularity: exit $rc: $log"

[[ $fails -eq 0 ]] && echo "viewer_sub_steps: ok"
exit $((fails > 0))
