#!/usr/bin/env bash
# The real hymesh-view window under Xvfb, driven by scripts: (1) NACA0012 stepped, sent back,
# sought, a layer toggled, zoomed, panned, clicked: exit 0, the reported step is right, the
# screenshot has the window size and is not blank; (2) the view exported as PNG holds the same
# pixels as `hymesh render` of the same state and size; (3) a click on the timeline bar seeks to
# the first stage; (4) a broken file on the command line and (5) one opened after a good file
# leave the viewer running (exit 0) with the error panel in the screenshot and, in (5), the last
# good state kept; (5b) the domain's and the pipeline's warnings are reported; (6) an unknown
# script command exits 2 naming its line.
# Usage: viewer_basic.sh HYMESH SOURCE_DIR (run from the build directory).
set -u
hymesh=$1; src=$2
viewer="$(dirname "$hymesh")/hymesh-view"
py=/usr/bin/python3
out=viewer_basic.out; rm -rf "$out"; mkdir -p "$out"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
run() { xvfb-run -a -s "-screen 0 1600x1000x24" "$viewer" "$@"; }

# PNG helper (tests/png_util.py): info, stats, diff, ink.
png="$src/tests/png_util.py"

# (1) + (2): stepping, layers, camera, click; export of the fitted view in the light palette.
cat > "$out/basic.txt" <<'S'
# stepping
step 5
back 2
seek 120
palette light
export viewer_basic.out/view120.png
palette dark
layer samples off
layer labels on
step          # one more
zoom 2
pan 40 -25
key Right
key Shift+Left
click 900 300
frames 2
S
log=$(run "$src/lessons/domains/naca0012.json" --size 1400x900 --script "$out/basic.txt" --screenshot "$out/basic.png"); rc=$?
[[ $rc -eq 0 ]] || fail "basic script: exit $rc"
[[ "$log" == *"step 112, sample"*"pinned ("* ]] || fail "basic script: expected step 112 in the sample stage with a pinned point, got: $log"
read -r w h colours red < <($py "$png" stats "$out/basic.png")
[[ "$w $h" == "1400 900" ]] || fail "basic screenshot is ${w}x${h}, expected 1400x900"
[[ ${colours:-0} -gt 200 ]] || fail "basic screenshot looks blank ($colours colours)"
[[ $(stat -c %s "$out/basic.png") -gt 50000 ]] || fail "basic screenshot is suspiciously small"
basic_red=${red:-0}

read -r vw vh < <($py "$png" info "$out/view120.png")
"$hymesh" render "$src/lessons/domains/naca0012.json" --step 120 --size "${vw}x${vh}" --palette light -o "$out/cli120.png" >/dev/null \
  || fail "hymesh render failed"
frac=$($py "$png" diff "$out/view120.png" "$out/cli120.png")
$py -c "import sys; sys.exit(0 if float('$frac') < 0.005 else 1)" \
  || fail "viewer export and hymesh render differ in a fraction $frac of the pixels"

# (3) A click on the first segment of the timeline bar (bottom panel at y >= 590 in a 1400x900
# window, left panel 330 wide) goes back to the first stage's first step.
printf 'seek 300\nclick 420 612\n' > "$out/timeline.txt"
log=$(run "$src/lessons/domains/naca0012.json" --size 1400x900 --script "$out/timeline.txt"); rc=$?
[[ $rc -eq 0 && "$log" == *"step 0, sample"* ]] || fail "timeline click: exit $rc, $log"

# (4) A broken file on the command line: the window runs and shows the error.
grep -v '^export' "$out/basic.txt" > "$out/bad.txt"  # the same commands, nothing to export
log=$(run "$src/tests/data/bad/open-loop.json" --size 1400x900 --script "$out/bad.txt" --screenshot "$out/bad.png" 2>&1); rc=$?
[[ $rc -eq 0 ]] || fail "bad file: exit $rc (crashed?): $log"
[[ "$log" == *"no domain loaded; error: "*"open-loop.json"*"open"* ]] || fail "bad file: the error is not reported: $log"
read -r w h colours red < <($py "$png" stats "$out/bad.png")
[[ "$w $h" == "1400 900" && ${red:-0} -gt 20000 && ${red:-0} -gt $((basic_red * 4)) ]] \
  || fail "bad file: no error panel in the screenshot (${w}x${h}, $red reddish pixels vs $basic_red)"

