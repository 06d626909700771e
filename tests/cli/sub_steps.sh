#!/usr/bin/env bash
# Sub-steps on the command line: `hymesh steps --sub-steps` prints each step's sub-steps (N.K)
# before its own line, which is the line `steps` prints without the flag; a Bowyer-Watson step
# lists its walk, the located triangle, its in-circle tests, the cavity; `render --at
# delaunay:N.K` draws a sub-step (not the whole step), and a sub-step the step does not have, or
# a malformed one, is one line on stderr and a non-zero exit with no output file.
# Usage: sub_steps.sh HYMESH SOURCE_DIR
set -u
hymesh=$1; src=$2; fails=0
domain="$src/lessons/domains/square-hole.json"
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL $*"; fails=$((fails + 1)); }

"$hymesh" steps "$domain" --from delaunay:200 --count 1 > "$out/whole.txt" || fail "steps exited $?"
"$hymesh" steps "$domain" --from delaunay:200 --count 1 --sub-steps > "$out/sub.txt" || fail "steps --sub-steps exited $?"
step=$(awk '{print $1; exit}' "$out/whole.txt")
[[ -n "$step" ]] || fail "no step line"
# The last line is the step itself, as without --sub-steps (the columns aside).
last=$(tail -n 1 "$out/sub.txt" | tr -s ' ')
[[ "$last" == "$(tr -s ' ' < "$out/whole.txt")" ]] || fail "last line '$last' is not the step's '$(cat "$out/whole.txt")'"
grep -q "^ *$step\.1 *delaunay " "$out/sub.txt" || fail "no sub-step $step.1: $(cat "$out/sub.txt")"
for what in "located: point" "circumcircle of" "cavity found:" "cavity removed, "; do
  grep -q "$what" "$out/sub.txt" || fail "no '$what' line: $(cat "$out/sub.txt")"
done
n=$(($(wc -l < "$out/sub.txt")))
[[ $n -ge 5 ]] || fail "only $n lines"
# The walk: somewhere in the stage's first steps a walk crosses a triangle.
"$hymesh" steps "$domain" --stage delaunay --from delaunay:150 --count 40 --sub-steps > "$out/walks.txt" || fail "steps (walks) exited $?"
grep -q "walk: point .* is not in triangle" "$out/walks.txt" || fail "no walk sub-step in 40 insertions"
# The advancing front's edges are divided too: the edge, each candidate, the decision.
"$hymesh" steps "$domain" --from front:10 --count 1 --sub-steps > "$out/front.txt" || fail "steps (front) exited $?"
grep -q "^ *[0-9]*\.1 *front *edge taken" "$out/front.txt" || fail "no front sub-step: $(cat "$out/front.txt")"

# render at a sub-step: it differs from the whole step and from the step before.
"$hymesh" render "$domain" --at delaunay:200.2 -o "$out/sub.svg" || fail "render at a sub-step exited $?"
"$hymesh" render "$domain" --at delaunay:200 -o "$out/whole.svg" || fail "render at the step exited $?"
"$hymesh" render "$domain" --at delaunay:199 -o "$out/before.svg" || fail "render before exited $?"
cmp -s "$out/sub.svg" "$out/whole.svg" && fail "the sub-step is drawn as the whole step"
cmp -s "$out/sub.svg" "$out/before.svg" && fail "the sub-step is drawn as the step before"
grep -q "sub-step 2 of" "$out/sub.svg" || fail "the sub-step's title is missing"
rm -f "$out"/*

expect_error() {
  local fragment=$1; shift
  "$hymesh" "$@" >/dev/null 2>"$out/.err"; local rc=$?
  local err; err=$(cat "$out/.err"); rm -f "$out/.err"
  [[ $rc -ne 0 ]] || fail "'$*': exit status 0"
  [[ $(printf '%s\n' "$err" | wc -l) -eq 1 ]] || fail "'$*': not one line on stderr: $err"
  [[ "$err" == *"$fragment"* ]] || fail "'$*': message '$err' lacks '$fragment'"
  [[ -z "$(ls -A "$out")" ]] || { fail "'$*': left output behind: $(ls -A "$out")"; rm -rf "${out:?}"/*; }
}
expect_error "has no sub-step 999" render "$domain" --at delaunay:200.999 -o "$out/x.png"
expect_error "has no sub-step 1 (it has no sub-steps" render "$domain" --at sample:5.1 -o "$out/x.png"
expect_error "a sub-step is N.K with N and K >= 1" render "$domain" --at delaunay:0.1 -o "$out/x.png"
expect_error "a sub-step is N.K with N and K >= 1" render "$domain" --at delaunay:end.1 -o "$out/x.png"
expect_error "--from: an animation runs by whole steps" animate "$domain" --from delaunay:10.2 --to delaunay:20 -o "$out/x.gif"
expect_error "--from: give a whole step" steps "$domain" --from delaunay:10.2

[[ $fails -eq 0 ]] && echo "sub_steps: ok"
exit $((fails > 0))
