// Bowyer–Watson insertion of the Delaunay kernel (paper §3.2: the boundary and interior points
// are triangulated by Delaunay insertion; see delaunay.hpp for the method and the ghost
// triangles). insert() is three steps: locate the point (a visibility walk), collect the cavity
// of triangles whose circumcircle strictly contains it, and stitch the cavity boundary to it.
// Every geometric decision is an exact predicate sign; the only floating-point constructions are
// the circumcircles recorded for the viewer.
#include "mesh/delaunay.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <utility>

#include "geometry/predicates.hpp"
#include "mesh/delaunay_detail.hpp"

namespace hymesh {

using namespace delaunay_detail;

Triangulation::Triangulation(std::vector<Vec2> points) : points_(std::move(points)) {
  point_state_.assign(points_.size(), kNotInserted);
  vertex_tri_.assign(points_.size(), -1);
  // n vertices make 2n - 2 triangles with the ghosts (a sphere): no reallocation while inserting.
  tris_.reserve(2 * points_.size());
}

int Triangulation::add_point(Vec2 p) {
  points_.push_back(p);
  point_state_.push_back(kNotInserted);
  vertex_tri_.push_back(-1);
  return static_cast<int>(points_.size()) - 1;
}

bool Triangulation::is_vertex(int i) const {
  return i >= 0 && i < static_cast<int>(points_.size()) && point_state_[static_cast<size_t>(i)] == kVertex;
}

Circle Triangulation::circumcircle(const Tri& t) const {
  const Vec2 a = points_[static_cast<size_t>(t.v[0])];
  const Vec2 b = points_[static_cast<size_t>(t.v[1])] - a;
  const Vec2 c = points_[static_cast<size_t>(t.v[2])] - a;
  const double d = 2.0 * cross(b, c);
  const double b2 = dot2(b, b), c2 = dot2(c, c);
  const Vec2 offset{(c.y * b2 - b.y * c2) / d, (b.x * c2 - c.x * b2) / d};
  return {a + offset, norm(offset)};
}

// ---------------------------------------------------------------------------------------------
// Insertion

void Triangulation::insert_all(const std::vector<int>& order) {
  const bool was_batch = batch_;
  batch_ = true;
  // The next points' coordinates and states are fetched ahead: in an insertion order that jumps
  // around the input (BRIO over unsorted points), reading them missed the cache on every insert.
  constexpr size_t kAhead = 8;
  const size_t n = order.size();
  const int n_points = static_cast<int>(points_.size());
  for (size_t i = 0; i < n; ++i) {
    if (i + kAhead < n) {
      const int ahead = order[i + kAhead];
      if (ahead >= 0 && ahead < n_points) {
        HYMESH_PREFETCH(&points_[static_cast<size_t>(ahead)]);
        HYMESH_PREFETCH(&point_state_[static_cast<size_t>(ahead)]);
        HYMESH_PREFETCH(&vertex_tri_[static_cast<size_t>(ahead)]);
      }
    }
    insert(order[i]);
  }
  batch_ = was_batch;
}

// Before the first triangle exists every point is collinear with the previous ones: keep them in
// pending_ until a point off their line arrives, then fan the sorted chain to that point.
InsertResult Triangulation::insert_collinear_phase(int index) {
  InsertResult result;
  const Vec2 p = points_[static_cast<size_t>(index)];
  for (int q : pending_) {
    if (points_[static_cast<size_t>(q)] == p) {
      result.status = InsertStatus::Duplicate;
      result.duplicate_of = q;
      point_state_[static_cast<size_t>(index)] = kSkipped;
      return result;
    }
  }
  if (pending_.size() < 2 ||
      orient2d(points_[static_cast<size_t>(pending_[0])], points_[static_cast<size_t>(pending_[1])], p) == 0) {
    pending_.push_back(index);
    point_state_[static_cast<size_t>(index)] = kPending;
    result.status = InsertStatus::Deferred;
    return result;
  }
  build_initial(index);
  if (!batch_) {
    for (const Tri& t : tris_)
      if (!t.is_ghost()) result.created.push_back(t.v);
  }
  return result;
}

void Triangulation::build_initial(int apex) {
  std::vector<int> chain = pending_;
  pending_.clear();
  std::sort(chain.begin(), chain.end(), [&](int i, int j) {
    return lex_less(points_[static_cast<size_t>(i)], points_[static_cast<size_t>(j)]);
  });
  const Vec2 p = points_[static_cast<size_t>(apex)];
  const bool forward =
      orient2d(points_[static_cast<size_t>(chain[0])], points_[static_cast<size_t>(chain[1])], p) > 0;
  tris_.clear();
  for (size_t i = 0; i + 1 < chain.size(); ++i) {
    Tri t;
    t.v = forward ? std::array<int, 3>{chain[i], chain[i + 1], apex}
                  : std::array<int, 3>{chain[i + 1], chain[i], apex};
    tris_.push_back(t);
  }
  finite_count_ = static_cast<int>(tris_.size());
  // Directed edges of the finite triangles; each unmatched one is a hull edge and gets a ghost.
  std::map<std::pair<int, int>, std::pair<int, int>> directed;
  for (int t = 0; t < finite_count_; ++t)
    for (int k = 0; k < 3; ++k) directed[{tris_[t].v[next3(k)], tris_[t].v[prev3(k)]}] = {t, k};
  for (int t = 0; t < finite_count_; ++t) {
    for (int k = 0; k < 3; ++k) {
      const int u = tris_[t].v[next3(k)], w = tris_[t].v[prev3(k)];
      if (directed.count({w, u}) == 0) {
        Tri g;
        g.v = {w, u, kGhostVertex};
        tris_.push_back(g);
      }
    }
  }
  directed.clear();
  for (int t = 0; t < static_cast<int>(tris_.size()); ++t)
    for (int k = 0; k < 3; ++k) directed[{tris_[t].v[next3(k)], tris_[t].v[prev3(k)]}] = {t, k};
  for (int t = 0; t < static_cast<int>(tris_.size()); ++t) {
    for (int k = 0; k < 3; ++k) {
      const auto it = directed.find({tris_[t].v[prev3(k)], tris_[t].v[next3(k)]});
      tris_[t].nb[k] = it->second.first;
    }
  }
  for (int q : chain) point_state_[static_cast<size_t>(q)] = kVertex;
  point_state_[static_cast<size_t>(apex)] = kVertex;
  for (int t = 0; t < static_cast<int>(tris_.size()); ++t)
    for (int k = 0; k < 3; ++k)
      if (tris_[t].v[k] >= 0) vertex_tri_[static_cast<size_t>(tris_[t].v[k])] = t;
  last_ = 0;
}

// Visibility walk: leave the triangle through the first edge (in slot order, never the one just
// crossed) that has p strictly on its outer side. In a Delaunay triangulation this walk cannot
// cycle (Edelsbrunner 1990); in a constrained one it might, so a step cap falls back to a scan.
int Triangulation::locate(Vec2 p) const { return walk(p, nullptr); }

// The walk of locate(). With on_edge, *on_edge is also set for a finite result: the last slot k
// whose edge (opposite v[k]) has p exactly on its line, -1 if none. The walk has evaluated
// orient2d for every edge of the last triangle but the one it entered through, and p is strictly
// inside that one (it was strictly outside of it seen from the other side), so no test is
// repeated; only a triangle entered through two edges at once (not in a valid triangulation) or
// the scan fallback test the edges again.
int Triangulation::walk(Vec2 p, int* on_edge, std::vector<std::array<int, 3>>* trace) const {
  const Tri* tris = tris_.data();
  const Vec2* pts = points_.data();
  const int n_tris = static_cast<int>(tris_.size());
  auto edge_orient = [&](const Tri& tri, int k) {
    return orient2d(pts[static_cast<size_t>(tri.v[next3(k)])], pts[static_cast<size_t>(tri.v[prev3(k)])], p);
  };
  auto last_zero_edge = [&](int t) {
    int zero = -1;
    if (!tris[t].is_ghost())
      for (int k = 0; k < 3; ++k)
        if (edge_orient(tris[t], k) == 0) zero = k;
    return zero;
  };
  int t = last_;
  if (t < 0 || t >= n_tris) t = 0;
  if (tris[t].is_ghost()) t = tris[t].nb[2];
  int came_from = -1;
  const size_t limit = tris_.size() + 16;
  for (size_t steps = 0; steps < limit; ++steps) {
    const Tri& tri = tris[t];
    if (tri.is_ghost()) {
      if (on_edge) *on_edge = -1;
      return t;
    }
    // The walk goes on into one of the neighbours, or the cavity search starts with all of
    // them: start loading them now.
    for (int n : tri.nb)
      if (n >= 0) HYMESH_PREFETCH(&tris[n]);
    int next = -1, zero = -1, skipped = 0;
    for (int k = 0; k < 3; ++k) {
      if (tri.nb[k] == came_from) {
        ++skipped;
        continue;
      }
      const double o = edge_orient(tri, k);
      if (o < 0) {
        next = tri.nb[k];
        break;
      }
      if (o == 0) zero = k;
    }
    if (next < 0) {
      if (on_edge) *on_edge = skipped > 1 ? last_zero_edge(t) : zero;
      return t;
    }
    if (trace) trace->push_back(tri.v);
    came_from = t;
    t = next;
  }
  t = locate_by_scan(p);
  if (on_edge) *on_edge = last_zero_edge(t);
  return t;
}

int Triangulation::locate_by_scan(Vec2 p) const {
  for (int t = 0; t < static_cast<int>(tris_.size()); ++t) {
    const Tri& tri = tris_[t];
    if (tri.is_ghost()) continue;
    bool inside = true;
    for (int k = 0; k < 3 && inside; ++k)
      inside = orient2d(points_[static_cast<size_t>(tri.v[next3(k)])], points_[static_cast<size_t>(tri.v[prev3(k)])], p) >= 0;
    if (inside) return t;
  }
  for (int t = 0; t < static_cast<int>(tris_.size()); ++t) {
    const Tri& tri = tris_[t];
    if (tri.is_ghost() && orient2d(points_[static_cast<size_t>(tri.v[0])], points_[static_cast<size_t>(tri.v[1])], p) > 0) return t;
  }
  throw std::logic_error("Triangulation::locate: point not found");
}

inline bool Triangulation::in_conflict(int t, Vec2 p) const {
  const Tri& tri = tris_[t];
  const Vec2 a = points_[static_cast<size_t>(tri.v[0])];
  const Vec2 b = points_[static_cast<size_t>(tri.v[1])];
  if (tri.is_ghost()) {
    // The "circumcircle" of a ghost is the open half-plane outside its hull edge, plus the open
    // edge itself (the chord of the finite neighbour's circumcircle).
    const double o = orient2d(a, b, p);
    return o > 0 || (o == 0 && strictly_between(a, b, p));
  }
  return incircle(a, b, points_[static_cast<size_t>(tri.v[2])], p) > 0;
}

// A fresh pair of stamps for mark_ (in, in + 1 == out): a triangle t is marked when mark_[t] holds
// one of them, so nothing needs clearing between insertions. mark_ covers every triangle slot;
// it follows the capacity of tris_ and is allocated only once a search needs it.
uint32_t Triangulation::new_stamp() {
  if (mark_.size() < tris_.size()) mark_.resize(std::max(tris_.capacity(), tris_.size() + 8), 0);
  if (stamp_ >= 0xfffffff0u) {
    std::fill(mark_.begin(), mark_.end(), 0);
    stamp_ = 0;
  }
  stamp_ += 2;
  return stamp_;
}

// Breadth-first growth of the cavity from cavity_[from..] through unconstrained edges.
void Triangulation::grow_cavity(size_t from, Vec2 p, std::vector<ConflictTest>* tests) {
  const uint32_t in = stamp_, out = stamp_ + 1;
  for (size_t i = from; i < cavity_.size(); ++i) {
    const Tri& tri = tris_[cavity_[i]];
    for (int k = 0; k < 3; ++k) {
      const int n = tri.nb[k];
      if (mark_[n] == in || mark_[n] == out || (tri.edge[k] & kEdgeConstrained)) continue;
      const bool conflict = in_conflict(n, p);
      if (tests) tests->push_back({tris_[n].v, conflict, {}});
      if (conflict) {
        mark_[n] = in;
        cavity_.push_back(n);
      } else {
        mark_[n] = out;
      }
    }
  }
}

// The cavity and its boundary in one breadth-first pass, for a triangulation that is known to be
// Delaunay without constraints (plain_delaunay_). A neighbour's conflict status is final once
// tested (nothing can enlarge the cavity later), so an edge can be classified as inner or
// boundary when it is first seen, in exactly the order the general two-pass code lists them.
// The general code's visibility check is not needed: for a boundary edge between a conflicting
// triangle t and a non-conflicting t', a point strictly inside circle(t) but not strictly inside
// circle(t') lies strictly on t's side of the edge, because on t''s side circle(t) lies inside
// circle(t') and on the edge's line both circles only meet the edge's endpoints (the ghost
// conflict rule keeps this true at the hull).
void Triangulation::collect_cavity_delaunay(Vec2 p, std::vector<ConflictTest>* tests) {
  uint32_t in = 0, out = 0;  // the stamps, once mark_ is in use
  // Which neighbours are known to be in or out: while the cavity is small (nearly always: 4 to
  // 8 triangles) by scanning the lists of them, which are in cache; reading mark_ instead cost a
  // cache miss per neighbour. A large cavity switches to mark_ (stamping what is known so far).
  rejected_.clear();
  bool use_marks = false;
  uint32_t* mark = nullptr;
  const Tri* tris = tris_.data();
  // The neighbours' records are fetched as soon as a triangle joins the cavity, so the (usually
  // three) cache misses overlap instead of coming one after the other in the tests below.
  auto prefetch_neighbours = [tris](const Tri& tri) {
    for (int n : tri.nb) HYMESH_PREFETCH(&tris[n]);
  };
  for (int t : cavity_) prefetch_neighbours(tris[t]);
  for (size_t i = 0; i < cavity_.size(); ++i) {
    const int t = cavity_[i];
    const Tri& tri = tris[t];
    for (int k = 0; k < 3; ++k) {
      const int n = tri.nb[k];
      bool known_out;
      if (use_marks) {
        if (mark[n] == in) continue;
        known_out = mark[n] == out;
      } else {
        if (std::find(cavity_.begin(), cavity_.end(), n) != cavity_.end()) continue;
        known_out = std::find(rejected_.begin(), rejected_.end(), n) != rejected_.end();
      }
      if (!known_out) {
        const bool conflict = in_conflict(n, p);
        if (tests) tests->push_back({tris[n].v, conflict, {}});
        if (conflict) {
          cavity_.push_back(n);
          prefetch_neighbours(tris[n]);
          if (use_marks) mark[n] = in;
          continue;
        }
        if (use_marks) mark[n] = out;
        else rejected_.push_back(n);
      }
      boundary_.push_back({tri.v[next3(k)], tri.v[prev3(k)], n, slot_pointing_to(tris[n], t), tri.edge[k]});
    }
    if (!use_marks && cavity_.size() + rejected_.size() > 24) {
      use_marks = true;
      in = new_stamp();
      out = in + 1;
      mark = mark_.data();
      for (int c : cavity_) mark[c] = in;
      for (int r : rejected_) mark[r] = out;
    }
  }
}

// The general cavity search (constrained edges, or flips that may have left non-Delaunay edges).
void Triangulation::collect_cavity_general(Vec2 p, int located, int split_other, std::vector<ConflictTest>* tests) {
  const uint32_t in = stamp_;
  grow_cavity(0, p, tests);
  // Collect the cavity boundary; every finite boundary edge must see p strictly on its inner
  // side (the cavity is then star-shaped from p). With exact predicates this holds for a
  // (constrained) Delaunay triangulation; the loop is a safeguard that enlarges the cavity.
  for (;;) {
    boundary_.clear();
    int invisible = -1;
    for (int t : cavity_) {
      const Tri& tri = tris_[t];
      for (int k = 0; k < 3; ++k) {
        const int n = tri.nb[k];
        if (mark_[n] == in) {
          const bool split_edge =
              (t == located && n == split_other) || (t == split_other && n == located);
          if ((tri.edge[k] & kEdgeConstrained) && !split_edge)
            throw std::logic_error("Triangulation::insert: constrained edge inside a cavity");
          continue;
        }
        const int u = tri.v[next3(k)], w = tri.v[prev3(k)];
        if (u >= 0 && w >= 0 && invisible < 0 &&
            orient2d(points_[static_cast<size_t>(u)], points_[static_cast<size_t>(w)], p) <= 0) {
          if (tri.edge[k] & kEdgeConstrained)
            throw std::logic_error("Triangulation::insert: constrained edge hides the cavity");
          invisible = n;
        }
        boundary_.push_back({u, w, n, slot_pointing_to(tris_[n], t), tri.edge[k]});
      }
    }
    if (invisible < 0) break;
    mark_[invisible] = in;
    const size_t from = cavity_.size();
    cavity_.push_back(invisible);
    grow_cavity(from, p, tests);
  }
}

InsertResult Triangulation::insert(int index) {
  if (index < 0 || index >= static_cast<int>(points_.size()))
    throw std::logic_error("Triangulation::insert: index out of range");
  if (outside_removed_) throw std::logic_error("Triangulation::insert: called after remove_outside");
  if (point_state_[static_cast<size_t>(index)] == kVertex || point_state_[static_cast<size_t>(index)] == kPending) {
    InsertResult again;
    again.status = InsertStatus::Duplicate;
    again.duplicate_of = index;
    return again;
  }
  if (tris_.empty()) return insert_collinear_phase(index);

  InsertResult result;
  const Vec2 p = points_[static_cast<size_t>(index)];
  int split_slot = -1;
  const int located = locate_for_insert(index, p, &split_slot, result);
  if (located < 0) return result;
  const SplitEdge split = collect_cavity(p, located, split_slot, result);
  stitch(index, split, result);
  return result;
}

// Step 1: the triangle containing p (a ghost when p is outside the hull), with *split_slot the
// slot opposite the open edge p lies on (-1 if none). Returns -1, with result set, when p
// coincides with a vertex.
int Triangulation::locate_for_insert(int index, Vec2 p, int* split_slot, InsertResult& result) {
  const int located = walk(p, split_slot, batch_ ? nullptr : &result.walk);
  const Tri& loc = tris_[located];
  if (!loc.is_ghost()) {
    for (int k = 0; k < 3; ++k) {
      if (points_[static_cast<size_t>(loc.v[k])] == p) {
        result.status = InsertStatus::Duplicate;
        result.duplicate_of = loc.v[k];
        point_state_[static_cast<size_t>(index)] = kSkipped;
        return -1;
      }
    }
  }
  if (!batch_) {
    result.located = loc.v;
  }
  return located;
}

// Step 2: the cavity (cavity_) and its boundary edges (boundary_); the triangles leave the finite
// count. Returns the split edge when p lies on a constrained edge.
Triangulation::SplitEdge Triangulation::collect_cavity(Vec2 p, int located, int split_slot,
                                                       InsertResult& result) {
  const Tri& loc = tris_[located];
  cavity_.clear();
  boundary_.clear();
  cavity_.push_back(located);
  // A point on an edge conflicts with both triangles of that edge; add the other one explicitly
  // because the edge may be constrained (then the two halves stay constrained).
  SplitEdge split;
  if (split_slot >= 0) {
    const int n = loc.nb[split_slot];
    cavity_.push_back(n);
    split.other = n;
    if (loc.edge[split_slot] & kEdgeConstrained) {
      split.u = loc.v[next3(split_slot)];
      split.w = loc.v[prev3(split_slot)];
      split.flags_here = loc.edge[split_slot];
      split.flags_there = tris_[n].edge[slot_pointing_to(tris_[n], located)];
    }
  }
  if (plain_delaunay_) {
    collect_cavity_delaunay(p, batch_ ? nullptr : &result.tests);
  } else {
    const uint32_t in = new_stamp();
    for (int t : cavity_) mark_[static_cast<size_t>(t)] = in;
    collect_cavity_general(p, located, split.other, batch_ ? nullptr : &result.tests);
  }
  if (boundary_.size() != cavity_.size() + 2)
    throw std::logic_error("Triangulation::insert: cavity is not a topological disc");

  if (!batch_) {
    for (ConflictTest& test : result.tests)
      if (test.v[2] != kGhostVertex) test.circle = circumcircle(Tri{test.v, {}, {}});
    for (int t : cavity_) {
      if (tris_[t].is_ghost()) {
        result.outside_hull = true;
        continue;
      }
      result.cavity.push_back(tris_[t].v);
      result.cavity_circles.push_back(circumcircle(tris_[t]));
    }
  }
  for (int t : cavity_)
    if (!tris_[t].is_ghost()) --finite_count_;
  return split;
}

// Step 3: new triangles (u, w, p), one per boundary edge, reusing the cavity slots first, linked
// to each other round p and to the triangles outside the cavity.
void Triangulation::stitch(int index, const SplitEdge& split, InsertResult& result) {
  std::vector<int>& ids = cavity_;  // reused: ids[j] is the slot of new triangle j
  const size_t count = boundary_.size();
  for (size_t j = cavity_.size(); j < count; ++j) {
    ids.push_back(static_cast<int>(tris_.size()));
    tris_.emplace_back();
  }
  // Around p, new triangle j = (u, w, p) has the one starting at w (u == w_j) across its edge
  // w -> p and the one ending at u across p -> u. A small boundary (the usual 4 to 8 edges) is
  // matched by scanning it; a large one through tables indexed by vertex (slot 0: the ghost).
  next_.resize(count);
  prev_.resize(count);
  constexpr size_t kScan = 32;
  if (count <= kScan) {
    int us[kScan], ws[kScan];  // local copies: no aliasing with the vectors written below
    for (size_t j = 0; j < count; ++j) {
      us[j] = boundary_[j].u;
      ws[j] = boundary_[j].w;
    }
    for (size_t j = 0; j < count; ++j) {
      size_t after = 0, before = 0;
      for (size_t i = 0; i < count; ++i) {
        if (us[i] == ws[j]) after = i;
        if (ws[i] == us[j]) before = i;
      }
      next_[j] = ids[after];
      prev_[j] = ids[before];
    }
  } else {
    const size_t vertex_slots = points_.size() + 1;
    if (starts_at_.size() < vertex_slots) {
      starts_at_.resize(vertex_slots);
      ends_at_.resize(vertex_slots);
    }
    for (size_t j = 0; j < count; ++j) {
      starts_at_[static_cast<size_t>(boundary_[j].u + 1)] = ids[j];
      ends_at_[static_cast<size_t>(boundary_[j].w + 1)] = ids[j];
    }
    for (size_t j = 0; j < count; ++j) {
      next_[j] = starts_at_[static_cast<size_t>(boundary_[j].w + 1)];
      prev_[j] = ends_at_[static_cast<size_t>(boundary_[j].u + 1)];
    }
  }
  for (size_t j = 0; j < count; ++j) {
    const BoundaryEdge& e = boundary_[j];
    std::array<int, 3> v{e.u, e.w, index};
    std::array<int, 3> nb{next_[j], prev_[j], e.outer};
    std::array<uint8_t, 3> flags{0, 0, e.flags};
    if (split.u >= 0) {  // the halves of a split constrained edge keep its flags
      // Edge opposite u is w -> p, edge opposite w is p -> u; the directed halves split.u -> p
      // and p -> split.w lie on the located triangle's side of the split edge.
      if (e.w == split.u) flags[0] = split.flags_here;
      if (e.w == split.w) flags[0] = split.flags_there;
      if (e.u == split.u) flags[1] = split.flags_there;
      if (e.u == split.w) flags[1] = split.flags_here;
    }
    // The ghost vertex goes to slot 2.
    const int rotate = e.w == kGhostVertex ? 2 : e.u == kGhostVertex ? 1 : 0;
    Tri& t = tris_[static_cast<size_t>(ids[j])];
    for (int k = 0; k < 3; ++k) {
      t.v[k] = v[(k + rotate) % 3];
      t.nb[k] = nb[(k + rotate) % 3];
      t.edge[k] = flags[(k + rotate) % 3];
    }
    tris_[e.outer].nb[e.outer_slot] = ids[j];
    if (!t.is_ghost()) {
      ++finite_count_;
      last_ = ids[j];
      if (!batch_) result.created.push_back(t.v);
    }
    if (e.u >= 0) vertex_tri_[static_cast<size_t>(e.u)] = ids[j];
    if (e.w >= 0) vertex_tri_[static_cast<size_t>(e.w)] = ids[j];
  }
  vertex_tri_[static_cast<size_t>(index)] = ids[count - 1];
  point_state_[static_cast<size_t>(index)] = kVertex;
}

}  // namespace hymesh
