// Uniform bucket grid: nearest point / nearest segment within a radius, even-odd inside test
// (see spatial_grid.hpp for the layout and the inside-test scheme).
#include "geometry/spatial_grid.hpp"
#include "geometry/predicates.hpp"
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace hymesh {

namespace {

double point_segment_distance_squared(Vec2 p, Vec2 a, Vec2 b) {
  Vec2 d = segment_foot_vector(p, a, b);
  return dot2(d, d);
}

// p lies in the closed axis-aligned box spanned by a and b.
bool in_span(Vec2 p, Vec2 a, Vec2 b) {
  return p.x >= std::min(a.x, b.x) && p.x <= std::max(a.x, b.x) && p.y >= std::min(a.y, b.y) &&
         p.y <= std::max(a.y, b.y);
}

}  // namespace

SpatialGrid::SpatialGrid(const BBox& box, double cell_size, std::size_t max_cells) {
  BBox b = box;
  if (b.empty()) b.add(Vec2{0, 0});
  Vec2 size = b.size();
  double extent = std::max({size.x, size.y, 1e-300});
  if (!(cell_size > 0) || !std::isfinite(cell_size)) cell_size = extent;
  max_cells = std::max<std::size_t>(max_cells, 1);
  for (;;) {
    double cols = std::max(1.0, std::ceil(size.x / cell_size));
    double rows = std::max(1.0, std::ceil(size.y / cell_size));
    if (cols * rows <= double(max_cells)) {
      nx_ = int(cols), ny_ = int(rows);
      break;
    }
    cell_size *= std::sqrt(cols * rows / double(max_cells)) * 1.0001;
  }
  origin_ = b.lo;
  cell_ = cell_size;
  points_ = PointQuadtree(origin_, Vec2{cell_, cell_}, nx_, ny_, kLeafCapacity, kMaxDepth);
}

Vec2 SpatialGrid::cell_centre(int ix, int iy) const {
  return origin_ + cell_ * Vec2{ix + 0.5, iy + 0.5};
}

std::uint32_t SpatialGrid::add_point(Vec2 p) {
  if (nx_ == 0) throw std::logic_error("SpatialGrid::add_point on a default-constructed grid");
  return points_.insert(p);
}

const std::vector<GridSegment>& SpatialGrid::boundary() const {
  static const std::vector<GridSegment> none;
  return boundary_ ? boundary_->segments : none;
}

void SpatialGrid::set_boundary(std::vector<GridSegment> segments) {
  if (nx_ == 0) throw std::logic_error("SpatialGrid::set_boundary on a default-constructed grid");
  auto b = std::make_shared<Boundary>();
  b->segments = std::move(segments);
  const std::size_t ncells = cell_count();
  const double eps = 1e-7 * cell_;
  const double inf = std::numeric_limits<double>::infinity();

  // Every cell a segment passes through, row by row: the segment's x-extent inside the row's
  // band (border rows and columns reach to infinity, as queries are clamped to them).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> cell_segment;  // (cell, segment)
  for (std::size_t s = 0; s < b->segments.size(); ++s) {
    const GridSegment& g = b->segments[s];
    int iy0 = row_of(std::min(g.a.y, g.b.y) - eps), iy1 = row_of(std::max(g.a.y, g.b.y) + eps);
    for (int iy = iy0; iy <= iy1; ++iy) {
      double y_lo = iy == 0 ? -inf : origin_.y + iy * cell_ - eps;
      double y_hi = iy == ny_ - 1 ? inf : origin_.y + (iy + 1) * cell_ + eps;
      double t0 = 0, t1 = 1;
      double dy = g.b.y - g.a.y;
      if (dy != 0) {
        double ta = (y_lo - g.a.y) / dy, tb = (y_hi - g.a.y) / dy;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta), t1 = std::min(t1, tb);
        if (t0 > t1) continue;
      }
      double xa = g.a.x + t0 * (g.b.x - g.a.x), xb = g.a.x + t1 * (g.b.x - g.a.x);
      int ix0 = column_of(std::min(xa, xb) - eps), ix1 = column_of(std::max(xa, xb) + eps);
      for (int ix = ix0; ix <= ix1; ++ix)
        cell_segment.emplace_back(std::uint32_t(cell_index(ix, iy)), std::uint32_t(s));
    }
  }
  std::sort(cell_segment.begin(), cell_segment.end());
  b->cell_begin.assign(ncells + 1, 0);
  for (const auto& cs : cell_segment) ++b->cell_begin[cs.first + 1];
  for (std::size_t c = 0; c < ncells; ++c) b->cell_begin[c + 1] += b->cell_begin[c];
  b->segment_ids.reserve(cell_segment.size());
  for (const auto& cs : cell_segment) b->segment_ids.push_back(cs.second);

  classify_cell_centres(*b);
  boundary_ = std::move(b);
}

