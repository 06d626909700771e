#!/usr/bin/env bash
# `hymesh render --histogram NAME`: a bad name, a missing name, or an option the chart cannot
# honour is one line on stderr, exit status 2, and no output file; a good name writes a PNG and
# an SVG (the same Scene) whose bars are in the --quality colours and whose caption has the counts.
# Usage: histogram.sh HYMESH SOURCE_DIR
set -u
hymesh=$1; src=$2; fails=0
domain="$src/lessons/domains/square-hole.json"
out_dir=$(mktemp -d); trap 'rm -rf "$out_dir"' EXIT
fail() { echo "FAIL $*"; fails=$((fails + 1)); }

# expect_usage_error FRAGMENT ARGS...: rc 2, one stderr line holding FRAGMENT, nothing written.
expect_usage_error() {
  local fragment=$1; shift
  timeout 60 "$hymesh" render "$domain" -o "$out_dir/h.png" "$@" >/dev/null 2>"$out_dir/.err"; local rc=$?
  local err; err=$(cat "$out_dir/.err"); rm -f "$out_dir/.err"
  local lines; lines=$(printf '%s\n' "$err" | wc -l)
  [[ $rc -eq 2 ]] || fail "'$*': exit status $rc, expected 2"
  [[ $lines -eq 1 ]] || fail "'$*': $lines lines on stderr: $err"
  [[ "$err" == "hymesh render: "*"$fragment"* ]] || fail "'$*': message '$err' lacks '$fragment'"
  [[ -z "$(ls -A "$out_dir")" ]] && return
  fail "'$*': left output behind: $(ls -A "$out_dir")"; rm -rf "${out_dir:?}"/* "$out_dir"/.[!.]*
}
expect_usage_error "--histogram expects min-angle, max-angle, radius-ratio or jacobian, got 'scaled-jacobian'" \
  --histogram scaled-jacobian
expect_usage_error "got 'min_angle'" --histogram min_angle
expect_usage_error "--histogram: 1 required NAME missing" --histogram
expect_usage_error "--view does not apply to --histogram" --histogram min-angle --view 0,0,1,1
expect_usage_error "--quality does not apply to --histogram" --histogram min-angle --quality
expect_usage_error "--histogram: At Most 1 required but received 2" --histogram min-angle --histogram max-angle

# A good name: the PNG and the SVG of the same chart.
if ! timeout 120 "$hymesh" render "$domain" -o "$out_dir/min.png" --histogram min-angle --size 800x600 >/dev/null; then
  fail "render --histogram min-angle to PNG"
fi
[[ "$(head -c 8 "$out_dir/min.png" 2>/dev/null | od -An -c | tr -d ' ')" == '211PNG\r\n032\n' ]] || fail "min.png is not a PNG"
timeout 120 "$hymesh" render "$domain" -o "$out_dir/min.svg" --histogram min-angle >/dev/null || fail "render to SVG"
svg=$(cat "$out_dir/min.svg" 2>/dev/null)
triangles=$("$hymesh" mesh "$domain" -o "$out_dir/m.msh" --stats - | sed -n 's/^  "triangles": \([0-9]*\),$/\1/p')
[[ -n "$triangles" ]] || fail "mesh --stats gave no triangle count"
[[ "$svg" == *"<title>Triangle minimum angle: "* ]] || fail "SVG title"
[[ "$svg" == *"<title>$triangles triangles (final mesh, step "*"): min "*"</title>"* ]] || fail "SVG caption with $triangles triangles"
[[ "$svg" == *'<g class="quality_good"'* ]] || fail "SVG has no good bars"
[[ "$svg" == *'<g class="axis"'* ]] || fail "SVG has no axes"
[[ "$svg" == *'<g class="threshold"'* ]] || fail "SVG has no thresholds"
# Every other measure renders too; the square with a hole has no quads.
for name in max-angle radius-ratio; do
  timeout 120 "$hymesh" render "$domain" -o "$out_dir/$name.svg" --histogram "$name" >/dev/null || fail "render --histogram $name"
  grep -q '<g class="bar"' "$out_dir/$name.svg" 2>/dev/null || fail "$name: no bars"
done
timeout 120 "$hymesh" render "$domain" -o "$out_dir/j.svg" --histogram jacobian >/dev/null || fail "render --histogram jacobian"
grep -q '<title>no quads yet (final mesh, step [0-9]*)</title>' "$out_dir/j.svg" 2>/dev/null || fail "jacobian of a mesh without quads"
# Before the triangles exist: an empty chart that says so.
timeout 120 "$hymesh" render "$domain" -o "$out_dir/s.svg" --histogram min-angle --stage sample >/dev/null || fail "render at sampling"
grep -q '<title>no triangles yet (end of Sample boundary, step [0-9]*)</title>' "$out_dir/s.svg" 2>/dev/null || fail "min-angle before the triangles exist"
echo "histogram: $fails failed"
[[ $fails -eq 0 ]]
