#!/bin/sh
# Benchmark (not a test; it prints figures): hymesh's rings against gmsh's BoundaryLayer field on
# the airfoil test set (tests/data/airfoil-set/). For each case it runs `hymesh mesh` on the domain
# (with the case's extra --set arguments), then gmsh 4.8 (Debian) on the same wall points: the
# domain without its zones is meshed by hymesh, which samples the walls exactly as for a ring's
# inner row, and bench/boundary_layer_geo.py writes a .geo with those walls as polylines (one
# element a segment), the same far field and density, and a BoundaryLayer field per ring with the
# ring's first height, thickness and geometric ratio (Quads = 1, fans at sharp corners). Both
# meshes are measured by the same code, bench/mesh_quality.py (meshio): elements, the quads'
# minimum scaled Jacobian, the triangles' minimum angle, the first-cell height over the walls
# (min / median / max against the request), and the CPU time (user + system) of the command.
# It prints one Markdown table row per case and tool; a run that fails prints its error instead.
# Usage: bench/boundary_layer_compare.sh [HYMESH (default build/hymesh)] [CASE ...] (default every case)
# KEEP_WORK=1 keeps the work folder (the meshes and .geo files) and prints its path.
set -eu
cd "$(dirname "$0")/.."
hymesh=${1:-build/hymesh}
[ $# -gt 0 ] && shift
only=" $* "
py=/usr/bin/python3  # Debian's, with meshio
set_dir=tests/data/airfoil-set
work=$(mktemp -d /tmp/boundary_layer_compare.XXXXXX)
trap 'rm -rf "$work"' EXIT
[ -n "${KEEP_WORK:-}" ] && trap - EXIT && echo "work: $work"

# The cases: NAME DOMAIN [--set PATH=VALUE ...] (the ring options of each case are switched here,
# e.g. `--set zones[0].columns=normal`).
cases() {
  cat <<'EOF'
naca0012-blunt naca0012-blunt.json
naca2412-blunt naca2412-blunt.json
naca23012-blunt naca23012-blunt.json
e211 e211.json
naca0012-lednicer-blunt naca0012-lednicer-blunt.json
main-flap-slot3 main-flap-slot3.json
main-flap-slot01 main-flap-slot01.json
EOF
}

cpu_of() { awk '{printf "%.2f", $1 + $2}' "$1"; }

row() {  # CASE TOOL QUALITY.json CPU REQUESTED_FIRST_HEIGHTS
  $py - "$@" <<'EOF'
import json, sys
case, tool, qfile, cpu, req = sys.argv[1:6]
q = json.load(open(qfile))
fh = q.get("first_height")
h = "%.3g / %.3g / %.3g (asked %s)" % (fh["min"], fh["median"], fh["max"], req) if fh else "–"
sj = "%.3f" % q["min_scaled_jacobian"] if "min_scaled_jacobian" in q else "–"
ang = "%.1f°" % q["min_angle_deg"] if "min_angle_deg" in q else "–"
print("| %s | %s | %d / %d | %s | %s | %s | %s s |" % (case, tool, q["quads"], q["triangles"], sj, ang, h, cpu))
EOF
}

echo "boundary_layer_compare: $($hymesh --version 2>&1 | head -1); gmsh $(gmsh --version 2>&1 | head -1)"
echo
echo "| case | mesher | quads / triangles | quad min scaled Jacobian | triangle min angle | first-cell height min / median / max | CPU |"
echo "|---|---|---|---|---|---|---|"
cases | while read -r name domain sets; do
  [ "$only" = "  " ] || case "$only" in *" $name "*) ;; *) continue ;; esac
  # shellcheck disable=SC2086  # the --set arguments are split on purpose
  set -- $sets
  overrides=""
  while [ $# -gt 0 ]; do
    [ "$1" = "--set" ] && { overrides="$overrides $2"; shift; }
    shift
  done
  src=$set_dir/$domain
  requested=$($py -c 'import json, sys
d = json.load(open(sys.argv[1]))
print(", ".join(str(z.get("first_height")) for z in d.get("zones", [])))' "$src")
  # hymesh, the case as given
  # shellcheck disable=SC2086
  if /usr/bin/time -f "%U %S" -o "$work/$name.hy.time" "$hymesh" mesh "$src" $sets -o "$work/$name.hy.msh" \
       > /dev/null 2> "$work/$name.hy.log"; then
    $py bench/mesh_quality.py "$work/$name.hy.msh" > "$work/$name.hy.json"
    row "$name" "hymesh${sets:+ $sets}" "$work/$name.hy.json" "$(cpu_of "$work/$name.hy.time")" "$requested"
  else
    echo "| $name | hymesh${sets:+ $sets} | fails: $(grep hymesh: "$work/$name.hy.log" | head -1 | sed "s|^hymesh: [^:]*: ||" | cut -c1-90)… | | | | |"
  fi
  # gmsh on the same wall points
  # shellcheck disable=SC2086
  $py bench/boundary_layer_geo.py strip "$src" "$work/$name.walls.json" $overrides
  "$hymesh" mesh "$work/$name.walls.json" -o "$work/$name.walls.msh" > /dev/null 2>&1
  "$hymesh" check "$work/$name.walls.json" > "$work/$name.check" 2>&1
  # shellcheck disable=SC2086
  $py bench/boundary_layer_geo.py geo "$src" "$work/$name.walls.msh" "$work/$name.check" "$work/$name.geo" $overrides > /dev/null
  status=0
  /usr/bin/time -f "%U %S" -o "$work/$name.gmsh.time" gmsh "$work/$name.geo" -2 -o "$work/$name.gmsh.msh" \
    > "$work/$name.gmsh.log" 2>&1 || status=$?
  if [ "$status" = 0 ] && [ -s "$work/$name.gmsh.msh" ]; then
    $py bench/mesh_quality.py "$work/$name.gmsh.msh" > "$work/$name.gmsh.json"
    row "$name" "gmsh BoundaryLayer" "$work/$name.gmsh.json" "$(cpu_of "$work/$name.gmsh.time")" "$requested"
  else
    why=$(grep -i error "$work/$name.gmsh.log" | head -1 | cut -c1-90)
    echo "| $name | gmsh BoundaryLayer | fails: exit status $status${why:+, $why} | | | | |"
  fi
done
