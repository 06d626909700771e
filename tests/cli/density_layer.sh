#!/usr/bin/env bash
# `hymesh render --layer density`: h(x, y) as a colour map with a legend, in the PNG and in the
# SVG. A bad layer name, or --layer with --histogram, is one line on stderr, exit status 2 and no
# file. With the layer the PNG is coloured inside the domain (viridis: the point source's corner
# dark, far from it yellow), not in the hole nor outside the L; without it the plate is not.
# Usage: density_layer.sh HYMESH SOURCE_DIR
set -u
hymesh=$1; src=$2; fails=0
domain="$src/tests/data/density-source.json"
out_dir=$(mktemp -d); trap 'rm -rf "$out_dir"' EXIT
fail() { echo "FAIL $*"; fails=$((fails + 1)); }

expect_usage_error() {
  local fragment=$1; shift
  timeout 60 "$hymesh" render "$domain" -o "$out_dir/d.png" "$@" >/dev/null 2>"$out_dir/.err"; local rc=$?
  local err; err=$(cat "$out_dir/.err"); rm -f "$out_dir/.err"
  [[ $rc -eq 2 ]] || fail "'$*': exit status $rc, expected 2"
  [[ $(printf '%s\n' "$err" | wc -l) -eq 1 ]] || fail "'$*': more than one line on stderr: $err"
  [[ "$err" == "hymesh render: "*"$fragment"* ]] || fail "'$*': message '$err' lacks '$fragment'"
  [[ -z "$(ls -A "$out_dir")" ]] || { fail "'$*': left output behind"; rm -rf "${out_dir:?}"/*; }
}
expect_usage_error "--layer expects density, got 'densty'" --layer densty
expect_usage_error "--layer does not apply to --histogram" --layer density --histogram min-angle

# The figure: 400x400 of the 4x4 L (fit view, 5 % margin): world (x, y) -> pixel.
timeout 120 "$hymesh" render "$domain" --at sample -o "$out_dir/d.png" --layer density --size 400x400 >/dev/null ||
  fail "render --layer density to PNG"
timeout 120 "$hymesh" render "$domain" --at sample -o "$out_dir/plain.png" --size 400x400 >/dev/null ||
  fail "render without the layer"
/usr/bin/python3 - "$out_dir/d.png" "$out_dir/plain.png" "$src/tests" <<'PY' || fail "PNG pixels (see above)"
import sys
sys.path.insert(0, sys.argv[3])
from png_util import read_png, pixel_at
d_image, plain_image = read_png(sys.argv[1]), read_png(sys.argv[2])
d = lambda x, y: pixel_at(d_image, x, y)
plain = lambda x, y: pixel_at(plain_image, x, y)
ppu = 400 / (4 * 1.1)  # the fit camera's 5 % margin on each side
px = lambda x, y: (int(200 + (x - 2) * ppu), int(200 - (y - 2) * ppu))
white = (255, 255, 255)
bad = []
for name, (x, y) in {'the hole': (1, 1), 'outside the L': (3, 3)}.items():
    if d(*px(x, y)) != white: bad.append(f'{name} is coloured: {d(*px(x, y))}')
far, near = d(*px(3.5, 0.5)), d(*px(2.07, 1.93))
if not (far[0] > 200 and far[1] > 200 and far[2] < 100): bad.append(f'far from the source not yellow: {far}')
if not (near[2] > near[1] and near[0] < 120): bad.append(f'near the source not dark blue/purple: {near}')
if plain(*px(3.5, 0.5)) != white: bad.append(f'without the layer the plate is coloured: {plain(*px(3.5, 0.5))}')
for b in bad: print(b)
sys.exit(1 if bad else 0)
PY

# The SVG: the field as an embedded PNG and a legend with its title and ticks; without the layer, neither.
timeout 120 "$hymesh" render "$domain" --at sample -o "$out_dir/d.svg" --layer density >/dev/null || fail "render to SVG"
timeout 120 "$hymesh" render "$domain" --at sample -o "$out_dir/plain.svg" >/dev/null || fail "render to SVG without it"
grep -q '<image class="density" [^>]*href="data:image/png;base64,' "$out_dir/d.svg" || fail "SVG has no field image"
grep -q '<g class="legend">' "$out_dir/d.svg" || fail "SVG has no legend"
grep -q 'class="density"\|class="legend"' "$out_dir/plain.svg" && fail "SVG without the layer has it"
exit $((fails > 0))
