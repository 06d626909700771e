#!/bin/sh
# Benchmark (not a test; it prints figures): hymesh against Debian's gmsh on the paper's test case,
# NACA0012 in a circular far field of radius 10 (paper §4). It writes a .geo of the profile (200
# spline points per side, closed trailing edge, cosine spacing) in a circle of radius 10 centred at
# (0.5, 0), with the size field of lessons/domains/naca0012.json (h = min(0.003 + 0.15 d_LE/TE,
# 0.02 + 0.15 d_profile, 1.5)) scaled by FACTOR (gmsh -clscale), then meshes it with gmsh -2
# -algo del2d (5) and -algo front2d (6), and runs `hymesh mesh` with the same density scaled the
# same way on naca0012.json (triangles only) and naca0012-8-layers.json (8 quad layers). Wall and
# CPU (user + system) seconds of each command come from /usr/bin/time (on a shared machine the CPU
# figure is the fair one); counts from the meshes written. Rates are elements per second.
# Usage: bench/gmsh_compare.sh [FACTOR (default 0.0735, about 1M elements)] [HYMESH (default build/hymesh)]
set -eu
cd "$(dirname "$0")/.."
factor=${1:-0.0735}
hymesh=${2:-build/hymesh}
work=$(mktemp -d /tmp/gmsh_compare.XXXXXX)
trap 'rm -rf "$work"' EXIT
py=/usr/bin/python3

timed() {  # OUT.time COMMAND...: runs COMMAND, writes "wall cpu" seconds to OUT.time
  out=$1
  shift
  /usr/bin/time -f "%e %U %S" -o "$out.raw" "$@"
  awk '{print $1, $2 + $3}' "$out.raw" > "$out"
}

# ---- the .geo: profile points from the NACA 4-digit formula (as src/core/io/airfoil.cpp) ----
$py - "$work/naca0012.geo" <<'EOF'
import math, sys
n = 200  # spline points per side, leading and trailing edge included
def thickness(x):
    return 0.12 / 0.2 * (0.2969 * math.sqrt(x) + x * (-0.1260 + x * (-0.3516 + x * (0.2843 + x * -0.1036))))
xs = [0.5 * (1 - math.cos(math.pi * i / (n - 1))) for i in range(n)]
lines = ["// NACA0012 (chord 1, leading edge at the origin) in a far field of radius 10 (gmsh_compare.sh)",
         "SetFactory(\"Built-in\");"]
pid = 0
def point(x, y):
    global pid
    pid += 1
    lines.append("Point(%d) = {%.17g, %.17g, 0, 1};" % (pid, x, y))
    return pid
le = point(0.0, 0.0)
te = point(1.0, 0.0)
upper = [le] + [point(x, thickness(x)) for x in xs[1:-1]] + [te]
lower = [te] + [point(x, -thickness(x)) for x in reversed(xs[1:-1])] + [le]
lines.append("Spline(1) = {%s};" % ", ".join(map(str, upper)))
lines.append("Spline(2) = {%s};" % ", ".join(map(str, lower)))
c = point(0.5, 0.0)
far = [point(0.5 + 10 * math.cos(k * math.pi / 2), 10 * math.sin(k * math.pi / 2)) for k in range(4)]
for k in range(4):
    lines.append("Circle(%d) = {%d, %d, %d};" % (3 + k, far[k], c, far[(k + 1) % 4]))
lines += ["Curve Loop(1) = {3, 4, 5, 6};", "Curve Loop(2) = {1, 2};", "Plane Surface(1) = {1, 2};",
          "Physical Surface(\"fluid\") = {1};",
          "Field[1] = Distance; Field[1].CurvesList = {1, 2}; Field[1].NumPointsPerCurve = 2000;",
          "Field[2] = Distance; Field[2].PointsList = {%d, %d};" % (le, te),
          "Field[3] = MathEval; Field[3].F = \"Min(Min(0.003 + 0.15 * F2, 0.02 + 0.15 * F1), 1.5)\";",
          "Background Field = 3;",
          "Mesh.MeshSizeExtendFromBoundary = 0; Mesh.MeshSizeFromPoints = 0; Mesh.MeshSizeFromCurvature = 0;"]
