#!/usr/bin/env bash
# Builds hymesh and runs every test (unit, snapshot, command line), installing any missing Debian
# package first. Ends with CTest's summary line. Usage: scripts/test.sh   (from anywhere)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh" --all
build="${HYMESH_BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DHYMESH_WERROR=ON >/dev/null
cmake --build "$build" -j"$(nproc)"
cd "$build"
ctest --output-on-failure -j"$(nproc)" --timeout 600
