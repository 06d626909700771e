#!/usr/bin/env bash
# hymesh-view's one scale control, HiDPI, full screen, follow and the "Go to step" field, under
# Xvfb through the script's `report` line (ViewerApp::report): (1) --ui-scale 2 at 1920x1080
# fits (--check-layout; the help overlay scrolls), the screenshot is 1920x1080, the panels and
# the canvas are at scale 2,
# and the `ui-scale` command changes both at run time; (2) the canvas' lines and markers are
# thicker at --ui-scale 2 (more drawn pixels in presentation mode's view of the same camera);
# (3) with Xft.dpi 192 (content scale 2) --size 3840x2160 on a 3840x2160 screen opens a window
# no larger than the screen (it was 7680x4320), at UI scale 2, and says so on stderr; (4) F11
# makes the window the monitor's size and F11 again restores it; (5) O (follow the current
# operation) frames a small box around the Delaunay insertion and moves with the steps; (6) the
# "Go to step" field shows the current step after seek, step and a lesson beat; (7) a beat framed
# by following its operation stays on that box when the view changes size.
# Usage: viewer_scale.sh HYMESH SOURCE_DIR (run from the build directory).
set -u
hymesh=$1; src=$2
viewer="$(dirname "$hymesh")/hymesh-view"
py=/usr/bin/python3
out=viewer_scale.out; rm -rf "$out"; mkdir -p "$out"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
run() { xvfb-run -a -s "-screen 0 1920x1080x24" "$viewer" "$@"; }
naca="$src/lessons/domains/naca0012-8-layers.json"
size_of() { $py -c "import struct,sys; d=open(sys.argv[1],'rb').read(24); print('%dx%d' % struct.unpack('>II', d[16:24]))" "$1"; }
# field NAME LINE: the value after "NAME " in a report line ("window 1920x1080, ..." -> 1920x1080).
field() { sed -n "s/.*[:,] $1 \([^,]*\).*/\1/p" <<<"$2"; }
reports() { grep "hymesh-view: report:" <<<"$1"; }

# PNG helper (tests/png_util.py): info, stats, diff, ink.
png="$src/tests/png_util.py"

# (1) --ui-scale 2 at 1920x1080: fits, full-size screenshot, panels and canvas at scale 2.
cat > "$out/scale.txt" <<'S'
stage front
report
next
next
report
key F1
frames 1
key F1
ui-scale 1
report
S
log=$(run --lesson "$src/lessons/07-delaunay-insertion.json" --size 1920x1080 --ui-scale 2 --script "$out/scale.txt" \
      --check-layout --screenshot "$out/scale2.png" 2>&1); rc=$?
[[ $rc -eq 0 && "$log" != *"clipped:"* ]] || fail "--ui-scale 2 at 1920x1080: exit $rc: $log"
[[ "$(size_of "$out/scale2.png")" == 1920x1080 ]] || fail "--ui-scale 2: the screenshot is $(size_of "$out/scale2.png")"
r=$(reports "$log")
[[ "$(field ui-scale "$(sed -n 1p <<<"$r")")" == 2 && "$(field canvas-scale "$(sed -n 1p <<<"$r")")" == 2 ]] \
  || fail "--ui-scale 2: expected ui-scale 2 and canvas-scale 2: $r"
[[ "$(field window "$(sed -n 1p <<<"$r")")" == 1920x1080 ]] || fail "--ui-scale 2: the window is not 1920x1080: $r"
[[ "$(field ui-scale "$(sed -n 3p <<<"$r")")" == 1 && "$(field canvas-scale "$(sed -n 3p <<<"$r")")" == 1 ]] \
  || fail "ui-scale 1 at run time: expected ui-scale 1 and canvas-scale 1: $r"
log=$(run "$naca" --size 1024x768 --ui-scale 9 2>&1); rc=$?
[[ $rc -eq 2 && "$log" == *"--ui-scale expects a number from 0.5 to 4, got '9'"* ]] || fail "--ui-scale 9: exit $rc: $log"

