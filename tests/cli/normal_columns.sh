#!/usr/bin/env bash
# Rings with columns normal to the wall from the command line: the shipped blunt-TE domain and
# e211 mesh; gmsh loads the .msh; meshio (Debian's /usr/bin/python3) reads it back and the
# first-layer nodes are first_height above the wall within 1 %, every quad's scaled Jacobian is
# at least 0.5 and the --stats ring counts match the file; the paper's chord map folding round
# the same blunt trailing edge names "columns: normal" among its remedies; contradicting
# first_height, ratio and offset is a one-line error. Usage: normal_columns.sh HYMESH SOURCE_DIR
set -eu
hymesh=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
dom=$src/lessons/domains/naca0012-blunt-normal.json
"$hymesh" mesh "$dom" -o "$tmp/blunt.msh" --stats "$tmp/blunt.json" >/dev/null
sed 's/"naca": "0012", "points_per_side": 101, "closed_te": false/"file": "e211.dat"/' "$dom" > "$tmp/e211.json"
cp "$src/lessons/domains/e211.dat" "$tmp/"
"$hymesh" mesh "$tmp/e211.json" -o "$tmp/e211.msh" >/dev/null
for m in blunt e211; do
  gmsh "$tmp/$m.msh" -0 -o "$tmp/$m-gmsh.msh" >"$tmp/gmsh.log" 2>&1 || { cat "$tmp/gmsh.log"; exit 1; }
  grep -qi "error" "$tmp/gmsh.log" && { cat "$tmp/gmsh.log"; exit 1; }
done
/usr/bin/python3 - "$tmp" <<'PY'
import json, sys, meshio, numpy as np
tmp = sys.argv[1]
h1 = 5e-4
for name in ("blunt", "e211"):
    m = meshio.read(f"{tmp}/{name}.msh")
    P = m.points[:, :2]
    tags = {v[0]: k for k, v in m.field_data.items()}
    wall, quads, ring_tris = [], [], []
    for blk, phys in zip(m.cells, m.cell_data["gmsh:physical"]):
        for c, t in zip(blk.data, phys):
            if blk.type == "line" and tags[t] == "airfoil": wall.append(c)
            if blk.type == "quad": quads.append(c)
            if blk.type == "triangle" and tags[t] == "ring0": ring_tris.append(c)
    wall = np.array(wall); on_wall = set(wall.flatten())
    first = set()
    for c in quads + ring_tris:
        for k in range(len(c)):
            a, b = c[k], c[(k + 1) % len(c)]
            if (a in on_wall) != (b in on_wall): first.add(b if a in on_wall else a)
    A, B = P[wall[:, 0]], P[wall[:, 1]]
    worst = 0
    for n in first:
        ab = B - A; t = np.clip(np.einsum("ij,ij->i", P[n] - A, ab) / np.einsum("ij,ij->i", ab, ab), 0, 1)
        d = np.min(np.linalg.norm(P[n] - (A + t[:, None] * ab), axis=1))
        worst = max(worst, abs(d / h1 - 1))
    assert len(first) > 100 and worst < 0.01, (name, len(first), worst)
    sj = 1
    for q in quads:
        v = P[q]
        for k in range(4):
            e1, e2 = v[(k + 1) % 4] - v[k], v[(k + 3) % 4] - v[k]
            sj = min(sj, (e1[0] * e2[1] - e1[1] * e2[0]) / np.linalg.norm(e1) / np.linalg.norm(e2))
    assert sj >= 0.5, (name, sj)
    assert len(ring_tris) >= 4, (name, len(ring_tris))  # the fans at the base's two corners
    if name == "blunt":
        z = json.load(open(f"{tmp}/blunt.json"))["zones"][0]
        assert z["quads"] == len(quads) and z["fan_triangles"] == len(ring_tris), (z, len(quads), len(ring_tris))
        assert abs(z["min_scaled_jacobian"] - sj) < 1e-6, (z["min_scaled_jacobian"], sj)
PY
set +e
out=$("$hymesh" mesh "$dom" --set zones[0].columns=chord -o "$tmp/x.msh" 2>&1); rc=$?
set -e
[[ $rc -ne 0 && "$out" == *"zones[0]: a ring needs 'outer'"* ]] || { echo "FAIL chord without offset: rc=$rc $out"; exit 1; }
sed 's/"columns": "normal", "layers": 12,/"offset": 0.05, "layers": 12,/; s/"first_height": 5e-4, "ratio": 1.2/"distribution": "uniform"/' "$dom" > "$tmp/chord.json"
set +e
out=$("$hymesh" mesh "$tmp/chord.json" -o "$tmp/x.msh" 2>&1); rc=$?
set -e
[[ $rc -ne 0 && "$out" == *"folds"*"or columns: normal)"* ]] || { echo "FAIL chord fold message: rc=$rc $out"; exit 1; }
[[ ! -e "$tmp/x.msh" ]] || { echo "FAIL a folded ring wrote a mesh"; exit 1; }
set +e
out=$("$hymesh" mesh "$dom" --set zones[0].offset=0.01 -o "$tmp/x.msh" 2>&1); rc=$?
set -e
[[ $rc -ne 0 && $(printf '%s\n' "$out" | wc -l) -eq 1 && "$out" == *"naca0012-blunt-normal.json: zones[0].offset: first_height"*"give two of"* ]] ||
  { echo "FAIL contradiction: rc=$rc $out"; exit 1; }
echo "normal columns ok"
