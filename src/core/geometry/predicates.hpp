// Exact geometric predicates (paper §3.2 needs them for the Delaunay triangulation; validation
// needs them for loop crossings). After Shewchuk, "Adaptive precision floating-point arithmetic
// and fast robust geometric predicates" (1997): a floating-point filter with a proven error bound,
// then exact expansion arithmetic when the filter cannot decide. The sign is always right.
#pragma once
#include "geometry/vec.hpp"

namespace hymesh {

// > 0 when a, b, c turn counter-clockwise, < 0 clockwise, 0 exactly when collinear.
// The magnitude approximates twice the signed area; only the sign is guaranteed.
double orient2d(Vec2 a, Vec2 b, Vec2 c);

// > 0 when d lies strictly inside the circle through a, b, c (a, b, c counter-clockwise),
// < 0 outside, 0 exactly when the four points are cocircular. Sign always exact.
double incircle(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

// Exact sign helpers: -1, 0, +1.
inline int orient_sign(Vec2 a, Vec2 b, Vec2 c) { double o = orient2d(a, b, c); return (o > 0) - (o < 0); }
inline int incircle_sign(Vec2 a, Vec2 b, Vec2 c, Vec2 d) { double o = incircle(a, b, c, d); return (o > 0) - (o < 0); }

// Closed segments [p1,p2] and [q1,q2] share at least one point (exact).
bool segments_intersect(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2);
// Segments cross at a single point interior to both (a proper crossing, exact).
bool segments_cross_properly(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2);

}  // namespace hymesh
