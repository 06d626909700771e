#!/usr/bin/env bash
# `hymesh render --caption TEXT|auto|none` (and `figures --caption`): none draws no text at all
# (no title, no caption: the SVG has no <title> and no text group); TEXT appears in the SVG, in
# the caption band, and not the title overlay; auto is the pipeline's caption; without --caption
# the title overlay stays (as the viewer draws it); an
# empty or blank text, or --caption with --histogram, is one line on stderr, exit status 2, and
# no output file.
# Usage: caption.sh HYMESH SOURCE_DIR
set -u
hymesh=$1; src=$2; fails=0
domain="$src/lessons/domains/square-hole.json"
out_dir=$(mktemp -d); trap 'rm -rf "$out_dir"' EXIT
fail() { echo "FAIL $*"; fails=$((fails + 1)); }

expect_usage_error() {
  local fragment=$1; shift
  timeout 60 "$hymesh" "$@" >/dev/null 2>"$out_dir/.err"; local rc=$?
  local err; err=$(cat "$out_dir/.err"); rm -f "$out_dir/.err"
  local lines; lines=$(printf '%s\n' "$err" | wc -l)
  [[ $rc -eq 2 ]] || fail "'$*': exit status $rc, expected 2"
  [[ $lines -eq 1 ]] || fail "'$*': $lines lines on stderr: $err"
  [[ "$err" == *"$fragment"* ]] || fail "'$*': message '$err' lacks '$fragment'"
  [[ -z "$(ls -A "$out_dir")" ]] && return
  fail "'$*': left output behind: $(ls -A "$out_dir")"; rm -rf "${out_dir:?}"/* "$out_dir"/.[!.]*
}
expect_usage_error "--caption expects TEXT, auto or none, got an empty text" render "$domain" -o "$out_dir/c.svg" --caption ""
expect_usage_error "--caption expects TEXT, auto or none, got an empty text" render "$domain" -o "$out_dir/c.svg" --caption "   "
expect_usage_error "--caption does not apply to --histogram" render "$domain" -o "$out_dir/c.svg" --histogram min-angle --caption none
expect_usage_error "--caption expects TEXT, auto or none, got an empty text" figures --out "$out_dir/figs" --caption ""

# none: no text element of any kind.
timeout 120 "$hymesh" render "$domain" -o "$out_dir/none.svg" --caption none >/dev/null || fail "render --caption none"
svg=$(cat "$out_dir/none.svg" 2>/dev/null)
[[ -n "$svg" ]] || fail "none.svg is empty"
[[ "$svg" != *"<title>"* ]] || fail "--caption none: the SVG has a <title>"
[[ "$svg" != *"<text"* ]] || fail "--caption none: the SVG has a <text> element"
[[ "$svg" != *'class="caption"'* ]] || fail "--caption none: the SVG has a caption band"

# TEXT: in the SVG's caption band, the title overlay gone.
text='Fig. 9. A hybrid grid & its caption'
timeout 120 "$hymesh" render "$domain" -o "$out_dir/text.svg" --caption "$text" >/dev/null || fail "render --caption TEXT"
svg=$(cat "$out_dir/text.svg" 2>/dev/null)
[[ "$svg" == *'class="caption"'* ]] || fail "--caption TEXT: no caption band"
[[ "$svg" == *"Fig. 9. A hybrid grid &amp; its caption"* ]] || fail "--caption TEXT: the text is not in the SVG"
[[ "$svg" != *"Laplacian smoothing: step"* ]] || fail "--caption TEXT: the title overlay is still drawn"

# auto: the pipeline's caption in the band, in the PNG as in the SVG.
timeout 120 "$hymesh" render "$domain" -o "$out_dir/auto.svg" --caption auto >/dev/null || fail "render --caption auto"
svg=$(cat "$out_dir/auto.svg" 2>/dev/null)
[[ "$svg" == *'class="caption"'* ]] || fail "auto: no caption band"
[[ "$svg" == *"the final mesh"* ]] || fail "auto: the caption is not the pipeline's ('..., the final mesh')"
timeout 120 "$hymesh" render "$domain" -o "$out_dir/auto.png" --caption auto >/dev/null || fail "render --caption auto to PNG"
[[ -s "$out_dir/auto.png" ]] || fail "auto.png missing"

# Without --caption: the title overlay, as the viewer draws it, and no band.
timeout 120 "$hymesh" render "$domain" -o "$out_dir/default.svg" >/dev/null || fail "render (no --caption)"
svg=$(cat "$out_dir/default.svg" 2>/dev/null)
[[ "$svg" != *'class="caption"'* ]] || fail "default: a caption band"
[[ "$svg" == *"<title>Laplacian smoothing: step"* ]] || fail "default: no title"

[[ $fails -eq 0 ]] && echo "caption: all checks passed"
exit $((fails > 0))
