#!/usr/bin/env bash
# Builds the browser version of the viewer into build-web/site/ (README "In the browser"): a
# static folder (index.html, lesson-NN.html, hymesh.js, hymesh.wasm, hymesh.data) that any static
# web host can serve as it is. Uses Debian's emscripten through emcmake in its own build folder;
# the native build is untouched. Needs scripts/install-deps.sh --web once. With a native hymesh
# (build/hymesh or HYMESH_NATIVE) also writes each lesson's static page into site/lessons/.
# Usage: scripts/web.sh [--serve [PORT]]   (--serve: then serves the site on http://127.0.0.1:PORT/,
#        default 8017, until interrupted)
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
build=${HYMESH_WEB_BUILD:-$src/build-web}
jobs=${HYMESH_JOBS:-2}
if ! command -v emcmake >/dev/null; then
  echo "hymesh: emscripten is not installed: run scripts/install-deps.sh --web" >&2
  exit 1
fi
# Debian's emscripten needs Debian's JavaScript modules (acorn, ...), whichever node is first on PATH.
export NODE_PATH=/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}
emcmake cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$jobs"
# The static lesson pages of `hymesh lesson` (figures and text) in site/lessons/NN-NAME/, each beat
# linked to its moment in the viewer page (--web-site), when a native hymesh is at hand
# (HYMESH_NATIVE, else build/hymesh); skipped otherwise.
native=${HYMESH_NATIVE:-$src/build/hymesh}
if [[ -x "$native" ]]; then
  for l in "$src"/lessons/[0-9][0-9]-*.json; do
    "$native" lesson "$l" --out "$build/site/lessons/$(basename "$l" .json)" --web-site ../.. >/dev/null
  done
  echo "hymesh: the lesson pages (hymesh lesson --web-site) are in $build/site/lessons"
else
  echo "hymesh: no native hymesh at $native: the static lesson pages are not written (HYMESH_NATIVE=...)"
fi
echo "hymesh: the site is in $build/site"
if [[ "${1:-}" == "--serve" ]]; then
  port=${2:-8017}
  echo "hymesh: serving http://127.0.0.1:$port/ (Ctrl-C stops)"
  exec python3 -m http.server --bind 127.0.0.1 --directory "$build/site" "$port"
fi
