// The map H of a structured zone and what the stage needs around it (paper §3.1, equations as
// corrected in /work/shared/paper/NOTES.md; the numbers below are the paper's). Departures from
// the printed text are marked "Departure:".
#include "stages/structured_map.hpp"

#include "geometry/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hymesh {

namespace {

// u wrapped periodically into [0, 1]; values already in [0, 1] (including 1) are kept as they are.
double wrap_unit(double u) {
  if (u >= 0.0 && u <= 1.0) return u;
  return u - std::floor(u);
}

int sign_of(double x) { return (x > 0) - (x < 0); }

void check_loop(const std::vector<Vec2>& pts, const char* what) {
  if (pts.size() < 3)
    throw std::invalid_argument(std::string(what) + " loop needs at least 3 points");
  for (size_t i = 0; i < pts.size(); ++i) {
    if (!is_finite(pts[i]))
      throw std::invalid_argument(std::string(what) + " loop has a non-finite point");
    if (pts[i] == pts[(i + 1) % pts.size()])
      throw std::invalid_argument(std::string(what) + " loop has a zero-length edge at point " +
                                  std::to_string(i));
  }
}

double closed_perimeter(const std::vector<Vec2>& pts) {
  double sum = 0;
  for (size_t i = 0; i < pts.size(); ++i) sum += dist(pts[i], pts[(i + 1) % pts.size()]);
  return sum;
}

// Closed periodic B-spline with the given points as control points (eq. 6 as printed), knots
// from the chord parameters c_i of the closed control polygon (eqs. 7-8): the domain knots are
// c_0 = 0, ..., c_n = 1, continued periodically by p knots on each side; the first p control
// points are repeated at the end (the unrolled storage curve.hpp describes).
// Departure: eq. 7 prints a clamped knot vector, which would leave a corner at Q_0 on a closed
// curve; NOTES.md calls the periodic vector the cleaner choice.
BSpline periodic_control_point_spline(const std::vector<Vec2>& q, int p,
                                      const std::vector<double>& c) {
  const int n = static_cast<int>(q.size());
  BSpline s;
  s.degree = p;
  s.periodic = true;
  s.ctrl = q;
  for (int l = 0; l < p; ++l) s.ctrl.push_back(q[static_cast<size_t>(l)]);
  s.knots.assign(static_cast<size_t>(n + 2 * p + 1), 0.0);
  auto cpar = [&](int i) { return i == n ? 1.0 : c[static_cast<size_t>(i)]; };
  for (int i = 0; i <= n; ++i) s.knots[static_cast<size_t>(p + i)] = cpar(i);
  for (int l = 1; l <= p; ++l) {
    s.knots[static_cast<size_t>(p - l)] = cpar(n - l) - 1.0;
    s.knots[static_cast<size_t>(p + n + l)] = cpar(l) + 1.0;
  }
  return s;
}

}  // namespace

double signed_area(const std::vector<Vec2>& pts) {
  double twice = 0;
  for (size_t i = 0; i < pts.size(); ++i) twice += cross(pts[i], pts[(i + 1) % pts.size()]);
  return 0.5 * twice;
}

// ---------------------------------------------------------------------------------------------
// RingMap

