// Delaunay advancing-front triangulation (paper §3.2, after Lo 1989): grid set-up, the ring
// search for the Delaunay point of a front edge, the visibility test against the front, and the
// front update (see delaunay_front.hpp for the algorithm and its invariants).
#include "mesh/delaunay_front.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "geometry/predicates.hpp"

namespace hymesh {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Circle through a, b, c in floating point (for drawing and for the search bound).
Circle circle_through(Vec2 a, Vec2 b, Vec2 c, bool* well_conditioned) {
  const Vec2 d = b - a, e = c - a;
  const double dd = dot2(d, d), ee = dot2(e, e);
  const double den = 2 * cross(d, e);
  // Below this angle between the two sides the floating-point centre may be far off.
  *well_conditioned = den > 2e-9 * std::sqrt(dd * ee);
  if (den == 0) return {0.5 * (a + b), kInfinity};
  const Vec2 offset{(e.y * dd - d.y * ee) / den, (d.x * ee - e.x * dd) / den};
  Circle circle{a + offset, norm(offset)};
  if (!is_finite(circle.center) || !std::isfinite(circle.radius)) *well_conditioned = false;
  return circle;
}

}  // namespace

const char* delaunay_front_status_name(DelaunayFrontStatus s) {
  switch (s) {
    case DelaunayFrontStatus::Running: return "running";
    case DelaunayFrontStatus::Done: return "done";
    case DelaunayFrontStatus::NoPointFound: return "no visible point left of a front edge";
    case DelaunayFrontStatus::StepLimit: return "step limit reached";
    case DelaunayFrontStatus::InconsistentFront: return "inconsistent front (overlapping loops)";
  }
  return "?";
}

const char* delaunay_front_outcome_name(DelaunayFrontOutcome o) {
  switch (o) {
    case DelaunayFrontOutcome::Chosen: return "chosen";
    case DelaunayFrontOutcome::NotLeft: return "not left of the edge";
    case DelaunayFrontOutcome::NotVisible: return "not visible";
    case DelaunayFrontOutcome::OutsideCircle: return "outside the circle";
  }
  return "?";
}

DelaunayFront::DelaunayFront(std::vector<Vec2> points, std::size_t boundary_count,
                             std::vector<std::uint32_t> loop_offsets)
    : points_(std::move(points)), boundary_count_(boundary_count), loop_offsets_(std::move(loop_offsets)) {
  const std::size_t n = points_.size();
  if (n >= (std::size_t{1} << 31)) throw std::invalid_argument("delaunay front: too many points");
  if (boundary_count_ > n)
    throw std::invalid_argument("delaunay front: boundary_count exceeds the number of points");
  if (loop_offsets_.empty()) loop_offsets_.push_back(0);
  if (loop_offsets_.front() != 0 || loop_offsets_.back() != boundary_count_)
    throw std::invalid_argument("delaunay front: loop offsets must run from 0 to boundary_count");
  for (std::size_t l = 0; l + 1 < loop_offsets_.size(); ++l)
    if (loop_offsets_[l + 1] < loop_offsets_[l] || loop_offsets_[l + 1] - loop_offsets_[l] < 3)
      throw std::invalid_argument("delaunay front: loop " + std::to_string(l) + " has fewer than 3 points");
  BBox box;
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_finite(points_[i]))
      throw std::invalid_argument("delaunay front: point " + std::to_string(i) + " is not finite");
    box.add(points_[i]);
  }
  const std::size_t loops = loop_offsets_.size() - 1;

  if (box.empty()) box.add(Vec2{0, 0});
  nodes_.emplace_back();
  nodes_[0].box = box;
  nodes_[0].end = nodes_[0].live_end = nodes_[0].live = std::uint32_t(n);
  leaf_points_.resize(n);
  for (std::size_t i = 0; i < n; ++i) leaf_points_[i] = std::uint32_t(i);
  build_tree();

  front_degree_.assign(n, 0);
  for (std::size_t l = 0; l < loops; ++l) {
    const std::uint32_t begin = loop_offsets_[l], end = loop_offsets_[l + 1];
    for (std::uint32_t i = begin; i < end; ++i) add_edge(i, i + 1 < end ? i + 1 : begin);
  }

  // Euler: a triangulation of a zone with `loops` boundary loops (one outer, the rest holes),
  // B boundary and I interior vertices has 2 I + B - 2 + 2 (loops - 1) triangles.
  if (loops > 0) expected_triangles_ = 2 * (n - boundary_count_) + boundary_count_ + 2 * loops - 4;
  max_steps_ = 2 * n + 2 * loops + 4;
  if (live_edges_ == 0) status_ = DelaunayFrontStatus::Done;
}

