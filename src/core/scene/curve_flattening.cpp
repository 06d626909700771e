// Screen-space flattening of segments, arcs and B-splines (see curve_flattening.hpp). The curve
// is cut into pieces on which bounds of |c'(t)| and |c''(t)| are known: the whole arc
// (|c'| = r |sweep|, |c''| = r sweep^2), or one knot span of a B-spline, bounded by the largest
// control point of its first and second derivative splines (Piegl & Tiller eq. 3.7; a B-spline
// lies in the convex hull of its control points, so its length does too). A piece of parameter
// length dt deviates from its chord by at most dt^2 max|c''| / 8 (the error of linear
// interpolation) and lies within dt max|c'| / 2 of its midpoint; it is halved until the first
// bound is below the tolerance in pixels or the second shows it outside the padded viewport.
#include "scene/curve_flattening.hpp"

#include <algorithm>
#include <cmath>

namespace hymesh {
namespace {

constexpr int kMaxDepth = 48;

struct Flattener {
  const Curve& curve;
  const Camera& cam;
  double tol_px, pad_px;
  std::vector<Vec2>& out;

  // Distance from the pixel p to the padded viewport rectangle (0 inside).
  double distance_to_view(Vec2 p) const {
    const double dx = std::max({-pad_px - p.x, 0.0, p.x - cam.width - pad_px});
    const double dy = std::max({-pad_px - p.y, 0.0, p.y - cam.height - pad_px});
    return std::hypot(dx, dy);
  }

  // Appends the points after c(t0) up to c(t1) (c(t1) = p1, already in pixels).
  void piece(double t0, double t1, Vec2 p1, double m1_px, double m2_px, int depth) {
    const double dt = t1 - t0;
    const double tm = 0.5 * (t0 + t1);
    const Vec2 pm = cam.to_pixel(evaluate(curve, tm));
    const bool off_view = distance_to_view(pm) > 0.5 * dt * m1_px;
    if (depth == 0 || off_view || 0.125 * dt * dt * m2_px <= tol_px) {
      out.push_back(p1);
      return;
    }
    piece(t0, tm, pm, m1_px, m2_px, depth - 1);
    piece(tm, t1, p1, m1_px, m2_px, depth - 1);
  }

  void span(double t0, double t1, double m1, double m2) {
    if (!(t1 > t0)) return;
    const double ppu = cam.pixels_per_unit;
    piece(t0, t1, cam.to_pixel(evaluate(curve, t1)), m1 * ppu, m2 * ppu, kMaxDepth);
  }
};

void bspline_spans(const BSpline& s, Flattener& f) {
  const int p = s.degree;
  const std::vector<double>& u = s.knots;
  const int n = static_cast<int>(s.ctrl.size());
  for (int k = p; k < n; ++k) {
    const double a = u[size_t(k)], b = u[size_t(k + 1)];
    if (!(b > a)) continue;
    // Control points of c' active on span k: D_i, i = k-p .. k-1; of c'': E_i, i = k-p .. k-2.
    Vec2 d[kMaxBSplineDegree];
    double m1 = 0, m2 = 0;
    for (int j = 0; j < p; ++j) {
      const int i = k - p + j;
      const double den = u[size_t(i + p + 1)] - u[size_t(i + 1)];
      d[j] = (static_cast<double>(p) / den) * (s.ctrl[size_t(i + 1)] - s.ctrl[size_t(i)]);
      m1 = std::max(m1, norm(d[j]));
    }
    for (int j = 0; j + 1 < p; ++j) {
      const int i = k - p + j;
      const double den = u[size_t(i + p + 1)] - u[size_t(i + 2)];
      m2 = std::max(m2, norm((static_cast<double>(p - 1) / den) * (d[j + 1] - d[j])));
    }
    f.span(std::max(a, 0.0), std::min(b, 1.0), m1, m2);
  }
}

}  // namespace

std::vector<Vec2> flatten_for_camera(const Curve& c, const Camera& cam, double tol_px, double pad_px) {
  std::vector<Vec2> out{cam.to_pixel(evaluate(c, 0.0))};
  Flattener f{c, cam, std::max(tol_px, 1e-6), pad_px, out};
  if (const auto* seg = std::get_if<Segment>(&c)) {
    out.push_back(cam.to_pixel(seg->b));
  } else if (const auto* arc = std::get_if<Arc>(&c)) {
    const double r = arc_radius(*arc), sweep = std::fabs(arc_sweep(*arc));
    f.span(0.0, 1.0, r * sweep, r * sweep * sweep);
  } else {
    bspline_spans(std::get<BSpline>(c), f);
  }
  return out;
}

std::vector<double> bspline_domain_knots(const BSpline& s) {
  std::vector<double> out;
  for (double k : s.knots)
    if (k >= 0.0 && k <= 1.0 && (out.empty() || k > out.back())) out.push_back(k);
  return out;
}

}  // namespace hymesh
