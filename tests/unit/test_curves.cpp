// Tests of the boundary curves (geometry/curve.hpp, paper §2 and eqs. 7-12): segment and arc
// evaluation against closed forms, B-spline basis properties (partition of unity, agreement of
// de Boor with Cox-de Boor), arc length against fine polylines, open and closed interpolation
// (through the points at their chord-length parameters, C^{p-1} at the seam of closed curves),
// reversal, closest points against brute force, derivatives against finite differences,
// flattening, and rejection of malformed input.
#include <catch2/catch.hpp>

#include "geometry/curve.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <vector>

using namespace hymesh;

namespace {

constexpr double kPi = std::numbers::pi;

struct Lcg {  // deterministic, library-independent
  uint64_t state;
  double unit() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1p-53;
  }
  double range(double lo, double hi) { return lo + (hi - lo) * unit(); }
};

double polyline_length(const Curve& c, int pieces) {
  double len = 0.0;
  Vec2 prev = evaluate(c, 0.0);
  for (int i = 1; i <= pieces; ++i) {
    const Vec2 q = evaluate(c, static_cast<double>(i) / pieces);
    len += dist(prev, q);
    prev = q;
  }
  return len;
}

// Points on a wobbly closed curve (a perturbed ellipse), not uniformly spaced.
std::vector<Vec2> wobbly_points(int n, double phase_jitter) {
  std::vector<Vec2> pts;
  for (int i = 0; i < n; ++i) {
    const double s = (i + phase_jitter * std::sin(3.0 * i)) / n;
    const double a = 2 * kPi * s;
    const double r = 1.0 + 0.2 * std::cos(5 * a);
    pts.push_back({3.0 * r * std::cos(a), 2.0 * r * std::sin(a)});
  }
  return pts;
}

std::vector<Vec2> open_points(int n) {
  std::vector<Vec2> pts;
  for (int i = 0; i < n; ++i) {
    const double x = i + 0.3 * std::sin(1.7 * i);
    pts.push_back({x, std::sin(0.7 * x) + 0.1 * std::cos(4.1 * i)});
  }
  return pts;
}

BSpline sample_spline() {
  return make_bspline({{0, 0}, {1, 2}, {3, 3}, {4, 0}, {6, -1}, {7, 2}, {9, 1}},
                      {0, 0, 0, 0, 0.1, 0.45, 0.5, 1, 1, 1, 1}, 3);
}

Vec2 finite_difference(const Curve& c, double t, double h) {
  return (evaluate(c, t + h) - evaluate(c, t - h)) / (2 * h);
}

}  // namespace

TEST_CASE("segment evaluation, derivative and length", "[geometry][curves]") {
  const Curve c = Segment{{1, 2}, {4, 6}};
  REQUIRE(std::string(curve_type_name(c)) == "segment");
  REQUIRE(start_point(c) == Vec2{1, 2});
  REQUIRE(end_point(c) == Vec2{4, 6});
  const Vec2 q = evaluate(c, 0.25);
  REQUIRE(q.x == Approx(1.75).epsilon(1e-15));
  REQUIRE(q.y == Approx(3.0).epsilon(1e-15));
  REQUIRE(derivative(c, 0.7) == Vec2{3, 4});
  REQUIRE(arc_length(c) == Approx(5.0).epsilon(1e-15));
  REQUIRE(arc_length(c, 0.2, 0.6) == Approx(2.0).epsilon(1e-14));
  const BBox box = bounding_box(c);
  REQUIRE(box.lo == Vec2{1, 2});
  REQUIRE(box.hi == Vec2{4, 6});
}

