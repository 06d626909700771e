// How thick an offset ring may be at each point of its inner loop (issue 16, "thin rings and
// narrow gaps"): at most the thickness asked for, at most a fraction of the distance from the
// point to the nearest other polyline (other loops, other rings' outer rows), and varying along
// the loop no faster than a given slope, so that neighbouring columns do not shear. With the
// fraction below 0.5, two rings limited against each other's loops never meet: a ring point is
// within f g_p of its inner point p, g_p <= |p - q| for a point q of the other loop, so two ring
// points are at least (1 - 2 f) |p - q| apart. Independent of how the columns are built (the
// paper's H(u, v) with an offset outer loop, or wall-normal columns): it only reads points.
#pragma once
#include "geometry/vec.hpp"
#include <cstddef>
#include <vector>

namespace hymesh {

struct RingThicknessOptions {
  double gap_fraction = 0.4;  // of the distance to the nearest other polyline (0 < f < 1)
  double max_slope = 0.25;    // |dt/ds|, thickness change per length along the inner loop (> 0)
};

// Where the limits bit hardest (filled when `where` is given).
struct RingThicknessLimit {
  bool limited = false;    // some point got less than the thickness asked for
  std::size_t point = 0;   // the inner point of least thickness
  Vec2 at{0, 0};           // that point
  double thickness = 0;    // its thickness
  int by = -1;             // the index in `others` of the polyline nearest to it (-1: none)
  std::size_t count = 0;   // how many points got less than asked for
};

// One thickness per point of the closed polyline `inner`: min(wanted, gap_fraction * g_i),
// g_i the distance from inner[i] to the nearest segment of the closed polylines `others`, then
// lowered to t_i = min_j (t_j + max_slope * (arc length from j to i along the loop, either way
// round)). Points whose neighbourhood of wanted / gap_fraction holds no other polyline get
// `wanted` exactly, so a ring with room around it is unchanged bit for bit. Throws
// std::invalid_argument for an inner loop of fewer than 3 points, a non-positive or non-finite
// wanted thickness, or options out of range.
std::vector<double> ring_thickness_limits(const std::vector<Vec2>& inner, double wanted,
                                          const std::vector<std::vector<Vec2>>& others,
                                          const RingThicknessOptions& options = {},
                                          RingThicknessLimit* where = nullptr);

}  // namespace hymesh
