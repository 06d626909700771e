#!/usr/bin/env bash
# Predict-the-next-step exercises in the real hymesh-view window under Xvfb at 1024x768, driven by
# scripts: (1) lesson 6's exercise beat: a guess by world coordinates on the accepted point
# (`guess X Y`), `reveal`, and a second exercise asked by hand (`exercise cavity`, revealed with
# no guess), written by `export-scores`: the CSV has the header, the lesson's row (beat, kind,
# step, a score near 1) and the free row (score 0), and is the same byte for byte on a second run;
# the layout holds (--check-layout). (2) lesson 7's exercise beat with a real click at the centre
# of the view (the beat frames the point to insert there, so the click takes the triangle it lies
# in, which is in its cavity): a score above 0 with no extra triangle. (3) `guess` with no
# exercise asking and `exercise flip` with none ahead fail naming the line (exit 1).
# Usage: viewer_exercise.sh HYMESH SOURCE_DIR (run from the build directory).
set -u
hymesh=$1; src=$2
viewer="$(dirname "$hymesh")/hymesh-view"
out=viewer_exercise.out; rm -rf "$out"; mkdir -p "$out"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
run() { xvfb-run -a -s "-screen 0 1600x1000x24" "$viewer" "$@"; }
l6="$src/lessons/06-advancing-front.json"; l7="$src/lessons/07-delaunay-insertion.json"
last6=$(/usr/bin/python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['beats']))" "$l6")
last7=$(/usr/bin/python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['beats']))" "$l7")

# (1) The accepted point of the step after lesson 6's exercise beat, as `hymesh steps` tells it.
step6=$("$hymesh" steps "$l6" --beat "$last6" 2>/dev/null | head -1)
cat > "$out/one.txt" <<S
beat $last6
frames 2
guess GUESS_X GUESS_Y
frames 2
reveal
frames 2
exercise cavity
reveal
export-scores $out/one.csv
export-scores $out/one-again.csv
S
S
