// Evaluation and measurement of the boundary curves of paper §2: straight segments, circular arcs
// (angle linear in t) and B-splines. B-splines are evaluated by de Boor's algorithm, which is the
// Cox-de Boor recursion of paper eq. (9) (in its degree form, see the README) rearranged over one knot
// span; the derivative is the degree p-1 B-spline with control points
// p (P_{i+1} - P_i) / (u_{i+p+1} - u_{i+1}) (Piegl & Tiller, eq. 3.7). Evaluation allocates
// nothing: the p + 1 active control points live in a fixed array (degree <= kMaxBSplineDegree).
// Arc length is adaptive 5-point Gauss-Legendre quadrature of |c'(t)| on every knot span;
// closest points are found globally by sampling every span and refining each sampled local
// minimum with a bracketed root search of (c(t) - p) . c'(t) = 0.
#include "geometry/curve.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hymesh {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// ---- B-spline evaluation ----

void check_bspline(const BSpline& s) {
  const int p = s.degree;
  if (p < 1 || p > kMaxBSplineDegree || s.ctrl.size() < static_cast<size_t>(p) + 1 ||
      s.knots.size() != s.ctrl.size() + static_cast<size_t>(p) + 1)
    throw std::invalid_argument("BSpline: degree must be 1.." + std::to_string(kMaxBSplineDegree) +
                                " with at least degree+1 control points and ctrl.size()+degree+1 "
                                "knots (got degree " + std::to_string(p) + ", " +
                                std::to_string(s.ctrl.size()) + " control points, " +
                                std::to_string(s.knots.size()) + " knots)");
}

double domain_lo(const BSpline& s) { return s.knots[static_cast<size_t>(s.degree)]; }
double domain_hi(const BSpline& s) { return s.knots[s.ctrl.size()]; }

// Maps t into the parameter domain: clamped for open splines, wrapped for periodic ones (the
// right end maps to the left end, so a closed spline ends exactly where it starts).
double to_domain(const BSpline& s, double t) {
  const double lo = domain_lo(s), hi = domain_hi(s);
  if (!s.periodic) return std::clamp(t, lo, hi);
  if (t >= lo && t < hi) return t;
  const double period = hi - lo;
  double w = t - lo;
  w -= std::floor(w / period) * period;
  double wrapped = lo + w;
  if (!(wrapped < hi) || wrapped < lo) wrapped = lo;
  return wrapped;
}

// The span k in [p, n-1] with knots[k] <= t < knots[k+1] (t == knots[n] gives n-1).
int find_span(const BSpline& s, double t) {
  const auto first = s.knots.begin() + s.degree + 1;
  const auto last = s.knots.begin() + static_cast<std::ptrdiff_t>(s.ctrl.size());
  return static_cast<int>(std::upper_bound(first, last, t) - s.knots.begin()) - 1;
}

// de Boor's triangle on d[0..p] (the control points P_{k-p}, ..., P_k) over the knot array u.
Vec2 de_boor(const double* u, int p, int k, double t, Vec2* d) {
  for (int r = 1; r <= p; ++r) {
    for (int j = p; j >= r; --j) {
      const double left = u[j + k - p];
      const double den = u[j + 1 + k - r] - left;
      const double alpha = den > 0.0 ? (t - left) / den : 0.0;
      d[j] = (1.0 - alpha) * d[j - 1] + alpha * d[j];
    }
  }
  return d[p];
}

Vec2 evaluate_bspline(const BSpline& s, double t) {
  check_bspline(s);
  t = to_domain(s, t);
  const int p = s.degree;
  const int k = find_span(s, t);
  Vec2 d[kMaxBSplineDegree + 1];
  for (int j = 0; j <= p; ++j) d[j] = s.ctrl[static_cast<size_t>(j + k - p)];
  return de_boor(s.knots.data(), p, k, t, d);
}

