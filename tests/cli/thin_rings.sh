#!/usr/bin/env bash
# Thin offset rings and rings in narrow gaps (issue 16): an offset ring of 0.002 chord round the
# shipped NACA0012 meshes (it "crossed the inner loop" before, whatever the offset below 0.005);
# `check` says where the rings round a main element and its flap were thinned by the other
# element, `steps` narrates it at the ring's set-up, and both slot domains mesh.
# Usage: thin_rings.sh HYMESH SOURCE_DIR
set -u
hymesh=$1; src=$2; fails=0
out_dir=$(mktemp -d); trap 'rm -rf "$out_dir"' EXIT
fail() { echo "FAIL $*"; fails=$((fails + 1)); }

for offset in 0.0005 0.002; do
  timeout 300 "$hymesh" mesh "$src/lessons/domains/naca0012-8-layers.json" --set "zones[0].offset=$offset" \
    --set zones[0].first_height=0.0001 -o "$out_dir/naca.msh" 2>"$out_dir/err" >/dev/null ||
    fail "offset $offset round NACA0012: $(cat "$out_dir/err")"
  [[ -s "$out_dir/naca.msh" ]] || fail "offset $offset: no mesh written"
  rm -f "$out_dir/naca.msh"
done

for slot in 0.1 3; do
  domain="$src/tests/data/two-element-slot-$slot.json"
  report=$(timeout 120 "$hymesh" check "$domain" 2>&1) || fail "check $slot: $report"
  [[ "$report" == *"zones[0]: thickness limited to "*" by loop 'flap'"* ]] || fail "check $slot: main's ring not reported: $report"
  [[ "$report" == *"zones[1]: thickness limited to "*" by loop 'main'"* ]] || fail "check $slot: the flap's ring not reported: $report"
  narration=$(timeout 120 "$hymesh" steps "$domain" --stage structured 2>&1 | grep -c "thickness limited to")
  [[ "$narration" -eq 2 ]] || fail "steps $slot: $narration set-up lines say the thickness was limited, expected 2"
  timeout 600 "$hymesh" mesh "$domain" -o "$out_dir/slot.msh" >/dev/null 2>"$out_dir/err" ||
    fail "mesh $slot: $(cat "$out_dir/err")"
  [[ -s "$out_dir/slot.msh" ]] || fail "mesh $slot: no mesh written"
done
# Room round the ring: nothing is limited, nothing is said.
report=$(timeout 120 "$hymesh" check "$src/lessons/domains/naca0012-8-layers.json" 2>&1)
[[ "$report" != *"thickness limited"* ]] || fail "a ring with room round it reported as limited: $report"

[[ $fails -eq 0 ]] && echo "thin rings ok"
exit $((fails > 0))