// Quadrants split at the box centre until a node holds at most kLeafSize points (or the depth
// limit stops coincident or extremely clustered points). Each node's points are the contiguous
// range [begin, end) of leaf_points_.
void DelaunayFront::build_tree() {
  constexpr std::uint32_t kLeafSize = 16;
  constexpr int kMaxDepth = 40;
  std::vector<std::pair<std::uint32_t, int>> todo{{0u, 0}};
  std::vector<std::uint32_t> scratch;
  while (!todo.empty()) {
    const auto [k, depth] = todo.back();
    todo.pop_back();
    const std::uint32_t begin = nodes_[k].begin, end = nodes_[k].end;
    if (end - begin <= kLeafSize || depth >= kMaxDepth) continue;
    const BBox box = nodes_[k].box;
    const Vec2 c = box.center();
    auto quadrant = [&](std::uint32_t p) { return int(points_[p].x >= c.x) + 2 * int(points_[p].y >= c.y); };
    std::uint32_t count[5] = {0, 0, 0, 0, 0};
    for (std::uint32_t i = begin; i < end; ++i) ++count[quadrant(leaf_points_[i]) + 1];
    for (int q = 0; q < 4; ++q) count[q + 1] += count[q];
    scratch.assign(end - begin, 0);
    std::uint32_t fill[4] = {count[0], count[1], count[2], count[3]};
    for (std::uint32_t i = begin; i < end; ++i) scratch[fill[quadrant(leaf_points_[i])]++] = leaf_points_[i];
    std::copy(scratch.begin(), scratch.end(), leaf_points_.begin() + begin);
    for (int q = 0; q < 4; ++q) {
      Node child;
      child.box.lo = {q & 1 ? c.x : box.lo.x, q & 2 ? c.y : box.lo.y};
      child.box.hi = {q & 1 ? box.hi.x : c.x, q & 2 ? box.hi.y : c.y};
      child.parent = std::int32_t(k);
      child.begin = begin + count[q];
      child.end = child.live_end = begin + count[q + 1];
      child.live = child.end - child.begin;
      nodes_[k].child[q] = std::int32_t(nodes_.size());
      todo.push_back({std::uint32_t(nodes_.size()), depth + 1});
      nodes_.push_back(child);
    }
  }
  const std::size_t n = points_.size();
  leaf_coords_.resize(n);
  slot_of_.resize(n);
  leaf_of_.resize(n);
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    if (!nodes_[k].is_leaf()) continue;
    for (std::uint32_t slot = nodes_[k].begin; slot < nodes_[k].end; ++slot) {
      const std::uint32_t p = leaf_points_[slot];
      leaf_coords_[slot] = points_[p];
      slot_of_[p] = slot;
      leaf_of_[p] = std::uint32_t(k);
    }
  }
}

void DelaunayFront::collect_leaves(const BBox& box) {
  leaves_scratch_.clear();
  stack_.assign(1, 0);
  while (!stack_.empty()) {
    const Node& node = nodes_[stack_.back()];
    const std::uint32_t k = stack_.back();
    stack_.pop_back();
    if (!node.box.overlaps(box)) continue;
    if (node.is_leaf()) leaves_scratch_.push_back(k);
    else
      for (std::int32_t c : node.child) stack_.push_back(std::uint32_t(c));
  }
}

void DelaunayFront::add_edge(std::uint32_t a, std::uint32_t b) {
  const std::uint32_t id = std::uint32_t(edges_.size());
  edges_.push_back({a, b, true});
  edge_stamp_.push_back(0);
  live_by_key_[key(a, b)] = id;
  ++front_degree_[a], ++front_degree_[b];
  ++live_edges_;
  BBox box;
  box.add(points_[a]);
  box.add(points_[b]);
  collect_leaves(box);
  for (std::uint32_t leaf : leaves_scratch_) {
    entry_edge_.push_back(id);
    entry_next_.push_back(nodes_[leaf].edge_head);
    nodes_[leaf].edge_head = std::int32_t(entry_edge_.size() - 1);
  }
}

void DelaunayFront::kill_edge(std::uint32_t id) {
  Edge& e = edges_[id];
  e.alive = false;
  live_by_key_.erase(key(e.a, e.b));
  --live_edges_;
  // A point loses its last front edge only when the triangles around it close up.
  if (--front_degree_[e.a] == 0) retire_enclosed_point(e.a);
  if (--front_degree_[e.b] == 0) retire_enclosed_point(e.b);
}

