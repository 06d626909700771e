#!/usr/bin/env bash
# The meshes hymesh writes are read by real clients: gmsh loads the .msh, meshio (Debian's, for
# /usr/bin/python3) reads the .msh, the .vtu and the .su2, and all agree with `hymesh mesh --stats`.
# A failing run writes no output file. Usage: mesh_clients.sh HYMESH SOURCE_DIR
set -eu
hymesh=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
for dom in naca0012-structured naca0012-8-layers; do
  "$hymesh" mesh "$src/lessons/domains/$dom.json" -o "$tmp/$dom.msh" --stats "$tmp/$dom.json" 2>/dev/null
  "$hymesh" mesh "$src/lessons/domains/$dom.json" -o "$tmp/$dom.vtu" 2>/dev/null
  "$hymesh" mesh "$src/lessons/domains/$dom.json" -o "$tmp/$dom.su2" 2>/dev/null
  gmsh "$tmp/$dom.msh" -0 -o "$tmp/$dom-gmsh.msh" >"$tmp/gmsh.log" 2>&1 || { cat "$tmp/gmsh.log"; exit 1; }
  grep -qi "error" "$tmp/gmsh.log" && { cat "$tmp/gmsh.log"; exit 1; }
  # gmsh 4.8 writes SU2 but cannot read it: its SU2 export of our .msh is the reference for ours.
  gmsh "$tmp/$dom.msh" -0 -o "$tmp/$dom-gmsh.su2" >"$tmp/gmsh.log" 2>&1 || { cat "$tmp/gmsh.log"; exit 1; }
  /usr/bin/python3 - "$tmp" "$dom" <<'PY'
import json, sys, meshio
tmp, dom = sys.argv[1], sys.argv[2]
stats = json.load(open(f"{tmp}/{dom}.json"))
for ext in ("msh", "vtu", "su2"):
    m = meshio.read(f"{tmp}/{dom}.{ext}")
    cells = {}
    for block in m.cells:
        cells[block.type] = cells.get(block.type, 0) + len(block.data)
    assert len(m.points) == stats["nodes"], (ext, len(m.points), stats["nodes"])
    assert cells.get("quad", 0) == stats["quads"], (ext, cells, stats["quads"])
    assert cells.get("triangle", 0) == stats["triangles"], (ext, cells)
    assert stats["conforming"] is True and stats["min_scaled_jacobian"] > 0
assert sum(stats["min_angle_histogram"]) == stats["triangles"], stats["min_angle_histogram"]
assert len(stats["zones"]) == 1 and stats["zones"][0]["quads"] == stats["quads"], stats["zones"]
assert 0 < stats["zones"][0]["min_scaled_jacobian"] <= stats["zones"][0]["mean_scaled_jacobian"] <= 1
assert stats["triangles"] == 0 or stats["min_angle_deg"] <= 60 <= stats["max_angle_deg"] < 180
# gmsh's own re-export has the same elements
g = meshio.read(f"{tmp}/{dom}-gmsh.msh")
assert sum(len(b.data) for b in g.cells if b.type == "quad") == stats["quads"]
names = set(m.field_data) if (m := meshio.read(f"{tmp}/{dom}.msh")) else set()
assert "airfoil" in names, names
# SU2: one marker per loop; the edges of each marker are those of the same loop in the .msh, and
# gmsh's own SU2 export of the .msh has the same elements and boundary edges.
def su2_markers(path):
    markers, lines, k = {}, open(path).read().split("\n"), 0
    while k < len(lines):
        if lines[k].startswith("MARKER_TAG="):
            tag, count = lines[k].split("=")[1].strip(), int(lines[k + 1].split("=")[1])
            markers[tag] = sorted(tuple(sorted(map(int, l.split()[1:3]))) for l in lines[k + 2:k + 2 + count])
            k += 2 + count
        else:
            k += 1
    return markers
ours = su2_markers(f"{tmp}/{dom}.su2")
assert sorted(ours) == ["airfoil", "farfield"], sorted(ours)
msh = meshio.read(f"{tmp}/{dom}.msh")
for tag, edges in ours.items():
    group = msh.cell_sets_dict[tag]["line"]
    line_cells = [c for b in msh.cells if b.type == "line" for c in b.data]  # cell_sets_dict indexes all line blocks
    assert edges == sorted(tuple(sorted(map(int, line_cells[i]))) for i in group), tag
