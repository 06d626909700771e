#!/usr/bin/env bash
# hymesh-view's compare mode under Xvfb: `compare PATH=VALUE` (the Parameters panel's Compare
# field) builds a second pipeline that moves with the first one, at the same stage position, on
# step, back, seek and play, and the window draws both side by side (the exported SVG of the view
# has the two panels); a bad override is an error that leaves compare mode off; `compare off` ends
# it; lesson 05's compare beat turns it on, and the next beat turns it off again. Screenshots at
# 1024x768 and 1920x1080 are kept in viewer_compare.out/ to be looked at.
# Usage: viewer_compare.sh HYMESH SOURCE_DIR (run from the build directory).
set -u
hymesh=$1; src=$2
viewer="$(dirname "$hymesh")/hymesh-view"
out=viewer_compare.out; rm -rf "$out"; mkdir -p "$out"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
run() { xvfb-run -a -s "-screen 0 2000x1200x24" "$viewer" "$@"; }
domain="$src/lessons/domains/square-hole.json"

cat > "$out/compare.txt" <<S
compare density.h0=0.3
stage front
step 5
report
back 2
report
seek 0
report
compare triangulator=fast
report
compare smoothing_sweeps=0
key End
report
export $out/compare.svg
compare off
report
S
log=$(run "$domain" --size 1024x768 --script "$out/compare.txt" --screenshot "$out/compare-1024.png" 2>&1); rc=$?
[[ $rc -eq 0 ]] || fail "compare script: exit $rc: $log"
reports=$(printf '%s\n' "$log" | grep 'report:')
r() { printf '%s\n' "$reports" | sed -n "$1p"; }
# Five steps into the front stage: B is five steps into its own front stage too.
a1=$(r 1 | sed -n 's/.*report: step \([0-9]*\), front.*/\1/p')
b1=$(r 1 | sed -n 's/.*compare density.h0=0.3 at step \([0-9]*\), front.*/\1/p')
[[ -n "$a1" && -n "$b1" ]] || fail "report 1 lacks both pipelines in the front stage: $(r 1)"
a2=$(r 2 | sed -n 's/.*report: step \([0-9]*\), front.*/\1/p')
b2=$(r 2 | sed -n 's/.*compare density.h0=0.3 at step \([0-9]*\), front.*/\1/p')
[[ -n "$a2" && $((a1 - a2)) -eq 2 && -n "$b2" && $((b1 - b2)) -eq 2 ]] || fail "back 2 did not move both: $(r 1) / $(r 2)"
[[ "$(r 3)" == *"report: step 0, "*"compare density.h0=0.3 at step 0, "* ]] || fail "seek 0: $(r 3)"
[[ "$(r 4)" == *"compare density.h0=0.3 at step 0"*"error: "*"triangulator: expected bowyer-watson"* ]] ||
  fail "a bad override must keep the last comparison and report the error: $(r 4)"
[[ "$(r 5)" == *"finished; compare smoothing_sweeps=0 at step "*", finished"* ]] || fail "End moves both to the end: $(r 5)"
[[ "$(r 6)" != *"compare "* ]] || fail "compare off: $(r 6)"
n=$(grep -c '<g class="inset">' "$out/compare.svg" 2>/dev/null)
[[ "$n" -eq 3 ]] || fail "the exported view at the end has $n panels, expected 3 (A, B, histograms)"

# Play moves both; a 1920x1080 window for the look.
cat > "$out/play.txt" <<S
compare triangulator=lo
stage delaunay
speed 600
play 20
report
S
log=$(run "$domain" --size 1920x1080 --script "$out/play.txt" --screenshot "$out/compare-1920.png" 2>&1); rc=$?
[[ $rc -eq 0 ]] || fail "play script: exit $rc: $log"
[[ "$log" == *"report: step "*", delaunay; compare triangulator=delaunay-front at step "*", delaunay"* ]] ||
  fail "play: both in the delaunay stage: $log"

# Lesson 05's last beat compares uniform with geometric layers; the beat before it does not.
cat > "$out/lesson.txt" <<S
beat 5
report
prev
report
S
log=$(run --lesson "$src/lessons/05-structured-layers.json" --size 1024x768 --script "$out/lesson.txt" \
  --screenshot "$out/lesson-1024.png" 2>&1); rc=$?
[[ $rc -eq 0 ]] || fail "lesson script: exit $rc: $log"
[[ "$log" == *"beat 5/5; compare zones[0].distribution=uniform at step "* ]] || fail "beat 5 compares: $log"
last=$(printf '%s\n' "$log" | grep 'report:' | tail -1)
[[ "$last" == *"beat 4/5"* && "$last" != *"compare "* ]] || fail "beat 4 does not compare: $last"

[[ $fails -eq 0 ]] && echo "viewer_compare: all passed"
exit $((fails > 0))
