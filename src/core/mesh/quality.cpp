// Element quality measures (see quality.hpp): Verdict-style scaled Jacobian, edge ratio and
// equiangle skewness for quads; smallest and largest angle and the radius ratio for triangles.
#include "mesh/quality.hpp"

#include "structured/ring_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace hymesh {

namespace {
double angle_deg(Vec2 u, Vec2 v) { return std::atan2(std::abs(cross(u, v)), dot2(u, v)) * 180.0 / M_PI; }
// 2 r_in / r_circ from the side lengths and the area: one expression for both functions below.
inline double radius_ratio(double la, double lb, double lc, double area) {
  double s = 0.5 * (la + lb + lc);
  double r_in = area / s, r_circ = la * lb * lc / (4 * area);
  return 2 * r_in / r_circ;
}
}  // namespace

double triangle_radius_ratio(Vec2 a, Vec2 b, Vec2 c) {
  return radius_ratio(dist(b, c), dist(c, a), dist(a, b), 0.5 * std::abs(cross(b - a, c - a)));
}

TriangleCosines triangle_cosines(Vec2 a, Vec2 b, Vec2 c) {
  // The same side lengths, area and choices as triangle_quality below.
  const double la = dist(b, c), lb = dist(c, a), lc = dist(a, b);
  const double area = 0.5 * std::abs(cross(b - a, c - a));
  TriangleCosines k;
  k.radius_ratio = radius_ratio(la, lb, lc, area);
  const double shortest = std::min({la, lb, lc}), longest = std::max({la, lb, lc});
  k.well_shaped = 2 * area > 1e-6 * longest * longest;
  if (!k.well_shaped) return k;
  // The angle at a is between sides lc (to b) and lb (to c), and so on round.
  const double cos_a = dot2(b - a, c - a) / (lb * lc);
  const double near = shortest * (1 + 1e-9);
  double m = -2;
  if (la <= near) m = cos_a;
  if (lb <= near) m = std::max(m, dot2(a - b, c - b) / (la * lc));
  if (lc <= near) m = std::max(m, dot2(a - c, b - c) / (la * lb));
  k.min_angle_cos = m;
  k.max_angle_cos = longest == la ? cos_a : longest == lb ? dot2(a - b, c - b) / (la * lc) : dot2(a - c, b - c) / (la * lb);
  return k;
}

TriangleQuality triangle_quality(Vec2 a, Vec2 b, Vec2 c) {
  double la = dist(b, c), lb = dist(c, a), lc = dist(a, b);
  double area = 0.5 * std::abs(cross(b - a, c - a));
  // The smallest angle is opposite the shortest side. Unless the triangle is nearly degenerate
  // (where rounding could reorder tiny angles), only the angles opposite sides within 1e-9 of the
  // shortest are computed: the others are larger by far more than atan2's rounding, so the
  // minimum is bit for bit that of all three.
  const double shortest = std::min({la, lb, lc}), longest = std::max({la, lb, lc});
  const bool well_shaped = 2 * area > 1e-6 * longest * longest;
  const double near = shortest * (1 + 1e-9);
  double m = std::numeric_limits<double>::infinity();
  if (!well_shaped || la <= near) m = std::min(m, angle_deg(b - a, c - a));
  if (!well_shaped || lb <= near) m = std::min(m, angle_deg(a - b, c - b));
  if (!well_shaped || lc <= near) m = std::min(m, angle_deg(a - c, b - c));
  // The largest angle is opposite the longest side.
  const double largest = longest == la ? angle_deg(b - a, c - a) : longest == lb ? angle_deg(a - b, c - b) : angle_deg(a - c, b - c);
  return {m, largest, radius_ratio(la, lb, lc, area)};
}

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
      if (grid.cell_kind(i, j) != StructuredGrid::CellKind::Quad) continue;  // a fan's triangles, not a quad
      const auto c = grid.cell(i, j);
      const QuadQuality q = quad_quality(c[0], c[1], c[2], c[3], orientation);
      gq.scaled_jacobian.add(q.scaled_jacobian);
      gq.edge_ratio.add(q.edge_ratio);
      gq.skewness.add(q.skewness);
    }
  }
  for (int i = 0; i < grid.ni; ++i) {
    // A column born further out in a fan (shared_rows >= 2) starts at its first own edge.
    const int shared = grid.shared_rows.empty() ? 0 : grid.shared_rows[size_t(i)];
    for (int j = shared >= 2 ? shared : 0; j + 2 <= grid.nk; ++j) {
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

}  // namespace hymesh
