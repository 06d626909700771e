// Flattening of a domain curve for one camera: the polyline, in pixels, that the GL renderer and
// the SVG writer draw for a SceneCurve. The chordal error (the distance of the curve from its
// chord) is at most tol_px pixels on every piece that reaches the viewport padded by pad_px, at
// any zoom, so arcs and leading edges are never visibly faceted; pieces wholly outside the padded
// viewport are kept as single chords (they stay outside it), so the cost follows what is seen.
// No paper equation: presentation only.
#pragma once
#include "geometry/curve.hpp"
#include "scene/camera.hpp"
#include <vector>

namespace hymesh {

inline constexpr double kCurveTolerancePx = 0.25;

// Pixel coordinates (Camera::to_pixel) of consecutive points of c from t = 0 to t = 1.
std::vector<Vec2> flatten_for_camera(const Curve& c, const Camera& cam, double tol_px = kCurveTolerancePx,
                                     double pad_px = 64.0);

// The distinct knot values of a B-spline inside its parameter domain [0, 1], both ends included
// (the knots marked on a drawn curve).
std::vector<double> bspline_domain_knots(const BSpline& s);

}  // namespace hymesh