open(sys.argv[1], "w").write("\n".join(lines) + "\n")
EOF

# ---- the hymesh domains with the density scaled by FACTOR ----
scale_domain() {  # SOURCE.json OUT.json
  $py - "$1" "$2" "$factor" <<'EOF'
import json, sys
doc = json.load(open(sys.argv[1]))
f = float(sys.argv[3])
for t in doc["density"]["terms"]:
    for key in ("h", "h0", "growth", "hmin", "hmax"):
        if key in t:
            t[key] *= f
json.dump(doc, open(sys.argv[2], "w"), indent=1)
EOF
}
scale_domain lessons/domains/naca0012.json "$work/naca0012.json"
scale_domain lessons/domains/naca0012-8-layers.json "$work/naca0012-8-layers.json"

triangles_in_msh2() {  # counts type-2 elements of an MSH 2.2 file
  awk '/^\$Elements/{on=1; getline; next} /^\$EndElements/{on=0} on && $2 == 2 {n++} END {print n + 0}' "$1"
}

echo "gmsh_compare: factor $factor; gmsh $(gmsh --version 2>&1 | head -1); $($hymesh --version 2>&1 | head -1)"
printf '%-34s %10s %8s %8s %8s %12s %12s\n' "mesher" "triangles" "quads" "wall s" "cpu s" "elem/s wall" "elem/s cpu"

report() {  # LABEL TRIANGLES QUADS TIMEFILE
  read -r wall cpu < "$4"
  awk -v l="$1" -v t="$2" -v q="$3" -v w="$wall" -v c="$cpu" \
    'BEGIN {printf "%-34s %10d %8d %8.2f %8.2f %12.0f %12.0f\n", l, t, q, w, c, (t + q) / w, (t + q) / c}'
  echo "$2 $3 $wall $cpu" > "$4.rate"
}

run_gmsh() {  # NAME ALGO_NUMBER
  timed "$work/gmsh_$1.time" gmsh "$work/naca0012.geo" -2 -algo "$1" -clscale "$factor" -format msh2 \
    -o "$work/gmsh_$1.msh" > "$work/gmsh_$1.log" 2>&1
  report "gmsh -2 -algo $1 ($2)" "$(triangles_in_msh2 "$work/gmsh_$1.msh")" 0 "$work/gmsh_$1.time"
}

run_hymesh() {  # DOMAIN_NAME
  timed "$work/$1.time" "$hymesh" mesh "$work/$1.json" -o "$work/$1.msh" --stats "$work/$1.stats.json" \
    2> "$work/$1.log"
  $py -c 'import json, sys; s = json.load(open(sys.argv[1])); print(s["triangles"], s["quads"])' \
    "$work/$1.stats.json" > "$work/$1.counts"
  read -r tris quads < "$work/$1.counts"
  report "hymesh mesh $1" "$tris" "$quads" "$work/$1.time"
  $py -c '
import json, sys
s = json.load(open(sys.argv[1]))
print("    min angle %.2f deg, mean radius ratio %.4f; stages (wall): %s" % (s["min_angle_deg"],
      s["mean_radius_ratio"], ", ".join("%s %.2f s" % (t["name"], t["seconds"]) for t in s["stages"])))' \
    "$work/$1.stats.json"
}

run_gmsh del2d 5
run_gmsh front2d 6
run_hymesh naca0012
run_hymesh naca0012-8-layers

# ---- ratios: elements per second of hymesh over gmsh (wall, and CPU) ----
for h in naca0012 naca0012-8-layers; do
  for g in del2d front2d; do
    read -r ht hq hw hc < "$work/$h.time.rate"
    read -r gt gq gw gc < "$work/gmsh_$g.time.rate"
    awk -v h="$h" -v g="$g" -v hn=$((ht + hq)) -v gn=$((gt + gq)) -v hw="$hw" -v hc="$hc" -v gw="$gw" -v gc="$gc" \
      'BEGIN {printf "elements/s ratio hymesh %s / gmsh %s: %.1f (wall), %.1f (cpu)\n", h, g, (hn / hw) / (gn / gw), (hn / hc) / (gn / gc)}'
  done
done
