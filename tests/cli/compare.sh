#!/usr/bin/env bash
# `hymesh render --compare PATH=VALUE`: a bad override (no '=', an unknown key of the domain, a bad
# option value, an option of a wrong kind) is one line on stderr, a non-zero exit and no file; good
# ones write a PNG and an SVG of two panels (the SVG has two insets and, at the end, a third with
# the histograms), and the command says how many elements each has alone.
# Usage: compare.sh HYMESH SOURCE_DIR
set -u
hymesh=$1; src=$2; fails=0
domain="$src/lessons/domains/square-hole.json"
out_dir=$(mktemp -d); trap 'rm -rf "$out_dir"' EXIT
fail() { echo "FAIL $*"; fails=$((fails + 1)); }

# expect_error FRAGMENT ARGS...: non-zero exit, one stderr line holding FRAGMENT, nothing written.
expect_error() {
  local fragment=$1; shift
  timeout 60 "$hymesh" render "$domain" -o "$out_dir/c.png" "$@" >/dev/null 2>"$out_dir/.err"; local rc=$?
  local err; err=$(cat "$out_dir/.err"); rm -f "$out_dir/.err"
  local lines; lines=$(printf '%s\n' "$err" | wc -l)
  [[ $rc -ne 0 ]] || fail "'$*': exit status 0"
  [[ $lines -eq 1 ]] || fail "'$*': $lines lines on stderr: $err"
  [[ "$err" == "hymesh"*": "*"$fragment"* ]] || fail "'$*': message '$err' lacks '$fragment'"
  [[ -z "$(ls -A "$out_dir")" ]] && return
  fail "'$*': left output behind: $(ls -A "$out_dir")"; rm -rf "${out_dir:?}"/* "$out_dir"/.[!.]*
}
expect_error "expected PATH=VALUE" --compare density
expect_error "expected PATH=VALUE" --compare =3
expect_error "triangulator: expected bowyer-watson (bw) or delaunay-front (lo), got 'fast'" --compare triangulator=fast
expect_error "smoothing_sweeps: expected a whole number" --compare smoothing_sweeps=-2
expect_error "density.nope: no such key" --compare density.nope.x=1
expect_error "zones: no such key" --compare zones[0].layers=3
expect_error "unknown stage 'mesh'" --compare density.h0=0.3 --at mesh:3

# Good overrides: a PNG and an SVG, with the panels and the histogram chart at the end.
out=$(timeout 120 "$hymesh" render "$domain" -o "$out_dir/end.png" --compare density.h0=0.3 --size 800x600) ||
  fail "render --compare to PNG"
[[ "$out" == *"elements in A only"*"in B only"* ]] || fail "no difference counts: $out"
[[ "$(head -c 8 "$out_dir/end.png" 2>/dev/null | od -An -c | tr -d ' ')" == '211PNG\r\n032\n' ]] || fail "end.png is not a PNG"
timeout 120 "$hymesh" render "$domain" -o "$out_dir/end.svg" --compare density.h0=0.3 >/dev/null || fail "render --compare to SVG"
n=$(grep -c '<g class="inset">' "$out_dir/end.svg")
[[ $n -eq 3 ]] || fail "end.svg has $n panels, expected 3 (A, B, histograms)"
grep -q 'B (density.h0=0.3)' "$out_dir/end.svg" || fail "end.svg: the chart does not name B"
grep -q '<g class="highlight"' "$out_dir/end.svg" || fail "end.svg: no highlighted elements"
# In the middle of a stage: two panels, no chart; Lo's front on the same points as Bowyer-Watson.
timeout 120 "$hymesh" render "$domain" -o "$out_dir/mid.svg" --compare triangulator=lo --at front:40 >/dev/null ||
  fail "render --compare triangulator=lo --at front:40"
n=$(grep -c '<g class="inset">' "$out_dir/mid.svg")
[[ $n -eq 2 ]] || fail "mid.svg has $n panels, expected 2"
grep -q 'triangulator=delaunay-front' "$out_dir/mid.svg" || fail "mid.svg: B's title lacks the override"
# The same command twice gives the same bytes.
timeout 120 "$hymesh" render "$domain" -o "$out_dir/end2.svg" --compare density.h0=0.3 >/dev/null
cmp -s "$out_dir/end.svg" "$out_dir/end2.svg" || fail "two runs differ"

[[ $fails -eq 0 ]] && echo "compare: all passed"
exit $((fails > 0))
