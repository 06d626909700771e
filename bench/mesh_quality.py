#!/usr/bin/python3
# The quality figures of bench/boundary_layer_compare.sh, computed by the same code for a hymesh
# and a gmsh mesh (so neither tool's own statistics are trusted): reads a 2-D .msh with meshio
# (Debian's python3-meshio: run with /usr/bin/python3) and prints one JSON object: quads,
# triangles, the quads' minimum scaled Jacobian (the smallest corner sine, cross(e1, e2) /
# (|e1| |e2|), over the four corners, with the corners of the quad taken in the order written,
# so a folded or clockwise quad is negative), the triangles' minimum angle in degrees, and the
# first-cell height over the walls: for every wall edge (a line element in a physical group
# whose name is not in --farfield) the cell that has that edge, and the distance from each of
# its other nodes to the walls (the nearest wall edge, as a segment: the wall-normal height, also
# where a column leans off its edge's normal next to a corner, where the distance to the line
# through the cell's own edge was up to 2.6 % short); min, median and max over all walls.
# Usage: mesh_quality.py MESH.msh [--farfield NAME[,NAME...]] (default farfield)
import json
import sys

import meshio
import numpy as np


def main():
    args = sys.argv[1:]
    farfield = {"farfield"}
    if "--farfield" in args:
        k = args.index("--farfield")
        farfield = set(args[k + 1].split(","))
        del args[k:k + 2]
    if len(args) != 1:
        sys.exit("usage: mesh_quality.py MESH.msh [--farfield NAME,...]")
    m = meshio.read(args[0])
    p = m.points[:, :2]
    quads = np.concatenate([c.data for c in m.cells if c.type == "quad"] or [np.zeros((0, 4), int)])
    tris = np.concatenate([c.data for c in m.cells if c.type == "triangle"] or [np.zeros((0, 3), int)])

    def corner_sines(cells):
        k = cells.shape[1]
        out = []
        for i in range(k):
            a, b, c = p[cells[:, i - 1]], p[cells[:, i]], p[cells[:, (i + 1) % k]]
            e1, e2 = c - b, a - b
            cross = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
            dot = (e1 * e2).sum(1)
            out.append((cross, dot, np.linalg.norm(e1, axis=1) * np.linalg.norm(e2, axis=1)))
        return out

    result = {"quads": int(len(quads)), "triangles": int(len(tris))}
    if len(quads):
        sj = np.min([cr / ln for cr, _, ln in corner_sines(quads)], axis=0)
        result["min_scaled_jacobian"] = float(sj.min())
    if len(tris):
        ang = np.min([np.degrees(np.arctan2(np.abs(cr), d)) for cr, d, _ in corner_sines(tris)], axis=0)
        result["min_angle_deg"] = float(ang.min())

    # Wall edges: line elements of the physical curve groups not named as far field.
    wall = []
    for name, per_block in m.cell_sets_dict.items():
        if name in farfield or name.startswith("gmsh:"):
            continue
        if "line" in per_block:
            lines = np.concatenate([c.data for c in m.cells if c.type == "line"])
            wall.append(lines[per_block["line"]])
    heights = []
    if wall:
        edge_cell = {}
        for cells in (quads, tris):
            k = cells.shape[1]
            for row in cells:
                for i in range(k):
                    edge_cell[frozenset((int(row[i]), int(row[(i + 1) % k])))] = row
        edges = np.concatenate(wall)
        first = set()
        for a, b in edges:
            row = edge_cell.get(frozenset((int(a), int(b))))
            if row is not None:
                first.update(int(v) for v in row if v != a and v != b)
        wall_nodes = set(int(v) for v in edges.ravel())
        pa, pb = p[edges[:, 0]], p[edges[:, 1]]
        ab = pb - pa
        ab2 = (ab * ab).sum(1)
        for v in sorted(first - wall_nodes):
            s = np.clip(((p[v] - pa) * ab).sum(1) / ab2, 0.0, 1.0)
            heights.append(float(np.min(np.linalg.norm(pa + s[:, None] * ab - p[v], axis=1))))
    if heights:
        h = np.array(heights)
        result["first_height"] = {"min": float(h.min()), "median": float(np.median(h)), "max": float(h.max())}
    print(json.dumps(result))


main()