TEST_CASE("quarter circle of radius 2, counter-clockwise and clockwise", "[geometry][curves]") {
  const Vec2 center{1, 1};
  const Arc ccw{{3, 1}, {1, 3}, center, true};
  const Arc cw{{3, 1}, {1, 3}, center, false};
  REQUIRE(std::string(curve_type_name(Curve{ccw})) == "arc");
  REQUIRE(arc_radius(ccw) == 2.0);
  REQUIRE(arc_sweep(ccw) == Approx(kPi / 2));
  REQUIRE(arc_sweep(cw) == Approx(-3 * kPi / 2));
  REQUIRE(arc_length(ccw) == Approx(kPi).epsilon(1e-14));
  REQUIRE(arc_length(cw) == Approx(3 * kPi).epsilon(1e-14));
  REQUIRE(start_point(ccw) == ccw.a);
  REQUIRE(end_point(ccw) == ccw.b);
  REQUIRE(end_point(cw) == cw.b);

  const Vec2 mid = evaluate(ccw, 0.5);
  REQUIRE(mid.x == Approx(1 + std::sqrt(2.0)).epsilon(1e-14));
  REQUIRE(mid.y == Approx(1 + std::sqrt(2.0)).epsilon(1e-14));
  const Vec2 mid_cw = evaluate(cw, 0.5);  // 135 degrees clockwise from 0: at -135 degrees
  REQUIRE(mid_cw.x == Approx(1 - std::sqrt(2.0)).epsilon(1e-14));
  REQUIRE(mid_cw.y == Approx(1 - std::sqrt(2.0)).epsilon(1e-14));
  // The angle is linear in t: every point on the circle, at angle t * sweep.
  for (int i = 0; i <= 20; ++i) {
    const double t = i / 20.0;
    const Vec2 p = evaluate(cw, t);
    REQUIRE(dist(p, center) == Approx(2.0).epsilon(1e-14));
    const Vec2 expected = center + 2.0 * Vec2{std::cos(-1.5 * kPi * t), std::sin(-1.5 * kPi * t)};
    REQUIRE(dist(p, expected) < 1e-13);
  }
  // Derivative: tangent of length r * |sweep|, turning left for ccw.
  const Vec2 d = derivative(ccw, 0.0);
  REQUIRE(d.x == Approx(0.0).margin(1e-14));
  REQUIRE(d.y == Approx(kPi).epsilon(1e-14));
  REQUIRE(derivative(cw, 0.0).y == Approx(-3 * kPi).epsilon(1e-14));

  const BBox box = bounding_box(ccw);
  REQUIRE(box.lo.x == Approx(1.0));
  REQUIRE(box.lo.y == Approx(1.0));
  REQUIRE(box.hi.x == Approx(3.0));
  REQUIRE(box.hi.y == Approx(3.0));
  const BBox box_cw = bounding_box(cw);
  REQUIRE(box_cw.lo.x == Approx(-1.0));
  REQUIRE(box_cw.lo.y == Approx(-1.0));
  REQUIRE(box_cw.hi.x == Approx(3.0));
  REQUIRE(box_cw.hi.y == Approx(3.0));
}

TEST_CASE("an arc with a == b is a full circle", "[geometry][curves]") {
  const Arc full{{2, 0}, {2, 0}, {0, 0}, true};
  const Arc full_cw{{2, 0}, {2, 0}, {0, 0}, false};
  REQUIRE(arc_length(full) == Approx(4 * kPi).epsilon(1e-14));
  REQUIRE(arc_length(full_cw) == Approx(4 * kPi).epsilon(1e-14));
  REQUIRE(dist(evaluate(full, 0.5), {-2, 0}) < 1e-14);
  REQUIRE(dist(evaluate(full, 0.25), {0, 2}) < 1e-14);
  REQUIRE(dist(evaluate(full_cw, 0.25), {0, -2}) < 1e-14);
  REQUIRE(end_point(full) == start_point(full));
  const BBox box = bounding_box(full);
  REQUIRE(box.lo.x == Approx(-2.0));
  REQUIRE(box.hi.y == Approx(2.0));
}

TEST_CASE("B-spline basis: partition of unity and agreement with de Boor", "[geometry][curves]") {
  const BSpline s = sample_spline();
  const size_t n = s.ctrl.size();
  for (int k = 0; k <= 1000; ++k) {
    const double t = k / 1000.0;
    double sum = 0.0;
    Vec2 combo{0, 0};
    for (size_t i = 0; i < n; ++i) {
      const double b = bspline_basis(s.knots, static_cast<int>(i), s.degree, t);
      REQUIRE(b >= -1e-15);
      sum += b;
      combo += b * s.ctrl[i];
    }
    REQUIRE(sum == Approx(1.0).epsilon(1e-14));
    REQUIRE(dist(combo, evaluate(s, t)) < 1e-13);
  }
  // The last span is closed at the right end; the first basis function is 1 at 0.
  REQUIRE(bspline_basis(s.knots, static_cast<int>(n) - 1, s.degree, 1.0) == 1.0);
  REQUIRE(bspline_basis(s.knots, 0, s.degree, 0.0) == 1.0);
  REQUIRE(bspline_basis(s.knots, 0, s.degree, 1.0) == 0.0);
  // Uniform degree-1 hat and a textbook value: quadratic on knots 0,1,2,3 at its middle.
  REQUIRE(bspline_basis({0, 1, 2}, 0, 1, 0.5) == 0.5);
  REQUIRE(bspline_basis({0, 1, 2, 3}, 0, 2, 1.5) == Approx(0.75));
  REQUIRE(bspline_basis({0, 1, 2, 3}, 0, 2, 0.5) == Approx(0.125));
}

