// Loops that touch without crossing (paper §2: boundary loops do not meet). The crossing check of
// domain.cpp decides exactly, but on polylines of the curves: a circular hole tangent to the
// outer loop at a point between two polyline vertices lies a sagitta inside it there, so the
// polylines never meet, and the mesh got a 0.7° sliver in the gap. This check measures the curves
// themselves: pieces of the curves whose chords come within the pieces' sagittas of each other
// (found through a uniform grid, never all pairs) are refined to the nearest pair of curve points.
#pragma once
#include "domain/domain.hpp"
#include <optional>

namespace hymesh {

struct LoopTouch {
  int loop_a = -1, curve_a = -1, loop_b = -1, curve_b = -1;  // loop_a < loop_b
  Vec2 at{0, 0};        // midway between the two nearest points
  double distance = 0;  // between the two curves there
};

// The first pair (loop_a, loop_b, curve_a, curve_b order) of curves of different loops that come
// within `tolerance` of each other, with the smallest distance found between them.
std::optional<LoopTouch> find_touching_loops(const std::vector<Loop>& loops, double tolerance);

}  // namespace hymesh
