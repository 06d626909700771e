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

# final SCRIPT_LINES...: runs them (1024x768) and prints the session's last summary line.
final() {
  printf '%s\n' "$@" > "$out/s.txt"
  run "$domain" --size 1024x768 --script "$out/s.txt" 2>&1 | grep '^hymesh-view: step ' | tail -1
}
# Five steps into the front stage: B is five steps into its own front stage too; back and seek
# move both.
l1=$(final "compare density.h0=0.3" "stage front" "step 5")
a1=$(printf '%s' "$l1" | sed -n 's/^hymesh-view: step \([0-9]*\), front.*/\1/p')
b1=$(printf '%s' "$l1" | sed -n 's/.*compare density.h0=0.3 at step \([0-9]*\), front.*/\1/p')
[[ -n "$a1" && -n "$b1" ]] || fail "step 5 into front: both pipelines in the front stage: $l1"
l2=$(final "compare density.h0=0.3" "stage front" "step 5" "back 2")
a2=$(printf '%s' "$l2" | sed -n 's/^hymesh-view: step \([0-9]*\), front.*/\1/p')
b2=$(printf '%s' "$l2" | sed -n 's/.*compare density.h0=0.3 at step \([0-9]*\), front.*/\1/p')
[[ -n "$a2" && -n "$b2" && $((a1 - a2)) -eq 2 && $((b1 - b2)) -eq 2 ]] || fail "back 2 did not move both: $l1 / $l2"
l3=$(final "compare density.h0=0.3" "stage front" "seek 0")
[[ "$l3" == "hymesh-view: step 0, "*"compare density.h0=0.3 at step 0, "* ]] || fail "seek 0: $l3"
l4=$(final "compare density.h0=0.3" "compare triangulator=fast")
[[ "$l4" == *"compare density.h0=0.3 at step "*"error: "*"triangulator: expected bowyer-watson"* ]] ||
  fail "a bad override must keep the last comparison and report the error: $l4"
l5=$(final "compare smoothing_sweeps=0" "key End" "export $out/compare.svg")
[[ "$l5" == *"finished; compare smoothing_sweeps=0 at step "*", finished"* ]] || fail "End moves both to the end: $l5"
n=$(grep -c '<g class="inset">' "$out/compare.svg" 2>/dev/null)
[[ "$n" -eq 3 ]] || fail "the exported view at the end has $n panels, expected 3 (A, B, histograms)"
l6=$(final "compare smoothing_sweeps=0" "step 3" "compare off")
[[ "$l6" != *"compare "* ]] || fail "compare off: $l6"
printf 'compare density.h0=0.3\nstage front\nstep 5\n' > "$out/shot.txt"
run "$domain" --size 1024x768 --script "$out/shot.txt" --screenshot "$out/compare-1024.png" >/dev/null 2>&1 ||
  fail "screenshot at 1024x768"

# Play moves both; a 1920x1080 window for the look.
printf 'compare triangulator=lo\nstage delaunay\nspeed 600\nplay 20\n' > "$out/play.txt"
log=$(run "$domain" --size 1920x1080 --script "$out/play.txt" --screenshot "$out/compare-1920.png" 2>&1); rc=$?
[[ $rc -eq 0 ]] || fail "play script: exit $rc: $log"
[[ "$log" == *"hymesh-view: step "*", delaunay; compare triangulator=delaunay-front at step "*", delaunay"* ]] ||
  fail "play: both in the delaunay stage: $log"

# Lesson 05's last beat compares uniform with geometric layers; the beat before it does not.
lesson() {
  printf '%s\n' "$@" > "$out/l.txt"
  run --lesson "$src/lessons/05-structured-layers.json" --size 1024x768 --script "$out/l.txt" \
    --screenshot "$out/lesson-1024.png" 2>&1 | grep '^hymesh-view: step ' | tail -1
}
l7=$(lesson "beat 4" "next")
[[ "$l7" == *"beat 5/5; compare zones[0].distribution=uniform at step "* ]] || fail "beat 5 compares: $l7"
l8=$(lesson "beat 5" "prev")
[[ "$l8" == *"beat 4/5"* && "$l8" != *"compare "* ]] || fail "beat 4 does not compare: $l8"
cp "$out/lesson-1024.png" "$out/lesson-beat4-1024.png" 2>/dev/null
lesson "beat 5" >/dev/null

[[ $fails -eq 0 ]] && echo "viewer_compare: all passed"
exit $((fails > 0))