RingMap::RingMap(std::vector<Vec2> inner, std::vector<Vec2> outer, OuterReading reading,
                 int degree)
    : inner_(std::move(inner)), outer_(std::move(outer)), reading_(reading) {
  check_loop(inner_, "inner");
  check_loop(outer_, "outer");
  if (degree < 1) throw std::invalid_argument("B-spline degree must be at least 1");
  inner_orientation_ = signed_area(inner_) >= 0 ? 1 : -1;
  outer_orientation_ = signed_area(outer_) >= 0 ? 1 : -1;

  // Eqs. 1-2: t_0 = 0, t_i = sum_{j<i} |P_j P_{j+1}|, m = t_{N1} (the closing edge included);
  // eqs. 4-5: u_i = t_i / m so that r'(u_i) = P_i.
  const size_t n1 = inner_.size();
  std::vector<double> t(n1, 0.0);
  for (size_t i = 1; i < n1; ++i) t[i] = t[i - 1] + dist(inner_[i - 1], inner_[i]);
  m_ = t[n1 - 1] + dist(inner_[n1 - 1], inner_[0]);
  u_.resize(n1);
  for (size_t i = 0; i < n1; ++i) u_[i] = t[i] / m_;
  for (size_t i = 1; i < n1; ++i)
    if (!(u_[i] > u_[i - 1])) throw std::invalid_argument("inner loop: chord parameters not increasing");
  if (!(u_[n1 - 1] < 1.0)) throw std::invalid_argument("inner loop: closing edge too short");

  // Eqs. 8, 11: tau_i / M, the chord parameters of the closed outer polygon (eq. 11 sums the
  // N2 edges Q_0Q_1 ... Q_{N2-1}Q_0; the printed upper limit N2 is a typo).
  M_ = closed_perimeter(outer_);
  tau_ = closed_chord_length_parameters(outer_);
  const int p = std::min(degree, static_cast<int>(outer_.size()) - 1);
  if (reading_ == OuterReading::Interpolate) {
    // Departure: eq. 6 prints the Q_i as control points; here s is the periodic spline through
    // them at tau_i / M, which is what makes eq. 12, s'(tau_i / M) = Q_i, true.
    spline_ = interpolate_closed_bspline(outer_, p);
    spline_shift_ = 0.0;
  } else {
    BSpline spline = periodic_control_point_spline(outer_, p, tau_);
    // u = 0 must face P_0 (NOTES on eq. 17), so s'(0) is put at the Greville abscissa of Q_0,
    // the parameter where Q_0 pulls the curve hardest.
    double g = 0;
    for (int l = 1; l <= p; ++l) g += spline.knots[static_cast<size_t>(l)];
    spline_ = std::move(spline);
    spline_shift_ = g / p;
  }
}

Vec2 RingMap::r(double u) const {
  // Eq. 3 with eq. 4 folded in: linear interpolation on [u_{i-1}, u_i]. Working in u = t/m
  // directly (rather than t = u m) means r'(u_i) is P_i bit for bit (eq. 5): the weight of the
  // far end is exactly 0 there.
  u = wrap_unit(u);
  const size_t n = u_.size();
  const size_t i = static_cast<size_t>(std::upper_bound(u_.begin(), u_.end(), u) - u_.begin()) - 1;
  const double u0 = u_[i];
  const double u1 = i + 1 < n ? u_[i + 1] : 1.0;
  const double w = (u - u0) / (u1 - u0);
  return inner_[i] * (1.0 - w) + inner_[(i + 1) % n] * w;
}

Vec2 RingMap::s(double u) const {
  // Eq. 10: s'(u) = s(u M) with s's parameter already normalised by M (eqs. 8, 11).
  double x = wrap_unit(u);
  if (spline_shift_ != 0.0) x = wrap_unit(x + spline_shift_);
  return evaluate(spline_, x);
}

Vec2 RingMap::H(double u, double v) const {
  // Eq. 14 in this form (not r + v (s - r)) so that v = 0 and v = 1 give r'(u) and s'(u)
  // exactly (eqs. 15, 16).
  return r(u) * (1.0 - v) + s(u) * v;
}

Vec2 RingMap::node(int i, double v) const {
  // Eq. 17 corrected: the column parameter is t_i / m, not t_i / N1.
  const int n = columns();
  const int ii = ((i % n) + n) % n;
  return H(u_[static_cast<size_t>(ii)], v);
}

Vec2 RingMap::node(int i, int j, int k) const {
  return node(i, static_cast<double>(j) / static_cast<double>(k));
}

double RingMap::column_width(int i) const {
  const int n = columns();
  const double u = u_[static_cast<size_t>(((i % n) + n) % n)];
  return dist(s(u), r(u));
}

// ---------------------------------------------------------------------------------------------
// Correspondence