Vec2 derivative_bspline(const BSpline& s, double t) {
  check_bspline(s);
  t = to_domain(s, t);
  const int p = s.degree;
  const int k = find_span(s, t);
  const double* u = s.knots.data();
  Vec2 q[kMaxBSplineDegree];
  for (int j = 0; j < p; ++j) {
    const int i = k - p + j;  // Q_i of the derivative spline
    const double den = u[i + p + 1] - u[i + 1];
    const Vec2 diff = s.ctrl[static_cast<size_t>(i + 1)] - s.ctrl[static_cast<size_t>(i)];
    q[j] = den > 0.0 ? (static_cast<double>(p) / den) * diff : Vec2{0, 0};
  }
  // The derivative spline has knots u[1..m-1]; span k of u is span k-1 there.
  return de_boor(u + 1, p - 1, k - 1, t, q);
}

// Distinct knot values strictly inside (t0, t1), in increasing order, bracketed by t0 and t1.
std::vector<double> span_breaks(const BSpline& s, double t0, double t1) {
  std::vector<double> breaks{t0};
  for (double u : s.knots)
    if (u > breaks.back() && u < t1) breaks.push_back(u);
  breaks.push_back(t1);
  return breaks;
}

// ---- arcs ----

double arc_start_angle(const Arc& arc) { return std::atan2(arc.a.y - arc.center.y, arc.a.x - arc.center.x); }

Vec2 evaluate_arc(const Arc& arc, double t) {
  if (t == 0.0) return arc.a;
  if (t == 1.0) return arc.b;
  const double theta = arc_start_angle(arc) + t * arc_sweep(arc);
  const double r = arc_radius(arc);
  return arc.center + r * Vec2{std::cos(theta), std::sin(theta)};
}

Vec2 derivative_arc(const Arc& arc, double t) {
  const double sweep = arc_sweep(arc);
  const double theta = arc_start_angle(arc) + t * sweep;
  const double r = arc_radius(arc);
  return (r * sweep) * Vec2{-std::sin(theta), std::cos(theta)};
}

// Angle from the start of the arc to direction phi, measured along the arc, in [0, 2 pi).
double angle_along_arc(const Arc& arc, double phi) {
  double delta = arc.ccw ? phi - arc_start_angle(arc) : arc_start_angle(arc) - phi;
  delta -= std::floor(delta / kTwoPi) * kTwoPi;
  if (delta >= kTwoPi) delta = 0.0;
  return delta;
}

// ---- quadrature ----

template <class F>
double gauss_legendre5(const F& f, double a, double b) {
  static constexpr double kNodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                       0.5384693101056831, 0.9061798459386640};
  static constexpr double kWeights[5] = {0.2369268850561891, 0.4786286704993665,
                                         0.5688888888888889, 0.4786286704993665,
                                         0.2369268850561891};
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  double sum = 0.0;
  for (int i = 0; i < 5; ++i) sum += kWeights[i] * f(mid + half * kNodes[i]);
  return half * sum;
}

template <class F>
double adaptive_gauss(const F& f, double a, double b, double whole, double rel_tol, int depth) {
  const double m = 0.5 * (a + b);
  const double left = gauss_legendre5(f, a, m);
  const double right = gauss_legendre5(f, m, b);
  const double both = left + right;
  if (depth <= 0 || std::fabs(both - whole) <= rel_tol * std::fabs(both) || both == 0.0 ||
      !(m > a && m < b))
    return both;
  return adaptive_gauss(f, a, m, left, rel_tol, depth - 1) +
         adaptive_gauss(f, m, b, right, rel_tol, depth - 1);
}

// ---- closest point refinement ----

double squared_distance(Vec2 a, Vec2 b) { return dot2(a - b, a - b); }

// A zero of g(t) = (c(t) - p) . c'(t) in [lo, hi] with g(lo) < 0 < g(hi), by the Illinois
// variant of regula falsi (bracketed, superlinear).
double refine_root(const Curve& c, Vec2 p, double lo, double hi, double g_lo, double g_hi) {
  int last_side = 0;
  double t = lo;
  for (int it = 0; it < 100; ++it) {
    double next = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == t) break;
    t = next;
    const double g = dot2(evaluate(c, t) - p, derivative(c, t));
    if (g == 0.0) break;
    if (g < 0.0) {
      lo = t;
      g_lo = g;
      if (last_side == -1) g_hi *= 0.5;
      last_side = -1;
    } else {
      hi = t;
      g_hi = g;
      if (last_side == 1) g_lo *= 0.5;
      last_side = 1;
    }
    if (hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::fabs(t))) break;
  }
  return t;
}

