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
  const double per_area = 4.0 / std::sqrt(3.0);
  auto add_leaf = [&](const Cell& c) {
    if (!inside(c.center)) return;
    double a = 4 * c.half_w * c.half_h;
    est.area += a;
    est.elements += per_area * a / (c.h * c.h);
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
