#!/usr/bin/env bash
# Ctrl-C (SIGINT) or SIGTERM during a long run leaves no output file and no temporary behind,
# and the program exits with a failure status. Usage: interrupt.sh HYMESH SOURCE_DIR
set -u
hymesh=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
for sig in INT TERM; do
  "$hymesh" mesh "$src/lessons/domains/naca0012-8-layers.json" --set density.terms[0].hmax=0.015 \
      --set density.terms[1].hmax=0.015 -o "$tmp/big.msh" 2>"$tmp/err" &
  pid=$!
  sleep 1.5
  kill -"$sig" "$pid"
  wait "$pid"; rc=$?
  [[ $rc -ne 0 ]] || { echo "FAIL: SIG$sig run exited 0"; exit 1; }
  left=$(ls -A "$tmp" | grep -v '^err$' || true)
  [[ -z "$left" ]] || { echo "FAIL: SIG$sig left: $left"; exit 1; }
done
echo "interrupted runs leave nothing behind"
