#!/usr/bin/env bash
# `hymesh mesh --binary -o X.msh` writes binary MSH 4.1 that gmsh and meshio (Debian's, for
# /usr/bin/python3) read, with the ASCII file's nodes, elements and physical groups: meshio's
# points, cells, cell sets and field data of the two files are equal, and gmsh's ASCII re-export
# of each is the same file. --binary with another format is a usage error that writes nothing.
# Usage: mesh_binary.sh HYMESH SOURCE_DIR
set -eu
hymesh=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
for dom in "$src/lessons/domains/naca0012-8-layers.json" "$src/tests/data/channel-named-boundaries.json"; do
  name=$(basename "$dom" .json)
  "$hymesh" mesh "$dom" -o "$tmp/$name.msh" 2>/dev/null
  "$hymesh" mesh "$dom" -o "$tmp/$name-bin.msh" --binary 2>/dev/null
  head -c 20 "$tmp/$name-bin.msh" | grep -q '^\$MeshFormat$' && [[ $(sed -n 2p "$tmp/$name-bin.msh") == "4.1 1 8" ]] ||
    { echo "FAIL $name: not a binary MSH 4.1 header"; exit 1; }
  cmp -s "$tmp/$name.msh" "$tmp/$name-bin.msh" && { echo "FAIL $name: --binary wrote the ASCII file"; exit 1; }
  for f in "$name" "$name-bin"; do
    gmsh "$tmp/$f.msh" -0 -format msh41 -o "$tmp/$f-gmsh.msh" >"$tmp/gmsh.log" 2>&1 || { cat "$tmp/gmsh.log"; exit 1; }
    grep -qi "error" "$tmp/gmsh.log" && { echo "FAIL gmsh on $f.msh"; cat "$tmp/gmsh.log"; exit 1; }
  done
  cmp "$tmp/$name-gmsh.msh" "$tmp/$name-bin-gmsh.msh" || { echo "FAIL $name: gmsh reads the binary file differently"; exit 1; }
  /usr/bin/python3 - "$tmp/$name.msh" "$tmp/$name-bin.msh" <<'PY'
import sys, meshio, numpy as np
a, b = meshio.read(sys.argv[1]), meshio.read(sys.argv[2])
assert np.array_equal(a.points, b.points), "points differ"
assert [c.type for c in a.cells] == [c.type for c in b.cells], ([c.type for c in a.cells], [c.type for c in b.cells])
for ca, cb in zip(a.cells, b.cells):
    assert np.array_equal(ca.data, cb.data), ca.type
assert {k: list(v) for k, v in a.field_data.items()} == {k: list(v) for k, v in b.field_data.items()}, (a.field_data, b.field_data)
assert len(a.field_data) >= 3, a.field_data
for key in ("gmsh:physical", "gmsh:geometrical"):
    for da, db in zip(a.cell_data[key], b.cell_data[key]):
        assert np.array_equal(da, db), key
sets_a = {k: [list(x) for x in v] for k, v in a.cell_sets_dict.items()}
sets_b = {k: [list(x) for x in v] for k, v in b.cell_sets_dict.items()}
assert sets_a == sets_b
print(sys.argv[2].rsplit("/", 1)[1], "ok:", len(b.points), "nodes,", sum(len(c.data) for c in b.cells), "cells, groups", sorted(b.field_data))
PY
done
# --binary is for .msh only: exit 2, one line naming the option, no file.
set +e
"$hymesh" mesh "$src/lessons/domains/naca0012.json" --binary -o "$tmp/x.vtu" 2>"$tmp/err"; rc=$?
set -e
[[ $rc -eq 2 && $(wc -l < "$tmp/err") -eq 1 ]] && grep -q -- "--binary" "$tmp/err" || { echo "FAIL --binary .vtu rc=$rc"; cat "$tmp/err"; exit 1; }
[[ ! -e "$tmp/x.vtu" ]] || { echo "FAIL --binary .vtu wrote a file"; exit 1; }
echo "mesh binary ok"
