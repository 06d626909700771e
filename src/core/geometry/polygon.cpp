// Closed polygons: area, inside test, the one simplicity / crossing check of every loop (domain
// loops, airfoil files, offset rings) and the offset loop of a ring (see polygon.hpp).
#include "geometry/polygon.hpp"

#include "geometry/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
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

// An axis-aligned closed box. Boxes are the exact min / max of coordinates, so two segments
// that share a point always have boxes that meet (no rounding is involved).
struct Box {
  double x0, x1, y0, y1;
  bool meets(const Box& b) const { return b.x0 <= x1 && x0 <= b.x1 && b.y0 <= y1 && y0 <= b.y1; }
};

Box segment_box(Vec2 a, Vec2 b) { return {std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.y, b.y), std::max(a.y, b.y)}; }

// A bounding-volume tree over boxes numbered 0..n-1: the boxes sorted along a Z-order (Morton)
// curve of their centres, cut into leaves of kLeaf consecutive boxes, and a binary tree that
// halves the ranges; a node's box is the union of its children's. The sort is the only n log n
// part; the tree's shape decides the speed of a search, never its answer. Each node also knows
// the least and greatest item number below it, so a search for pairs in item order can skip a
// node whose items all come too late.
class BoxTree {
 public:
  struct Node {
    Box box;
    std::uint32_t begin = 0, end = 0;
    std::int32_t left = -1, right = -1;
    std::uint32_t min_item = 0, max_item = 0;
    bool leaf() const { return left < 0; }
  };
  struct Item {
    Box box;
    std::uint32_t id;
  };
  explicit BoxTree(const std::vector<Box>& boxes) {
    if (boxes.empty()) return;
    Box all = boxes[0];
    for (const Box& b : boxes)
      all = {std::min(all.x0, b.x0), std::max(all.x1, b.x1), std::min(all.y0, b.y0), std::max(all.y1, b.y1)};
    const double sx = all.x1 > all.x0 ? 4294967295.0 / (all.x1 - all.x0) : 0.0;
    const double sy = all.y1 > all.y0 ? 4294967295.0 / (all.y1 - all.y0) : 0.0;
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(boxes.size());
    for (std::uint32_t i = 0; i < boxes.size(); ++i) {
      const Box& b = boxes[i];
      // The centre in 32-bit cells (clamped: a NaN or rounding never leaves the range).
      auto cell = [](double v) { return std::uint32_t(std::clamp(v, 0.0, 4294967295.0)); };
      const std::uint32_t cx = cell((0.5 * (b.x0 + b.x1) - all.x0) * sx), cy = cell((0.5 * (b.y0 + b.y1) - all.y0) * sy);
      keyed[i] = {interleave(cx) | (interleave(cy) << 1), i};
    }
    std::sort(keyed.begin(), keyed.end());
    items_.resize(boxes.size());
    for (std::size_t k = 0; k < keyed.size(); ++k) items_[k] = {boxes[keyed[k].second], keyed[k].second};
    nodes_.reserve(2 * (items_.size() / kLeaf + 1));
    build(0, std::uint32_t(items_.size()));
  }
  const std::vector<Node>& nodes() const { return nodes_; }
  const Item& item(std::uint32_t k) const { return items_[k]; }
  // Calls leaf(id, box) for every item below a node that keep(node) accepts (keep sees the node
  // before its children; a rejected node is not entered).
  template <class Keep, class Leaf>
  void search(Keep keep, Leaf leaf) const {
    if (nodes_.empty()) return;
    std::vector<std::int32_t> stack{0};
    while (!stack.empty()) {
      const Node& n = nodes_[std::size_t(stack.back())];
      stack.pop_back();
      if (!keep(n)) continue;
      if (n.leaf()) {
        for (std::uint32_t k = n.begin; k < n.end; ++k) leaf(items_[k].id, items_[k].box);
      } else {
        stack.push_back(n.right);
        stack.push_back(n.left);
      }
    }
  }
  // Calls pair(item, item) for every two items (each pair once) whose leaves' boxes meet, below
  // node pairs that keep(node, node) accepts (it sees a node paired with itself too).
  template <class Keep, class Pair>
  void self_join(Keep keep, Pair pair) const {
    if (nodes_.empty()) return;
    std::vector<std::pair<std::int32_t, std::int32_t>> stack{{0, 0}};
    while (!stack.empty()) {
      const auto [ia, ib] = stack.back();
      stack.pop_back();
      const Node &a = nodes_[std::size_t(ia)], &b = nodes_[std::size_t(ib)];
      if (!keep(a, b)) continue;
      if (ia == ib) {
        if (a.leaf()) {
          for (std::uint32_t i = a.begin; i < a.end; ++i)
            for (std::uint32_t j = i + 1; j < a.end; ++j) pair(items_[i], items_[j]);
        } else {
          stack.push_back({a.left, a.right});
          stack.push_back({a.right, a.right});
          stack.push_back({a.left, a.left});
        }
        continue;
      }
      if (!a.box.meets(b.box)) continue;
      if (a.leaf() && b.leaf()) {
        for (std::uint32_t i = a.begin; i < a.end; ++i)
          for (std::uint32_t j = b.begin; j < b.end; ++j) pair(items_[i], items_[j]);
      } else if (a.leaf() || (!b.leaf() && b.end - b.begin > a.end - a.begin)) {
        stack.push_back({ia, b.right});
        stack.push_back({ia, b.left});
      } else {
        stack.push_back({a.right, ib});
        stack.push_back({a.left, ib});
      }
    }
  }

