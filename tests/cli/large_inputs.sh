#!/usr/bin/env bash
# Large inputs that must not take quadratic time, and runs that would not fit in memory. Generated
# by bench/large_domains.py: a comb-shaped outer loop of 2·10^5 segments with its teeth along x
# and along y (3.2·10^6 edges to check; 49 s and over 130 s before the checks used a tree), 99 x
# 99 = 9801 circular holes (21 s before), and 10^6 point sources of a distance density (a small
# mesh did not finish in 150 s). Each must be valid and finish within a CPU-time limit far below
# the old times (CPU time, so that a loaded machine does not fail the test; `timeout` stops a
# hang). Then, under `ulimit -v 2000000`, a request within the element budget but not within the
# memory is refused at once with one line and exit status 5, and a small mesh still runs.
# Usage: large_inputs.sh HYMESH SOURCE_DIR
set -u
hymesh=$1; src=$2; fails=0; n=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
gen="$src/bench/large_domains.py"
python3 "$gen" comb 200004 x "$tmp/comb-x.json"
python3 "$gen" comb 200004 y "$tmp/comb-y.json"
python3 "$gen" holes 99 circle "$tmp/holes.json"
python3 "$gen" sources 1000000 "$tmp/sources.json"

# within SECONDS CMD...: CMD must exit 0 using at most SECONDS of CPU time (user + system).
within() {
  local limit=$1; shift; n=$((n + 1))
  local TIMEFORMAT='%U %S' t
  t=$( { time timeout 120 "$@" >/dev/null 2>"$tmp/err"; echo "rc=$?" >"$tmp/rc"; } 2>&1 )
  local rc; rc=$(cat "$tmp/rc")
  local cpu; cpu=$(awk '{print $1 + $2}' <<<"$t")
  if [[ $rc != rc=0 ]] || awk -v c="$cpu" -v l="$limit" 'BEGIN {exit !(c > l)}'; then
    echo "FAIL ($*): $rc, $cpu s CPU (limit $limit s): $(head -c 300 "$tmp/err")"; fails=$((fails + 1))
  else
    echo "ok: $cpu s CPU (limit $limit s): ${*:2}"
  fi
}
within 10 "$hymesh" check "$tmp/comb-x.json"
within 10 "$hymesh" check "$tmp/comb-y.json"
within 8 "$hymesh" check "$tmp/holes.json"
within 10 "$hymesh" mesh "$tmp/sources.json" -o "$tmp/sources.msh"

# Memory: 1.4·10^7 elements fit the element budget (2·10^7) but not 2 GB of address space (a
# batch element costs about 220 bytes of it); nor do 1.6·10^6 in stepping mode (2000 bytes).
sq='{"loops": [{"name": "box", "kind": "outer", "curves": [{"type": "segment", "from": [0, 0], "to": [1, 0]}, {"type": "segment", "from": [1, 0], "to": [1, 1]}, {"type": "segment", "from": [1, 1], "to": [0, 1]}, {"type": "segment", "from": [0, 1], "to": [0, 0]}]}], "density": {"h": 0.0004}}'
echo "$sq" > "$tmp/square.json"
mkdir "$tmp/out"
# expect_oom ESTIMATE CMD...: exit 5, one line naming the estimate and the memory, no output.
expect_oom() {
  local estimate=$1; shift; n=$((n + 1))
  ( ulimit -v 2000000; timeout 20 "$@" >/dev/null 2>"$tmp/err" ); local rc=$?
  local lines; lines=$(wc -l <"$tmp/err")
  if [[ $rc -ne 5 || $lines -ne 1 ]] || ! grep -q "square.json: density: about $estimate elements need about .* MiB .* more than the .* MiB available (under ulimit -v / ulimit -d); use a larger h" "$tmp/err"; then
    echo "FAIL ($*): rc=$rc lines=$lines: $(head -c 300 "$tmp/err")"; fails=$((fails + 1))
  fi
  if [[ -n "$(ls -A "$tmp/out")" ]]; then echo "FAIL ($*): left output behind"; fails=$((fails + 1)); rm -rf "${tmp:?}/out/"*; fi
}
expect_oom 1.44e+07 "$hymesh" mesh "$tmp/square.json" -o "$tmp/out/m.msh"
expect_oom 1.61e+06 "$hymesh" steps "$tmp/square.json" --set density.h=0.0012
expect_oom 1.61e+06 "$hymesh" render "$tmp/square.json" --set density.h=0.0012 -o "$tmp/out/m.png"
n=$((n + 1))
( ulimit -v 2000000; timeout 60 "$hymesh" mesh "$tmp/square.json" --set density.h=0.01 -o "$tmp/out/small.msh" 2>"$tmp/err" ); rc=$?
[[ $rc -eq 0 && -s "$tmp/out/small.msh" ]] || { echo "FAIL (small mesh under ulimit -v): rc=$rc $(head -c 300 "$tmp/err")"; fails=$((fails + 1)); }

echo "$n large inputs, $fails failed"
[[ $fails -eq 0 ]]