# (2) Thicker canvas lines: presentation mode (the view is the whole window, the same camera at
# both scales), the view exported, its drawn pixels counted.
cat > "$out/ink.txt" <<'S'
stage front
key Tab
frames 2
export EXPORT
S
for s in 1 2; do
  sed "s#EXPORT#$out/ink$s.png#" "$out/ink.txt" > "$out/ink$s.txt"
  log=$(run "$naca" --size 1024x768 --ui-scale $s --script "$out/ink$s.txt" 2>&1) || fail "ink at scale $s: $log"
done
ink1=$($py "$png" ink "$out/ink1.png"); ink2=$($py "$png" ink "$out/ink2.png")
[[ "$(size_of "$out/ink1.png")" == "$(size_of "$out/ink2.png")" ]] || fail "the two views differ in size"
(( ink2 * 10 > ink1 * 15 )) || fail "lines at --ui-scale 2 are not thicker: $ink2 drawn pixels against $ink1 at scale 1"

# (3) HiDPI: Xft.dpi 192 (content scale 2) and --size 3840x2160 on a 3840x2160 screen.
cat > "$out/report.txt" <<'S'
report
S
# -noreset: Xvfb would drop the root window's resources when xprop, its first client, disconnects.
log=$(xvfb-run -a -s "-screen 0 3840x2160x24 -noreset" bash -c \
  'xprop -root -format RESOURCE_MANAGER 8s -set RESOURCE_MANAGER "Xft.dpi:	192" && exec "$@"' _ \
  "$viewer" "$naca" --size 3840x2160 --script "$out/report.txt" --screenshot "$out/hidpi.png" 2>&1); rc=$?
r=$(reports "$log")
read -r ww wh < <(tr x ' ' <<<"$(field window "$r")")
[[ $rc -eq 0 && -n "${ww:-}" ]] || fail "HiDPI: exit $rc: $log"
(( ${ww:-99999} <= 3840 && ${wh:-99999} <= 2160 )) || fail "HiDPI: the window is ${ww:-?}x${wh:-?}, larger than the 3840x2160 screen: $log"
read -r pw ph < <(tr x ' ' <<<"$(size_of "$out/hidpi.png")")
(( ${pw:-99999} <= 3840 && ${ph:-99999} <= 2160 )) || fail "HiDPI: the screenshot is ${pw:-?}x${ph:-?}"
[[ "$(field ui-scale "$r")" == 2 ]] || fail "HiDPI: the content scale 2 is not applied: $r"
[[ "$log" == *"larger than the screen's work area 3840x2160"* ]] || fail "HiDPI: the capped size is not reported: $log"

# (4) F11: full screen is the monitor's size; F11 again gives the window back.
cat > "$out/fullscreen.txt" <<'S'
report
key F11
frames 3
report
key F11
frames 3
report
S
log=$(run "$naca" --size 1024x768 --script "$out/fullscreen.txt" 2>&1); rc=$?
r=$(reports "$log")
[[ $rc -eq 0 && $(wc -l <<<"$r") -eq 3 ]] || fail "F11: exit $rc: $log"
[[ "$(field window "$(sed -n 1p <<<"$r")")" == 1024x768 && "$(field fullscreen "$(sed -n 1p <<<"$r")")" == off ]] \
  || fail "F11: the window does not start at 1024x768: $r"
[[ "$(field window "$(sed -n 2p <<<"$r")")" == 1920x1080 && "$(field fullscreen "$(sed -n 2p <<<"$r")")" == on ]] \
  || fail "F11: full screen is not the 1920x1080 monitor: $r"
[[ "$(field window "$(sed -n 3p <<<"$r")")" == 1024x768 && "$(field fullscreen "$(sed -n 3p <<<"$r")")" == off ]] \
  || fail "F11 again: the window is not back at 1024x768: $r"

