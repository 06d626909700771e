// The density field of a domain over a background triangulation of it (see density_field.hpp).
// 1. Each boundary loop (outer and holes) flattened within 0.02 rad a piece.
// 2. A quadtree over the square on the domain's box, split level by level where a cell is wider
//    than cell_per_h h(centre); its cells' corners inside the domain and clear of the boundary by
//    a third of their cell are the interior points.
// 3. Delaunay insertion of the boundary points then the interior points, every boundary edge
//    recovered, the outside and the holes removed.
// 4. h at every vertex.
#include "sizing/density_field.hpp"

#include "geometry/polygon.hpp"
#include "mesh/delaunay.hpp"
#include "scene/field.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

namespace hymesh {

namespace {

struct Cell {
  int level;
  std::int64_t ix, iy;
};

}  // namespace

SceneField density_field(const Domain& d, const DensityFieldOptions& options) {
  // 1. The boundary polygons.
  std::vector<std::vector<Vec2>> loops;
  for (const Loop& loop : d.loops) {
    if (loop.kind == LoopKind::Interior) continue;
    std::vector<Vec2> poly;
    for (const Curve& c : loop.curves) {
      const std::vector<Vec2> pts = flatten(c, 16, 0.02);
      for (std::size_t k = 0; k + 1 < pts.size(); ++k)  // the end is the next curve's start
        if (poly.empty() || !(pts[k] == poly.back())) poly.push_back(pts[k]);
    }
    while (poly.size() > 1 && poly.back() == poly.front()) poly.pop_back();
    if (poly.size() >= 3) loops.push_back(std::move(poly));
  }
  const int outer = [&] {
    int k = 0;
    for (const Loop& loop : d.loops) {
      if (loop.kind == LoopKind::Interior) continue;
      if (loop.kind == LoopKind::Outer) return k;
      ++k;
    }
    return 0;
  }();
  SceneField field;
  field.title = "h(x, y)";
  if (loops.empty()) return field;

  BBox box;
  for (Vec2 p : loops[size_t(outer)]) box.add(p);
  const double side = std::max(box.size().x, box.size().y);
  const PolygonSet polygons(loops);
  auto inside = [&](Vec2 p) {
    const std::vector<int> in = polygons.containing(p);
    return std::find(in.begin(), in.end(), outer) != in.end() && in.size() == 1;
  };
  DensityTerm boundary;  // only for its distance to the boundary edges
  boundary.kind = DensityTerm::Kind::Distance;
  for (const auto& poly : loops)
    for (std::size_t k = 0; k < poly.size(); ++k) boundary.segments.emplace_back(poly[k], poly[(k + 1) % poly.size()]);

  // 2. The quadtree, level by level.
  const int top = std::max(options.max_depth, options.min_depth);
  std::vector<Cell> leaves, level{{0, 0, 0}};
  auto cell_size = [&](int lvl) { return side / std::ldexp(1.0, lvl); };
  while (!level.empty()) {
    std::vector<Cell> next;
    for (const Cell& c : level) {
      const double s = cell_size(c.level);
      const Vec2 lo{box.lo.x + double(c.ix) * s, box.lo.y + double(c.iy) * s};
      if (lo.x > box.hi.x || lo.y > box.hi.y) continue;  // beyond the box (the square's extra part)
      const Vec2 centre = lo + Vec2{0.5 * s, 0.5 * s};
      const bool split = c.level < top && (c.level < options.min_depth || s > options.cell_per_h * d.density(centre));
      if (split && leaves.size() + next.size() + 4 * level.size() <= options.max_cells) {
        for (int k = 0; k < 4; ++k) next.push_back({c.level + 1, 2 * c.ix + (k & 1), 2 * c.iy + (k >> 1)});
      } else {
        leaves.push_back(c);
      }
    }
    level = std::move(next);
  }

  // The cells' corners, each once, with the smallest cell it is a corner of.
  std::vector<Vec2> points;
  for (const auto& poly : loops) points.insert(points.end(), poly.begin(), poly.end());
  std::map<std::pair<std::int64_t, std::int64_t>, std::size_t> corner_index;
  std::vector<std::pair<Vec2, double>> corners;
  for (const Cell& c : leaves) {
    const int shift = top - c.level;
    for (int k = 0; k < 4; ++k) {
      const std::int64_t X = (c.ix + (k & 1)) << shift, Y = (c.iy + (k >> 1)) << shift;
      const double s = cell_size(c.level);
      auto [it, fresh] = corner_index.try_emplace({X, Y}, corners.size());
      if (fresh) {
        const double unit = cell_size(top);
        corners.push_back({{box.lo.x + double(X) * unit, box.lo.y + double(Y) * unit}, s});
      } else {
        corners[it->second].second = std::min(corners[it->second].second, s);
      }
    }
  }
  for (const auto& [p, s] : corners)
    if (inside(p) && boundary.distance_to_sources(p) > s / 3) points.push_back(p);

  // 3. The constrained Delaunay triangulation of the domain.
  Triangulation tri(points);
  tri.set_batch(true);
  std::vector<int> order(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) order[k] = int(k);
  tri.insert_all(order);
  bool recovered = true;
  std::size_t first = 0;
  for (const auto& poly : loops) {
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const int a = int(first + k), b = int(first + (k + 1) % poly.size());
      if (tri.recover_edge(a, b).status != RecoverStatus::Recovered) recovered = false;
    }
    first += poly.size();
  }
  std::vector<Tri> tris;
  if (recovered) {
    tri.remove_outside();
    tris = tri.triangles();
  } else {
    // A boundary edge the flips could not make (loops closer than their flattening): keep the
    // triangles whose centroid is in the domain.
    for (const Tri& t : tri.triangles()) {
      const auto& P = tri.points();
      const Vec2 c = (P[size_t(t.v[0])] + P[size_t(t.v[1])] + P[size_t(t.v[2])]) / 3.0;
      if (inside(c)) tris.push_back(t);
    }
  }

  // 4. The vertices used, numbered in order of first use, with h.
  std::unordered_map<int, std::uint32_t> renumber;
  for (const Tri& t : tris) {
    std::array<std::uint32_t, 3> v{};
    for (int k = 0; k < 3; ++k) {
      auto [it, fresh] = renumber.try_emplace(t.v[size_t(k)], std::uint32_t(field.points.size()));
      if (fresh) {
        const Vec2 p = tri.points()[size_t(t.v[size_t(k)])];
        field.points.push_back(p);
        field.values.push_back(d.density(p));
      }
      v[size_t(k)] = it->second;
    }
    field.triangles.push_back(v);
  }
  if (!field.values.empty()) {
    field.lo = *std::min_element(field.values.begin(), field.values.end());
    field.hi = *std::max_element(field.values.begin(), field.values.end());
  }
  field.log_scale = wants_log_scale(field.lo, field.hi);
  return field;
}

}  // namespace hymesh