 private:
  static constexpr std::uint32_t kLeaf = 6;
  static std::uint64_t interleave(std::uint32_t v) {  // bit i of v to bit 2i
    std::uint64_t x = v;
    x = (x | (x << 16)) & 0x0000FFFF0000FFFFull;
    x = (x | (x << 8)) & 0x00FF00FF00FF00FFull;
    x = (x | (x << 4)) & 0x0F0F0F0F0F0F0F0Full;
    x = (x | (x << 2)) & 0x3333333333333333ull;
    x = (x | (x << 1)) & 0x5555555555555555ull;
    return x;
  }
  std::int32_t build(std::uint32_t begin, std::uint32_t end) {
    const auto index = std::int32_t(nodes_.size());
    nodes_.push_back({});
    Node node;
    node.begin = begin, node.end = end;
    if (end - begin <= kLeaf) {
      node.box = items_[begin].box;
      node.min_item = node.max_item = items_[begin].id;
      for (std::uint32_t k = begin; k < end; ++k) {
        const Box& b = items_[k].box;
        node.box = {std::min(node.box.x0, b.x0), std::max(node.box.x1, b.x1), std::min(node.box.y0, b.y0),
                    std::max(node.box.y1, b.y1)};
        node.min_item = std::min(node.min_item, items_[k].id);
        node.max_item = std::max(node.max_item, items_[k].id);
      }
    } else {
      const std::uint32_t mid = begin + (end - begin) / 2;
      node.left = build(begin, mid);
      node.right = build(mid, end);
      const Node &l = nodes_[std::size_t(node.left)], &r = nodes_[std::size_t(node.right)];
      node.box = {std::min(l.box.x0, r.box.x0), std::max(l.box.x1, r.box.x1), std::min(l.box.y0, r.box.y0),
                  std::max(l.box.y1, r.box.y1)};
      node.min_item = std::min(l.min_item, r.min_item);
      node.max_item = std::max(l.max_item, r.max_item);
    }
    nodes_[std::size_t(index)] = node;
    return index;
  }
  std::vector<Item> items_;  // in tree order
  std::vector<Node> nodes_;
};

// Edges (x, s) and (s, y) share s; they overlap beyond it when x, s, y are collinear and x, y
// lie on the same side of s.
bool adjacent_overlap(Vec2 x, Vec2 s, Vec2 y) {
  return orient2d(x, s, y) == 0.0 && dot2(x - s, y - s) > 0.0;
}

