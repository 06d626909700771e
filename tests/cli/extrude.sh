#!/usr/bin/env bash
# `hymesh mesh -o X.msh --extrude DZ`, the OpenFOAM route: a one-cell-thick 3-D MSH 2.2 file.
# gmsh reads it (no error, every element, and its re-export holds the hexahedra and prisms), meshio
# reads it: a hexahedron per quad and a prism per triangle in the volume "fluid", every one of
# positive volume, their sum the 2-D area times DZ; "front" (normals +z) and "back" (-z) faces
# over every cell; per boundary name the side faces over exactly that boundary's edges of the 2-D
# .msh, each pointing out of its cell. The same input gives the same bytes. Bad --extrude
# arguments and a boundary named "front" are refused (exit 2, no file). Usage: extrude.sh HYMESH SOURCE_DIR
set -eu
hymesh=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
dom=$src/tests/data/airfoil-set/main-flap-slot3.json
"$hymesh" mesh "$dom" -o "$tmp/flat.msh" --stats "$tmp/stats.json" 2>/dev/null
"$hymesh" mesh "$dom" -o "$tmp/ext.msh" --extrude 0.05 2>/dev/null
"$hymesh" mesh "$dom" -o "$tmp/again.msh" --extrude 0.05 2>/dev/null
cmp "$tmp/ext.msh" "$tmp/again.msh"
head -2 "$tmp/ext.msh" | grep -qx "2.2 0 8" || { echo "not MSH 2.2"; exit 1; }
gmsh "$tmp/ext.msh" -0 -o "$tmp/gmsh.msh" >"$tmp/gmsh.log" 2>&1 || { cat "$tmp/gmsh.log"; exit 1; }
if grep -qiE "error|warning" "$tmp/gmsh.log"; then cat "$tmp/gmsh.log"; exit 1; fi
gmsh "$tmp/ext.msh" -check >"$tmp/check.log" 2>&1 || { cat "$tmp/check.log"; exit 1; }
if grep -qiE "error|warning" "$tmp/check.log"; then cat "$tmp/check.log"; exit 1; fi
/usr/bin/python3 - "$tmp" <<'PY' 2>"$tmp/py.err" || { cat "$tmp/py.err"; exit 1; }
import json, re, sys
import numpy as np
import meshio
tmp = sys.argv[1]
stats = json.load(open(f"{tmp}/stats.json"))
dz = 0.05
nq, nt = stats["quads"], stats["triangles"]
flat = meshio.read(f"{tmp}/flat.msh")
edges = np.concatenate([b.data for b in flat.cells if b.type == "line"])
walls = {name: len(s["line"]) for name, s in flat.cell_sets_dict.items() if "line" in s}
m = meshio.read(f"{tmp}/ext.msh")
n = stats["nodes"]
p = m.points
assert len(p) == 2 * n and np.all(p[:n, 2] == 0) and np.all(p[n:, 2] == dz), "nodes"
assert np.array_equal(p[:n, :2], p[n:, :2]), "the top nodes are not over the bottom ones"
names = {int(v[0]): (k, int(v[1])) for k, v in m.field_data.items()}
assert sorted(k for k, _ in names.values()) == sorted(list(walls) + ["front", "back", "fluid"]), names
groups = {}
for block, tags in zip(m.cells, m.cell_data["gmsh:physical"]):
    for cell, tag in zip(block.data, tags):
        groups.setdefault(names[int(tag)][0], []).append((block.type, cell))
count = lambda g, t: sum(1 for ty, _ in groups[g] if ty == t)
assert count("fluid", "hexahedron") == nq and count("fluid", "wedge") == nt and len(groups["fluid"]) == nq + nt
for face in ("front", "back"):
    assert count(face, "quad") == nq and count(face, "triangle") == nt and len(groups[face]) == nq + nt, face
for wall, k in walls.items():
    assert count(wall, "quad") == k and len(groups[wall]) == k, (wall, k)

def area(xy):  # shoelace, counter-clockwise positive
    return 0.5 * sum(xy[i - 1][0] * xy[i][1] - xy[i][0] * xy[i - 1][1] for i in range(len(xy)))