TEST_CASE("clamped B-splines interpolate their end control points", "[geometry][curves]") {
  for (int degree = 1; degree <= kMaxBSplineDegree; ++degree) {
    std::vector<Vec2> ctrl;
    for (int i = 0; i < degree + 4; ++i) ctrl.push_back({i * 1.3, std::cos(i * 0.9)});
    const BSpline s = make_clamped_bspline(ctrl, degree);
    REQUIRE(s.knots.size() == ctrl.size() + static_cast<size_t>(degree) + 1);
    REQUIRE(s.knots[static_cast<size_t>(degree)] == 0.0);
    REQUIRE(s.knots[ctrl.size()] == 1.0);
    REQUIRE(evaluate(s, 0.0) == ctrl.front());
    REQUIRE(evaluate(s, 1.0) == ctrl.back());
    // Outside the domain the curve is clamped to its ends.
    REQUIRE(evaluate(s, -0.5) == ctrl.front());
    REQUIRE(evaluate(s, 1.5) == ctrl.back());
    // End tangents point along the first and last legs of the control polygon.
    REQUIRE(std::fabs(cross(derivative(s, 0.0), ctrl[1] - ctrl[0])) < 1e-12);
    REQUIRE(std::fabs(cross(derivative(s, 1.0), ctrl.back() - ctrl[ctrl.size() - 2])) < 1e-12);
  }
}

TEST_CASE("make_bspline normalises knots to [0, 1]", "[geometry][curves]") {
  const BSpline s = make_bspline({{0, 0}, {1, 1}, {2, 0}, {3, 1}, {4, 0}},
                                 {2, 2, 2, 2, 3, 5, 5, 5, 5}, 3);
  const std::vector<double> expected{0, 0, 0, 0, 1.0 / 3.0, 1, 1, 1, 1};
  REQUIRE(s.knots.size() == expected.size());
  for (size_t i = 0; i < expected.size(); ++i) REQUIRE(s.knots[i] == Approx(expected[i]));
  REQUIRE(!s.periodic);
}

TEST_CASE("B-spline arc length matches a fine polyline", "[geometry][curves]") {
  const BSpline s = sample_spline();
  const double quad = arc_length(s);
  const double poly = polyline_length(s, 400000);
  REQUIRE(quad == Approx(poly).epsilon(1e-9));
  REQUIRE(quad > poly);  // a polyline is always shorter
  // Additivity over a split point that is not a knot.
  REQUIRE(arc_length(s, 0, 0.3) + arc_length(s, 0.3, 1) == Approx(quad).epsilon(1e-12));
  // Quadrature of a B-spline arc that is exactly a segment (collinear control points).
  const BSpline line = make_clamped_bspline({{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}}, 3);
  REQUIRE(arc_length(line) == Approx(4 * std::sqrt(2.0)).epsilon(1e-12));
}

