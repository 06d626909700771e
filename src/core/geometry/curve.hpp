// The curves of a domain boundary (paper §2): straight segment, circular arc, B-spline.
// A Curve is a value (std::variant), so domains and pipeline states copy cheaply and exactly.
// Every curve is parametrised over t in [0, 1], start at t = 0 and end at t = 1.
//  - Segment: a + t (b - a).
//  - Arc: from a to b around center, counter-clockwise when ccw is true; the angle is linear in t.
//    The radius is |a - center|; b must lie on that circle (validation checks it). a == b means
//    a full circle.
//  - BSpline: clamped B-spline of degree p (Cox-de Boor, paper eq. 9 as read in docs/paper-notes.md)
//    with control points ctrl and knot vector knots (size ctrl.size() + p + 1), knots[p] = 0 and
//    knots[n] = 1 after normalisation. Periodic (closed, C^{p-1} at the seam) B-splines are stored
//    unrolled: p control points repeated at the end and a uniform-continuation knot vector, with
//    the parameter domain still [knots[p], knots[n]] == [0, 1].
#pragma once
#include "geometry/vec.hpp"
#include <string>
#include <variant>
#include <vector>

namespace hymesh {

struct Segment {
  Vec2 a, b;
};

struct Arc {
  Vec2 a, b, center;
  bool ccw = true;
};

struct BSpline {
  int degree = 3;
  std::vector<Vec2> ctrl;
  std::vector<double> knots;
  bool periodic = false;
};

using Curve = std::variant<Segment, Arc, BSpline>;

const char* curve_type_name(const Curve& c);  // "segment", "arc", "bspline"

// Highest B-spline degree accepted (evaluation uses fixed-size scratch arrays).
inline constexpr int kMaxBSplineDegree = 7;

// |a - center|.
double arc_radius(const Arc& arc);
// Signed swept angle in radians: in (0, 2 pi] when ccw, in [-2 pi, 0) when not; +-2 pi when a == b.
double arc_sweep(const Arc& arc);

Vec2 evaluate(const Curve& c, double t);
Vec2 derivative(const Curve& c, double t);  // d/dt
inline Vec2 start_point(const Curve& c) { return evaluate(c, 0.0); }
inline Vec2 end_point(const Curve& c) { return evaluate(c, 1.0); }

// Arc length between t0 and t1 (t0 <= t1) by adaptive Gauss-Legendre quadrature of |c'(t)|,
// relative tolerance rel_tol.
double arc_length(const Curve& c, double t0 = 0.0, double t1 = 1.0, double rel_tol = 1e-10);

// A box containing the whole curve (tight for segments and arcs; the control polygon's box for
// B-splines, which holds the curve by the convex hull property).
BBox bounding_box(const Curve& c);

struct ClosestPoint {
  double t = 0;
  Vec2 point{0, 0};
  double distance = 0;
};
// The point of the curve nearest to p (global: coarse sampling, then Newton refinement per span).
ClosestPoint closest_point(const Curve& c, Vec2 p);

// The curve run backwards: evaluate(reversed(c), t) == evaluate(c, 1 - t).
Curve reversed(const Curve& c);

// Polyline approximation with at least min_pieces pieces, finer where the curve bends
// (for drawing, crossing checks and area); includes both ends.
std::vector<Vec2> flatten(const Curve& c, int min_pieces = 16, double angle_tol_rad = 0.05);

// --- B-spline construction ---
// Clamped, uniform interior knots on [0,1]. Needs ctrl.size() >= degree + 1.
BSpline make_clamped_bspline(std::vector<Vec2> ctrl, int degree = 3);
// Clamped B-spline with the given knot vector; knots are normalised to [0, 1].
BSpline make_bspline(std::vector<Vec2> ctrl, std::vector<double> knots, int degree);
// Open curve through pts (pts.size() >= 2) at chord-length parameters, clamped knots by
// averaging (Piegl & Tiller 9.2.1); degree drops to pts.size()-1 when there are too few points.
// evaluate(result, params[i]) == pts[i] where params = chord_length_parameters(pts).
BSpline interpolate_bspline(const std::vector<Vec2>& pts, int degree = 3);
// Closed periodic curve through pts (first point not repeated at the end; pts.size() >= 3),
// chord-length parameters of the closed polygon: evaluate(result, params[i]) == pts[i] with
// params = closed_chord_length_parameters(pts) (size pts.size(), params[0] == 0).
BSpline interpolate_closed_bspline(const std::vector<Vec2>& pts, int degree = 3);
// The same through pts[i] at params[i] (one per point, params[0] = 0, increasing, below 1; the
// curve is back at pts[0] at 1) instead of at the chord-length parameters.
BSpline interpolate_closed_bspline(const std::vector<Vec2>& pts, int degree, const std::vector<double>& params);
// Cumulative chord length normalised to [0, 1] (paper eqs. 2 and 8, divided by the total).
std::vector<double> chord_length_parameters(const std::vector<Vec2>& pts);
// The same for the closed polygon pts[0], ..., pts[n-1], pts[0]: n values, the first 0,
// parameter 1 being the return to pts[0].
std::vector<double> closed_chord_length_parameters(const std::vector<Vec2>& pts);

// B_{i,p}(t) over a knot vector (Cox-de Boor, 0/0 = 0); the last span is closed at its right end.
double bspline_basis(const std::vector<double>& knots, int i, int p, double t);

}  // namespace hymesh