// Even-odd state of every cell centre: a scanline per row through the centres, crossings by the
// half-open rule (a.y > y) != (b.y > y). A centre within rounding distance of a crossing or of a
// segment is marked unknown; points in such cells use the exact ray casting.
void SpatialGrid::classify_cell_centres(Boundary& b) const {
  const std::size_t ncells = cell_count();
  b.centre_state.assign(ncells, kOutside);
  struct Crossing {
    int row;
    double x;
    bool operator<(const Crossing& o) const { return row != o.row ? row < o.row : x < o.x; }
  };
  std::vector<Crossing> crossings;
  for (const GridSegment& g : b.segments) {
    if (g.a.y == g.b.y) continue;
    int iy0 = row_of(std::min(g.a.y, g.b.y)), iy1 = row_of(std::max(g.a.y, g.b.y));
    for (int iy = iy0; iy <= iy1; ++iy) {
      double yc = origin_.y + (iy + 0.5) * cell_;
      if ((g.a.y > yc) == (g.b.y > yc)) continue;
      double x = g.a.x + (yc - g.a.y) * (g.b.x - g.a.x) / (g.b.y - g.a.y);
      crossings.push_back({iy, x});
    }
  }
  std::sort(crossings.begin(), crossings.end());
  std::size_t row_begin = 0;
  for (int iy = 0; iy < ny_; ++iy) {
    std::size_t row_end = row_begin;
    while (row_end < crossings.size() && crossings[row_end].row == iy) ++row_end;
    std::size_t m = row_begin;  // first crossing of this row at or right of the centre
    for (int ix = 0; ix < nx_; ++ix) {
      double xc = origin_.x + (ix + 0.5) * cell_;
      double tol = 1e-9 * (cell_ + std::abs(xc));
      while (m < row_end && crossings[m].x < xc) ++m;
      bool near = (m > row_begin && crossings[m - 1].x > xc - tol) || (m < row_end && crossings[m].x < xc + tol);
      bool inside = ((m - row_begin) & 1) != 0;
      b.centre_state[cell_index(ix, iy)] = near ? kUnknown : (inside ? kInside : kOutside);
    }
    row_begin = row_end;
  }
  // Centres lying (nearly) on a segment, e.g. on a horizontal one the scanline ignores.
  for (int iy = 0; iy < ny_; ++iy)
    for (int ix = 0; ix < nx_; ++ix) {
      std::size_t c = cell_index(ix, iy);
      Vec2 centre = cell_centre(ix, iy);
      double tol = 1e-9 * (cell_ + std::abs(centre.x) + std::abs(centre.y));
      for (std::uint32_t j = b.cell_begin[c]; j < b.cell_begin[c + 1]; ++j) {
        const GridSegment& g = b.segments[b.segment_ids[j]];
        if (point_segment_distance_squared(centre, g.a, g.b) <= tol * tol) b.centre_state[c] = kUnknown;
      }
    }
}

GridHit SpatialGrid::nearest_segment_within(Vec2 p, double r) const {
  GridHit hit;
  if (!(r > 0) || !boundary_) return hit;
  const Boundary& b = *boundary_;
  double best = r * r;
  int ix0 = column_of(p.x - r), ix1 = column_of(p.x + r);
  int iy0 = row_of(p.y - r), iy1 = row_of(p.y + r);
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix) {
      std::size_t c = cell_index(ix, iy);
      for (std::uint32_t j = b.cell_begin[c]; j < b.cell_begin[c + 1]; ++j) {
        std::uint32_t s = b.segment_ids[j];
        const GridSegment& g = b.segments[s];
        double d2 = point_segment_distance_squared(p, g.a, g.b);
        if (d2 < best || (d2 == best && hit.found() && s < hit.index)) {
          best = d2;
          hit.index = s;
        }
      }
    }
  if (hit.found()) hit.distance = std::sqrt(best);
  return hit;
}

bool SpatialGrid::inside(Vec2 p) const {
  if (!boundary_ || boundary_->segments.empty() || !is_finite(p)) return false;
  const Boundary& b = *boundary_;
  int ix = column_of(p.x), iy = row_of(p.y);
  std::size_t c = cell_index(ix, iy);
  if (b.centre_state[c] == kUnknown) return inside_by_ray_casting(p);
  // The segment centre -> p stays in the cell (border cells reach to infinity and stay convex),
  // so only the segments listed in this cell can cross it.
  Vec2 centre = cell_centre(ix, iy);
  bool inside = b.centre_state[c] == kInside;
  for (std::uint32_t j = b.cell_begin[c]; j < b.cell_begin[c + 1]; ++j) {
    const GridSegment& g = b.segments[b.segment_ids[j]];
    int o_centre = orient_sign(g.a, g.b, centre), o_p = orient_sign(g.a, g.b, p);
    if (o_p == 0 && in_span(p, g.a, g.b)) return false;  // p on the boundary
    if (o_centre == 0 || o_p == 0 || o_centre == o_p) continue;
    int o_a = orient_sign(centre, p, g.a), o_b = orient_sign(centre, p, g.b);
    if (o_a == 0 || o_b == 0) return inside_by_ray_casting(p);  // passes through a vertex
    if (o_a != o_b) inside = !inside;
  }
  return inside;
}

bool SpatialGrid::inside_by_ray_casting(Vec2 p) const {
  if (!boundary_ || !is_finite(p)) return false;
  bool inside = false;
  for (const GridSegment& g : boundary_->segments) {
    int o = orient_sign(g.a, g.b, p);
    if (o == 0 && in_span(p, g.a, g.b)) return false;
    if ((g.a.y > p.y) == (g.b.y > p.y)) continue;
    // The ray to +x crosses an upward segment when p is on its left, a downward one on its right.
    if ((g.b.y > g.a.y) ? o > 0 : o < 0) inside = !inside;
  }
  return inside;
}

}  // namespace hymesh