# (5) Follow the current operation (O): a small box around the Delaunay insertion, moving with it.
cat > "$out/follow.txt" <<'S'
stage delaunay
step 40
report
key O
frames 1
report
step 300
report
key O
key F
frames 1
report
S
log=$(run "$naca" --size 1280x720 --script "$out/follow.txt" 2>&1); rc=$?
r=$(reports "$log")
[[ $rc -eq 0 && $(wc -l <<<"$r") -eq 4 ]] || fail "follow: exit $rc: $log"
width_of() { $py -c "import re,sys; v=[float(x) for x in re.findall(r'[-0-9.e+]+', sys.argv[1])]; print(v[2]-v[0])" "$(field view "$1")"; }
w_off=$(width_of "$(sed -n 1p <<<"$r")"); w_on=$(width_of "$(sed -n 2p <<<"$r")")
[[ "$(field follow "$(sed -n 2p <<<"$r")")" == on && "$(field follow "$(sed -n 4p <<<"$r")")" == off ]] || fail "follow: O does not toggle it: $r"
$py -c "import sys; sys.exit(not float(sys.argv[2]) < 0.5 * float(sys.argv[1]))" "$w_off" "$w_on" \
  || fail "follow: the followed view ($w_on wide) is not much smaller than the whole domain ($w_off): $r"
[[ "$(field view "$(sed -n 2p <<<"$r")")" != "$(field view "$(sed -n 3p <<<"$r")")" ]] || fail "follow: the view did not move with the steps: $r"
[[ "$(field view "$(sed -n 4p <<<"$r")")" == "$(field view "$(sed -n 1p <<<"$r")")" ]] || fail "follow off and F: not the whole domain again: $r"
"$viewer" --help | grep -q "^  O .*follow the current operation" || fail "--help does not list O (follow)"

# (6) The "Go to step" field shows the current step.
cat > "$out/goto.txt" <<'S'
seek 300
report
step 7
report
back 100
report
S
log=$(run "$naca" --size 1280x720 --script "$out/goto.txt" 2>&1); rc=$?
r=$(reports "$log")
[[ $rc -eq 0 && "$(sed -n 1p <<<"$r" | grep -o 'go-to-step [0-9]*, step [0-9]*')" == "go-to-step 300, step 300" &&
   "$(sed -n 2p <<<"$r" | grep -o 'go-to-step [0-9]*, step [0-9]*')" == "go-to-step 307, step 307" &&
   "$(sed -n 3p <<<"$r" | grep -o 'go-to-step [0-9]*, step [0-9]*')" == "go-to-step 207, step 207" ]] \
  || fail "Go to step: the field does not show the current step: exit $rc: $r"
cat > "$out/gobeat.txt" <<'S'
beat 3
report
S
log=$(run --lesson "$src/lessons/06-advancing-front.json" --size 1280x720 --script "$out/gobeat.txt" 2>&1); rc=$?
r=$(reports "$log")
field_step=$(grep -o 'go-to-step [0-9]*' <<<"$r" | cut -d' ' -f2); step=$(grep -o ', step [0-9]*' <<<"$r" | cut -d' ' -f3)
[[ $rc -eq 0 && -n "$field_step" && "$field_step" == "$step" && "$step" != 0 ]] || fail "Go to step at a beat: $r"

# (7) A beat framed by following its operation (lesson 7 beat 2 gives no camera) stays framed on
# that box when the view changes size (Tab and back): the same centre, the same view after.
cat > "$out/refit.txt" <<'S'
beat 2
report
key Tab
frames 2
report
key Tab
frames 2
report
S
log=$(run --lesson "$src/lessons/07-delaunay-insertion.json" --size 1280x720 --script "$out/refit.txt" 2>&1); rc=$?
r=$(reports "$log")
[[ $rc -eq 0 && $(wc -l <<<"$r") -eq 3 ]] || fail "refit: exit $rc: $log"
$py - "$(field view "$(sed -n 1p <<<"$r")")" "$(field view "$(sed -n 2p <<<"$r")")" "$(field view "$(sed -n 3p <<<"$r")")" <<'PY' \
  || fail "refit: the beat's follow box is not kept when the view changes size: $r"
import re, sys
a, b, c = ([float(x) for x in re.findall(r'[-0-9.e+]+', v)] for v in sys.argv[1:4])
centre = lambda v: ((v[0] + v[2]) / 2, (v[1] + v[3]) / 2)
size = max(a[2] - a[0], a[3] - a[1])
ok = all(abs(p - q) < 1e-4 * size for p, q in zip(centre(a), centre(b))) and all(abs(p - q) < 1e-4 * size for p, q in zip(a, c))
sys.exit(0 if ok else 1)
PY

echo "viewer_scale: $fails failed"
[[ $fails -eq 0 ]]