Correspondence match_outer_to_inner(const std::vector<Vec2>& inner, const std::vector<Vec2>& outer,
                                    std::optional<int> outer_start) {
  check_loop(inner, "inner");
  check_loop(outer, "outer");
  const double a_in = signed_area(inner);
  const double a_out = signed_area(outer);
  if (a_in == 0.0 || a_out == 0.0) throw std::invalid_argument("loop with zero area");
  const int n = static_cast<int>(outer.size());

  Correspondence c;
  c.reversed = sign_of(a_in) != sign_of(a_out);
  if (outer_start) {
    if (*outer_start < 0 || *outer_start >= n)
      throw std::invalid_argument("outer start index out of range");
    c.start_index = *outer_start;
    c.explicit_start = true;
  } else {
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      const double d = dist(outer[static_cast<size_t>(i)], inner[0]);
      if (d < best) {
        best = d;
        c.start_index = i;
      }
    }
  }
  c.outer.reserve(outer.size());
  for (int k = 0; k < n; ++k) {
    const int idx = c.reversed ? (c.start_index - k + n) % n : (c.start_index + k) % n;
    c.outer.push_back(outer[static_cast<size_t>(idx)]);
  }
  c.start_distance = dist(c.outer[0], inner[0]);
  return c;
}

// ---------------------------------------------------------------------------------------------
// Layer distributions

