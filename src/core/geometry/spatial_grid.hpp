// A uniform bucket grid over a box, the spatial index of the advancing front (paper §3.2): it
// answers "the nearest point within r", "the nearest boundary segment within r" and "is this
// point inside the boundary" in time independent of the number of points.
//  - Points are added one at a time (the generated points) and kept in insertion order. Each cell
//    is the root of a bucket quadtree: a leaf holds a singly linked list of at most 8 points
//    (head per node, next per point) and splits into four when it overflows. A graded mesh puts
//    thousands of points into one cell of a grid sized by the mean spacing (an airfoil's edges
//    are 100 times finer than the far field); the quadtree keeps a query at a few dozen points
//    wherever it is. The whole structure is a few flat vectors (cheap to copy for checkpoints).
//    A border cell's outer sides are open (a point beyond the box is clamped into it), so the
//    box pruning stays exact for points anywhere.
//  - Boundary segments are given once; every cell lists the segments passing through it
//    (compressed rows). With them each cell centre is classified inside/outside by an even-odd
//    scanline; a query point then needs only the parity of the boundary crossings between it
//    and its own cell centre (exact predicates), with an exact ray-casting fallback for the
//    rare degenerate configurations. The static part is shared between copies.
#pragma once
#include "geometry/vec.hpp"
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

namespace hymesh {

struct GridSegment {
  Vec2 a, b;
};

// The answer to a "nearest within r" query: index < 0 when nothing is strictly closer than r.
struct GridHit {
  std::int64_t index = -1;
  double distance = 0;
  bool found() const { return index >= 0; }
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
  const std::vector<Vec2>& points() const { return points_; }
  // The point nearest to p with distance < r (ties: smallest index).
  GridHit nearest_point_within(Vec2 p, double r) const;
  // Calls f(index, distance) for every point with distance < r (in no particular order).
  template <class F>
  void for_each_point_within(Vec2 p, double r, F&& f) const {
    if (!(r > 0) || points_.empty()) return;
    const double r2 = r * r;
    visit_nodes_within(p, r, [&](const PointNode& node) {
      for (std::int32_t i = node.head; i >= 0; i = next_[std::size_t(i)]) {
        Vec2 d = points_[std::size_t(i)] - p;
        double d2 = dot2(d, d);
        if (d2 < r2) f(std::uint32_t(i), std::sqrt(d2));
      }
      return r2;
    });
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

  int column_of(double x) const;
  int row_of(double y) const;
  std::size_t cell_index(int ix, int iy) const { return std::size_t(iy) * std::size_t(nx_) + std::size_t(ix); }
  Vec2 cell_centre(int ix, int iy) const;
  void classify_cell_centres(Boundary& b) const;

  Vec2 origin_{0, 0};
  double cell_ = 1;
  int nx_ = 0, ny_ = 0;
  // A quadtree node: a leaf (first_child < 0) lists its points from head through next_.
  struct PointNode {
    std::int32_t first_child = -1;  // the four children are consecutive: SW, SE, NW, NE
    std::int32_t head = -1;
    std::int32_t count = 0;
  };
  static constexpr std::int32_t kLeafCapacity = 8;
  static constexpr int kMaxDepth = 24;  // below cell / 2^24 points stay in one leaf (duplicates)
  struct NodeBox {
    std::int32_t node;
    std::uint8_t open;  // bits: 1 left, 2 right, 4 bottom, 8 top side open (border cells)
    std::uint8_t depth;
    double x0, y0, size;
  };
  static double box_distance2(Vec2 p, const NodeBox& b);
  // Calls leaf(node) for every leaf whose box is nearer to p than the bound leaf() returns
  // (squared; it starts at r * r and may shrink as the caller finds points).
  template <class Leaf>
  void visit_nodes_within(Vec2 p, double r, Leaf&& leaf) const {
    double bound2 = r * r;
    int ix0 = column_of(p.x - r), ix1 = column_of(p.x + r);
    int iy0 = row_of(p.y - r), iy1 = row_of(p.y + r);
    NodeBox stack[4 * kMaxDepth + 8];
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix) {
        std::int32_t root = head_[cell_index(ix, iy)];
        if (root < 0) continue;
        int top = 0;
        stack[top++] = root_box(ix, iy, root);
        while (top > 0) {
          const NodeBox b = stack[--top];
          if (box_distance2(p, b) > bound2) continue;
          const PointNode& node = nodes_[std::size_t(b.node)];
          if (node.first_child < 0) {
            bound2 = std::min(bound2, leaf(node));
            continue;
          }
          for (int q = 0; q < 4; ++q) stack[top++] = child_box(b, node.first_child, q);
        }
      }
  }
  NodeBox root_box(int ix, int iy, std::int32_t root) const;
  static NodeBox child_box(const NodeBox& b, std::int32_t first_child, int quadrant);
  void split(const NodeBox& b);
  std::vector<Vec2> points_;
  std::vector<std::int32_t> head_;  // per cell: its quadtree's root node, -1 if none
  std::vector<PointNode> nodes_;
  std::vector<std::int32_t> next_;  // per point: the next point of the same leaf, -1 at the end
  std::shared_ptr<const Boundary> boundary_;  // immutable once built, shared by copies
};

}  // namespace hymesh