cell_of_face, volume = {}, 0.0
for ty, c in groups["fluid"]:
    k = 4 if ty == "hexahedron" else 3
    bottom, top = c[:k], c[k:]
    assert np.all(top == bottom + n), "a column is not vertical"
    a = area(p[bottom, :2])
    assert a > 0, "a cell of non-positive volume"
    volume += a * dz
    centre = p[c].mean(0)
    cell_of_face[frozenset(bottom.tolist())] = cell_of_face[frozenset(top.tolist())] = centre
    for i in range(k):
        side = [bottom[i], bottom[(i + 1) % k], top[(i + 1) % k], top[i]]
        cell_of_face.setdefault(frozenset(int(v) for v in side), centre)
assert abs(volume - stats["area"] * dz) <= 1e-9 * volume, (volume, stats["area"] * dz)
for name, faces in groups.items():
    if name == "fluid":
        continue
    for _, f in faces:
        q = p[f]
        normal = np.cross(q[1] - q[0], q[2] - q[0])
        centre = cell_of_face.get(frozenset(int(v) for v in f))
        assert centre is not None, (name, "a face of no cell")
        assert np.dot(normal, q.mean(0) - centre) > 0, (name, "a face pointing into its cell")
# The sides of each wall lie over that wall's 2-D edges.
for wall in walls:
    ours = sorted(tuple(sorted((int(f[0]), int(f[1])))) for _, f in groups[wall])
    theirs = sorted(tuple(sorted(map(int, edges[i]))) for i in flat.cell_sets_dict[wall]["line"])
    assert ours == theirs, wall
g = meshio.read(f"{tmp}/gmsh.msh")
gc = {}
for b in g.cells:
    gc[b.type] = gc.get(b.type, 0) + len(b.data)
assert gc.get("hexahedron") == nq and gc.get("wedge") == nt, gc
read = int(re.search(r"(\d+) elements", open(f"{tmp}/gmsh.log").read()).group(1))
assert read == len(edges) + 3 * (nq + nt), read
print("extrude ok:", nq, "hexahedra,", nt, "prisms,", sorted(walls))
PY
# Refused: not a .msh, a thickness that is not positive and finite, a boundary named front.
for bad in "-o $tmp/x.vtu --extrude 1" "-o $tmp/x.msh --extrude 0" "-o $tmp/x.msh --extrude -1" \
           "-o $tmp/x.msh --extrude nan" "-o $tmp/x.msh --extrude inf" "-o $tmp/x.msh --extrude abc"; do
  status=0
  # shellcheck disable=SC2086
  "$hymesh" mesh "$src/lessons/domains/annulus.json" $bad 2>"$tmp/err" || status=$?
  [ "$status" = 2 ] || { echo "$bad: exit $status"; cat "$tmp/err"; exit 1; }
  [ "$(wc -l < "$tmp/err")" = 1 ] || { echo "$bad: not one line"; cat "$tmp/err"; exit 1; }
  [ ! -e "$tmp/x.msh" ] && [ ! -e "$tmp/x.vtu" ] || { echo "$bad: a file was written"; exit 1; }
done
cat > "$tmp/front.json" <<'JSON'
{"loops": [{"name": "box", "kind": "outer", "curves": [{"type": "circle", "center": [0, 0], "radius": 2}]},
           {"name": "hole", "boundary": "front", "kind": "hole", "curves": [{"type": "circle", "center": [0, 0], "radius": 0.5, "ccw": false}]}],
 "density": {"h": 0.3}}
JSON
status=0
"$hymesh" mesh "$tmp/front.json" -o "$tmp/x.msh" --extrude 1 2>"$tmp/err" || status=$?
[ "$status" = 2 ] && grep -q "boundary name 'front'" "$tmp/err" && [ ! -e "$tmp/x.msh" ] || { echo "front: exit $status"; cat "$tmp/err"; exit 1; }
"$hymesh" mesh "$tmp/front.json" -o "$tmp/x.msh" 2>/dev/null  # without --extrude the name is fine
echo "extrude: refusals ok"
