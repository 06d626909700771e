#!/usr/bin/env bash
# "Run until the next event" in the real hymesh-view window under Xvfb at 1024x768: (1) the script
# command `until rejection` lands on the step `hymesh steps --until rejection` ends at, and says
# so; (2) `until flip` on a domain without one stays put and says why; (3) key 5 runs to the next
# step of the Timeline's chosen stage (recover by default), key 1 to the next rejection; (4) a
# click on the step bar seeks (the screenshot shows the bar with its marks); (5) an unknown event
# in a script is an error naming the line (exit 2).
# Usage: viewer_until.sh HYMESH SOURCE_DIR (run from the build directory).
set -u
hymesh=$1; src=$2
viewer="$(dirname "$hymesh")/hymesh-view"
out=viewer_until.out; rm -rf "$out"; mkdir -p "$out"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
run() { xvfb-run -a -s "-screen 0 1024x768x24" "$viewer" "$@"; }
domain="$src/lessons/domains/square-hole.json"

first=$("$hymesh" steps "$domain" --until rejection | tail -n1 | awk '{print $1}')
second=$("$hymesh" steps "$domain" --from $((first + 1)) --until rejection | tail -n1 | awk '{print $1}')
recover=$("$hymesh" steps "$domain" --until recover | tail -n1 | awk '{print $1}')
[[ -n "$first" && -n "$second" && -n "$recover" ]] || fail "hymesh steps --until gave no steps"

# (1) + (2)
cat > "$out/until.txt" <<'S'
until rejection
report
until flip
S
log=$(run "$domain" --size 1024x768 --script "$out/until.txt"); rc=$?
[[ $rc -eq 0 ]] || fail "until script: exit $rc: $log"
[[ "$log" == *"hymesh-view: until rejection: next rejected candidate: step $first"* ]] || fail "until rejection: $log"
[[ "$log" == *"report: "*", step $first, "* ]] || fail "until rejection: the report's step is not $first: $log"
[[ "$log" == *"hymesh-view: until flip: no recovery flip after step $first (the pipeline ends at step "* ]] ||
  fail "until flip: $log"
[[ "$(tail -n1 <<<"$log")" == "hymesh-view: step $first, front"* ]] || fail "until flip moved the pipeline: $log"

# (3) The keys.
printf 'key 1\nkey 1\nreport\nkey 5\nreport\n' > "$out/keys.txt"
log=$(run "$domain" --size 1024x768 --script "$out/keys.txt"); rc=$?
reports=$(grep "report:" <<<"$log")
[[ $rc -eq 0 && "$(sed -n 1p <<<"$reports")" == *", step $second, "* ]] || fail "key 1 twice: not at step $second: $log"
[[ "$(sed -n 2p <<<"$reports")" == *", step $recover, "* ]] || fail "key 5: not at step $recover: $log"

# (4) The step bar with the rejections marked; a click on its middle seeks to about half the steps.
total=$("$hymesh" steps "$domain" | tail -n1 | awk '{print $1}')
printf 'marks rejection\nseek %s\nframes 2\n' "$first" > "$out/bar.txt"
log=$(run "$domain" --size 1024x768 --script "$out/bar.txt" --screenshot "$out/bar.png"); rc=$?
[[ $rc -eq 0 && -s "$out/bar.png" ]] || fail "bar screenshot: exit $rc: $log"
printf 'click %s %s\nreport\n' 695 525 > "$out/click.txt"
log=$(run "$domain" --size 1024x768 --script "$out/click.txt"); rc=$?
step=$(grep "report:" <<<"$log" | sed -E 's/.*, step ([0-9]+),.*/\1/')
[[ $rc -eq 0 && -n "$step" ]] || fail "bar click: exit $rc: $log"
half=$((total / 2))
[[ -n "$step" && $step -gt $((half - total / 10)) && $step -lt $((half + total / 10)) ]] ||
  fail "a click on the middle of the step bar went to step $step, not about $half of $total"

# (5)
printf 'step 1\nuntil flips\n' > "$out/bad.txt"
err=$(run "$domain" --script "$out/bad.txt" 2>&1 >/dev/null); rc=$?
[[ $rc -eq 2 && "$err" == *"bad.txt:2: until: expected rejection, flip, fold, refusal, or a stage"*"got 'flips'"* ]] ||
  fail "until flips: exit $rc, $err"

echo "viewer_until: $fails failed"
[[ $fails -eq 0 ]]
