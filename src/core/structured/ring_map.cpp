// The ring map H, the correspondence of the two loops, the grid and the fold check of a
// structured zone (paper §3.1; see ring_map.hpp). Departures from the printed text are marked
// "Departure:".
#include "structured/ring_map.hpp"

#include "geometry/polygon.hpp"
#include "geometry/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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
// curve; the periodic vector keeps it as smooth at Q_0 as everywhere else.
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

// ---------------------------------------------------------------------------------------------
// RingMap

RingMap::RingMap(std::vector<Vec2> inner, std::vector<Vec2> outer, OuterReading reading,
                 int degree)
    : inner_(std::move(inner)), outer_(std::move(outer)), reading_(reading) {
  check_polygon(inner_, "inner");
  check_polygon(outer_, "outer");
  if (degree < 1) throw std::invalid_argument("B-spline degree must be at least 1");
  inner_orientation_ = polygon_signed_area(inner_) >= 0 ? 1 : -1;
  outer_orientation_ = polygon_signed_area(outer_) >= 0 ? 1 : -1;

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
  if (reading_ == OuterReading::PointForPoint) {
    if (outer_.size() != n1) throw std::invalid_argument("point-for-point outer loop: needs one point per inner point");
    tau_ = u_;
    spline_ = interpolate_closed_bspline(outer_, p, u_);
    spline_shift_ = 0.0;
  } else if (reading_ == OuterReading::Interpolate) {
    // Departure: eq. 6 prints the Q_i as control points; here s is the periodic spline through
    // them at tau_i / M, which is what makes eq. 12, s'(tau_i / M) = Q_i, true.
    spline_ = interpolate_closed_bspline(outer_, p);
    spline_shift_ = 0.0;
  } else {
    BSpline spline = periodic_control_point_spline(outer_, p, tau_);
    // u = 0 must face P_0 (eq. 17), so s'(0) is put at the Greville abscissa of Q_0,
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
  check_polygon(inner, "inner");
  check_polygon(outer, "outer");
  const double a_in = polygon_signed_area(inner);
  const double a_out = polygon_signed_area(outer);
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
// Grid

int StructuredGrid::index(int i, int j) const {
  if (periodic) i = ((i % ni) + ni) % ni;
  return j * ni + i;
}

std::array<Vec2, 4> StructuredGrid::cell(int i, int j) const {
  return {node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)};
}

StructuredGrid::CellKind StructuredGrid::cell_kind(int i, int j) const {
  if (shared_rows.empty()) return CellKind::Quad;
  const int s = shared_rows[static_cast<size_t>(index(i + 1, 0))];
  if (j + 1 < s) return CellKind::Empty;
  if (j + 1 == s) return CellKind::Triangle;
  if (j == 0) return CellKind::Quad;
  // The column owning node (i, j+1): was it born at row j (its node there its left neighbour's)?
  int owner = index(i, 0);
  while (j + 1 < shared_rows[static_cast<size_t>(owner)]) owner = index(owner - 1, 0);
  return shared_rows[static_cast<size_t>(owner)] == j + 1 ? CellKind::Pair : CellKind::Quad;
}

StructuredGrid::CellCounts StructuredGrid::cell_counts() const {
  CellCounts n;
  for (int j = 0; j < nk; ++j)
    for (int i = 0; i < cells_per_row(); ++i) switch (cell_kind(i, j)) {
        case CellKind::Quad: ++n.quads; break;
        case CellKind::Triangle: ++n.triangles; break;
        case CellKind::Pair: n.triangles += 2; break;
        case CellKind::Empty: break;
      }
  return n;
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
      const StructuredGrid::CellKind kind = grid.cell_kind(i, j);
      if (kind == StructuredGrid::CellKind::Empty) continue;
      if (kind == StructuredGrid::CellKind::Triangle) {
        worst = expected * orient2d(c[0], c[2], c[3]);
        if (!(worst > 0.0)) folded.push_back({i, j, worst});
        continue;
      }
      if (kind == StructuredGrid::CellKind::Pair) {
        worst = std::min(expected * orient2d(c[0], c[1], c[3]), expected * orient2d(c[1], c[2], c[3]));
        if (!(worst > 0.0)) folded.push_back({i, j, worst});
        continue;
      }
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

}  // namespace hymesh