// Golden-section search for the minimum of |c(t) - p|^2 on [lo, hi] (fallback when g does not
// change sign across the bracket).
double golden_minimum(const Curve& c, Vec2 p, double lo, double hi) {
  const double inv_phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = hi - inv_phi * (hi - lo), x2 = lo + inv_phi * (hi - lo);
  double f1 = squared_distance(evaluate(c, x1), p), f2 = squared_distance(evaluate(c, x2), p);
  for (int it = 0; it < 80 && hi - lo > 1e-15; ++it) {
    if (f1 <= f2) {
      hi = x2; x2 = x1; f2 = f1;
      x1 = hi - inv_phi * (hi - lo);
      f1 = squared_distance(evaluate(c, x1), p);
    } else {
      lo = x1; x1 = x2; f1 = f2;
      x2 = lo + inv_phi * (hi - lo);
      f2 = squared_distance(evaluate(c, x2), p);
    }
  }
  return f1 <= f2 ? x1 : x2;
}

void consider(const Curve& c, Vec2 p, double t, ClosestPoint& best, bool& have) {
  const Vec2 q = evaluate(c, t);
  const double d = dist(q, p);
  if (!have || d < best.distance || (d == best.distance && t < best.t)) {
    best = {t, q, d};
    have = true;
  }
}

// Distance from p to a box (0 inside).
double distance_to_box(const BBox& box, Vec2 p) {
  const double dx = std::max({box.lo.x - p.x, 0.0, p.x - box.hi.x});
  const double dy = std::max({box.lo.y - p.y, 0.0, p.y - box.hi.y});
  return std::hypot(dx, dy);
}

// Spans are visited nearest first by the box of their p + 1 control points (which holds the
// span, convex hull property); once that lower bound exceeds the best distance found, stop.
// Within a span: uniform samples, each sampled local minimum refined inside its bracket.
ClosestPoint closest_point_sampled(const BSpline& s, const Curve& c, Vec2 p) {
  const std::vector<double> breaks = span_breaks(s, 0.0, 1.0);
  struct SpanOrder {
    double lower_bound;
    size_t index;
  };
  std::vector<SpanOrder> order;
  for (size_t i = 0; i + 1 < breaks.size(); ++i) {
    const int k = find_span(s, 0.5 * (breaks[i] + breaks[i + 1]));
    BBox hull;
    for (int j = k - s.degree; j <= k; ++j) hull.add(s.ctrl[static_cast<size_t>(j)]);
    order.push_back({distance_to_box(hull, p), i});
  }
  std::sort(order.begin(), order.end(), [](const SpanOrder& x, const SpanOrder& y) {
    return x.lower_bound < y.lower_bound || (x.lower_bound == y.lower_bound && x.index < y.index);
  });

  ClosestPoint best;
  bool have = false;
  consider(c, p, 0.0, best, have);
  consider(c, p, 1.0, best, have);
  const int samples = 2 * s.degree + 4;
  double ts[4 * kMaxBSplineDegree + 5], d2[4 * kMaxBSplineDegree + 5];
  for (const SpanOrder& span : order) {
    if (span.lower_bound > best.distance) break;
    const double a = breaks[span.index], b = breaks[span.index + 1];
    for (int j = 0; j <= samples; ++j) {
      ts[j] = j == samples ? b : a + (b - a) * j / samples;
      d2[j] = squared_distance(evaluate(c, ts[j]), p);
    }
    for (int j = 0; j <= samples; ++j) {
      const bool left_ok = j == 0 || d2[j] <= d2[j - 1];
      const bool right_ok = j == samples || d2[j] <= d2[j + 1];
      if (!left_ok || !right_ok) continue;
      const double lo = ts[j == 0 ? 0 : j - 1], hi = ts[j == samples ? samples : j + 1];
      const double g_lo = dot2(evaluate(c, lo) - p, derivative(c, lo));
      const double g_hi = dot2(evaluate(c, hi) - p, derivative(c, hi));
      const double t = g_lo < 0.0 && g_hi > 0.0 ? refine_root(c, p, lo, hi, g_lo, g_hi)
                                                : golden_minimum(c, p, lo, hi);
      consider(c, p, ts[j], best, have);
      consider(c, p, t, best, have);
    }
  }
  return best;
}

