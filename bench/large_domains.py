#!/usr/bin/env python3
# Writes large domain files for timing the checks that must not be quadratic (README,
# "Robustness"): a comb-shaped outer loop of many segments, a square with a grid of many holes,
# and a unit square whose distance density has many point sources. Every file is a valid domain.
# Usage: large_domains.py comb N_POINTS [x|y] OUT.json
#        large_domains.py holes N_PER_SIDE [square|circle] OUT.json
#        large_domains.py sources N_POINTS OUT.json [H0]
# The comb's teeth run along x (every tooth edge spans the comb's width: the worst case of a sweep
# along x) or along y; its loop has N_POINTS points (a multiple of 4, plus 4), one segment each.
# The holes are N_PER_SIDE^2 squares (4 segments) or circles in [0, 1]^2. The sources are a
# pseudo-random (fixed seed) set of N_POINTS points in [0, 1]^2, h = h0 + 0.5 d, hmax 0.1.
import json
import random
import sys


def write(path, doc):
    with open(path, "w") as f:
        json.dump(doc, f, separators=(",", ":"))


def loop_of_points(pts):
    return [{"type": "segment", "from": list(pts[i]), "to": list(pts[(i + 1) % len(pts)])}
            for i in range(len(pts))]


def comb(n_points, axis):
    teeth = max(1, (n_points - 4) // 4)
    w = 1.0 / (2 * teeth)  # tooth and gap width; teeth 1 long
    pts = []
    for k in range(teeth):
        y0 = 2 * k * w
        pts += [(0.0, y0), (1.0, y0), (1.0, y0 + w), (0.0, y0 + w)]
    top = 2 * teeth * w - w
    pts += [(0.0, top + w * 0.5), (-0.5, top + w * 0.5), (-0.5, 0.0), (-0.25, 0.0)]
    pts = [(round(x, 12), round(y, 12)) for x, y in pts]
    if axis == "y":
        pts = [(y, -x) for x, y in pts]  # turned a quarter: still counter-clockwise
    return {"name": f"comb of {len(pts)} points",
            "loops": [{"name": "comb", "kind": "outer", "curves": loop_of_points(pts)}],
            "density": {"type": "constant", "h": 0.5}}


def holes(per_side, shape):
    loops = [{"name": "box", "kind": "outer",
              "curves": loop_of_points([(0, 0), (1, 0), (1, 1), (0, 1)])}]
    step = 1.0 / per_side
    r = 0.25 * step
    for i in range(per_side):
        for j in range(per_side):
            cx, cy = (i + 0.5) * step, (j + 0.5) * step
            if shape == "circle":
                curves = [{"type": "circle", "center": [cx, cy], "radius": r, "ccw": False}]
            else:
                curves = loop_of_points([(cx - r, cy - r), (cx - r, cy + r), (cx + r, cy + r), (cx + r, cy - r)])
            loops.append({"name": f"h{i}_{j}", "kind": "hole", "curves": curves})
    return {"name": f"{per_side * per_side} holes", "loops": loops,
            "density": {"type": "constant", "h": 0.5 * r}}


def sources(n, h0):
    rng = random.Random(12345)
    pts = [[round(rng.random(), 9), round(rng.random(), 9)] for _ in range(n)]
    return {"name": f"{n} density sources",
            "loops": [{"name": "box", "kind": "outer",
                       "curves": loop_of_points([(0, 0), (1, 0), (1, 1), (0, 1)])}],
            "density": {"type": "distance", "h0": h0, "growth": 0.5, "hmax": 0.1, "points": pts}}


def main(argv):
    if len(argv) >= 3 and argv[0] == "comb":
        axis = argv[2] if len(argv) == 4 else "x"
        write(argv[-1], comb(int(argv[1]), axis))
    elif len(argv) >= 3 and argv[0] == "holes":
        shape = argv[2] if len(argv) == 4 else "square"
        write(argv[-1], holes(int(argv[1]), shape))
    elif len(argv) in (3, 4) and argv[0] == "sources":
        write(argv[2], sources(int(argv[1]), float(argv[3]) if len(argv) == 4 else 0.02))
    else:
        sys.exit(__doc__ if __doc__ else "usage: large_domains.py comb|holes|sources ...")


if __name__ == "__main__":
    main(sys.argv[1:])