gmsh_su2 = open(f"{tmp}/{dom}-gmsh.su2").read()
assert f"NELEM= {stats['quads'] + stats['triangles']}" in gmsh_su2 and f"NELEM= {stats['quads'] + stats['triangles']}" in open(f"{tmp}/{dom}.su2").read()
assert sum(len(e) for e in su2_markers(f"{tmp}/{dom}-gmsh.su2").values()) == sum(len(e) for e in ours.values())
print(dom, "ok:", stats["nodes"], "nodes,", stats["quads"], "quads")
PY
done
# Hostile but legal names (unicode, spaces, markup characters, the longest allowed: 127 bytes, all gmsh keeps) are
# written whole and read back by gmsh and meshio.
long_name=$(printf 'n%.0s' $(seq 127))
cat > "$tmp/names.json" <<JSON
{"loops": [{"name": "outer ring ✈ naïve", "kind": "outer", "curves": [{"type": "circle", "center": [0, 0], "radius": 2}]},
           {"name": "a<b & c'd>", "kind": "hole", "curves": [{"type": "circle", "center": [0, 0], "radius": 0.5, "ccw": false}]},
           {"name": "$long_name", "kind": "hole", "curves": [{"type": "circle", "center": [1.2, 0], "radius": 0.3, "ccw": false}]}],
 "density": {"h": 0.2}}
JSON
"$hymesh" mesh "$tmp/names.json" -o "$tmp/names.msh" 2>/dev/null
"$hymesh" mesh "$tmp/names.json" -o "$tmp/names.vtu" 2>/dev/null
gmsh "$tmp/names.msh" -0 -o "$tmp/names-gmsh.msh" >"$tmp/gmsh.log" 2>&1 || { cat "$tmp/gmsh.log"; exit 1; }
grep -qi "error" "$tmp/gmsh.log" && { cat "$tmp/gmsh.log"; exit 1; }
/usr/bin/python3 - "$tmp" "$long_name" <<'PY'
import sys, meshio
tmp, long_name = sys.argv[1], sys.argv[2]
want = {"outer ring ✈ naïve", "a<b & c'd>", long_name}
for f in ("names.msh", "names-gmsh.msh"):
    names = set(meshio.read(f"{tmp}/{f}").field_data)
    assert want <= names, (f, names)
meshio.read(f"{tmp}/names.vtu")
print("hostile names ok")
PY
# Named boundaries: gmsh and meshio see one physical group (and meshio one SU2 marker) per name.
"$hymesh" mesh "$src/tests/data/channel-named-boundaries.json" -o "$tmp/channel.msh" 2>/dev/null
"$hymesh" mesh "$src/tests/data/channel-named-boundaries.json" -o "$tmp/channel.su2" 2>/dev/null
gmsh "$tmp/channel.msh" -0 -o "$tmp/channel-gmsh.msh" >"$tmp/gmsh.log" 2>&1 || { cat "$tmp/gmsh.log"; exit 1; }
/usr/bin/python3 - "$tmp" <<'PY'
import sys, meshio
tmp = sys.argv[1]
for f in ("channel.msh", "channel-gmsh.msh"):
    names = set(meshio.read(f"{tmp}/{f}").field_data)
    assert {"walls", "outlet", "inlet", "cylinders", "unstructured"} == names, (f, names)
tags = [l.split("=")[1].strip() for l in open(f"{tmp}/channel.su2") if l.startswith("MARKER_TAG=")]
assert tags == ["walls", "outlet", "inlet", "cylinders"], tags
meshio.read(f"{tmp}/channel.su2")
print("named boundaries ok")
PY
# A run that fails (a folding ring) leaves no file behind.
set +e
"$hymesh" mesh "$src/lessons/domains/naca0012-structured.json" --set zones[0].outer_start=21 -o "$tmp/fold.msh" 2>"$tmp/err"; rc=$?
set -e
[[ $rc -eq 2 ]] || { echo "FAIL folding ring rc=$rc"; cat "$tmp/err"; exit 1; }
grep -q "folds" "$tmp/err" || { echo "FAIL message"; cat "$tmp/err"; exit 1; }
[[ ! -e "$tmp/fold.msh" ]] || { echo "FAIL partial output left"; exit 1; }
ls "$tmp" | grep -q tmp && { echo "FAIL temporary file left"; exit 1; }
# Rendering it writes the figure (that is how the fold is seen) but is still an error: one line on
# stderr naming the figure, exit 2, and nothing on stdout claiming the pipeline finished.
set +e
"$hymesh" render "$src/lessons/domains/naca0012-structured.json" --set zones[0].outer_start=21 -o "$tmp/fold.png" >"$tmp/out" 2>"$tmp/err"; rc=$?
set -e
[[ $rc -eq 2 ]] || { echo "FAIL render of a folding ring rc=$rc"; cat "$tmp/out" "$tmp/err"; exit 1; }
[[ -s "$tmp/fold.png" ]] || { echo "FAIL render of a folding ring wrote no figure"; exit 1; }
[[ $(wc -l < "$tmp/err") -eq 1 ]] && grep -q "folds.*the figure $tmp/fold.png shows it" "$tmp/err" ||
  { echo "FAIL render message"; cat "$tmp/err"; exit 1; }
grep -q "pipeline finished" "$tmp/out" && { echo "FAIL render said the pipeline finished"; exit 1; }
echo "mesh clients ok"