// find_first_contact over the given loops; pairs within one loop only when `within_loops`,
// pairs of different loops only when `between_loops`. Edges are numbered in (loop, edge) order;
// a self-join of the tree gives every pair of edges whose boxes meet, each decided by the exact
// predicates, and the least pair (g, f), g < f, that touches is the first contact in the order,
// as an all-pairs scan would find it.
std::optional<EdgeContact> first_contact(const std::vector<const std::vector<Vec2>*>& loops,
                                         bool within_loops, bool between_loops) {
  std::vector<std::uint32_t> first_edge(loops.size() + 1, 0);
  for (size_t l = 0; l < loops.size(); ++l) first_edge[l + 1] = first_edge[l] + std::uint32_t(loops[l]->size());
  const std::uint32_t total = first_edge.back();
  std::vector<Box> boxes;
  std::vector<std::int32_t> loop_of;
  boxes.reserve(total);
  loop_of.reserve(total);
  for (size_t l = 0; l < loops.size(); ++l) {
    const std::vector<Vec2>& p = *loops[l];
    for (size_t i = 0; i < p.size(); ++i) {
      boxes.push_back(segment_box(p[i], p[(i + 1) % p.size()]));
      loop_of.push_back(std::int32_t(l));
    }
  }
  const BoxTree tree(boxes);
  boxes = {};
  auto point = [&](int l, int i) {
    const std::vector<Vec2>& p = *loops[size_t(l)];
    const int n = int(p.size());
    return p[size_t(((i % n) + n) % n)];
  };
  // Whether edges g < f touch, by the rules of find_first_contact; sets `adjacent`.
  auto touch = [&](std::uint32_t g, std::uint32_t f, bool& adjacent) {
    const int la = loop_of[g], lb = loop_of[f];
    const int a = int(g - first_edge[size_t(la)]), b = int(f - first_edge[size_t(lb)]);
    adjacent = false;
    if (la == lb) {
      if (!within_loops) return false;
      const int n = int(loops[size_t(la)]->size());
      if (n < 3) return false;
      if (b == a + 1) return adjacent = adjacent_overlap(point(la, a), point(la, b), point(la, b + 1));
      if (a == 0 && b == n - 1) return adjacent = adjacent_overlap(point(la, 1), point(la, 0), point(la, n - 1));
      return segments_intersect(point(la, a), point(la, a + 1), point(la, b), point(la, b + 1));
    }
    if (!between_loops) return false;
    return segments_intersect(point(la, a), point(la, a + 1), point(lb, b), point(lb, b + 1));
  };
  // Every pair whose boxes meet is decided, except those that cannot come before the best
  // contact found so far; the least pair in (g, f) order wins whatever order the join takes.
  std::uint32_t best_g = total, best_f = total;
  bool best_adjacent = false;
  tree.self_join(
      [&](const BoxTree::Node& a, const BoxTree::Node& b) { return std::min(a.min_item, b.min_item) <= best_g; },
      [&](const BoxTree::Item& x, const BoxTree::Item& y) {
        const std::uint32_t g = std::min(x.id, y.id), f = std::max(x.id, y.id);
        if (g > best_g || (g == best_g && f >= best_f) || !x.box.meets(y.box)) return;
        bool adjacent = false;
        if (touch(g, f, adjacent)) best_g = g, best_f = f, best_adjacent = adjacent;
      });
  if (best_g < total) {
    const int la = loop_of[best_g], lb = loop_of[best_f];
    return EdgeContact{la, int(best_g - first_edge[size_t(la)]), lb, int(best_f - first_edge[size_t(lb)]),
                       best_adjacent};
  }
  return std::nullopt;
}

}  // namespace

struct PolygonSet::Impl {
  const std::vector<std::vector<Vec2>>& polygons;
  std::size_t queries = 0;
  std::size_t edges = 0;
  std::vector<std::int32_t> polygon_of;     // per edge
  std::vector<std::uint32_t> first_edge;    // per polygon
  double margin = 0;                        // slack of the x filter
  std::optional<BoxTree> tree;
  explicit Impl(const std::vector<std::vector<Vec2>>& polys) : polygons(polys) {
    for (const auto& p : polys) edges += p.size();
  }
  void build() {
    std::vector<Box> boxes;
    boxes.reserve(edges);
    polygon_of.reserve(edges);
    double scale = 0;
    for (size_t l = 0; l < polygons.size(); ++l) {
      const std::vector<Vec2>& p = polygons[l];
      first_edge.push_back(std::uint32_t(boxes.size()));
      for (size_t i = 0; i < p.size(); ++i) {
        boxes.push_back(segment_box(p[i], p[(i + 1) % p.size()]));
        polygon_of.push_back(std::int32_t(l));
        scale = std::max(scale, std::abs(p[i].x));
      }
    }
    // point_in_polygon's crossing abscissa a.x + (b.x - a.x) t, t = (p.y - a.y) / (b.y - a.y),
    // exceeds max(a.x, b.x) by a few units of rounding of 2 |x| at most: 1e-9 of the largest
    // |x| is far beyond that.
    margin = 1e-9 * scale + 1e-300;
    tree.emplace(boxes);
  }
};

PolygonSet::PolygonSet(const std::vector<std::vector<Vec2>>& polygons) : impl_(std::make_unique<Impl>(polygons)) {}

PolygonSet::~PolygonSet() = default;

