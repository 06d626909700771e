// Rings with wall-normal columns and fans at sharp corners (see normal_columns.hpp).
#include "structured/normal_columns.hpp"

#include "geometry/polygon.hpp"
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hymesh {

namespace {

Vec2 unit(Vec2 a) { return a / norm(a); }
Vec2 rotate(Vec2 a, double t) { return {a.x * std::cos(t) - a.y * std::sin(t), a.x * std::sin(t) + a.y * std::cos(t)}; }

// Geometric heights with first height h1 and ratio r.
std::vector<double> geometric_heights(double h1, double r, int k) {
  std::vector<double> d(size_t(k) + 1, 0.0);
  double step = h1;
  for (int j = 1; j <= k; ++j) d[size_t(j)] = d[size_t(j) - 1] + step, step *= r;
  return d;
}

// Distance from p to the edges of `poly` within `reach` edges of point i.
double local_distance(const std::vector<Vec2>& poly, int i, int reach, Vec2 p) {
  const int n = int(poly.size());
  double best = INFINITY;
  for (int e = -reach; e < reach; ++e) {
    const int a = ((i + e) % n + n) % n, b = (a + 1) % n;
    best = std::min(best, point_segment_distance(p, poly[size_t(a)], poly[size_t(b)]));
  }
  return best;
}

double min_angle(Vec2 a, Vec2 b, Vec2 c) {
  auto at = [](Vec2 p, Vec2 q, Vec2 r) { return std::abs(std::atan2(cross(q - p, r - p), dot2(q - p, r - p))); };
  return std::min({at(a, b, c), at(b, c, a), at(c, a, b)});
}

// The smallest angle of the three triangles a sector of angle `theta` becomes where it is halved
// at row b of a fan with heights d (radial columns): (A, M, D), (A, B, M), (B, C, M) with A, B at
// row b on its two sides, D, C above them and M, the new column's first node, between D and C.
double halving_quality(const std::vector<double>& d, double theta, int b) {
  auto at = [&](int j, double angle) { return d[size_t(j)] * Vec2{std::cos(angle), std::sin(angle)}; };
  const Vec2 a = at(b, 0), bb = at(b, theta), c = at(b + 1, theta), m = at(b + 1, theta / 2), e = at(b + 1, 0);
  return std::min({min_angle(a, m, e), min_angle(a, bb, m), min_angle(bb, c, m)});
}

// The rows b_1 < ... < b_D (1 <= b < k) at which a fan's sectors, `theta` wide at the corner, are
// halved (halving c has sectors theta / 2^(c-1)): those that make the smallest angle of the
// halvings' triangles as large as it can be, and among them those with the largest sum of the
// halvings' smallest angles (so the halvings that do not set the minimum are not left at poor
// rows); ties go to the lower rows. Two passes of one dynamic programme over (halving, row).
std::vector<int> halving_rows(const std::vector<double>& d, double theta, int halvings) {
  const int k = int(d.size()) - 1;
  if (halvings == 0) return {};
  std::vector<std::vector<double>> quality(size_t(halvings), std::vector<double>(size_t(k), -1));
  for (int c = 0; c < halvings; ++c)
    for (int b = 1 + c; b <= k - halvings + c; ++b) quality[size_t(c)][size_t(b)] = halving_quality(d, theta / double(1 << c), b);
  auto solve = [&](bool by_sum, double floor, double& score) {
    // best[c][b]: the best score of halvings 0..c with halving c at row b; from[c][b] its b_{c-1}.
    std::vector<std::vector<double>> best(size_t(halvings), std::vector<double>(size_t(k), -1));
    std::vector<std::vector<int>> from(size_t(halvings), std::vector<int>(size_t(k), -1));
    for (int c = 0; c < halvings; ++c)
      for (int b = 1 + c; b <= k - halvings + c; ++b) {
        const double q = quality[size_t(c)][size_t(b)];
        if (q < floor) continue;
        if (c == 0) {
          best[0][size_t(b)] = q;
          continue;
        }
        for (int p = c; p < b; ++p) {
          const double before = best[size_t(c) - 1][size_t(p)];
          if (before < 0) continue;
          const double with = by_sum ? before + q : std::min(before, q);
          if (with > best[size_t(c)][size_t(b)]) best[size_t(c)][size_t(b)] = with, from[size_t(c)][size_t(b)] = p;
        }
      }
    int b = -1;
    for (int r = 1; r < k; ++r)
      if (best.back()[size_t(r)] >= 0 && (b < 0 || best.back()[size_t(r)] > best.back()[size_t(b)])) b = r;
    score = best.back()[size_t(b)];
    std::vector<int> rows(static_cast<size_t>(halvings), 0);
    for (int c = halvings - 1; c >= 0; --c) rows[size_t(c)] = b, b = from[size_t(c)][size_t(b)];
    return rows;
  };
  double smallest = 0, sum = 0;
  solve(false, 0, smallest);
  return solve(true, smallest, sum);
}

}  // namespace

std::vector<double> wall_heights(const NormalColumnSpec& spec) {
  const int k = spec.layers;
  if (k < 1) throw std::invalid_argument("a structured zone needs at least one layer");
  if (spec.kind == LayerKind::Geometric) {
    if (!(spec.first_height > 0)) throw std::invalid_argument("normal columns with a geometric distribution need a positive first_height");
    if (!(spec.ratio > 0)) throw std::invalid_argument("growth ratio must be positive");
    return geometric_heights(spec.first_height, spec.ratio, k);
  }
  if (!(spec.thickness > 0)) throw std::invalid_argument("normal columns with a " + std::string(spec.kind == LayerKind::Tanh ? "tanh" : "uniform") +
                                                         " distribution need a positive offset (the thickness)");
  LayerSpec ls;
  ls.kind = spec.kind;
  ls.layers = k;
  ls.tanh_beta = spec.tanh_beta;
  std::vector<double> d = layer_params(ls, 1.0);
  for (double& x : d) x *= spec.thickness;
  return d;
}

NormalColumns make_normal_columns(const std::vector<Vec2>& inner, const NormalColumnSpec& spec,
                                  const std::vector<double>* max_thickness) {
  const int n = int(inner.size());
  if (n < 3) throw std::invalid_argument("a ring's inner loop needs at least 3 points");
  if (max_thickness && int(max_thickness->size()) != n)
    throw std::invalid_argument("max_thickness needs one value per inner point");
  for (int i = 0; i < n; ++i)
    if (!(dist(inner[size_t(i)], inner[size_t((i + 1) % n)]) > 0)) throw std::invalid_argument("zero-length edge in the inner loop");
  NormalColumns c;
  c.orientation = polygon_signed_area(inner) > 0 ? 1 : -1;
  const double o = c.orientation;
  // Edge e runs from point e to e+1; its normal points away from the hole (to the right of a CCW loop).
  std::vector<Vec2> edge_normal(static_cast<size_t>(n));
  for (int e = 0; e < n; ++e) {
    const Vec2 t = unit(inner[size_t((e + 1) % n)] - inner[size_t(e)]);
    edge_normal[size_t(e)] = o * Vec2{t.y, -t.x};
  }
  // Turning angle at point i from edge i-1 to edge i; positive when convex as seen from outside.
  std::vector<double> turn(static_cast<size_t>(n));
  const double fan_at = spec.fan_angle_deg * std::numbers::pi / 180;
  std::vector<bool> fan(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Vec2 a = inner[size_t(i)] - inner[size_t((i + n - 1) % n)], b = inner[size_t((i + 1) % n)] - inner[size_t(i)];
    turn[size_t(i)] = std::atan2(cross(a, b), dot2(a, b));  // signed, the loop's sense
    fan[size_t(i)] = o * turn[size_t(i)] > fan_at;
  }
  // Point directions: mean of the two edge normals, then Jacobi passes; a fan corner's neighbours
  // see its incoming (or outgoing) edge normal, so nothing is averaged across the corner.
  std::vector<Vec2> dir(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) dir[size_t(i)] = unit(edge_normal[size_t((i + n - 1) % n)] + edge_normal[size_t(i)]);
  for (int pass = 0; pass < spec.smoothing_passes; ++pass) {
    std::vector<Vec2> next = dir;
    for (int i = 0; i < n; ++i) {
      if (fan[size_t(i)]) continue;
      const int p = (i + n - 1) % n, q = (i + 1) % n;
      const Vec2 before = fan[size_t(p)] ? edge_normal[size_t(p)] : dir[size_t(p)];
      const Vec2 after = fan[size_t(q)] ? edge_normal[size_t(i)] : dir[size_t(q)];
      next[size_t(i)] = unit(before + 2.0 * dir[size_t(i)] + after);
    }
    dir = std::move(next);
  }
  const std::vector<double> heights = wall_heights(spec);
  const double h1 = heights[1];
  const double step = spec.fan_step_deg * std::numbers::pi / 180;
  for (int i = 0; i < n; ++i) {
    std::vector<double> d = heights;
    bool capped = false;
    if (max_thickness && d.back() > (*max_thickness)[size_t(i)]) {
      const double cap = (*max_thickness)[size_t(i)];
      if (!(cap > 0)) throw std::invalid_argument("max_thickness must be positive");
      capped = true;
      const int k = spec.layers;
      if (spec.kind == LayerKind::Geometric && k >= 2 && h1 * k < cap) {
        d = geometric_heights(h1, geometric_ratio_for_first_layer(h1 / cap, k), k);
        d.back() = cap;
      } else {
        const double f = cap / heights.back();
        if (spec.kind == LayerKind::Geometric) for (int j = 0; j <= k; ++j) d[size_t(j)] = cap * j / k;
        else for (double& x : d) x *= f;
      }
    }
    auto add = [&](Vec2 direction, int shared) {
      c.base.push_back(inner[size_t(i)]);
      c.point.push_back(i);
      c.direction.push_back(direction);
      c.heights.push_back(d);
      c.capped.push_back(capped);
      c.shared.push_back(shared);
    };
    if (fan[size_t(i)]) {
      c.fan_corners.push_back(i);
      const double t = turn[size_t(i)];
      const int k = spec.layers;
      // The outer row has at least floor(turn / fan_step) sectors, and enough that it is spaced
      // no wider than the longer of the corner's two edges: the unstructured zone meets the
      // ring's outer row, and edges there much longer than the sampling around them cost it its
      // 30 degrees. The corner has about `base` sectors, as many as fit fan_step; they halve D
      // times on the way out (a row per halving, from row 1 to row k-1), so the corner gets
      // ceil(outer / 2^D) of them, between base and 2 base unless the layers are too few.
      const double edge = std::max(dist(inner[size_t((i + n - 1) % n)], inner[size_t(i)]), dist(inner[size_t(i)], inner[size_t((i + 1) % n)]));
      const int base = std::max(2, int(std::floor(std::abs(t) / step + 1e-9)));
      const int wanted = std::max(base, int(std::ceil(std::abs(t) * d.back() / edge - 1e-9)));
      int halvings = 0;
      while (halvings < std::min(k - 1, 20) && base * (2 << halvings) <= wanted) ++halvings;
      const int corner_sectors = (wanted + (1 << halvings) - 1) >> halvings;
      const std::vector<int> rows = halving_rows(d, std::abs(t) / corner_sectors, halvings);
      std::vector<std::pair<double, int>> fan_columns;  // (fraction of the turn, rows shared)
      for (int s = 0; s <= corner_sectors; ++s) fan_columns.emplace_back(double(s) / corner_sectors, s == 0 ? 0 : 1);
      for (int b : rows) {
        std::vector<std::pair<double, int>> next;
        for (size_t s = 0; s + 1 < fan_columns.size(); ++s)
          next.push_back(fan_columns[s]), next.emplace_back(0.5 * (fan_columns[s].first + fan_columns[s + 1].first), b + 1);
        next.push_back(fan_columns.back());
        fan_columns = std::move(next);
      }
      for (const auto& [fraction, shared] : fan_columns) add(rotate(edge_normal[size_t((i + n - 1) % n)], t * fraction), shared);
    } else {
      add(dir[size_t(i)], 0);
    }
  }
  // Scale: the first node's distance to the (local) inner polyline is d_1. It is d_1 at scale 1
  // when the column lies in the corner's normal wedge (convex points, fans) and grows up to the
  // miter factor where the column leans over an edge; bisection between the two.
  const int reach = std::min(n / 2, 8);
  for (int col = 0; col < c.columns(); ++col) {
    const int i = c.point[size_t(col)];
    const Vec2 p = c.base[size_t(col)], u = c.direction[size_t(col)];
    const double d1 = c.heights[size_t(col)][1];
    auto height = [&](double s) { return local_distance(inner, i, reach, p + s * d1 * u); };
    double lo = 1, hi = 1;
    if (height(1) < d1 * (1 - 1e-12)) {
      const double lean = std::min(dot2(u, edge_normal[size_t((i + n - 1) % n)]), dot2(u, edge_normal[size_t(i)]));
      hi = 1.0 / std::max(lean, 0.25);
      if (height(hi) < d1) lo = hi;
      for (int it = 0; it < 60 && hi - lo > 1e-13; ++it) {
        const double mid = 0.5 * (lo + hi);
        (height(mid) < d1 ? lo : hi) = mid;
      }
    }
    c.scale.push_back(hi);
  }
  return c;
}

StructuredGrid build_grid(const NormalColumns& columns) {
  StructuredGrid g;
  g.ni = columns.columns();
  g.nk = int(columns.heights.front().size()) - 1;
  g.periodic = true;
  g.inner_orientation = columns.orientation;
  g.column_point = columns.point;
  g.shared_rows = columns.shared;
  g.nodes.resize(size_t(g.ni) * size_t(g.nk + 1));
  for (int j = 0; j <= g.nk; ++j)
    for (int i = 0; i < g.ni; ++i) g.nodes[size_t(g.index(i, j))] = j == 0 ? columns.base[size_t(i)] : columns.node(i, j);
  return g;
}

}  // namespace hymesh
