// Point quadtree (paper §3.2): insertion with splits on overflow, removal, the nearest point
// within a radius (see point_quadtree.hpp for the layout).
#include "geometry/point_quadtree.hpp"
#include <stdexcept>

namespace hymesh {

PointQuadtree::PointQuadtree(Vec2 origin, Vec2 cell, int columns, int rows, int leaf_capacity, int max_depth)
    : origin_(origin),
      cell_(cell),
      nx_(std::max(columns, 1)),
      ny_(std::max(rows, 1)),
      leaf_capacity_(std::max(leaf_capacity, 1)),
      max_depth_(std::clamp(max_depth, 0, kDepthLimit)) {
  roots_.assign(std::size_t(nx_) * std::size_t(ny_), -1);
}

int PointQuadtree::column_of(double x) const {
  double v = std::floor((x - origin_.x) / cell_.x);
  if (!(v >= 0)) return 0;  // also NaN
  return v >= nx_ ? nx_ - 1 : int(v);
}

int PointQuadtree::row_of(double y) const {
  double v = std::floor((y - origin_.y) / cell_.y);
  if (!(v >= 0)) return 0;
  return v >= ny_ ? ny_ - 1 : int(v);
}

PointQuadtree::NodeBox PointQuadtree::root_box(int ix, int iy, std::int32_t root) const {
  std::uint8_t open = std::uint8_t((ix == 0 ? 1 : 0) | (ix == nx_ - 1 ? 2 : 0) | (iy == 0 ? 4 : 0) | (iy == ny_ - 1 ? 8 : 0));
  return {root, open, 0, origin_.x + ix * cell_.x, origin_.y + iy * cell_.y, origin_.x + (ix + 1) * cell_.x,
          origin_.y + (iy + 1) * cell_.y};
}

std::uint32_t PointQuadtree::insert(Vec2 p) {
  if (roots_.empty()) throw std::logic_error("PointQuadtree::insert on a default-constructed tree");
  if (points_.size() >= std::size_t(INT32_MAX)) throw std::length_error("PointQuadtree: too many points");
  auto index = std::uint32_t(points_.size());
  const int ix = column_of(p.x), iy = row_of(p.y);
  std::int32_t& root = roots_[cell_index(ix, iy)];
  if (root < 0) {
    root = std::int32_t(nodes_.size());
    nodes_.push_back({});
  }
  points_.push_back(p);
  next_.push_back(-1);
  ++live_;
  NodeBox b = root_box(ix, iy, root);
  for (;;) {
    Node& node = nodes_[std::size_t(b.node)];
    ++node.count;
    if (node.first_child < 0) break;
    b = child_box(b, node.first_child, quadrant(b, p));
  }
  Node& leaf = nodes_[std::size_t(b.node)];
  next_[index] = leaf.head;
  leaf.head = std::int32_t(index);
  if (leaf.count > leaf_capacity_ && b.depth < max_depth_) split(b);
  return index;
}

// Moves an overflowing leaf's points into four new children, and splits those still above the
// capacity (the list order within a leaf is not used by any query).
void PointQuadtree::split(const NodeBox& b) {
  const auto first = std::int32_t(nodes_.size());
  nodes_.resize(nodes_.size() + 4);
  Node& leaf = nodes_[std::size_t(b.node)];
  for (std::int32_t i = leaf.head; i >= 0;) {
    std::int32_t next = next_[std::size_t(i)];
    Node& child = nodes_[std::size_t(first + quadrant(b, points_[std::size_t(i)]))];
    next_[std::size_t(i)] = child.head;
    child.head = i;
    ++child.count;
    i = next;
  }
  leaf.head = -1;
  leaf.first_child = first;
  for (int q = 0; q < 4; ++q) {
    const NodeBox c = child_box(b, first, q);
    if (nodes_[std::size_t(c.node)].count > leaf_capacity_ && c.depth < max_depth_) split(c);
  }
}

bool PointQuadtree::remove(std::uint32_t i) {
  if (i >= points_.size() || roots_.empty()) return false;
  const Vec2 p = points_[i];
  const int ix = column_of(p.x), iy = row_of(p.y);
  const std::int32_t root = roots_[cell_index(ix, iy)];
  if (root < 0) return false;
  std::int32_t path[kDepthLimit + 1];
  int depth = 0;
  NodeBox b = root_box(ix, iy, root);
  path[depth++] = b.node;
  while (nodes_[std::size_t(b.node)].first_child >= 0) {
    b = child_box(b, nodes_[std::size_t(b.node)].first_child, quadrant(b, p));
    path[depth++] = b.node;
  }
  std::int32_t* link = &nodes_[std::size_t(b.node)].head;
  while (*link >= 0 && *link != std::int32_t(i)) link = &next_[std::size_t(*link)];
  if (*link < 0) return false;
  *link = next_[i];
  next_[i] = -1;
  for (int k = 0; k < depth; ++k) --nodes_[std::size_t(path[k])].count;
  --live_;
  return true;
}

GridHit PointQuadtree::nearest_within(Vec2 p, double r) const {
  GridHit hit;
  if (!(r > 0) || live_ == 0) return hit;
  double best = r * r;
  const double r2 = best;
  visit_leaves_within(p, r, [&](std::int32_t leaf) {
    for_each_in_leaf(leaf, [&](std::uint32_t i, Vec2 q) {
      Vec2 d = q - p;
      double d2 = dot2(d, d);
      if (d2 < r2 && (d2 < best || !hit.found() || (d2 == best && i < hit.index))) {
        best = d2;
        hit.index = i;
      }
    });
    return best;  // a leaf farther than the best so far cannot hold a nearer point (or a tie: >)
  });
  if (hit.found()) hit.distance = std::sqrt(best);
  return hit;
}

}  // namespace hymesh
