#!/usr/bin/env bash
# `--until EVENT` of steps, render and animate (stages/run_until.hpp): `steps --until rejection`
# stops at the first rejected candidate (its line last, naming the rejection), `--from` moves the
# search start; `render --until rejection` draws that step (the printed step and the caption agree
# with `steps`); a stage name runs to that stage's next step; an event the pipeline never has
# (no flip on square-hole) is one line and exit 1 with nothing written; an unknown EVENT is a usage
# error (exit 2) listing the valid names; `animate --until` ends at the event and refuses --to with it.
# Usage: until.sh HYMESH SOURCE_DIR
set -u
hymesh=$1; src=$2; fails=0
domain="$src/lessons/domains/square-hole.json"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL $*"; fails=$((fails + 1)); }

# 1. steps --until rejection: the last line is the first step with a rejected candidate.
all=$(timeout 120 "$hymesh" steps "$domain" --stage front) || fail "steps --stage front"
first=$(grep -m1 -E "rejected|too close|outside" <<<"$all" | awk '{print $1}')
[[ -n "$first" ]] || fail "no rejection in the front's narration of square-hole: $(head -5 <<<"$all")"
out=$(timeout 120 "$hymesh" steps "$domain" --until rejection); rc=$?
[[ $rc -eq 0 ]] || fail "steps --until rejection: exit $rc"
last=$(tail -n1 <<<"$out" | awk '{print $1}')
[[ "$last" == "$first" ]] || fail "steps --until rejection ends at step $last, the first rejection is step $first"
[[ $(wc -l <<<"$out") -eq $first ]] || fail "steps --until rejection printed $(wc -l <<<"$out") lines, expected $first"
# --from after it: the next rejection, later.
out2=$(timeout 120 "$hymesh" steps "$domain" --from $((first + 1)) --until rejection) || fail "steps --from --until"
next=$(tail -n1 <<<"$out2" | awk '{print $1}')
[[ $next -gt $first ]] || fail "the rejection after step $first is step $next"
[[ $(head -n1 <<<"$out2" | awk '{print $1}') -eq $((first + 1)) ]] || fail "--from $((first + 1)) --until: first line $(head -n1 <<<"$out2")"

# 2. steps --until smooth: its first step, the smoothing set-up.
out=$(timeout 120 "$hymesh" steps "$domain" --until smooth | tail -n1)
[[ "$out" == *" smooth "* ]] || fail "steps --until smooth: last line '$out'"

# 3. steps --until flip on a domain without one: the steps, then one line on stderr, exit 1.
timeout 120 "$hymesh" steps "$domain" --until flip >"$tmp/out" 2>"$tmp/err"; rc=$?
[[ $rc -eq 1 ]] || fail "steps --until flip (none): exit $rc, expected 1"
[[ "$(cat "$tmp/err")" == "hymesh: steps: --until flip: no recovery flip after step 0 (the pipeline ends at step "*")" ]] ||
  fail "steps --until flip (none): stderr '$(cat "$tmp/err")'"
[[ $(wc -l <"$tmp/err") -eq 1 ]] || fail "steps --until flip: more than one line on stderr"

# 4. render --until rejection: the same step as steps, and its caption says so.
msg=$(timeout 120 "$hymesh" render "$domain" --until rejection -o "$tmp/r.svg" --size 320x240 --caption auto); rc=$?
[[ $rc -eq 0 && "$msg" == "$tmp/r.svg: step $first, "* ]] || fail "render --until rejection: exit $rc, '$msg' (expected step $first)"
grep -q "step $first" "$tmp/r.svg" || fail "render --until rejection: the figure's caption lacks 'step $first'"
timeout 120 "$hymesh" render "$domain" --at front:1 --until rejection -o "$tmp/r.png" --size 320x240 >/dev/null ||
  fail "render --at front:1 --until rejection"
[[ -s "$tmp/r.png" ]] || fail "render --until rejection wrote no PNG"
# From a position past the first rejection, the next one.
msg=$(timeout 120 "$hymesh" render "$domain" --step "$first" --until rejection -o "$tmp/r2.svg" --size 320x240)
[[ "$msg" == "$tmp/r2.svg: step $next, "* ]] || fail "render --step $first --until rejection: '$msg', expected step $next"
# No flip: exit 1, nothing written.
timeout 120 "$hymesh" render "$domain" --until flip -o "$tmp/none.png" >/dev/null 2>"$tmp/err"; rc=$?
[[ $rc -eq 1 && ! -e "$tmp/none.png" ]] || fail "render --until flip (none): exit $rc, file $(ls "$tmp")"
[[ "$(cat "$tmp/err")" == *"no recovery flip after step 0"* ]] || fail "render --until flip: '$(cat "$tmp/err")'"

# 5. Unknown EVENT: a usage error naming the valid ones, for each command; nothing written.
for cmd in "steps $domain" "render $domain -o $tmp/u.png" "animate $domain -o $tmp/u.gif --from 0"; do
  # shellcheck disable=SC2086
  timeout 60 "$hymesh" $cmd --until flips >/dev/null 2>"$tmp/err"; rc=$?
  err=$(cat "$tmp/err")
  [[ $rc -eq 2 ]] || fail "$cmd --until flips: exit $rc, expected 2"
  [[ "$err" == *"--until expects rejection, flip, fold, refusal, or a stage (its next step): sample, structured, front, delaunay, recover, smooth; got 'flips'"* ]] ||
    fail "$cmd --until flips: '$err'"
  [[ $(wc -l <<<"$err") -eq 1 ]] || fail "$cmd --until flips: more than one line"
done
[[ ! -e "$tmp/u.png" && ! -e "$tmp/u.gif" ]] || fail "a usage error left a file"
timeout 60 "$hymesh" render --help | grep -q -- "--until EVENT" || fail "render --help lacks --until"
timeout 60 "$hymesh" steps --help | tr -s ' \n' ' ' | grep -q "rejection, flip, fold, refusal" || fail "steps --help lacks the names"

# 6. animate --until: the last frame is the event's step; --to and --until together refused.
msg=$(timeout 120 "$hymesh" animate "$domain" --from front:0 --until rejection -o "$tmp/a.gif" --size 160x120); rc=$?
[[ $rc -eq 0 && "$msg" == *"to $first every"* ]] || fail "animate --until rejection: exit $rc, '$msg' (expected to step $first)"
timeout 60 "$hymesh" animate "$domain" --from 0 --to 10 --until flip -o "$tmp/b.gif" >/dev/null 2>"$tmp/err"; rc=$?
[[ $rc -eq 2 && "$(cat "$tmp/err")" == *"give --to or --until"* ]] || fail "animate --to --until: exit $rc, '$(cat "$tmp/err")'"

[[ $fails -eq 0 ]] && echo "until: all checks passed"
exit $((fails > 0))
