#!/usr/bin/env bash
# `hymesh animate` figures: a GIF stores each frame's changed rectangle only, so the Delaunay run
# of naca0012 (99 frames at 400x300) is at most twice its MP4 (measured 267 KB against 187 KB,
# 1.43x; before, with every frame whole, the 800x600 run of 203 frames was 17.5 MB against
# 0.57 MB); the GIF is checked frame by frame in tests/snapshot/test_gif_writer.cpp. STAGE:0 is
# drawn by that stage: `render --at delaunay:0` is the picture of `delaunay:1` (the set-up step
# only prepares) but for the step number, not the front's last picture that `--at front`, the same
# global step, draws; animate's first frame of `--from delaunay:0` is the same picture.
# Usage: animate_gif.sh HYMESH SOURCE_DIR
set -u
hymesh=$1; src=$2; fails=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL $*"; fails=$((fails + 1)); }
dom="$src/lessons/domains/naca0012.json"
run() { timeout 120 "$hymesh" "$@" >"$tmp/log" 2>&1 || fail "hymesh $*: $(cat "$tmp/log")"; }

# 1. GIF against MP4, the same frames.
run animate "$dom" --from delaunay:0 --to delaunay --size 400x300 -o "$tmp/d.gif"
[[ "$(head -c 6 "$tmp/d.gif")" == "GIF89a" ]] || fail "d.gif is not a GIF89a"
if command -v ffmpeg >/dev/null; then
  run animate "$dom" --from delaunay:0 --to delaunay --size 400x300 -o "$tmp/d.mp4"
  gif=$(stat -c %s "$tmp/d.gif"); mp4=$(stat -c %s "$tmp/d.mp4")
  (( gif > 0 && mp4 > 0 && gif <= 2 * mp4 )) || fail "GIF $gif bytes against MP4 $mp4 bytes: more than 2x"
else
  echo "SKIP the GIF/MP4 comparison: no ffmpeg on PATH"
fi

# 2. STAGE:0 is that stage's picture.
sq="$src/lessons/domains/square-hole.json"
run render "$sq" --at delaunay:0 -o "$tmp/d0.svg"
run render "$sq" --at delaunay:1 -o "$tmp/d1.svg"
run render "$sq" --at front -o "$tmp/f.svg"
step0=$(grep -o 'step [0-9]*' "$tmp/d0.svg" | head -1); step1=$(grep -o 'step [0-9]*' "$tmp/d1.svg" | head -1)
[[ -n "$step0" && "$step0" != "$step1" ]] || fail "delaunay:0 and delaunay:1 should name different steps ($step0, $step1)"
grep -q '<title>Delaunay insertion: ' "$tmp/d0.svg" || fail "render --at delaunay:0 is not titled by the Delaunay stage"
grep -q '<title>Delaunay insertion: ' "$tmp/f.svg" && fail "render --at front is titled by the Delaunay stage"
# The same drawing as after the set-up step, once the titles (the step numbers) are set aside:
# the text blocks (<g><title>... up to their closing </g> line) and the glyph outlines they use.
untitled() { sed '/^<g><title>/,/^<\/g>$/d; /^<title>/d; /^<defs>/,/^<\/defs>/d' "$1"; }
untitled "$tmp/d0.svg" >"$tmp/d0.txt"; untitled "$tmp/d1.svg" >"$tmp/d1.txt"
[[ -s "$tmp/d0.txt" ]] || fail "render --at delaunay:0 wrote no drawing"
cmp -s "$tmp/d0.txt" "$tmp/d1.txt" || fail "render --at delaunay:0 differs from delaunay:1 beyond the step number"
cmp -s "$tmp/d0.svg" "$tmp/f.svg" && fail "render --at delaunay:0 draws the front's picture"
# animate's first frame: a one-frame GIF of delaunay:0 is not the front's end, which is the same step.
run animate "$sq" --from delaunay:0 --to delaunay:0 --size 160x120 -o "$tmp/a0.gif"
run animate "$sq" --from front --to front --size 160x120 -o "$tmp/af.gif"
cmp -s "$tmp/a0.gif" "$tmp/af.gif" && fail "animate --from delaunay:0 starts with the front's picture"

[[ $fails -eq 0 ]] && echo "animate_gif: ok"
exit $(( fails > 0 ))