namespace {

// (r^j - 1)/(r^k - 1) with x = ln r, written with expm1 so it stays accurate as r -> 1.
double geometric_fraction(double x, int j, int k) {
  if (x == 0.0) return static_cast<double>(j) / k;
  return std::expm1(j * x) / std::expm1(k * x);
}

double log_ratio_for_first_layer(double v1, int k) {
  if (!(v1 > 0.0 && v1 < 1.0)) throw std::invalid_argument("first layer fraction must be in (0, 1)");
  if (k < 2) throw std::invalid_argument("first height needs at least 2 layers");
  const double uniform = 1.0 / k;
  if (v1 == uniform) return 0.0;
  // f(x) = geometric_fraction(x, 1, k) falls strictly from 1 (x -> -inf) through 1/k (x = 0)
  // to 0 (x -> +inf); bracket the root, then bisect.
  double lo = 0, hi = 0;
  if (v1 < uniform) {
    hi = 1.0;
    while (geometric_fraction(hi, 1, k) > v1 && hi < 700.0) hi *= 2.0;
  } else {
    lo = -1.0;
    while (geometric_fraction(lo, 1, k) < v1 && lo > -700.0) lo *= 2.0;
  }
  for (int it = 0; it < 200 && hi - lo > 1e-15 * std::max(1.0, std::abs(lo) + std::abs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi);
    if (geometric_fraction(mid, 1, k) > v1) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double geometric_ratio_for_first_layer(double v1, int k) {
  return std::exp(log_ratio_for_first_layer(v1, k));
}

std::vector<double> layer_params(const LayerSpec& spec, double ring_width) {
  const int k = spec.layers;
  if (k < 1) throw std::invalid_argument("a structured zone needs at least one layer");
  std::vector<double> v(static_cast<size_t>(k) + 1);
  switch (spec.kind) {
    case LayerKind::Uniform:
      for (int j = 0; j <= k; ++j) v[static_cast<size_t>(j)] = static_cast<double>(j) / k;
      break;
    case LayerKind::Geometric: {
      double x = 0;
      if (spec.first_height) {
        const double h1 = *spec.first_height;
        if (!(h1 > 0.0)) throw std::invalid_argument("first layer height must be positive");
        if (!(ring_width > 0.0)) throw std::invalid_argument("ring width must be positive");
        if (k == 1) {
          if (h1 != ring_width)
            throw std::invalid_argument("one layer: its height is the ring width");
        } else {
          if (h1 >= ring_width)
            throw std::invalid_argument("first layer height " + std::to_string(h1) +
                                        " is not below the ring width " +
                                        std::to_string(ring_width));
          x = log_ratio_for_first_layer(h1 / ring_width, k);
        }
      } else {
        if (!(spec.ratio > 0.0)) throw std::invalid_argument("growth ratio must be positive");
        x = std::log(spec.ratio);
      }
      for (int j = 0; j <= k; ++j) v[static_cast<size_t>(j)] = geometric_fraction(x, j, k);
      break;
    }
    case LayerKind::Tanh: {
      const double beta = spec.tanh_beta;
      if (!(beta > 0.0)) throw std::invalid_argument("tanh stretching needs beta > 0");
      const double denom = std::tanh(0.5 * beta);
      for (int j = 0; j <= k; ++j)
        v[static_cast<size_t>(j)] =
            0.5 * (1.0 + std::tanh(beta * (static_cast<double>(j) / k - 0.5)) / denom);
      break;
    }
  }
  v.front() = 0.0;
  v.back() = 1.0;
  for (size_t j = 1; j < v.size(); ++j)
    if (!(v[j] > v[j - 1])) throw std::invalid_argument("layer parameters not increasing");
  return v;
}

std::vector<std::vector<double>> column_layer_params(const RingMap& map, const LayerSpec& spec) {
  std::vector<std::vector<double>> out;
  out.reserve(static_cast<size_t>(map.columns()));
  const bool per_column = spec.kind == LayerKind::Geometric && spec.first_height.has_value();
  const std::vector<double> shared = per_column ? std::vector<double>{} : layer_params(spec, 1.0);
  for (int i = 0; i < map.columns(); ++i)
    out.push_back(per_column ? layer_params(spec, map.column_width(i)) : shared);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Grid

int StructuredGrid::index(int i, int j) const {
  if (periodic) i = ((i % ni) + ni) % ni;
  return j * ni + i;
}

std::array<Vec2, 4> StructuredGrid::cell(int i, int j) const {
  return {node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)};
}

namespace {

void check_layer_vector(const std::vector<double>& v) {
  if (v.size() < 2) throw std::invalid_argument("layer parameters need at least v_0 and v_k");
  if (v.front() != 0.0 || v.back() != 1.0)
    throw std::invalid_argument("layer parameters must run from 0 to 1");
  for (size_t j = 1; j < v.size(); ++j)
    if (!(v[j] > v[j - 1])) throw std::invalid_argument("layer parameters not increasing");
}

}  // namespace

StructuredGrid build_grid(const RingMap& map, const std::vector<double>& v) {
  check_layer_vector(v);
  return build_grid(map, std::vector<std::vector<double>>(static_cast<size_t>(map.columns()), v));
}

StructuredGrid build_grid(const RingMap& map, const std::vector<std::vector<double>>& v) {
  const int n = map.columns();
  if (static_cast<int>(v.size()) != n)
    throw std::invalid_argument("need one layer-parameter vector per column");
  for (const auto& col : v) {
    check_layer_vector(col);
    if (col.size() != v[0].size()) throw std::invalid_argument("columns differ in layer count");
  }
  StructuredGrid g;
  g.ni = n;
  g.nk = static_cast<int>(v[0].size()) - 1;
  g.periodic = true;
  g.inner_orientation = map.inner_orientation();
  g.nodes.resize(static_cast<size_t>(g.ni) * static_cast<size_t>(g.nk + 1));
  for (int j = 0; j <= g.nk; ++j)
    for (int i = 0; i < n; ++i)
      g.nodes[static_cast<size_t>(g.index(i, j))] =
          map.node(i, v[static_cast<size_t>(i)][static_cast<size_t>(j)]);
  return g;
}

// ---------------------------------------------------------------------------------------------
// Fold check

std::vector<FoldedCell> find_folded_cells(const StructuredGrid& grid) {
  std::vector<FoldedCell> folded;
  const double expected = -grid.inner_orientation;
  for (int j = 0; j < grid.nk; ++j) {
    for (int i = 0; i < grid.cells_per_row(); ++i) {
      const auto c = grid.cell(i, j);
      double worst = std::numeric_limits<double>::infinity();
      for (int q = 0; q < 4; ++q) {
        const Vec2 prev = c[static_cast<size_t>((q + 3) % 4)];
        const Vec2 next = c[static_cast<size_t>((q + 1) % 4)];
        worst = std::min(worst, expected * orient2d(c[static_cast<size_t>(q)], next, prev));
      }
      if (!(worst > 0.0)) folded.push_back({i, j, worst});
    }
  }
  return folded;
}

// ---------------------------------------------------------------------------------------------
// Quality

void Stat::add(double x) {
  if (count == 0) {
    min = max = x;
    mean = 0;
  }
  min = std::min(min, x);
  max = std::max(max, x);
  mean += x;
  ++count;
}

void Stat::finish() {
  if (count > 0) mean /= count;
}

QuadQuality quad_quality(Vec2 a, Vec2 b, Vec2 c, Vec2 d, int orientation) {
  const std::array<Vec2, 4> v{a, b, c, d};
  const double half_pi = 0.5 * std::numbers::pi;
  QuadQuality q;
  q.scaled_jacobian = std::numeric_limits<double>::infinity();
  double theta_min = std::numeric_limits<double>::infinity();
  double theta_max = -std::numeric_limits<double>::infinity();
  double edge_min = std::numeric_limits<double>::infinity();
  double edge_max = 0;
  for (size_t k = 0; k < 4; ++k) {
    const Vec2 e1 = v[(k + 1) % 4] - v[k];
    const Vec2 e2 = v[(k + 3) % 4] - v[k];
    const double l1 = norm(e1);
    const double l2 = norm(e2);
    edge_min = std::min(edge_min, l1);
    edge_max = std::max(edge_max, l1);
    const double cr = orientation * cross(e1, e2);
    const double sj = (l1 > 0 && l2 > 0) ? cr / (l1 * l2) : 0.0;
    q.scaled_jacobian = std::min(q.scaled_jacobian, sj);
    // Interior angle from e1 to e2, in (0, 2 pi): reflex corners count as more than pi.
    double theta = std::atan2(cr, dot2(e1, e2));
    if (theta < 0) theta += 2.0 * std::numbers::pi;
    theta_min = std::min(theta_min, theta);
    theta_max = std::max(theta_max, theta);
  }
  q.edge_ratio = edge_min > 0 ? edge_max / edge_min : std::numeric_limits<double>::infinity();
  q.skewness = std::max(theta_max - half_pi, half_pi - theta_min) / half_pi;
  return q;
}

GridQuality grid_quality(const StructuredGrid& grid) {
  GridQuality gq;
  const int orientation = -grid.inner_orientation;
  for (int j = 0; j < grid.nk; ++j) {
    for (int i = 0; i < grid.cells_per_row(); ++i) {
      const auto c = grid.cell(i, j);
      const QuadQuality q = quad_quality(c[0], c[1], c[2], c[3], orientation);
      gq.scaled_jacobian.add(q.scaled_jacobian);
      gq.edge_ratio.add(q.edge_ratio);
      gq.skewness.add(q.skewness);
    }
  }
  for (int i = 0; i < grid.ni; ++i) {
    for (int j = 0; j + 2 <= grid.nk; ++j) {
      const double h0 = dist(grid.node(i, j + 1), grid.node(i, j));
      const double h1 = dist(grid.node(i, j + 2), grid.node(i, j + 1));
      gq.growth_ratio.add(h0 > 0 ? h1 / h0 : std::numeric_limits<double>::infinity());
    }
  }
  gq.scaled_jacobian.finish();
  gq.edge_ratio.finish();
  gq.skewness.finish();
  gq.growth_ratio.finish();
  return gq;
}

// ---------------------------------------------------------------------------------------------
// Offset loop and crossing checks

namespace {

struct SegBox {
  double x0, x1, y0, y1;
};

std::vector<SegBox> segment_boxes(const std::vector<Vec2>& p) {
  std::vector<SegBox> boxes(p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % p.size()];
    boxes[i] = {std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.y, b.y), std::max(a.y, b.y)};
  }
  return boxes;
}

bool boxes_meet(const SegBox& a, const SegBox& b) {
  return !(a.x1 < b.x0 || b.x1 < a.x0 || a.y1 < b.y0 || b.y1 < a.y0);
}

// Edges (x, s) and (s, y) share s; they overlap beyond it when x, s, y are collinear and x, y
// lie on the same side of s.
bool adjacent_overlap(Vec2 x, Vec2 s, Vec2 y) {
  return orient2d(x, s, y) == 0.0 && dot2(x - s, y - s) > 0.0;
}

}  // namespace

std::optional<LoopCrossing> find_self_intersection(const std::vector<Vec2>& loop) {
  const int n = static_cast<int>(loop.size());
  if (n < 3) return std::nullopt;
  const auto boxes = segment_boxes(loop);
  auto pt = [&](int i) { return loop[static_cast<size_t>(((i % n) + n) % n)]; };
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      if (!boxes_meet(boxes[static_cast<size_t>(a)], boxes[static_cast<size_t>(b)])) continue;
      bool hit = false;
      if (b == a + 1) {
        hit = adjacent_overlap(pt(a), pt(b), pt(b + 1));
      } else if (a == 0 && b == n - 1) {
        hit = adjacent_overlap(pt(1), pt(0), pt(n - 1));
      } else {
        hit = segments_intersect(pt(a), pt(a + 1), pt(b), pt(b + 1));
      }
      if (hit) return LoopCrossing{a, b};
    }
  }
  return std::nullopt;
}

