// Element-count estimate from the density (see element_estimate.hpp): a midpoint sum of
// 4 / (sqrt(3) h^2) over a quadtree refined where h varies across a cell.
#include "sizing/element_estimate.hpp"
#include "io/input_error.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace hymesh {

namespace {

struct Cell {
  Vec2 center;
  double half_w, half_h;
  double h;  // density at the center
};

double lipschitz_constant(const DensityFunction& f) {
  double g = 0;
  for (const DensityTerm& t : f.terms)
    if (t.kind == DensityTerm::Kind::Distance) g = std::max(g, std::abs(t.growth));
  return g;
}

// The advancing front grows its triangles by at most 30 % a row, a row being sqrt(3)/2 of a
// side high (the gradation limit of front/advancing_front.hpp, step 2): away from the boundary, where
// the front starts, h rises at most 0.3/0.866 per unit distance. A term whose sources are on the
// boundary (loops, or points such as a leading edge) and that grows faster is estimated at that
// rate, or the estimate would fall short by up to 3x. A term about interior points is left as
// it is: the front shrinks towards those at h's own rate.
constexpr double kFrontGrowthLimit = 0.3 / 0.86602540378443864676;

double distance_to_polygons(const std::vector<std::vector<Vec2>>& polygons, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& poly : polygons)
    for (std::size_t i = 0; i < poly.size(); ++i)
      best = std::min(best, point_segment_distance(p, poly[i], poly[(i + 1) % poly.size()]));
  return best;
}

DensityFunction as_graded_by_front(const DensityFunction& f, const std::vector<std::vector<Vec2>>& polygons,
                                   double tolerance) {
  DensityFunction g = f;
  for (DensityTerm& t : g.terms) {
    if (t.kind != DensityTerm::Kind::Distance) continue;
    bool on_boundary = true;
    for (Vec2 p : t.points) on_boundary = on_boundary && distance_to_polygons(polygons, p) <= tolerance;
    if (on_boundary) t.growth = std::min(t.growth, kFrontGrowthLimit);
  }
  return g;
}

// The points the boundary sampler puts on one loop: ∫ ds / h along its polygon (at least one
// per curve), a midpoint sum over pieces of each edge, a piece halved while h could change by
// more than a quarter of its value along it. `evaluations` counts against max_evaluations; once
// spent, the remaining pieces are not refined further.
double loop_points(const Loop& loop, const std::vector<Vec2>& poly, const DensityFunction& h, double lipschitz,
                   std::size_t& evaluations, std::size_t max_evaluations) {
  double points = 0;
  std::vector<std::pair<Vec2, Vec2>> pieces;
  for (std::size_t i = 0; i < poly.size(); ++i) pieces.push_back({poly[i], poly[(i + 1) % poly.size()]});
  for (int depth = 0; !pieces.empty(); ++depth) {
    std::vector<std::pair<Vec2, Vec2>> split;
    for (const auto& [a, b] : pieces) {
      const Vec2 mid{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
      const double length = norm(b - a), at_mid = h(mid);
      ++evaluations;
      if (depth < 40 && evaluations < max_evaluations && lipschitz * 0.5 * length > 0.25 * at_mid) {
        split.push_back({a, mid});
        split.push_back({mid, b});
      } else {
        points += length / at_mid;
      }
    }
    pieces.swap(split);
  }
  return std::max(points, double(loop.curves.size()));
}

}  // namespace

