// The point quadtree of the mesher (paper §3.2): the one spatial index of points, used by the
// advancing front's spatial grid (the nearest point within a radius, the candidates for closing
// a triangle) and by Lo's Delaunay advancing front (leaves nearest to an edge first, the leaves a
// front edge's box meets).
//  - The top level is a uniform array of root cells (one cell for a plain quadtree); each cell
//    that received a point is the root of a bucket quadtree. A leaf holds a singly linked list of
//    its points (head per node, next per point); it splits into four quadrants at its box centre
//    when it holds more than the leaf capacity, again in any quadrant still above it, down to a
//    depth limit (coincident points stay together). Graded point sets (an airfoil's edges 100
//    times finer than the far field) so cost the same per query as uniform ones.
//  - Points are numbered in insertion order; removing one takes it out of the tree (queries no
//    longer see it) and keeps its number and coordinates in points().
//  - Boxes are not stored: a traversal derives them from the root cell, children sharing their
//    parent's centre lines exactly, so within a cell a box holds exactly the points its node was
//    given. A border cell's outer sides are open (points beyond the cells go to the border
//    cells), so box pruning holds for points anywhere.
//  - Every node counts the points of its subtree; searches skip empty subtrees.
// The whole structure is a few flat vectors (cheap to copy for checkpoints).
#pragma once
#include "geometry/vec.hpp"
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace hymesh {

// The answer to a "nearest within r" query: index < 0 when nothing is strictly closer than r.
struct GridHit {
  std::int64_t index = -1;
  double distance = 0;
  bool found() const { return index >= 0; }
};

class PointQuadtree {
 public:
  // Depth limit of any tree (the traversal stacks are sized by it).
  static constexpr int kDepthLimit = 48;

  // The box of a node during a traversal.
  struct NodeBox {
    std::int32_t node;
    std::uint8_t open;  // bits: 1 left, 2 right, 4 bottom, 8 top side open (border cells)
    std::uint8_t depth;
    double x0, y0, x1, y1;
  };
  // An entry of visit_leaves_nearest_first's heap (the caller keeps the vector, as scratch).
  struct QueuedNode {
    double distance2;
    NodeBox box;
  };

  PointQuadtree() = default;
  // columns x rows root cells of size cell.x by cell.y, the first with its lower left corner at
  // origin; leaves split above leaf_capacity points, at most max_depth levels below a cell.
  PointQuadtree(Vec2 origin, Vec2 cell, int columns, int rows, int leaf_capacity, int max_depth);

  int columns() const { return nx_; }
  int rows() const { return ny_; }
  // The cell column / row of a coordinate (clamped to the border cells; NaN gives 0).
  int column_of(double x) const;
  int row_of(double y) const;

  // ---- points ----
  std::uint32_t insert(Vec2 p);  // returns its index (insertion order)
  // Takes point i out of the tree; false when it was not in it (removed before).
  bool remove(std::uint32_t i);
  const std::vector<Vec2>& points() const { return points_; }
  std::size_t size() const { return live_; }  // points in the tree (inserted minus removed)

  // The point nearest to p with distance < r (ties: smallest index).
  GridHit nearest_within(Vec2 p, double r) const;
  // Calls f(index, distance) for every point with distance < r (in no particular order).
  template <class F>
  void for_each_within(Vec2 p, double r, F&& f) const {
    if (!(r > 0) || live_ == 0) return;
    const double r2 = r * r;
    visit_leaves_within(p, r, [&](std::int32_t leaf) {
      for_each_in_leaf(leaf, [&](std::uint32_t i, Vec2 q) {
        Vec2 d = q - p;
        double d2 = dot2(d, d);
        if (d2 < r2) f(i, std::sqrt(d2));
      });
      return r2;
    });
  }

  // ---- nodes ----
  // Node ids are stable: insertion only appends nodes, removal never merges them.
  std::size_t node_count() const { return nodes_.size(); }
  // Calls f(index, position) for the points of a leaf.
  template <class F>
  void for_each_in_leaf(std::int32_t leaf, F&& f) const {
    for (std::int32_t i = nodes_[std::size_t(leaf)].head; i >= 0; i = next_[std::size_t(i)])
      f(std::uint32_t(i), points_[std::size_t(i)]);
  }
  // Calls leaf(id) for every non-empty leaf whose box is nearer to p than the bound (squared):
  // r * r at first, then what leaf() returns. Depth first, cell by cell.
  template <class Leaf>
  void visit_leaves_within(Vec2 p, double r, Leaf&& leaf) const {
    double bound2 = r * r;
    depth_first(p.x - r, p.x + r, p.y - r, p.y + r, [&](const NodeBox& b) { return box_distance2(p, b) <= bound2; },
                [&](std::int32_t id) { bound2 = leaf(id); });
  }
  // Calls leaf(id) for the non-empty leaves in order of their box's distance to p (ties: the
  // smaller node id) until the next one is farther than the bound (squared): infinite at first,
  // then what leaf() returns. Returns the squared distance of the first leaf or node not
  // visited (infinity when none was left): every point nearer than that was seen. Starts from
  // every cell's root, so it is meant for few cells.
  template <class Leaf>
  double visit_leaves_nearest_first(Vec2 p, std::vector<QueuedNode>& heap, Leaf&& leaf) const {
    const auto later = [](const QueuedNode& u, const QueuedNode& v) {
      return u.distance2 != v.distance2 ? u.distance2 > v.distance2 : u.box.node > v.box.node;
    };
    heap.clear();
    const auto push = [&](const NodeBox& b) {
      if (nodes_[std::size_t(b.node)].count == 0) return;
      heap.push_back({box_distance2(p, b), b});
      std::push_heap(heap.begin(), heap.end(), later);
    };
    const double inf = std::numeric_limits<double>::infinity();
    for_each_root(-inf, inf, -inf, inf, push);
    double bound2 = std::numeric_limits<double>::infinity();
    while (!heap.empty()) {
      if (heap.front().distance2 > bound2) return heap.front().distance2;
      std::pop_heap(heap.begin(), heap.end(), later);
      const NodeBox b = heap.back().box;
      heap.pop_back();
      const Node& node = nodes_[std::size_t(b.node)];
      if (node.first_child < 0) bound2 = leaf(b.node);
      else
        for (int q = 0; q < 4; ++q) push(child_box(b, node.first_child, q));
    }
    return std::numeric_limits<double>::infinity();
  }
  // Calls f(id) for every leaf, empty or not, whose closed box meets `box` (in the cells the box
  // spans: a root cell is taken as met). A cell that never received a point has no leaves.
  template <class F>
  void for_each_leaf_meeting(const BBox& box, F&& f) const {
    NodeBox stack[3 * kDepthLimit + 4];
    for_each_root(box.lo.x, box.hi.x, box.lo.y, box.hi.y, [&](NodeBox b) {
      int top = 0;
      for (;;) {
        const std::int32_t first = nodes_[std::size_t(b.node)].first_child;
        if (first < 0) {
          f(b.node);
          if (top == 0) break;
          b = stack[--top];
          continue;
        }
        // The box meets this node's; a child's box adds a centre line on each axis. The
        // south-west-most child met is next, the others wait on the stack.
        const double mx = 0.5 * (b.x0 + b.x1), my = 0.5 * (b.y0 + b.y1);
        const bool west = box.lo.x <= mx, east = box.hi.x >= mx;
        const bool south = box.lo.y <= my, north = box.hi.y >= my;
        if (north && east && (west || south)) stack[top++] = child_box(b, first, 3);
        if (north && west && south) stack[top++] = child_box(b, first, 2);
        if (south && east && west) stack[top++] = child_box(b, first, 1);
        b = child_box(b, first, (south ? 0 : 2) | (west ? 0 : 1));
      }
    });
  }

 private:
  struct Node {
    std::int32_t first_child = -1;  // < 0: a leaf; else the four children SW, SE, NW, NE
    std::int32_t head = -1;         // leaf: its first point, -1 if none
    std::int32_t count = 0;         // points in the subtree
  };

  std::size_t cell_index(int ix, int iy) const { return std::size_t(iy) * std::size_t(nx_) + std::size_t(ix); }
  NodeBox root_box(int ix, int iy, std::int32_t root) const;
  static double box_distance2(Vec2 p, const NodeBox& b) {
    double dx = 0, dy = 0;
    if (!(b.open & 1) && p.x < b.x0) dx = b.x0 - p.x;
    if (!(b.open & 2) && p.x > b.x1) dx = p.x - b.x1;
    if (!(b.open & 4) && p.y < b.y0) dy = b.y0 - p.y;
    if (!(b.open & 8) && p.y > b.y1) dy = p.y - b.y1;
    return dx * dx + dy * dy;
  }
  // Quadrant of p in b: bit 0 east, bit 1 north of the centre lines.
  static int quadrant(const NodeBox& b, Vec2 p) {
    return (p.x >= 0.5 * (b.x0 + b.x1) ? 1 : 0) | (p.y >= 0.5 * (b.y0 + b.y1) ? 2 : 0);
  }
  static NodeBox child_box(const NodeBox& b, std::int32_t first_child, int quadrant) {
    const double mx = 0.5 * (b.x0 + b.x1), my = 0.5 * (b.y0 + b.y1);
    const bool east = quadrant & 1, north = quadrant & 2;
    const std::uint8_t open = std::uint8_t(b.open & ((east ? 2 : 1) | (north ? 8 : 4)));
    return {first_child + quadrant, open, std::uint8_t(b.depth + 1), east ? mx : b.x0, north ? my : b.y0,
            east ? b.x1 : mx, north ? b.y1 : my};
  }
  // Calls f(root box) for every cell spanned by [x_lo, x_hi] x [y_lo, y_hi] that has a tree.
  template <class F>
  void for_each_root(double x_lo, double x_hi, double y_lo, double y_hi, F&& f) const {
    if (roots_.empty()) return;
    const int ix0 = column_of(x_lo), ix1 = column_of(x_hi);
    const int iy0 = row_of(y_lo), iy1 = row_of(y_hi);
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix)
        if (const std::int32_t root = roots_[cell_index(ix, iy)]; root >= 0) f(root_box(ix, iy, root));
  }
  // Depth first over the trees of the cells spanning [x_lo, x_hi] x [y_lo, y_hi], into the
  // nodes whose box meets(), checked when a node is queued and again when it is taken (the
  // criterion may have narrowed); leaf(id) for the non-empty leaves reached.
  template <class Meets, class Leaf>
  void depth_first(double x_lo, double x_hi, double y_lo, double y_hi, Meets&& meets, Leaf&& leaf) const {
    NodeBox stack[3 * kDepthLimit + 4];
    for_each_root(x_lo, x_hi, y_lo, y_hi, [&](const NodeBox& root) {
      int top = 0;
      stack[top++] = root;
      while (top > 0) {
        const NodeBox b = stack[--top];
        if (!meets(b)) continue;
        const Node& node = nodes_[std::size_t(b.node)];
        if (node.count == 0) continue;
        if (node.first_child < 0) {
          leaf(b.node);
          continue;
        }
        for (int q = 0; q < 4; ++q) {
          const NodeBox c = child_box(b, node.first_child, q);
          if (meets(c)) stack[top++] = c;
        }
      }
    });
  }
  void split(const NodeBox& b);

  Vec2 origin_{0, 0};
  Vec2 cell_{1, 1};
  int nx_ = 0, ny_ = 0;
  std::int32_t leaf_capacity_ = 8;
  int max_depth_ = 0;
  std::size_t live_ = 0;
  std::vector<Vec2> points_;
  std::vector<std::int32_t> roots_;  // per cell: its tree's root node, -1 if none
  std::vector<Node> nodes_;
  std::vector<std::int32_t> next_;  // per point: the next point of the same leaf, -1 at the end
};

}  // namespace hymesh
