// A uniform bucket grid over a box, the spatial index of the advancing front (paper §3.2): it
// answers "the nearest point within r", "the nearest boundary segment within r" and "is this
// point inside the boundary" in time independent of the number of points.
//  - Points are added one at a time (the generated points) and kept in insertion order, in a
//    PointQuadtree (geometry/point_quadtree.hpp) over the same cells: each cell is the root of a
//    bucket quadtree with leaves of at most 8 points. A graded mesh puts thousands of points
//    into one cell of a grid sized by the mean spacing (an airfoil's edges are 100 times finer
//    than the far field); the quadtree keeps a query at a few dozen points wherever it is.
//  - Boundary segments are given once; every cell lists the segments passing through it
//    (compressed rows). With them each cell centre is classified inside/outside by an even-odd
//    scanline; a query point then needs only the parity of the boundary crossings between it
//    and its own cell centre (exact predicates), with an exact ray-casting fallback for the
//    rare degenerate configurations. The static part is shared between copies.
#pragma once
#include "geometry/point_quadtree.hpp"
#include "geometry/vec.hpp"
#include <cstdint>
#include <memory>
#include <vector>

namespace hymesh {

struct GridSegment {
  Vec2 a, b;
};

class SpatialGrid {
 public:
  SpatialGrid() = default;
  // Cells of side `cell_size` covering `box` (queries outside the box are answered correctly,
  // they are clamped to the border cells). The side is enlarged when the cell count would
  // exceed `max_cells`.
  SpatialGrid(const BBox& box, double cell_size, std::size_t max_cells = std::size_t{1} << 24);

  double cell_size() const { return cell_; }
  int columns() const { return nx_; }
  int rows() const { return ny_; }

  // ---- points ----
  std::uint32_t add_point(Vec2 p);  // returns its index (insertion order)
  const std::vector<Vec2>& points() const { return points_.points(); }
  // The point nearest to p with distance < r (ties: smallest index).
  GridHit nearest_point_within(Vec2 p, double r) const { return points_.nearest_within(p, r); }
  // Calls f(index, distance) for every point with distance < r (in no particular order).
  template <class F>
  void for_each_point_within(Vec2 p, double r, F&& f) const {
    points_.for_each_within(p, r, f);
  }
  // ---- boundary segments (set once; replaces earlier ones) ----
  void set_boundary(std::vector<GridSegment> segments);
  const std::vector<GridSegment>& boundary() const;
  // The boundary segment nearest to p with distance < r (ties: smallest index).
  GridHit nearest_segment_within(Vec2 p, double r) const;
  // Even-odd inside test against all boundary segments (false for points on the boundary).
  bool inside(Vec2 p) const;
  // The same test by casting a ray over every segment: the exact reference, O(segments).
  bool inside_by_ray_casting(Vec2 p) const;

 private:
  struct Boundary {
    std::vector<GridSegment> segments;
    std::vector<std::uint32_t> cell_begin;  // ncells + 1 offsets into segment_ids
    std::vector<std::uint32_t> segment_ids;
    std::vector<std::uint8_t> centre_state;  // CellState per cell
  };
  enum CellState : std::uint8_t { kOutside = 0, kInside = 1, kUnknown = 2 };

  int column_of(double x) const { return points_.column_of(x); }
  int row_of(double y) const { return points_.row_of(y); }
  std::size_t cell_index(int ix, int iy) const { return std::size_t(iy) * std::size_t(nx_) + std::size_t(ix); }
  std::size_t cell_count() const { return std::size_t(nx_) * std::size_t(ny_); }
  Vec2 cell_centre(int ix, int iy) const;
  void classify_cell_centres(Boundary& b) const;

  Vec2 origin_{0, 0};
  double cell_ = 1;
  int nx_ = 0, ny_ = 0;
  static constexpr int kLeafCapacity = 8;
  static constexpr int kMaxDepth = 24;  // below cell / 2^24 points stay in one leaf (duplicates)
  PointQuadtree points_;  // its root cells are the grid's cells
  std::shared_ptr<const Boundary> boundary_;  // immutable once built, shared by copies
};

}  // namespace hymesh
