#!/usr/bin/env bash
# The viewer draws only what changed (issue 18): under Xvfb, a scripted viewer left idle for 60
# frames redraws the window at most once and does not redraw its mesh view; a step redraws both
# (the view once); a zoom redraws the view; idle again, nothing. Read from the `report` lines'
# "frames F, redrawn R, mesh drawn V".
# Usage: viewer_idle.sh HYMESH SOURCE_DIR (run from the build directory).
set -u
hymesh=$1; src=$2
viewer="$(dirname "$hymesh")/hymesh-view"
out=viewer_idle.out; rm -rf "$out"; mkdir -p "$out"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

cat > "$out/idle.txt" <<'S'
frames 10
report
frames 60
report
step 1
frames 5
report
zoom 1.5
frames 5
report
frames 60
report
S
log=$(xvfb-run -a -s "-screen 0 1600x1000x24" "$viewer" "$src/lessons/domains/annulus.json" --size 1200x800 \
        --script "$out/idle.txt" 2>&1); rc=$?
[[ $rc -eq 0 ]] || fail "script: exit $rc: $log"
mapfile -t reports < <(printf '%s\n' "$log" | grep "report:")
[[ ${#reports[@]} -eq 5 ]] || { echo "FAIL: expected 5 reports, got ${#reports[@]}: $log"; exit 1; }
field() {  # report index, name: the number after the name
  [[ "${reports[$1]}" =~ $2\ ([0-9]+) ]] && echo "${BASH_REMATCH[1]}" || echo -1
}
for i in 0 1 2 3 4; do
  r[$i]=$(field $i "redrawn"); v[$i]=$(field $i "mesh drawn"); f[$i]=$(field $i "frames")
  [[ ${r[$i]} -ge 0 && ${v[$i]} -ge 1 ]] || fail "report $i has no redrawn / mesh drawn counts: ${reports[$i]}"
done
(( f[1] - f[0] == 60 )) || fail "frames: expected 60 more between reports 0 and 1, got ${f[0]} -> ${f[1]}"
(( r[1] - r[0] <= 1 )) || fail "idle: the window was redrawn $(( r[1] - r[0] )) times in 60 frames"
(( v[1] == v[0] )) || fail "idle: the mesh view was drawn $(( v[1] - v[0] )) times in 60 frames"
(( v[2] == v[1] + 1 )) || fail "a step: the mesh view was drawn $(( v[2] - v[1] )) times, expected once"
(( r[2] > r[1] )) || fail "a step: the window was not redrawn"
(( v[3] == v[2] + 1 )) || fail "a zoom: the mesh view was drawn $(( v[3] - v[2] )) times, expected once"
(( r[4] - r[3] <= 1 && v[4] == v[3] )) || fail "idle again: redrawn $(( r[4] - r[3] )), mesh drawn $(( v[4] - v[3] ))"

[[ $fails -eq 0 ]] && echo "viewer_idle: all checks passed"
exit $(( fails > 0 ))