ElementEstimate estimate_elements(const Domain& d, std::size_t max_evaluations) {
  ElementEstimate est;
  std::vector<std::vector<Vec2>> polygons;
  for (const Loop& l : d.loops)
    if (l.kind != LoopKind::Interior) polygons.push_back(loop_polygon(l, 16));
  auto inside = [&](Vec2 p) {
    bool in = false;  // even-odd over the outer loop and the holes
    for (const auto& poly : polygons) in ^= point_in_polygon(poly, p);
    return in;
  };
  const BBox box = d.bounds();
  const double width = box.hi.x - box.lo.x, height = box.hi.y - box.lo.y;
  if (!(width > 0) || !(height > 0)) return est;
  const DensityFunction density = as_graded_by_front(d.density, polygons, 1e-3 * box.diagonal());
  const double lipschitz = lipschitz_constant(density);
  // About 32 cells along the longer side, fitted to the box exactly.
  const int base = 32;
  const int nx = std::max(1, int(std::lround(base * std::min(1.0, width / height))));
  const int ny = std::max(1, int(std::lround(base * std::min(1.0, height / width))));
  const double cw = width / nx, ch = height / ny;

  std::vector<Cell> level, next;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      Vec2 c{box.lo.x + (i + 0.5) * cw, box.lo.y + (j + 0.5) * ch};
      level.push_back({c, 0.5 * cw, 0.5 * ch, density(c)});
    }
  est.evaluations = level.size();
  // Triangles, the other bound: a triangulation of n boundary points has at least n - 2.
  std::vector<double> points(d.loops.size());
  const double raw_lipschitz = lipschitz_constant(d.density);
  std::size_t boundary_evaluations = 0;  // a budget of its own: the area's refinement is unchanged
  for (std::size_t l = 0; l < d.loops.size(); ++l) {
    points[l] = loop_points(d.loops[l], loop_polygon(d.loops[l], 16), d.density, raw_lipschitz, boundary_evaluations,
                            max_evaluations);
    est.boundary_points += points[l];
  }
  // A ring has `layers` rows of as many columns as its loops have points (the more of the two).
  for (const ZoneSpec& z : d.zones) {
    if (z.inner_loop < 0 || std::size_t(z.inner_loop) >= points.size()) continue;
    const double inner = points[std::size_t(z.inner_loop)];
    const double outer = z.outer_loop >= 0 && std::size_t(z.outer_loop) < points.size() ? points[std::size_t(z.outer_loop)] : inner;
    est.ring_quads += double(std::max(z.layers, 0)) * (inner + outer);
  }
  const double per_area = 4.0 / std::sqrt(3.0);
  auto add_leaf = [&](const Cell& c) {
    if (!inside(c.center)) return;
    double a = 4 * c.half_w * c.half_h;
    est.area += a;
    est.area_elements += per_area * a / (c.h * c.h);
  };
  const int max_depth = 40;
  for (int depth = 0; !level.empty(); ++depth) {
    std::vector<const Cell*> split;
    for (const Cell& c : level) {
      double half_diagonal = std::hypot(c.half_w, c.half_h);
      if (depth < max_depth && lipschitz * half_diagonal > 0.25 * c.h) split.push_back(&c);
      else add_leaf(c);
    }
    // The budget is spent a whole level at a time, so the result does not depend on cell order.
    if (est.evaluations + 4 * split.size() > max_evaluations) {
      for (const Cell* c : split) add_leaf(*c);
      break;
    }
    next.clear();
    for (const Cell* c : split)
      for (int k = 0; k < 4; ++k) {
        double hw = 0.5 * c->half_w, hh = 0.5 * c->half_h;
        Vec2 p{c->center.x + (k & 1 ? hw : -hw), c->center.y + (k & 2 ? hh : -hh)};
        next.push_back({p, hw, hh, density(p)});
      }
    est.evaluations += next.size();
    level.swap(next);
  }
  est.evaluations += boundary_evaluations;
  est.elements = est.area_elements + est.boundary_points + est.ring_quads;
  return est;
}

ElementEstimate enforce_element_budget(const Domain& d, double max_elements) {
  ElementEstimate est = estimate_elements(d);
  if (est.elements > max_elements) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "density: asks for about %.3g elements, more than the limit of %.3g "
                  "(use a larger h, or raise --max-elements)",
                  est.elements, max_elements);
    throw InputError(d.source_file + ": " + buf);
  }
  return est;
}

}  // namespace hymesh
