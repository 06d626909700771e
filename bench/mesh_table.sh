#!/usr/bin/env bash
# Prints the README's table of the shipped domains' meshes: counts, quality, time and peak memory
# of `hymesh mesh` (batch mode). Usage: bench/mesh_table.sh [BUILD_DIR]   (from the repository root)
set -euo pipefail
build=${1:-build}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
echo "| domain | nodes | quads | triangles | min scaled Jacobian | min angle | mean radius ratio | time | peak memory |"
echo "|---|---|---|---|---|---|---|---|---|"
for d in naca0012-structured naca0012-8-layers binaca0012-2-2 binaca0012-5-2 naca0012-zone-loop naca0012-density naca0012 binaca0012 e211 square-hole annulus; do
  /usr/bin/time -f "%e %M" -o "$tmp/time" "$build/hymesh" mesh "lessons/domains/$d.json" -o "$tmp/m.msh" --stats "$tmp/s.json" 2>/dev/null
  /usr/bin/python3 - "$d" "$tmp" <<'PY'
import json, sys
d, tmp = sys.argv[1], sys.argv[2]
j = json.load(open(f"{tmp}/s.json"))
secs, kb = open(f"{tmp}/time").read().split()
q = f"{j['min_scaled_jacobian']:.3f}" if j["quads"] else "–"
a = f"{j['min_angle_deg']:.1f}°" if j["triangles"] else "–"
r = f"{j['mean_radius_ratio']:.3f}" if j["triangles"] else "–"
print(f"| {d} | {j['nodes']} | {j['quads']} | {j['triangles']} | {q} | {a} | {r} | {secs} s | {int(kb)//1024} MiB |")
PY
done