std::optional<LoopCrossing> find_loop_crossing(const std::vector<Vec2>& a,
                                               const std::vector<Vec2>& b) {
  const auto ba = segment_boxes(a);
  const auto bb = segment_boxes(b);
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t k = 0; k < b.size(); ++k)
      if (boxes_meet(ba[i], bb[k]) &&
          segments_intersect(a[i], a[(i + 1) % a.size()], b[k], b[(k + 1) % b.size()]))
        return LoopCrossing{static_cast<int>(i), static_cast<int>(k)};
  return std::nullopt;
}

OffsetLoop offset_loop(const std::vector<Vec2>& inner, double distance, int smoothing_passes) {
  check_loop(inner, "inner");
  if (!(distance > 0.0)) throw std::invalid_argument("offset distance must be positive");
  if (smoothing_passes < 0) throw std::invalid_argument("smoothing passes must be >= 0");
  const size_t n = inner.size();
  const double orientation = signed_area(inner) >= 0 ? 1.0 : -1.0;

  // Unit outward normal of edge i (from point i to i+1): to the right of the direction of
  // travel on a CCW loop, to the left on a CW one.
  std::vector<Vec2> edge_normal(n), edge_dir(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec2 t = inner[(i + 1) % n] - inner[i];
    edge_dir[i] = t / norm(t);
    edge_normal[i] = -orientation * perp_left(edge_dir[i]);
  }
  OffsetLoop out;
  out.points.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const size_t prev = (i + n - 1) % n;
    Vec2 nrm = edge_normal[prev] + edge_normal[i];
    double len = norm(nrm);
    if (len < 1e-12) {
      // A cusp (the loop turns back on itself): the outward direction continues the incoming
      // edge.
      nrm = edge_dir[prev] - edge_dir[i];
      len = norm(nrm);
    }
    out.points[i] = inner[i] + (distance / len) * nrm;
  }
  // Each pass: a Laplacian (Jacobi) step on the offset curve, then every point is put back at
  // `distance` from its inner point along the smoothed direction. Plain Laplacian passes pull a
  // lone trailing-edge point, which spans a gap much wider than its fine-spaced neighbours, deep
  // towards the profile (to about a quarter of the distance after 5 passes on a cosine-spaced
  // NACA0012); restoring the distance turns the passes into smoothing of the direction field,
  // which fans the directions round the sharp edge into a rounded cap at full distance.
  std::vector<Vec2> next(n);
  for (int pass = 0; pass < smoothing_passes; ++pass) {
    for (size_t i = 0; i < n; ++i) {
      const Vec2 mean = 0.5 * (out.points[(i + n - 1) % n] + out.points[(i + 1) % n]);
      const Vec2 moved = out.points[i] + 0.5 * (mean - out.points[i]);
      const Vec2 dir = moved - inner[i];
      const double len = norm(dir);
      next[i] = len > 0.0 ? inner[i] + (distance / len) * dir : out.points[i];
    }
    out.points.swap(next);
  }
  out.self_intersection = find_self_intersection(out.points);
  out.inner_crossing = find_loop_crossing(inner, out.points);
  return out;
}

}  // namespace hymesh