void DelaunayFront::retire_enclosed_point(std::uint32_t p) {
  const std::uint32_t leaf = leaf_of_[p];
  const std::uint32_t slot = slot_of_[p], last = --nodes_[leaf].live_end;
  const std::uint32_t q = leaf_points_[last];
  std::swap(leaf_points_[slot], leaf_points_[last]);
  std::swap(leaf_coords_[slot], leaf_coords_[last]);
  slot_of_[q] = slot;
  slot_of_[p] = last;
  for (std::int32_t k = std::int32_t(leaf); k >= 0; k = nodes_[std::size_t(k)].parent) --nodes_[std::size_t(k)].live;
}

std::int64_t DelaunayFront::find_live_edge(std::uint32_t a, std::uint32_t b) const {
  auto it = live_by_key_.find(key(a, b));
  return it == live_by_key_.end() ? -1 : std::int64_t(it->second);
}

std::int64_t DelaunayFront::crossing_front_edge(Vec2 p, Vec2 q) {
  if (++stamp_ == 0) {
    std::fill(edge_stamp_.begin(), edge_stamp_.end(), 0);
    stamp_ = 1;
  }
  BBox box;
  box.add(p);
  box.add(q);
  collect_leaves(box);
  for (std::uint32_t leaf : leaves_scratch_) {
    std::int32_t prev = -1;
    for (std::int32_t k = nodes_[leaf].edge_head; k >= 0;) {
      const std::int32_t next = entry_next_[std::size_t(k)];
      const std::uint32_t id = entry_edge_[std::size_t(k)];
      const Edge& e = edges_[id];
      if (!e.alive) {  // unlink: dead edges never come back
        if (prev < 0) nodes_[leaf].edge_head = next;
        else entry_next_[std::size_t(prev)] = next;
        k = next;
        continue;
      }
      prev = k;
      k = next;
      if (edge_stamp_[id] == stamp_) continue;
      edge_stamp_[id] = stamp_;
      if (segments_cross_properly(p, q, points_[e.a], points_[e.b])) return id;
    }
  }
  return -1;
}

void DelaunayFront::step() { process_next_edge(true); }

void DelaunayFront::run() {
  while (!done()) process_next_edge(false);
}

