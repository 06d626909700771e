// Closed polygons: area, inside test, the one simplicity / crossing check of every loop (domain
// loops, airfoil files, offset rings) and the offset loop of a ring (see polygon.hpp).
#include "geometry/polygon.hpp"

#include "geometry/predicates.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <tuple>

namespace hymesh {

double polygon_signed_area(const std::vector<Vec2>& poly) {
  // Relative to the first point: with absolute coordinates the terms are about |x| |y| each and
  // cancel, so a loop small against its distance from the origin (1e-8 across at (1, 1)) got an
  // area of rounding noise and could seem to run the wrong way round.
  if (poly.empty()) return 0;
  const Vec2 o = poly[0];
  double twice = 0;
  for (size_t i = 1, n = poly.size(); i + 1 < n; ++i) twice += cross(poly[i] - o, poly[i + 1] - o);
  return 0.5 * twice;
}

bool point_in_polygon(const std::vector<Vec2>& poly, Vec2 p) {
  bool inside = false;
  for (size_t i = 0, n = poly.size(), j = n - 1; i < n; j = i++) {
    Vec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

void check_polygon(const std::vector<Vec2>& pts, const char* what) {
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

namespace {

struct SweepEdge {
  double x0, x1, y0, y1;
  int loop, edge;
};

// Edges (x, s) and (s, y) share s; they overlap beyond it when x, s, y are collinear and x, y
// lie on the same side of s.
bool adjacent_overlap(Vec2 x, Vec2 s, Vec2 y) {
  return orient2d(x, s, y) == 0.0 && dot2(x - s, y - s) > 0.0;
}

// The sweep of find_first_contact over the given loops; pairs within one loop only when
// `within_loops`, pairs of different loops only when `between_loops`.
std::optional<EdgeContact> first_contact(const std::vector<const std::vector<Vec2>*>& loops,
                                         bool within_loops, bool between_loops) {
  std::vector<SweepEdge> edges;
  for (size_t l = 0; l < loops.size(); ++l) {
    const std::vector<Vec2>& p = *loops[l];
    for (size_t i = 0; i < p.size(); ++i) {
      const Vec2 a = p[i], b = p[(i + 1) % p.size()];
      edges.push_back({std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.y, b.y), std::max(a.y, b.y),
                       int(l), int(i)});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const SweepEdge& s, const SweepEdge& t) {
    return std::tie(s.x0, s.loop, s.edge) < std::tie(t.x0, t.loop, t.edge);
  });
  auto point = [&](int l, int i) {
    const std::vector<Vec2>& p = *loops[size_t(l)];
    const int n = int(p.size());
    return p[size_t(((i % n) + n) % n)];
  };
  std::optional<EdgeContact> best;
  for (size_t s = 0; s < edges.size(); ++s) {
    for (size_t t = s + 1; t < edges.size() && edges[t].x0 <= edges[s].x1; ++t) {
      const SweepEdge *e = &edges[s], *f = &edges[t];
      if (f->y0 > e->y1 || f->y1 < e->y0) continue;
      if (std::tie(f->loop, f->edge) < std::tie(e->loop, e->edge)) std::swap(e, f);
      EdgeContact c{e->loop, e->edge, f->loop, f->edge, false};
      if (best && std::tie(best->loop_a, best->edge_a, best->loop_b, best->edge_b) <
                      std::tie(c.loop_a, c.edge_a, c.loop_b, c.edge_b))
        continue;
      bool hit = false;
      if (c.loop_a == c.loop_b) {
        if (!within_loops) continue;
        const int n = int(loops[size_t(c.loop_a)]->size()), a = c.edge_a, b = c.edge_b;
        if (n < 3) continue;
        if (b == a + 1) {
          hit = c.adjacent = adjacent_overlap(point(c.loop_a, a), point(c.loop_a, b), point(c.loop_a, b + 1));
        } else if (a == 0 && b == n - 1) {
          hit = c.adjacent = adjacent_overlap(point(c.loop_a, 1), point(c.loop_a, 0), point(c.loop_a, n - 1));
        } else {
          hit = segments_intersect(point(c.loop_a, a), point(c.loop_a, a + 1), point(c.loop_a, b), point(c.loop_a, b + 1));
        }
      } else {
        if (!between_loops) continue;
        hit = segments_intersect(point(c.loop_a, c.edge_a), point(c.loop_a, c.edge_a + 1),
                                 point(c.loop_b, c.edge_b), point(c.loop_b, c.edge_b + 1));
      }
      if (hit) best = c;
    }
  }
  return best;
}

}  // namespace

std::optional<EdgeContact> find_first_contact(const std::vector<std::vector<Vec2>>& loops) {
  std::vector<const std::vector<Vec2>*> list;
  for (const auto& l : loops) list.push_back(&l);
  return first_contact(list, true, true);
}

std::optional<LoopCrossing> find_self_intersection(const std::vector<Vec2>& loop) {
  if (loop.size() < 3) return std::nullopt;
  const auto c = first_contact({&loop}, true, false);
  if (!c) return std::nullopt;
  return LoopCrossing{c->edge_a, c->edge_b};
}

std::optional<LoopCrossing> find_loop_crossing(const std::vector<Vec2>& a,
                                               const std::vector<Vec2>& b) {
  const auto c = first_contact({&a, &b}, false, true);
  if (!c) return std::nullopt;
  return LoopCrossing{c->edge_a, c->edge_b};
}

OffsetLoop offset_loop(const std::vector<Vec2>& inner, double distance, int smoothing_passes) {
  check_polygon(inner, "inner");
  if (!(distance > 0.0)) throw std::invalid_argument("offset distance must be positive");
  if (smoothing_passes < 0) throw std::invalid_argument("smoothing passes must be >= 0");
  const size_t n = inner.size();
  const double orientation = polygon_signed_area(inner) >= 0 ? 1.0 : -1.0;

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
