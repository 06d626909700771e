// Exact geometric predicates (paper §3.2 needs them for the Delaunay triangulation; validation
// needs them for loop crossings). After Shewchuk, "Adaptive precision floating-point arithmetic
// and fast robust geometric predicates" (1997): a floating-point filter with a proven error bound,
// then exact expansion arithmetic when the filter cannot decide. The sign is always right.
//
// The filters are inline here (a Delaunay insertion calls them a dozen times; a call into
// predicates.cpp cost more than the filter itself), the exact fallbacks live in predicates.cpp.
// The filter's error bound assumes every product and difference is rounded separately to double:
// a fused multiply-add or extended-precision intermediate would change the rounding the bound is
// proved for. So the filter is inlined only where that is certain (GCC without an FMA target,
// clang with contraction switched off in the function, FLT_EVAL_METHOD 0); otherwise orient2d
// and incircle are ordinary calls into predicates.cpp, which is compiled with -ffp-contract=off.
#pragma once
#include <cmath>

#include "geometry/vec.hpp"

#if defined(__FLT_EVAL_METHOD__) && __FLT_EVAL_METHOD__ == 0 && \
    (defined(__clang__) || (defined(__GNUC__) && !defined(__FP_FAST_FMA)))
#define HYMESH_INLINE_PREDICATES 1
#else
#define HYMESH_INLINE_PREDICATES 0
#endif

#if defined(__clang__)
#define HYMESH_NO_FP_CONTRACT _Pragma("clang fp contract(off)")
#else
#define HYMESH_NO_FP_CONTRACT
#endif

namespace hymesh {

namespace predicates_detail {

// Shewchuk's a-priori bounds (1997, §4.3; eps = 2^-53, half an ulp of 1): if |det| exceeds
// bound * (the same sum with every term's absolute value), det has the exact sign.
inline constexpr double kEpsilon = 0x1p-53;
inline constexpr double kCcwErrBoundA = (3.0 + 16.0 * kEpsilon) * kEpsilon;
inline constexpr double kIccErrBoundA = (10.0 + 96.0 * kEpsilon) * kEpsilon;

// Exact evaluations (predicates.cpp), called when the filter cannot decide.
double orient2d_exact(Vec2 a, Vec2 b, Vec2 c);
double incircle_exact(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

// Filter, then exact fallback (Shewchuk's orient2d stage A).
inline double orient2d_filtered(Vec2 a, Vec2 b, Vec2 c) {
  HYMESH_NO_FP_CONTRACT
  const double det_left = (a.x - c.x) * (b.y - c.y);
  const double det_right = (a.y - c.y) * (b.x - c.x);
  const double det = det_left - det_right;
  double det_sum;
  // Terms of opposite signs (or a zero one): the difference is computed with one rounding of
  // two exact-sign terms and cannot have the wrong sign.
  if (det_left > 0.0) {
    if (det_right <= 0.0) return det;
    det_sum = det_left + det_right;
  } else if (det_left < 0.0) {
    if (det_right >= 0.0) return det;
    det_sum = -det_left - det_right;
  } else {
    return det;
  }
  const double err_bound = kCcwErrBoundA * det_sum;
  if (det >= err_bound || -det >= err_bound) return det;
  return orient2d_exact(a, b, c);
}

// Filter, then exact fallback (Shewchuk's incircle stage A; the permanent is the determinant with
// every product replaced by its absolute value).
inline double incircle_filtered(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  HYMESH_NO_FP_CONTRACT
  const double adx = a.x - d.x, ady = a.y - d.y;
  const double bdx = b.x - d.x, bdy = b.y - d.y;
  const double cdx = c.x - d.x, cdy = c.y - d.y;

  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double alift = adx * adx + ady * ady;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double blift = bdx * bdx + bdy * bdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double clift = cdx * cdx + cdy * cdy;

  const double det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * blift +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
  const double err_bound = kIccErrBoundA * permanent;
  if (det > err_bound || -det > err_bound) return det;
  return incircle_exact(a, b, c, d);
}

}  // namespace predicates_detail

// > 0 when a, b, c turn counter-clockwise, < 0 clockwise, 0 exactly when collinear.
// The magnitude approximates twice the signed area; only the sign is guaranteed.
// > 0 when d lies strictly inside the circle through a, b, c (a, b, c counter-clockwise),
// < 0 outside, 0 exactly when the four points are cocircular. Sign always exact.
#if HYMESH_INLINE_PREDICATES
inline double orient2d(Vec2 a, Vec2 b, Vec2 c) { return predicates_detail::orient2d_filtered(a, b, c); }
inline double incircle(Vec2 a, Vec2 b, Vec2 c, Vec2 d) { return predicates_detail::incircle_filtered(a, b, c, d); }
#else
double orient2d(Vec2 a, Vec2 b, Vec2 c);
double incircle(Vec2 a, Vec2 b, Vec2 c, Vec2 d);
#endif

// Exact sign helpers: -1, 0, +1.
inline int orient_sign(Vec2 a, Vec2 b, Vec2 c) { double o = orient2d(a, b, c); return (o > 0) - (o < 0); }
inline int incircle_sign(Vec2 a, Vec2 b, Vec2 c, Vec2 d) { double o = incircle(a, b, c, d); return (o > 0) - (o < 0); }

// Closed segments [p1,p2] and [q1,q2] share at least one point (exact).
bool segments_intersect(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2);
// Segments cross at a single point interior to both (a proper crossing, exact).
bool segments_cross_properly(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2);

}  // namespace hymesh