std::vector<int> PolygonSet::containing(Vec2 p) const {
  Impl& m = *impl_;
  std::vector<int> inside;
  // The first few queries scan (a domain of one or two loops never pays for the tree).
  if (!m.tree && ++m.queries <= 4) {
    for (size_t l = 0; l < m.polygons.size(); ++l)
      if (point_in_polygon(m.polygons[l], p)) inside.push_back(int(l));
    return inside;
  }
  if (!m.tree) m.build();
  std::vector<int> crossed;  // polygon of every edge the ray crosses
  const double x_from = p.x - m.margin;
  m.tree->search(
      [&](const BoxTree::Node& n) { return n.box.y0 <= p.y && p.y <= n.box.y1 && n.box.x1 >= x_from; },
      [&](std::uint32_t e, const Box& b) {
        if (!(b.y0 <= p.y && p.y <= b.y1 && b.x1 >= x_from)) return;
        const int l = m.polygon_of[e];
        const std::vector<Vec2>& poly = m.polygons[size_t(l)];
        const size_t i = e - m.first_edge[size_t(l)], n = poly.size();
        // point_in_polygon's pair (poly[i], poly[j]) with j = i - 1 is edge j here: a = its end.
        const Vec2 a = poly[(i + 1) % n], c = poly[i];
        if ((a.y > p.y) != (c.y > p.y) && p.x < (c.x - a.x) * (p.y - a.y) / (c.y - a.y) + a.x) crossed.push_back(l);
      });
  std::sort(crossed.begin(), crossed.end());
  for (size_t k = 0; k < crossed.size();) {
    size_t e = k;
    while (e < crossed.size() && crossed[e] == crossed[k]) ++e;
    if ((e - k) % 2 == 1) inside.push_back(crossed[k]);
    k = e;
  }
  return inside;
}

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
  return offset_loop(inner, std::vector<double>(inner.size(), distance), smoothing_passes);
}

OffsetLoop offset_loop(const std::vector<Vec2>& inner, const std::vector<double>& distance, int smoothing_passes) {
  check_polygon(inner, "inner");
  if (distance.size() != inner.size()) throw std::invalid_argument("offset distances must be one per inner point");
  for (double d : distance)
    if (!(d > 0.0) || !std::isfinite(d)) throw std::invalid_argument("offset distance must be positive");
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
  std::vector<Vec2> normal(n);  // the averaged unit normal at each point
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
    normal[i] = nrm / len;
    out.points[i] = inner[i] + (distance[i] / len) * nrm;
  }
  // Each pass: a Laplacian (Jacobi) step on the offset curve, then every point is put back at
  // `distance` from its inner point along the smoothed direction. Plain Laplacian passes pull a
  // lone trailing-edge point, which spans a gap much wider than its fine-spaced neighbours, deep
  // towards the profile (to about a quarter of the distance after 5 passes on a cosine-spaced
  // NACA0012); restoring the distance turns the passes into smoothing of the direction field,
  // which fans the directions round the sharp edge into a rounded cap at full distance.
  std::vector<Vec2> next(n);
  bool flipped = false;
  for (int pass = 0; pass < smoothing_passes; ++pass) {
    for (size_t i = 0; i < n; ++i) {
      const Vec2 mean = 0.5 * (out.points[(i + n - 1) % n] + out.points[(i + 1) % n]);
      const Vec2 moved = out.points[i] + 0.5 * (mean - out.points[i]);
      const Vec2 dir = moved - inner[i];
      const double len = norm(dir);
      next[i] = len > 0.0 ? inner[i] + (distance[i] / len) * dir : out.points[i];
    }
    out.points.swap(next);
  }
  for (size_t i = 0; i < n && !flipped; ++i) flipped = !(dot2(out.points[i] - inner[i], normal[i]) > 0.0);
  out.self_intersection = find_self_intersection(out.points);
  out.inner_crossing = find_loop_crossing(inner, out.points);
  if (!flipped && out.ok()) return out;
  // The passes on the directions (see offset_loop in polygon.hpp).
  std::vector<Vec2> dir = normal, next_dir(n);
  for (int pass = 0; pass < smoothing_passes; ++pass) {
    for (size_t i = 0; i < n; ++i) {
      const Vec2 moved = dir[i] + 0.5 * (0.5 * (dir[(i + n - 1) % n] + dir[(i + 1) % n]) - dir[i]);
      const double len = norm(moved);
      next_dir[i] = len > 0.0 ? moved / len : dir[i];
    }
    dir.swap(next_dir);
  }
  for (size_t i = 0; i < n; ++i) out.points[i] = inner[i] + distance[i] * dir[i];
  out.self_intersection = find_self_intersection(out.points);
  out.inner_crossing = find_loop_crossing(inner, out.points);
  return out;
}

}  // namespace hymesh
