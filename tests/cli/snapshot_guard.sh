#!/usr/bin/env bash
# The snapshot "update goldens" mode (HYMESH_UPDATE_SNAPSHOTS=1) cannot be active in CI: with CI
# set, scripts/test.sh stops before building and the snapshot tests fail instead of rewriting a
# golden (the goldens stay as they are). Usage: snapshot_guard.sh HYMESH SOURCE_DIR
set -u
hymesh=$1; src=$2; fails=0
fail() { echo "FAIL $*"; fails=$((fails + 1)); }
out=$(CI=1 HYMESH_UPDATE_SNAPSHOTS=1 HYMESH_BUILD_DIR=/nonexistent timeout 20 bash "$src/scripts/test.sh" 2>&1); rc=$?
[[ $rc -ne 0 && "$out" == *"HYMESH_UPDATE_SNAPSHOTS is refused when CI is set"* ]] || fail "scripts/test.sh: rc=$rc: $out"
snapshots="$(dirname "$hymesh")/hymesh_snapshot_tests"
if [[ -x "$snapshots" ]]; then
  before=$(cat "$src"/tests/snapshots/*.txt | sha256sum)
  out=$(cd "$(dirname "$hymesh")" && CI=true HYMESH_UPDATE_SNAPSHOTS=1 timeout 300 "$snapshots" "sampled boundary of every shipped domain" 2>&1); rc=$?
  [[ $rc -ne 0 && "$out" == *"refused when CI is set"* ]] || fail "snapshot tests with CI set: rc=$rc: $(tail -5 <<<"$out")"
  [[ "$(cat "$src"/tests/snapshots/*.txt | sha256sum)" == "$before" ]] || fail "a golden was rewritten with CI set"
else
  fail "no snapshot test program next to $hymesh"
fi
[[ $fails -eq 0 ]] && echo "snapshot guard: goldens cannot be updated in CI"
exit $((fails > 0))