// ---- flattening ----

double angle_between(Vec2 u, Vec2 v) {
  if (dot2(u, u) == 0.0 || dot2(v, v) == 0.0) return 0.0;
  return std::atan2(std::fabs(cross(u, v)), dot2(u, v));
}

void flatten_piece(const Curve& c, double ta, Vec2 pa, double tb, Vec2 pb, double angle_tol,
                   int depth, std::vector<Vec2>& out) {
  const double tm = 0.5 * (ta + tb);
  const Vec2 pm = evaluate(c, tm);
  const bool bends = angle_between(pm - pa, pb - pm) > angle_tol ||
                     angle_between(derivative(c, ta), derivative(c, tb)) > angle_tol;
  if (depth > 0 && bends) {
    flatten_piece(c, ta, pa, tm, pm, angle_tol, depth - 1, out);
    flatten_piece(c, tm, pm, tb, pb, angle_tol, depth - 1, out);
  } else {
    out.push_back(pb);
  }
}

}  // namespace

// ---- public API ----

const char* curve_type_name(const Curve& c) {
  switch (c.index()) {
    case 0: return "segment";
    case 1: return "arc";
    default: return "bspline";
  }
}

double arc_radius(const Arc& arc) { return dist(arc.a, arc.center); }

double arc_sweep(const Arc& arc) {
  if (arc.a == arc.b) return arc.ccw ? kTwoPi : -kTwoPi;
  const double theta_b = std::atan2(arc.b.y - arc.center.y, arc.b.x - arc.center.x);
  double delta = arc.ccw ? theta_b - arc_start_angle(arc) : arc_start_angle(arc) - theta_b;
  delta -= std::floor(delta / kTwoPi) * kTwoPi;  // [0, 2 pi)
  if (delta <= 0.0 || delta > kTwoPi) delta = kTwoPi;
  return arc.ccw ? delta : -delta;
}

Vec2 evaluate(const Curve& c, double t) {
  if (const auto* s = std::get_if<BSpline>(&c)) return evaluate_bspline(*s, t);
  if (const auto* seg = std::get_if<Segment>(&c)) return (1.0 - t) * seg->a + t * seg->b;
  return evaluate_arc(std::get<Arc>(c), t);
}

Vec2 derivative(const Curve& c, double t) {
  if (const auto* s = std::get_if<BSpline>(&c)) return derivative_bspline(*s, t);
  if (const auto* seg = std::get_if<Segment>(&c)) return seg->b - seg->a;
  return derivative_arc(std::get<Arc>(c), t);
}

double arc_length(const Curve& c, double t0, double t1, double rel_tol) {
  if (t1 < t0) return -arc_length(c, t1, t0, rel_tol);
  if (const auto* seg = std::get_if<Segment>(&c)) return dist(seg->a, seg->b) * (t1 - t0);
  if (const auto* arc = std::get_if<Arc>(&c))
    return arc_radius(*arc) * std::fabs(arc_sweep(*arc)) * (t1 - t0);
  const BSpline& s = std::get<BSpline>(c);
  check_bspline(s);
  const double lo = std::max(t0, 0.0), hi = std::min(t1, 1.0);
  if (!(hi > lo)) return 0.0;
  const auto speed = [&c](double t) { return norm(derivative(c, t)); };
  const double tol = std::max(rel_tol, 1e-15);
  const std::vector<double> breaks = span_breaks(s, lo, hi);
  double total = 0.0;
  for (size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double whole = gauss_legendre5(speed, breaks[i], breaks[i + 1]);
    total += adaptive_gauss(speed, breaks[i], breaks[i + 1], whole, tol, 40);
  }
  return total;
}