# (5) A broken file opened after a good one keeps the last good state.
printf 'seek 50\nopen %s\nframes 2\n' "$src/tests/data/bad/open-loop.json" > "$out/reopen.txt"
log=$(run "$src/lessons/domains/naca0012.json" --size 1400x900 --script "$out/reopen.txt" --screenshot "$out/reopen.png"); rc=$?
[[ $rc -eq 0 && "$log" == *"step 50, sample; error: "*"open-loop.json"* ]] || fail "reopen: exit $rc, $log"

# An export with nothing loaded is an error of the script (exit 1), not a blank file.
printf 'export %s\n' "$out/none.png" > "$out/none.txt"
err=$(run "$src/tests/data/bad/open-loop.json" --script "$out/none.txt" 2>&1 >/dev/null); rc=$?
[[ $rc -eq 1 && "$err" == *"none.txt:1: export failed: no domain loaded"* && ! -e "$out/none.png" ]] \
  || fail "export without a domain: exit $rc, $err"

# (5b) The domain reader's and the pipeline's warnings reach the viewer: a hole running the wrong
# way (reversed on reading) and an interior loop no ring uses (left out by the pipeline).
$py - "$src/lessons/domains/square-hole.json" "$out/warned.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["loops"][1]["curves"][0]["ccw"] = True
d["loops"].append({"name": "lonely", "kind": "interior",
                   "curves": [{"type": "circle", "center": [0.6, 0.6], "radius": 0.3, "ccw": False}]})
json.dump(d, open(sys.argv[2], "w"))
PY
printf 'frames 1\n' > "$out/warn0.txt"
log=$(run "$out/warned.json" --script "$out/warn0.txt" 2>&1); rc=$?
[[ $rc -eq 0 && "$log" == "hymesh-view: step 0, sample; 1 warning" ]] || fail "domain warning: exit $rc, $log"
printf 'key End\nframes 1\n' > "$out/warn1.txt"
log=$(run "$out/warned.json" --script "$out/warn1.txt" 2>&1); rc=$?
[[ $rc -eq 0 && "$log" == *", finished; 2 warnings" ]] || fail "pipeline warning: exit $rc, $log"

# (6) Script errors: exit 2 with the line number, before any window work.
printf 'step 3\n\n# fine\nwobble 4\n' > "$out/unknown.txt"
err=$(run "$src/lessons/domains/naca0012.json" --script "$out/unknown.txt" 2>&1 >/dev/null); rc=$?
[[ $rc -eq 2 && "$err" == *"unknown.txt:4: unknown command 'wobble'"* ]] || fail "unknown command: exit $rc, $err"
printf 'layer nosuch on\n' > "$out/badlayer.txt"
err=$(run "$src/lessons/domains/naca0012.json" --script "$out/badlayer.txt" 2>&1 >/dev/null); rc=$?
[[ $rc -eq 2 && "$err" == *"badlayer.txt:1: unknown layer 'nosuch'"* ]] || fail "unknown layer: exit $rc, $err"
printf 'step 1\nframes 1e15\n' > "$out/frames.txt"
err=$(run "$src/lessons/domains/naca0012.json" --script "$out/frames.txt" 2>&1 >/dev/null); rc=$?
[[ $rc -eq 2 && "$err" == *"frames.txt:2: frames: at most 1000000 frames, got '1e15'"* ]] || fail "frames 1e15: exit $rc, $err"

echo "viewer_basic: $fails failed"
[[ $fails -eq 0 ]]
