#!/usr/bin/env bash
# The main job: installs what is missing, builds, and shows hymesh at work. With a display it
# opens the viewer on the first lesson; without one it meshes NACA0012 headlessly, writes the
# meshes and renders the figures and a lesson, printing where they are.
# Usage: scripts/run.sh [OUT_DIR]   (default OUT_DIR: out/)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
build="${HYMESH_BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)" --target hymesh hymesh-view
out="${1:-$root/out}"
mkdir -p "$out"
cd "$root"
if [[ -n "${DISPLAY:-}" && -x "$build/hymesh-view" ]]; then
  exec "$build/hymesh-view" --lesson lessons/01-domains-loops-curves.json
fi
echo "No display: meshing NACA0012 headlessly."
"$build/hymesh" check lessons/domains/naca0012.json
"$build/hymesh" steps lessons/domains/naca0012.json --count 5
"$build/hymesh" render lessons/domains/naca0012.json -o "$out/naca0012.png"
"$build/hymesh" render lessons/domains/naca0012.json --view -0.1,-0.35,1.1,0.35 -o "$out/naca0012-airfoil.png"
"$build/hymesh" render lessons/domains/naca0012.json -o "$out/naca0012.svg"
"$build/hymesh" mesh lessons/domains/naca0012-8-layers.json -o "$out/naca0012-8-layers.msh" --stats "$out/naca0012-8-layers.json"
"$build/hymesh" mesh lessons/domains/naca0012-8-layers.json -o "$out/naca0012-8-layers.vtu"
"$build/hymesh" render lessons/domains/naca0012-8-layers.json --view -0.3,-0.45,1.45,0.45 -o "$out/naca0012-8-layers.png"
"$build/hymesh" figures --out "$out/figures"
"$build/hymesh" lesson lessons/04-the-h-mapping.json --out "$out/lesson-04"
echo "Figures written to $out"