BBox bounding_box(const Curve& c) {
  BBox box;
  if (const auto* seg = std::get_if<Segment>(&c)) {
    box.add(seg->a);
    box.add(seg->b);
  } else if (const auto* arc = std::get_if<Arc>(&c)) {
    box.add(arc->a);
    box.add(arc->b);
    const double r = arc_radius(*arc);
    const double sweep = std::fabs(arc_sweep(*arc));
    const Vec2 axis_points[4] = {{r, 0}, {0, r}, {-r, 0}, {0, -r}};
    for (int k = 0; k < 4; ++k)
      if (angle_along_arc(*arc, k * 0.5 * std::numbers::pi) <= sweep)
        box.add(arc->center + axis_points[k]);
  } else {
    for (Vec2 q : std::get<BSpline>(c).ctrl) box.add(q);
  }
  return box;
}

ClosestPoint closest_point(const Curve& c, Vec2 p) {
  if (const auto* seg = std::get_if<Segment>(&c)) {
    const Vec2 d = seg->b - seg->a;
    const double len2 = dot2(d, d);
    const double t = len2 > 0.0 ? std::clamp(dot2(p - seg->a, d) / len2, 0.0, 1.0) : 0.0;
    const Vec2 q = evaluate(c, t);
    return {t, q, dist(q, p)};
  }
  if (const auto* arc = std::get_if<Arc>(&c)) {
    ClosestPoint best;
    bool have = false;
    consider(c, p, 0.0, best, have);
    consider(c, p, 1.0, best, have);
    const Vec2 v = p - arc->center;
    if (v.x != 0.0 || v.y != 0.0) {
      const double along = angle_along_arc(*arc, std::atan2(v.y, v.x));
      const double sweep = std::fabs(arc_sweep(*arc));
      if (along <= sweep) consider(c, p, along / sweep, best, have);
    }
    return best;
  }
  const BSpline& s = std::get<BSpline>(c);
  check_bspline(s);
  return closest_point_sampled(s, c, p);
}

Curve reversed(const Curve& c) {
  if (const auto* seg = std::get_if<Segment>(&c)) return Segment{seg->b, seg->a};
  if (const auto* arc = std::get_if<Arc>(&c)) return Arc{arc->b, arc->a, arc->center, !arc->ccw};
  const BSpline& s = std::get<BSpline>(c);
  check_bspline(s);
  BSpline r = s;
  std::reverse(r.ctrl.begin(), r.ctrl.end());
  const double mirror = domain_lo(s) + domain_hi(s);
  const size_t m = s.knots.size() - 1;
  for (size_t i = 0; i <= m; ++i) r.knots[i] = mirror - s.knots[m - i];
  r.knots[static_cast<size_t>(s.degree)] = domain_lo(s);
  r.knots[s.ctrl.size()] = domain_hi(s);
  return r;
}

std::vector<Vec2> flatten(const Curve& c, int min_pieces, double angle_tol_rad) {
  int pieces = std::max(1, min_pieces);
  const double tol = angle_tol_rad > 0.0 ? angle_tol_rad : 0.05;
  std::vector<Vec2> out;
  if (const auto* arc = std::get_if<Arc>(&c)) {
    const double turn = std::fabs(arc_sweep(*arc));
    pieces = std::max(pieces, static_cast<int>(std::ceil(turn / tol)));
  }
  out.reserve(static_cast<size_t>(pieces) + 1);
  out.push_back(evaluate(c, 0.0));
  if (!std::holds_alternative<BSpline>(c)) {
    for (int i = 1; i <= pieces; ++i) out.push_back(evaluate(c, static_cast<double>(i) / pieces));
    return out;
  }
  Vec2 prev = out.back();
  for (int i = 1; i <= pieces; ++i) {
    const double ta = static_cast<double>(i - 1) / pieces, tb = static_cast<double>(i) / pieces;
    const Vec2 pb = evaluate(c, tb);
    flatten_piece(c, ta, prev, tb, pb, tol, 20, out);
    prev = pb;
  }
  return out;
}

}  // namespace hymesh