void DelaunayFront::process_next_edge(bool record) {
  if (done()) return;
  if (triangles_.size() >= max_steps_) {
    status_ = DelaunayFrontStatus::StepLimit;
    return;
  }
  while (!edges_[next_edge_].alive) ++next_edge_;  // live_edges_ > 0, all at ids >= next_edge_
  const std::uint32_t id = std::uint32_t(next_edge_);
  const std::uint32_t a = edges_[id].a, b = edges_[id].b;
  const Vec2 pa = points_[a], pb = points_[b];
  const Vec2 mid = 0.5 * (pa + pb);

  DelaunayFrontStep rec;
  if (record) {
    rec.valid = true;
    rec.edge = {a, b, id};
  }

  std::int64_t best = -1;
  std::size_t best_record = 0;
  double bound = kInfinity;  // every point that could beat `best` is closer than this to mid
  Circle best_circle;
  // p beats q: p is strictly inside the circle through a, b, q; on it, the smaller index wins.
  auto beats = [&](std::uint32_t p, std::uint32_t q) {
    const double s = incircle(pa, pb, points_[q], points_[p]);
    return s > 0 || (s == 0 && p < q);
  };
  auto note = [&](std::uint32_t p, DelaunayFrontOutcome outcome, std::int64_t blocker) {
    if (!record) return;
    DelaunayFrontCandidate cand;
    cand.point = p;
    cand.outcome = outcome;
    if (blocker >= 0) {
      cand.blocking_edge = blocker;
      cand.blocking_segment = {edges_[std::size_t(blocker)].a, edges_[std::size_t(blocker)].b};
    }
    rec.candidates.push_back(cand);
  };
  // Points that beat the best so far wait in pending_ until their leaf is done.
  pending_.clear();
  auto examine = [&](std::uint32_t p, Vec2 pp) {
    if (p == a || p == b) return;
    if (orient2d(pa, pb, pp) <= 0) note(p, DelaunayFrontOutcome::NotLeft, -1);
    else if (best >= 0 && !beats(p, std::uint32_t(best))) note(p, DelaunayFrontOutcome::OutsideCircle, -1);
    else pending_.push_back(p);
  };
  // The visibility test (the expensive one) goes to the best pending point first: once one is
  // visible, every other pending point is worse than it.
  auto resolve_pending = [&] {
    while (!pending_.empty()) {
      std::size_t m = 0;
      for (std::size_t i = 1; i < pending_.size(); ++i)
        if (beats(pending_[i], pending_[m])) m = i;
      const std::uint32_t p = pending_[m];
      pending_[m] = pending_.back();
      pending_.pop_back();
      const Vec2 pp = points_[p];
      std::int64_t blocker = crossing_front_edge(pa, pp);
      if (blocker < 0) blocker = crossing_front_edge(pb, pp);
      if (blocker >= 0) {
        note(p, DelaunayFrontOutcome::NotVisible, blocker);
        continue;
      }
      if (record && best >= 0) rec.candidates[best_record].outcome = DelaunayFrontOutcome::OutsideCircle;
      best = p;
      best_record = rec.candidates.size();
      note(p, DelaunayFrontOutcome::Chosen, -1);
      bool well_conditioned = false;
      best_circle = circle_through(pa, pb, pp, &well_conditioned);
      bound = well_conditioned ? (dist(best_circle.center, mid) + best_circle.radius) * (1 + 1e-6) : kInfinity;
      for (std::uint32_t q : pending_) note(q, DelaunayFrontOutcome::OutsideCircle, -1);
      pending_.clear();
    }
  };

  // Leaves nearest to the midpoint first (ties by node index); a node farther than the bound
  // holds nothing that could beat the best point.
  auto box_distance_squared = [&](const BBox& box) {
    const double dx = std::max({box.lo.x - mid.x, 0.0, mid.x - box.hi.x});
    const double dy = std::max({box.lo.y - mid.y, 0.0, mid.y - box.hi.y});
    return dx * dx + dy * dy;
  };
  heap_.clear();
  auto push_node = [&](std::uint32_t k) {
    if (nodes_[k].live == 0) return;
    heap_.push_back({box_distance_squared(nodes_[k].box), k});
    std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
  };
  push_node(0);
  std::uint32_t leaves = 0;
  while (!heap_.empty()) {
    const auto [distance_squared, k] = heap_.front();
    if (best >= 0 && distance_squared > bound * bound) break;
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    heap_.pop_back();
    const Node& node = nodes_[k];
    if (node.is_leaf()) {
      ++leaves;
      for (std::uint32_t slot = node.begin; slot < node.live_end; ++slot) examine(leaf_points_[slot], leaf_coords_[slot]);
      resolve_pending();
    } else {
      for (std::int32_t c : node.child) push_node(std::uint32_t(c));
    }
  }
  if (record) {
    rec.leaves_searched = leaves;
    rec.search_radius = heap_.empty() ? kInfinity : std::sqrt(heap_.front().first);
  }

  if (best < 0) {
    status_ = DelaunayFrontStatus::NoPointFound;
    failed_edge_ = {a, b, id};
    if (record) last_ = std::move(rec);
    return;
  }
  const std::uint32_t c = std::uint32_t(best);
  // (a, c) or (c, b) already in the front with the same direction would put the new triangle
  // on the triangulated side: only overlapping or touching input loops can do that.
  if (find_live_edge(a, c) >= 0 || find_live_edge(c, b) >= 0) {
    status_ = DelaunayFrontStatus::InconsistentFront;
    failed_edge_ = {a, b, id};
    if (record) last_ = std::move(rec);
    return;
  }
  kill_edge(id);
  std::uint32_t added = 0, cancelled = 0;
  for (const auto& [u, v] : {std::pair{a, c}, std::pair{c, b}}) {
    const std::int64_t reverse = find_live_edge(v, u);
    if (reverse >= 0) {
      kill_edge(std::uint32_t(reverse));
      ++cancelled;
    } else {
      add_edge(u, v);
      ++added;
    }
  }
  triangles_.push_back({a, b, c});
  if (live_edges_ == 0) status_ = DelaunayFrontStatus::Done;

  if (record) {
    rec.found = true;
    rec.chosen = c;
    rec.circle = best_circle;
    rec.triangle = {a, b, c};
    rec.edges_added = added;
    rec.edges_cancelled = cancelled;
    last_ = std::move(rec);
  }
}

double DelaunayFront::progress() const {
  if (status_ == DelaunayFrontStatus::Done) return 1;
  if (expected_triangles_ == 0) return 0;
  return std::min(1.0, double(triangles_.size()) / double(expected_triangles_));
}

std::vector<DelaunayFrontEdge> DelaunayFront::front_edges() const {
  std::vector<DelaunayFrontEdge> out;
  out.reserve(live_edges_);
  for (std::size_t i = next_edge_; i < edges_.size(); ++i)
    if (edges_[i].alive) out.push_back({edges_[i].a, edges_[i].b, std::uint32_t(i)});
  return out;
}

}  // namespace hymesh
