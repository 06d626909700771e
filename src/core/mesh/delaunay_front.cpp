// Delaunay advancing-front triangulation (paper §3.2, after Lo 1989): quadtree set-up, the
// nearest-first search for the Delaunay point of a front edge, the visibility test against the
// front, and the front update (see delaunay_front.hpp for the algorithm and its invariants).
#include "mesh/delaunay_front.hpp"

#include <algorithm>
#include <cmath>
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
    : boundary_count_(boundary_count), loop_offsets_(std::move(loop_offsets)) {
  const std::size_t n = points.size();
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
    if (!is_finite(points[i]))
      throw std::invalid_argument("delaunay front: point " + std::to_string(i) + " is not finite");
    box.add(points[i]);
  }
  const std::size_t loops = loop_offsets_.size() - 1;

  // One root cell, the bounding box; leaves of at most 16 points, down to 40 levels (below that
  // coincident or extremely clustered points share a leaf).
  if (box.empty()) box.add(Vec2{0, 0});
  tree_ = PointQuadtree(box.lo, box.size(), 1, 1, 16, 40);
  for (Vec2 p : points) tree_.insert(p);
  edge_head_.assign(tree_.node_count(), -1);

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

void DelaunayFront::collect_leaves(const BBox& box) {
  leaves_scratch_.clear();
  tree_.for_each_leaf_meeting(box, [&](std::int32_t leaf) { leaves_scratch_.push_back(leaf); });
}

void DelaunayFront::add_edge(std::uint32_t a, std::uint32_t b) {
  const std::uint32_t id = std::uint32_t(edges_.size());
  edges_.push_back({a, b, true});
  edge_stamp_.push_back(0);
  live_by_key_[key(a, b)] = id;
  ++front_degree_[a], ++front_degree_[b];
  ++live_edges_;
  BBox box;
  box.add(points()[a]);
  box.add(points()[b]);
  collect_leaves(box);
  for (std::int32_t leaf : leaves_scratch_) {
    entry_edge_.push_back(id);
    entry_next_.push_back(edge_head_[std::size_t(leaf)]);
    edge_head_[std::size_t(leaf)] = std::int32_t(entry_edge_.size() - 1);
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

void DelaunayFront::retire_enclosed_point(std::uint32_t p) { tree_.remove(p); }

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
  for (std::int32_t leaf : leaves_scratch_) {
    std::int32_t& head = edge_head_[std::size_t(leaf)];
    std::int32_t prev = -1;
    for (std::int32_t k = head; k >= 0;) {
      const std::int32_t next = entry_next_[std::size_t(k)];
      const std::uint32_t id = entry_edge_[std::size_t(k)];
      const Edge& e = edges_[id];
      if (!e.alive) {  // unlink: dead edges never come back
        if (prev < 0) head = next;
        else entry_next_[std::size_t(prev)] = next;
        k = next;
        continue;
      }
      prev = k;
      k = next;
      if (edge_stamp_[id] == stamp_) continue;
      edge_stamp_[id] = stamp_;
      if (segments_cross_properly(p, q, points()[e.a], points()[e.b])) return id;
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
  const Vec2 pa = points()[a], pb = points()[b];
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
    const double s = incircle(pa, pb, points()[q], points()[p]);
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
      const Vec2 pp = points()[p];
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
  std::uint32_t leaves = 0;
  const double unseen_distance2 = tree_.visit_leaves_nearest_first(mid, heap_, [&](std::int32_t leaf) {
    ++leaves;
    tree_.for_each_in_leaf(leaf, examine);
    resolve_pending();
    return best >= 0 ? bound * bound : kInfinity;
  });
  if (record) {
    rec.leaves_searched = leaves;
    rec.search_radius = std::sqrt(unseen_distance2);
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
