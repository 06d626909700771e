// Gaps narrower than the density asks for (issue 16/5): where two loops of the unstructured zone
// (holes, the outer loop, rings' outer rows) come closer than h / (2 sqrt 3), a triangle reaching
// across the gap has its base of about h on one side and its apex within the gap's width on the
// other, so its base angles are below 30° whatever the mesher does (a slot narrower than h gave
// 6.4° triangles silently). This finds, per pair of loops, the narrowest place measured in h.
// No paper equation: a diagnostic on the boundary of paper §3.2's unstructured zone.
#pragma once
#include "geometry/vec.hpp"
#include "sizing/density.hpp"
#include <vector>

namespace hymesh {

struct NarrowGap {
  int loop_a = -1, loop_b = -1;  // zone loops, loop_a < loop_b
  Vec2 at{0, 0};                 // the point of loop_a (or loop_b) at the narrowest place
  double width = 0;              // distance from it to the other loop's polyline
  double h = 0;                  // the density there
};

// h / (2 sqrt 3): below this width a triangle across the gap has angles under 30°.
inline constexpr double kNarrowGapFraction = 0.28867513459481287;

// One entry per pair of loops that come within kNarrowGapFraction * h(p) of each other at some
// boundary point p, at the place where width / h is least; in loop pair order. Each point is
// compared with the segments of the other loops' points within h(p) of it (a point quadtree),
// so the cost is about linear in the number of boundary points.
std::vector<NarrowGap> find_narrow_gaps(const std::vector<std::vector<Vec2>>& loops, const DensityFunction& h);

}  // namespace hymesh
