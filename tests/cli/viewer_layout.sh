#!/usr/bin/env bash
# hymesh-view's layout at the window sizes of a lecture hall, under Xvfb with --check-layout
# (ImGui's own record of each window's content extent, and the text the stage bar had to cut):
# at 1024x768 (a common projector), 1280x720, 1920x1080 and 3840x2160, stepping through every
# stage of NACA0012 with 8 layers, a parameter change, a bad value, and a lesson's beats (the last an exercise), nothing
# is clipped (exit 0, no "clipped:" line) and the screenshot has the window's size; a window too
# small for the panels (640x480) is reported, one line per clipped panel, with exit 3. The help
# overlay (F1) fits too, and presentation mode (Tab) gives the view the whole window (its PNG
# export has the window's size) and comes back with the panels.
# Usage: viewer_layout.sh HYMESH SOURCE_DIR (run from the build directory).
set -u
hymesh=$1; src=$2
viewer="$(dirname "$hymesh")/hymesh-view"
out=viewer_layout.out; rm -rf "$out"; mkdir -p "$out"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
run() { xvfb-run -a -s "-screen 0 3840x2160x24" "$viewer" "$@"; }
size_of() { /usr/bin/python3 -c "import struct,sys; d=open(sys.argv[1],'rb').read(24); print('%dx%d' % struct.unpack('>II', d[16:24]))" "$1"; }

cat > "$out/domain.txt" <<'S'
seek 466
stage front
seek 2645
stage delaunay
step 40
stage recover
stage smooth
key End
set zones[0].layers 5
set zones[0].layers -3
key Escape
seek 300
key F1
frames 1
S
cat > "$out/lesson.txt" <<'S'
next
next
key Tab
frames 2
export viewer_layout.out/presentation.png
key Tab
next
next
next
S
for size in 1024x768 1280x720 1920x1080 3840x2160; do
  log=$(run "$src/lessons/domains/naca0012-8-layers.json" --size "$size" --script "$out/domain.txt" --check-layout \
        --screenshot "$out/domain-$size.png" 2>&1); rc=$?
  [[ $rc -eq 0 && "$log" != *"clipped:"* ]] || fail "$size, domain: exit $rc: $log"
  [[ "$(size_of "$out/domain-$size.png")" == "$size" ]] || fail "$size: the screenshot is $(size_of "$out/domain-$size.png")"
  log=$(run --lesson "$src/lessons/06-advancing-front.json" --size "$size" --script "$out/lesson.txt" --check-layout \
        --screenshot "$out/lesson-$size.png" 2>&1); rc=$?
  [[ $rc -eq 0 && "$log" != *"clipped:"* && "$log" == *"beat 6/6; exercise next-point asking"* ]] || fail "$size, lesson: exit $rc: $log"
  [[ "$(size_of "$out/presentation.png")" == "$size" ]] || fail "$size: presentation mode's view is $(size_of "$out/presentation.png")"
  [[ "$(size_of "$out/lesson-$size.png")" == "$size" ]] || fail "$size: the lesson screenshot is $(size_of "$out/lesson-$size.png")"
  rm -f "$out/presentation.png"
done

# The check sees clipping: 640x480 is too narrow for the side windows' rows.
log=$(run "$src/lessons/domains/naca0012-8-layers.json" --size 640x480 --script "$out/domain.txt" --check-layout 2>&1); rc=$?
[[ $rc -eq 3 && "$log" == *"hymesh-view: clipped: "*": content "*" px wide in "*" px"* ]] || fail "640x480: expected clipped panels and exit 3, got exit $rc: $log"
[[ $(grep -c "clipped:" <<<"$log") -eq $(grep "clipped:" <<<"$log" | cut -d: -f3,4 | sed 's/[0-9]//g' | sort -u | wc -l) ]] \
  || fail "640x480: a panel is reported twice for the same kind of problem: $log"

echo "viewer_layout: $fails failed"
[[ $fails -eq 0 ]]
