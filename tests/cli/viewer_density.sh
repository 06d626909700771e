#!/usr/bin/env bash
# The viewer's density layer under Xvfb: off by default (an exported SVG has no field), on with
# `layer density on` (the field image and its legend in the SVG export, like `render --layer
# density`), and in lesson 3 on at the beats that ask for it ("density": true) and off at the
# others.
# Usage: viewer_density.sh HYMESH SOURCE_DIR (run from the build directory).
set -u
hymesh=$1; src=$2
viewer="$(dirname "$hymesh")/hymesh-view"
out=viewer_density.out; rm -rf "$out"; mkdir -p "$out"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
run() { xvfb-run -a -s "-screen 0 1600x1000x24" timeout 300 "$viewer" "$@" >/dev/null; }
has_field() { grep -q '<image class="density" ' "$1" && grep -q '<g class="legend">' "$1"; }

printf 'frames 2\nexport %s\nlayer density on\nframes 2\nexport %s\n' "$out/off.svg" "$out/on.svg" > "$out/layer.txt"
run "$src/lessons/domains/naca0012.json" --size 1000x700 --script "$out/layer.txt" || fail "viewer script (layer) failed"
[[ -f "$out/off.svg" ]] && ! has_field "$out/off.svg" || fail "the density layer is on by default"
has_field "$out/on.svg" || fail "'layer density on' exported no field and legend"

printf 'beat 1\nframes 2\nexport %s\nbeat 2\nframes 2\nexport %s\nbeat 3\nframes 2\nexport %s\n' \
  "$out/b1.svg" "$out/b2.svg" "$out/b3.svg" > "$out/lesson.txt"
run --lesson "$src/lessons/03-density-and-sampling.json" --size 1000x700 --script "$out/lesson.txt" ||
  fail "viewer script (lesson) failed"
has_field "$out/b1.svg" || fail "lesson 3 beat 1 shows no density"
[[ -f "$out/b2.svg" ]] && ! has_field "$out/b2.svg" || fail "lesson 3 beat 2 shows the density it does not ask for"
has_field "$out/b3.svg" || fail "lesson 3 beat 3 shows no density"
exit $((fails > 0))