TEST_CASE("chord-length parameters", "[geometry][curves]") {
  const std::vector<double> open = chord_length_parameters({{0, 0}, {3, 4}, {3, 10}});
  REQUIRE(open.size() == 3);
  REQUIRE(open[0] == 0.0);
  REQUIRE(open[1] == Approx(5.0 / 11.0));
  REQUIRE(open[2] == 1.0);
  const std::vector<double> closed = closed_chord_length_parameters({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  REQUIRE(closed.size() == 4);
  REQUIRE(closed[0] == 0.0);
  REQUIRE(closed[1] == Approx(0.25));
  REQUIRE(closed[2] == Approx(0.5));
  REQUIRE(closed[3] == Approx(0.75));
}

TEST_CASE("open interpolating B-spline passes through its points", "[geometry][curves]") {
  for (int degree : {1, 2, 3, 4, 5, 7}) {
    for (int n : {2, 3, 4, 9, 60}) {
      const std::vector<Vec2> pts = open_points(n);
      const BSpline s = interpolate_bspline(pts, degree);
      REQUIRE(s.degree == std::min(degree, n - 1));
      REQUIRE(s.knots.size() == s.ctrl.size() + static_cast<size_t>(s.degree) + 1);
      const std::vector<double> params = chord_length_parameters(pts);
      for (size_t i = 0; i < pts.size(); ++i) REQUIRE(dist(evaluate(s, params[i]), pts[i]) < 1e-9);
      REQUIRE(start_point(s) == pts.front());
      REQUIRE(end_point(s) == pts.back());
    }
  }
}

TEST_CASE("interpolation scales to thousands of points", "[geometry][curves]") {
  const std::vector<Vec2> open = open_points(2000);
  const BSpline s = interpolate_bspline(open, 3);
  const std::vector<double> params = chord_length_parameters(open);
  double worst = 0.0;
  for (size_t i = 0; i < open.size(); ++i) worst = std::max(worst, dist(evaluate(s, params[i]), open[i]));
  REQUIRE(worst < 1e-9);

  const std::vector<Vec2> ring = wobbly_points(2000, 0.3);
  const BSpline c = interpolate_closed_bspline(ring, 3);
  const std::vector<double> cparams = closed_chord_length_parameters(ring);
  worst = 0.0;
  for (size_t i = 0; i < ring.size(); ++i) worst = std::max(worst, dist(evaluate(c, cparams[i]), ring[i]));
  REQUIRE(worst < 1e-9);
}

TEST_CASE("closed interpolating B-spline: through its points, C^{p-1} at the seam",
          "[geometry][curves]") {
  for (int degree : {1, 2, 3, 4, 5}) {
    for (int n : {3, 4, 5, 7, 12, 40}) {
      CAPTURE(degree, n);
      const std::vector<Vec2> pts = wobbly_points(n, 0.35);
      const BSpline s = interpolate_closed_bspline(pts, degree);
      REQUIRE(s.periodic);
      const int p = s.degree;
      REQUIRE(p == std::min(degree, n - 1));
      const size_t nc = s.ctrl.size();
      REQUIRE(s.knots.size() == nc + static_cast<size_t>(p) + 1);
      REQUIRE(s.knots[static_cast<size_t>(p)] == 0.0);
      REQUIRE(s.knots[nc] == 1.0);
      for (int i = 0; i < p; ++i)  // stored unrolled: the first p control points repeat at the end
        REQUIRE(s.ctrl[static_cast<size_t>(i)] == s.ctrl[nc - static_cast<size_t>(p) + static_cast<size_t>(i)]);

      const std::vector<double> params = closed_chord_length_parameters(pts);
      for (size_t i = 0; i < pts.size(); ++i) REQUIRE(dist(evaluate(s, params[i]), pts[i]) < 1e-9);
      REQUIRE(end_point(s) == start_point(s));

      // Seam: the last span evaluated up to t = 1 (read as an open spline, no wrapping) must
      // meet the first span at t = 0 with equal derivatives up to order p - 1.
      BSpline unwrapped = s;
      unwrapped.periodic = false;
      REQUIRE(dist(evaluate(unwrapped, 1.0), evaluate(s, 0.0)) < 1e-12);
      if (p >= 2) {
        const Vec2 d_end = derivative(unwrapped, 1.0), d_start = derivative(s, 0.0);
        REQUIRE(dist(d_end, d_start) < 1e-9 * (1 + norm(d_start)));
      }
      // Wrapping: parameters differing by whole periods give the same point.
      REQUIRE(dist(evaluate(s, 0.3), evaluate(s, 1.3)) < 1e-12);
      REQUIRE(dist(evaluate(s, 0.3), evaluate(s, -0.7)) < 1e-12);
    }
  }
}

TEST_CASE("reversed curves run backwards", "[geometry][curves]") {
  const std::vector<Curve> curves{
      Segment{{0, 0}, {3, 1}},
      Arc{{3, 1}, {1, 3}, {1, 1}, true},
      Arc{{3, 1}, {1, 3}, {1, 1}, false},
      Arc{{2, 0}, {2, 0}, {0, 0}, true},
      sample_spline(),
      interpolate_closed_bspline(wobbly_points(9, 0.3), 3),
      interpolate_closed_bspline(wobbly_points(9, 0.3), 2),
  };
  for (size_t ci = 0; ci < curves.size(); ++ci) {
    CAPTURE(ci);
    const Curve& c = curves[ci];
    const Curve r = reversed(c);
    REQUIRE(r.index() == c.index());
    const bool periodic = std::holds_alternative<BSpline>(c) && std::get<BSpline>(c).periodic;
    if (periodic) {  // the seam point is computed from the other side of the knot vector
      REQUIRE(dist(start_point(r), end_point(c)) < 1e-12);
      REQUIRE(dist(end_point(r), start_point(c)) < 1e-12);
    } else {
      REQUIRE(start_point(r) == end_point(c));
      REQUIRE(end_point(r) == start_point(c));
    }
    for (int i = 0; i <= 50; ++i) {
      const double t = i / 50.0;
      REQUIRE(dist(evaluate(r, t), evaluate(c, 1 - t)) < 1e-12);
      const Vec2 dr = derivative(r, t), dc = derivative(c, 1 - t);
      if (i > 0 && i < 50) REQUIRE(dist(dr, -dc) < 1e-9 * (1 + norm(dc)));
    }
    REQUIRE(arc_length(r) == Approx(arc_length(c)).epsilon(1e-10));
  }
}

TEST_CASE("closest point agrees with brute force", "[geometry][curves]") {
  const std::vector<Curve> curves{
      Segment{{0, 0}, {3, 1}},
      Arc{{3, 1}, {1, 3}, {1, 1}, true},
      Arc{{3, 1}, {1, 3}, {1, 1}, false},
      Arc{{2, 0}, {2, 0}, {0, 0}, true},
      sample_spline(),
      interpolate_bspline(open_points(12), 3),
      interpolate_closed_bspline(wobbly_points(15, 0.2), 3),
  };
  Lcg rng{42};
  for (size_t ci = 0; ci < curves.size(); ++ci) {
    CAPTURE(ci);
    const Curve& c = curves[ci];
    const BBox box = bounding_box(c).inflated(1.0);
    const int samples = 20000;
    std::vector<Vec2> dense(samples + 1);
    for (int i = 0; i <= samples; ++i) dense[static_cast<size_t>(i)] = evaluate(c, static_cast<double>(i) / samples);
    for (int k = 0; k < 60; ++k) {
      const Vec2 p{rng.range(box.lo.x, box.hi.x), rng.range(box.lo.y, box.hi.y)};
      // Brute force: the best of the dense samples, then a fine scan of its two neighbours.
      size_t best = 0;
      for (size_t i = 0; i < dense.size(); ++i)
        if (dist(p, dense[i]) < dist(p, dense[best])) best = i;
      const double lo = static_cast<double>(best == 0 ? 0 : best - 1) / samples;
      const double hi = static_cast<double>(std::min<size_t>(best + 1, samples)) / samples;
      double brute = dist(p, dense[best]);
      for (int i = 0; i <= 4000; ++i) brute = std::min(brute, dist(p, evaluate(c, lo + (hi - lo) * i / 4000)));
      const ClosestPoint cp = closest_point(c, p);
      REQUIRE(cp.t >= 0.0);
      REQUIRE(cp.t <= 1.0);
      REQUIRE(dist(cp.point, evaluate(c, cp.t)) < 1e-14);
      REQUIRE(cp.distance == Approx(dist(p, cp.point)).epsilon(1e-15));
      REQUIRE(cp.distance <= brute + 1e-12);
      REQUIRE(cp.distance >= brute - 1e-9);
    }
  }
  // A point on the curve is its own closest point.
  const BSpline s = sample_spline();
  const ClosestPoint on = closest_point(s, evaluate(s, 0.37));
  REQUIRE(on.distance < 1e-12);
  REQUIRE(on.t == Approx(0.37).epsilon(1e-9));
}

TEST_CASE("derivatives agree with finite differences", "[geometry][curves]") {
  const std::vector<Curve> curves{
      Segment{{0, 0}, {3, 1}},
      Arc{{3, 1}, {1, 3}, {1, 1}, false},
      sample_spline(),
      make_clamped_bspline({{0, 0}, {1, 3}, {2, -1}, {4, 4}, {5, 0}, {6, 1}}, 5),
      make_clamped_bspline({{0, 0}, {1, 3}, {2, -1}, {4, 4}}, 1),
      interpolate_closed_bspline(wobbly_points(10, 0.3), 3),
      interpolate_closed_bspline(wobbly_points(10, 0.3), 4),
  };
  Lcg rng{5};
  for (const Curve& c : curves) {
    for (int k = 0; k < 200; ++k) {
      const double t = rng.range(0.001, 0.999);
      const Vec2 d = derivative(c, t);
      const Vec2 fd = finite_difference(c, t, 1e-6);
      REQUIRE(dist(d, fd) < 1e-5 * (1 + norm(d)));
    }
  }
}

TEST_CASE("flatten is adaptive, deterministic and keeps the ends", "[geometry][curves]") {
  const std::vector<Curve> curves{
      Segment{{0, 0}, {3, 1}},
      Arc{{3, 1}, {1, 3}, {1, 1}, false},
      sample_spline(),
      interpolate_closed_bspline(wobbly_points(20, 0.3), 3),
  };
  for (const Curve& c : curves) {
    const double tol = 0.05;
    const std::vector<Vec2> poly = flatten(c, 16, tol);
    REQUIRE(poly.size() >= 17);
    REQUIRE(poly.front() == start_point(c));
    REQUIRE(poly.back() == end_point(c));
    REQUIRE(flatten(c, 16, tol) == poly);
    double len = 0.0, worst_turn = 0.0;
    for (size_t i = 1; i < poly.size(); ++i) {
      len += dist(poly[i - 1], poly[i]);
      if (i + 1 < poly.size()) {
        const Vec2 u = poly[i] - poly[i - 1], v = poly[i + 1] - poly[i];
        worst_turn = std::max(worst_turn, std::atan2(std::fabs(cross(u, v)), dot2(u, v)));
      }
    }
    REQUIRE(worst_turn < 3 * tol);
    REQUIRE(len == Approx(arc_length(c)).epsilon(2e-3));
  }
  // A tighter tolerance gives more pieces.
  const BSpline s = sample_spline();
  REQUIRE(flatten(s, 4, 0.01).size() > flatten(s, 4, 0.1).size());
  REQUIRE(flatten(Arc{{2, 0}, {2, 0}, {0, 0}, true}, 1, 0.1).size() >= 64);
}

TEST_CASE("bad B-spline input throws std::invalid_argument", "[geometry][curves]") {
  const std::vector<Vec2> four{{0, 0}, {1, 1}, {2, 0}, {3, 1}};
  REQUIRE_THROWS_AS(make_clamped_bspline({{0, 0}, {1, 1}, {2, 0}}, 3), std::invalid_argument);
  REQUIRE_THROWS_AS(make_clamped_bspline(four, 0), std::invalid_argument);
  REQUIRE_THROWS_AS(make_clamped_bspline(std::vector<Vec2>(10, Vec2{0, 0}), 8), std::invalid_argument);
  REQUIRE_THROWS_AS(make_clamped_bspline({{0, 0}, {NAN, 1}, {2, 0}, {3, 1}}, 3), std::invalid_argument);
  REQUIRE_THROWS_AS(make_bspline(four, {0, 0, 0, 0, 1, 1, 1}, 3), std::invalid_argument);   // too few knots
  REQUIRE_THROWS_AS(make_bspline(four, {0, 0, 0, 1, 0.5, 1, 1, 1}, 3), std::invalid_argument);  // non-monotone
  REQUIRE_THROWS_AS(make_bspline(four, {0, 0, 0, 0, 0, 0, 0, 0}, 3), std::invalid_argument);  // empty domain
  REQUIRE_THROWS_AS(make_bspline(four, {0, 0, 0, 0, 1, 1, 1, 1}, 0), std::invalid_argument);
  REQUIRE_THROWS_AS(make_bspline({{0, 0}, {1, 1}}, {0, 0, 0, 1, 1, 1}, 3), std::invalid_argument);
  REQUIRE_NOTHROW(make_bspline(four, {0, 0, 0, 0, 1, 1, 1, 1}, 3));
  REQUIRE_THROWS_AS(interpolate_bspline({{0, 0}}, 3), std::invalid_argument);
  REQUIRE_THROWS_AS(interpolate_bspline({{0, 0}, {1, 1}, {1, 1}, {2, 0}}, 3), std::invalid_argument);
  REQUIRE_THROWS_AS(interpolate_bspline(four, 9), std::invalid_argument);
  REQUIRE_THROWS_AS(interpolate_closed_bspline({{0, 0}, {1, 1}}, 3), std::invalid_argument);
  REQUIRE_THROWS_AS(interpolate_closed_bspline({{0, 0}, {1, 1}, {2, 0}, {0, 0}}, 3), std::invalid_argument);
  REQUIRE_THROWS_AS(chord_length_parameters({{1, 1}, {1, 1}}), std::invalid_argument);
  // A hand-built malformed spline is rejected by evaluation rather than read out of bounds.
  BSpline broken;
  broken.degree = 3;
  broken.ctrl = four;
  broken.knots = {0, 0, 1, 1};
  REQUIRE_THROWS_AS(evaluate(broken, 0.5), std::invalid_argument);
  REQUIRE_THROWS_AS(derivative(broken, 0.5), std::invalid_argument);
}
