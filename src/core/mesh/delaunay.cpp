// Delaunay triangulation kernel (paper §3.2): Bowyer–Watson insertion with ghost triangles,
// Sloan's constrained-edge recovery by flips, Lawson restoration and removal of the outside.
// See delaunay.hpp for the overview. Every geometric decision is an exact predicate sign; the
// only floating-point constructions are the circumcircles recorded for the viewer.
#include "mesh/delaunay.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "geometry/predicates.hpp"

namespace hymesh {

namespace {

// A hint to start loading a cache line (a no-op where the compiler has no such builtin).
#if defined(__GNUC__) || defined(__clang__)
#define HYMESH_PREFETCH(address) __builtin_prefetch(address)
#else
#define HYMESH_PREFETCH(address) ((void)(address))
#endif

inline int next3(int k) { return k == 2 ? 0 : k + 1; }
inline int prev3(int k) { return k == 0 ? 2 : k - 1; }

inline bool lex_less(Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

// p collinear with a and b: does it lie strictly between them? (exact comparisons)
inline bool strictly_between(Vec2 a, Vec2 b, Vec2 p) {
  return (lex_less(a, p) && lex_less(p, b)) || (lex_less(b, p) && lex_less(p, a));
}

inline int slot_of(const Tri& t, int vertex) {
  return t.v[0] == vertex ? 0 : t.v[1] == vertex ? 1 : t.v[2] == vertex ? 2 : -1;
}

inline int slot_pointing_to(const Tri& t, int neighbour) {
  return t.nb[0] == neighbour ? 0 : t.nb[1] == neighbour ? 1 : t.nb[2] == neighbour ? 2 : -1;
}

}  // namespace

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
int Triangulation::walk(Vec2 p, int* on_edge) const {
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
void Triangulation::grow_cavity(size_t from, Vec2 p) {
  const uint32_t in = stamp_, out = stamp_ + 1;
  for (size_t i = from; i < cavity_.size(); ++i) {
    const Tri& tri = tris_[cavity_[i]];
    for (int k = 0; k < 3; ++k) {
      const int n = tri.nb[k];
      if (mark_[n] == in || mark_[n] == out || (tri.edge[k] & kEdgeConstrained)) continue;
      if (in_conflict(n, p)) {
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
void Triangulation::collect_cavity_delaunay(Vec2 p) {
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
        if (in_conflict(n, p)) {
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
void Triangulation::collect_cavity_general(Vec2 p, int located, int split_other) {
  const uint32_t in = stamp_;
  grow_cavity(0, p);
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
    grow_cavity(from, p);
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
  int split_slot = -1;  // p on the open edge opposite loc.v[split_slot]
  const int located = walk(p, &split_slot);
  const Tri loc = tris_[located];  // a copy: tris_ grows below
  if (!loc.is_ghost()) {
    for (int k = 0; k < 3; ++k) {
      if (points_[static_cast<size_t>(loc.v[k])] == p) {
        result.status = InsertStatus::Duplicate;
        result.duplicate_of = loc.v[k];
        point_state_[static_cast<size_t>(index)] = kSkipped;
        return result;
      }
    }
  }
  if (!batch_) {
    result.located = loc.v;
  }

  cavity_.clear();
  boundary_.clear();
  cavity_.push_back(located);
  // A point on an edge conflicts with both triangles of that edge; add the other one explicitly
  // because the edge may be constrained (then the two halves stay constrained).
  int split_u = -1, split_w = -1, split_other = -1;
  uint8_t split_flags_here = 0, split_flags_there = 0;
  if (split_slot >= 0) {
    const int n = loc.nb[split_slot];
    cavity_.push_back(n);
    split_other = n;
    if (loc.edge[split_slot] & kEdgeConstrained) {
      split_u = loc.v[next3(split_slot)];
      split_w = loc.v[prev3(split_slot)];
      split_flags_here = loc.edge[split_slot];
      split_flags_there = tris_[n].edge[slot_pointing_to(tris_[n], located)];
    }
  }
  if (plain_delaunay_) {
    collect_cavity_delaunay(p);
  } else {
    const uint32_t in = new_stamp();
    for (int t : cavity_) mark_[static_cast<size_t>(t)] = in;
    collect_cavity_general(p, located, split_other);
  }
  if (boundary_.size() != cavity_.size() + 2)
    throw std::logic_error("Triangulation::insert: cavity is not a topological disc");

  if (!batch_) {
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

  // New triangles (u, w, p), one per boundary edge, reusing the cavity slots first.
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
    if (split_u >= 0) {  // the halves of a split constrained edge keep its flags
      // Edge opposite u is w -> p, edge opposite w is p -> u; the directed halves split_u -> p
      // and p -> split_w lie on the located triangle's side of the split edge.
      if (e.w == split_u) flags[0] = split_flags_here;
      if (e.w == split_w) flags[0] = split_flags_there;
      if (e.u == split_u) flags[1] = split_flags_there;
      if (e.u == split_w) flags[1] = split_flags_here;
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
  return result;
}

// ---------------------------------------------------------------------------------------------
// Flips and constrained edges

// The triangle having the directed edge a -> b (in its counter-clockwise order), with *slot the
// index of that edge; -1 if there is none.
int Triangulation::find_directed_edge(int a, int b, int* slot) const {
  if (a < 0 || a >= static_cast<int>(points_.size())) return -1;
  const int start = vertex_tri_[static_cast<size_t>(a)];
  if (start < 0) return -1;
  // Counter-clockwise around a, then clockwise if the star is open (after remove_outside).
  for (int direction = 0; direction < 2; ++direction) {
    int t = start;
    do {
      const Tri& tri = tris_[t];
      const int i = slot_of(tri, a);
      if (tri.v[next3(i)] == b) {
        if (slot) *slot = prev3(i);
        return t;
      }
      t = direction == 0 ? tri.nb[next3(i)] : tri.nb[prev3(i)];
    } while (t >= 0 && t != start);
    if (t == start) break;
  }
  return -1;
}

bool Triangulation::has_edge(int a, int b) const {
  return find_directed_edge(a, b, nullptr) >= 0 || find_directed_edge(b, a, nullptr) >= 0;
}

bool Triangulation::is_constrained(int a, int b) const {
  int slot = -1;
  int t = find_directed_edge(a, b, &slot);
  if (t < 0) t = find_directed_edge(b, a, &slot);
  return t >= 0 && (tris_[t].edge[slot] & kEdgeConstrained);
}

void Triangulation::set_edge_flags(int t, int k, uint8_t flags_here, uint8_t flags_there) {
  tris_[t].edge[k] = flags_here;
  const int n = tris_[t].nb[k];
  if (n >= 0) tris_[n].edge[slot_pointing_to(tris_[n], t)] = flags_there;
}

void Triangulation::mark_constrained(int a, int b) {
  plain_delaunay_ = false;
  int slot = -1;
  const int t = find_directed_edge(a, b, &slot);
  if (t >= 0) {
    const int n = tris_[t].nb[slot];
    const uint8_t there = n >= 0 ? tris_[n].edge[slot_pointing_to(tris_[n], t)] : 0;
    set_edge_flags(t, slot, tris_[t].edge[slot] | kEdgeConstrained,
                   there | kEdgeConstrained | kEdgeOutsideSide);
    return;
  }
  const int r = find_directed_edge(b, a, &slot);
  if (r >= 0) tris_[r].edge[slot] |= kEdgeConstrained | kEdgeOutsideSide;
}

// The quadrilateral of the edge opposite tris_[t].v[k] is strictly convex (the flip is valid).
bool Triangulation::flip_is_convex(int t, int k) const {
  const Tri& tri = tris_[t];
  const int n = tri.nb[k];
  if (n < 0 || tri.is_ghost() || tris_[n].is_ghost()) return false;
  const Tri& other = tris_[n];
  const int q = other.v[slot_pointing_to(other, t)];
  const Vec2 P = points_[static_cast<size_t>(tri.v[k])], Q = points_[static_cast<size_t>(q)];
  return orient2d(P, points_[static_cast<size_t>(tri.v[next3(k)])], Q) > 0 &&
         orient2d(Q, points_[static_cast<size_t>(tri.v[prev3(k)])], P) > 0;
}

// Replaces the diagonal e0-e1 of triangles t = (p, e0, e1) and n = (q, e1, e0) by p-q:
// t becomes (p, e0, q) and n becomes (q, e1, p).
void Triangulation::flip(int t, int k) {
  plain_delaunay_ = false;
  Tri& T = tris_[t];
  const int n = T.nb[k];
  Tri& N = tris_[n];
  const int j = slot_pointing_to(N, t);
  const int p = T.v[k], e0 = T.v[next3(k)], e1 = T.v[prev3(k)], q = N.v[j];
  const int A = T.nb[next3(k)], B = T.nb[prev3(k)];
  const uint8_t fa = T.edge[next3(k)], fb = T.edge[prev3(k)];
  const int C = N.nb[next3(j)], D = N.nb[prev3(j)];
  const uint8_t fc = N.edge[next3(j)], fd = N.edge[prev3(j)];
  T.v = {p, e0, q};
  T.nb = {C, n, B};
  T.edge = {fc, 0, fb};
  N.v = {q, e1, p};
  N.nb = {A, t, D};
  N.edge = {fa, 0, fd};
  if (A >= 0) tris_[A].nb[slot_pointing_to(tris_[A], t)] = n;
  if (C >= 0) tris_[C].nb[slot_pointing_to(tris_[C], n)] = t;
  vertex_tri_[static_cast<size_t>(p)] = t;
  vertex_tri_[static_cast<size_t>(e0)] = t;
  vertex_tri_[static_cast<size_t>(q)] = t;
  vertex_tri_[static_cast<size_t>(e1)] = n;
}

EdgeRecovery Triangulation::begin_recovery(int a, int b) {
  EdgeRecovery rec;
  rec.a_ = a;
  rec.b_ = b;
  rec.done_ = true;
  if (!is_vertex(a) || !is_vertex(b) || a == b || outside_removed_) {
    rec.result_.status = RecoverStatus::NotInserted;
    return rec;
  }
  if (has_edge(a, b)) {
    mark_constrained(a, b);
    return rec;
  }
  const Vec2 A = points_[static_cast<size_t>(a)], B = points_[static_cast<size_t>(b)];
  auto on_segment = [&](int x) {
    return orient2d(A, B, points_[static_cast<size_t>(x)]) == 0 && strictly_between(A, B, points_[static_cast<size_t>(x)]);
  };
  // The triangle around a whose opposite edge u -> w is crossed by the ray a -> b.
  int t = vertex_tri_[static_cast<size_t>(a)], slot = -1;
  const int start = t;
  do {
    const Tri& tri = tris_[t];
    const int i = slot_of(tri, a);
    const int u = tri.v[next3(i)], w = tri.v[prev3(i)];
    if (!tri.is_ghost()) {
      if (on_segment(u) || on_segment(w)) {
        rec.result_.status = RecoverStatus::VertexOnSegment;
        rec.result_.vertex = on_segment(u) ? u : w;
        return rec;
      }
      if (orient2d(A, B, points_[static_cast<size_t>(u)]) < 0 && orient2d(A, B, points_[static_cast<size_t>(w)]) > 0) {
        slot = i;
        break;
      }
    }
    t = tri.nb[next3(i)];
  } while (t != start);
  if (slot < 0) {
    rec.result_.status = RecoverStatus::Failed;
    return rec;
  }
  // Walk along a -> b through the crossed edges (u right of the segment, w left of it).
  for (;;) {
    const Tri& tri = tris_[t];
    const int u = tri.v[next3(slot)], w = tri.v[prev3(slot)];
    if (tri.edge[slot] & kEdgeConstrained) {
      rec.result_.status = RecoverStatus::CrossesConstraint;
      rec.result_.blocking_edge = {u, w};
      rec.crossing_.clear();
      return rec;
    }
    rec.crossing_.push_back({u, w});
    const int n = tri.nb[slot];
    const Tri& other = tris_[n];
    const int j = slot_pointing_to(other, t);
    const int x = other.v[j];
    if (x == b) break;
    if (x == kGhostVertex) {
      rec.result_.status = RecoverStatus::Failed;
      rec.crossing_.clear();
      return rec;
    }
    const double side = orient2d(A, B, points_[static_cast<size_t>(x)]);
    if (side == 0) {
      rec.result_.status = RecoverStatus::VertexOnSegment;
      rec.result_.vertex = x;
      rec.crossing_.clear();
      return rec;
    }
    t = n;
    slot = side < 0 ? next3(next3(j)) : next3(j);  // edge x -> w, or edge u -> x
  }
  rec.done_ = false;
  return rec;
}

bool Triangulation::step_recovery(EdgeRecovery& rec, FlipEvent* flip_out) {
  if (rec.done_) return false;
  const Vec2 A = points_[static_cast<size_t>(rec.a_)], B = points_[static_cast<size_t>(rec.b_)];
  while (!rec.crossing_.empty()) {
    const std::array<int, 2> e = rec.crossing_.front();
    rec.crossing_.pop_front();
    int slot = -1;
    const int t = find_directed_edge(e[0], e[1], &slot);
    if (t < 0 || !flip_is_convex(t, slot)) {
      // Sloan: a non-convex quadrilateral goes to the back; some edge in the list is flippable.
      rec.crossing_.push_back(e);
      if (++rec.failed_attempts_ > static_cast<int>(rec.crossing_.size()) + 1) {
        rec.result_.status = RecoverStatus::Failed;
        rec.done_ = true;
        return false;
      }
      continue;
    }
    rec.failed_attempts_ = 0;
    const int p = tris_[t].v[slot];
    flip(t, slot);
    const int q = tris_[t].v[2];
    if (flip_out) *flip_out = {{e[0], e[1]}, {p, q}};
    ++rec.result_.flips;
    if (p != rec.a_ && p != rec.b_ && q != rec.a_ && q != rec.b_) {
      const double sp = orient2d(A, B, points_[static_cast<size_t>(p)]);
      const double sq = orient2d(A, B, points_[static_cast<size_t>(q)]);
      if ((sp < 0 && sq > 0) || (sp > 0 && sq < 0)) rec.crossing_.push_back({p, q});
    }
    if (rec.crossing_.empty()) finish_recovery(rec);
    return true;
  }
  finish_recovery(rec);
  return false;
}

void Triangulation::finish_recovery(EdgeRecovery& rec) {
  rec.done_ = true;
  if (!has_edge(rec.a_, rec.b_)) {
    rec.result_.status = RecoverStatus::Failed;
    return;
  }
  mark_constrained(rec.a_, rec.b_);
  rec.result_.status = RecoverStatus::Recovered;
}

RecoverResult Triangulation::recover_edge(int a, int b, const std::function<void(const FlipEvent&)>& on_flip) {
  EdgeRecovery rec = begin_recovery(a, b);
  FlipEvent event;
  while (!rec.done()) {
    if (step_recovery(rec, &event) && on_flip) on_flip(event);
  }
  return rec.result();
}

int Triangulation::restore_delaunay_except_constraints(const std::function<void(const FlipEvent&)>& on_flip) {
  std::vector<std::array<int, 2>> stack;
  for (const Tri& tri : tris_) {
    if (tri.is_ghost()) continue;
    for (int k = 0; k < 3; ++k) {
      const int u = tri.v[next3(k)], w = tri.v[prev3(k)];
      if (u < w) stack.push_back({u, w});
    }
  }
  std::reverse(stack.begin(), stack.end());  // process in storage order
  int flips = 0;
  while (!stack.empty()) {
    const std::array<int, 2> e = stack.back();
    stack.pop_back();
    int slot = -1;
    const int t = find_directed_edge(e[0], e[1], &slot);
    if (t < 0 || (tris_[t].edge[slot] & kEdgeConstrained)) continue;
    const Tri& tri = tris_[t];
    const int n = tri.nb[slot];
    if (n < 0 || tri.is_ghost() || tris_[n].is_ghost()) continue;
    const int q = tris_[n].v[slot_pointing_to(tris_[n], t)];
    if (incircle(points_[static_cast<size_t>(tri.v[0])], points_[static_cast<size_t>(tri.v[1])],
                 points_[static_cast<size_t>(tri.v[2])], points_[static_cast<size_t>(q)]) <= 0)
      continue;
    if (!flip_is_convex(t, slot)) continue;
    const int p = tri.v[slot];
    flip(t, slot);
    ++flips;
    if (on_flip) on_flip({{e[0], e[1]}, {p, q}});
    // The four edges of the new quadrilateral may have become illegal.
    for (int s : {t, n}) {
      const Tri& r = tris_[s];
      for (int k = 0; k < 3; ++k) {
        const int u = r.v[next3(k)], w = r.v[prev3(k)];
        if (!((u == p && w == q) || (u == q && w == p))) stack.push_back({u, w});
      }
    }
  }
  return flips;
}

int Triangulation::remove_outside(const std::vector<Vec2>& hole_seeds) {
  std::vector<uint8_t> dead(tris_.size(), 0);
  std::vector<int> queue;
  for (int t = 0; t < static_cast<int>(tris_.size()); ++t) {
    const Tri& tri = tris_[t];
    bool seed = tri.is_ghost();
    for (int k = 0; k < 3; ++k) seed = seed || (tri.edge[k] & kEdgeOutsideSide);
    if (seed) {
      dead[t] = 1;
      queue.push_back(t);
    }
  }
  if (!outside_removed_ && !tris_.empty()) {
    for (const Vec2& s : hole_seeds) {
      const int t = locate(s);
      if (!dead[t]) {
        dead[t] = 1;
        queue.push_back(t);
      }
    }
  }
  for (size_t i = 0; i < queue.size(); ++i) {
    const Tri& tri = tris_[queue[i]];
    for (int k = 0; k < 3; ++k) {
      const int n = tri.nb[k];
      if (n < 0 || dead[n] || (tri.edge[k] & kEdgeConstrained)) continue;
      dead[n] = 1;
      queue.push_back(n);
    }
  }
  std::vector<int> new_id(tris_.size(), -1);
  int alive = 0, removed_finite = 0;
  for (size_t t = 0; t < tris_.size(); ++t) {
    if (!dead[t]) new_id[t] = alive++;
    else if (!tris_[t].is_ghost()) ++removed_finite;
  }
  std::vector<Tri> kept;
  kept.reserve(static_cast<size_t>(alive));
  for (size_t t = 0; t < tris_.size(); ++t) {
    if (dead[t]) continue;
    Tri tri = tris_[t];
    for (int k = 0; k < 3; ++k) tri.nb[k] = tri.nb[k] >= 0 ? new_id[static_cast<size_t>(tri.nb[k])] : -1;
    kept.push_back(tri);
  }
  tris_ = std::move(kept);
  finite_count_ = alive;
  std::fill(vertex_tri_.begin(), vertex_tri_.end(), -1);
  for (int t = 0; t < alive; ++t)
    for (int v : tris_[t].v) vertex_tri_[static_cast<size_t>(v)] = t;
  last_ = alive > 0 ? 0 : -1;
  outside_removed_ = true;
  mark_.clear();
  return removed_finite;
}

// ---------------------------------------------------------------------------------------------
// Accessors and validation

std::vector<Tri> Triangulation::triangles() const {
  std::vector<int> new_id(tris_.size(), -1);
  int count = 0;
  for (size_t t = 0; t < tris_.size(); ++t)
    if (!tris_[t].is_ghost()) new_id[t] = count++;
  std::vector<Tri> out;
  out.reserve(static_cast<size_t>(count));
  for (const Tri& tri : tris_) {
    if (tri.is_ghost()) continue;
    Tri copy = tri;
    for (int k = 0; k < 3; ++k) copy.nb[k] = copy.nb[k] >= 0 ? new_id[static_cast<size_t>(copy.nb[k])] : -1;
    out.push_back(copy);
  }
  return out;
}

std::string Triangulation::check_topology() const {
  std::ostringstream err;
  const int n_tris = static_cast<int>(tris_.size());
  const int n_points = static_cast<int>(points_.size());
  std::vector<std::pair<int, int>> directed;
  directed.reserve(3 * tris_.size());
  int finite = 0;
  for (int t = 0; t < n_tris; ++t) {
    const Tri& tri = tris_[t];
    for (int k = 0; k < 3; ++k) {
      const int v = tri.v[k];
      if (v == kGhostVertex ? k != 2 : (v < 0 || v >= n_points || point_state_[static_cast<size_t>(v)] != kVertex)) {
        err << "triangle " << t << ": bad vertex " << v << " at " << k;
        return err.str();
      }
    }
    if (tri.v[0] == tri.v[1] || tri.v[1] == tri.v[2] || tri.v[0] == tri.v[2]) {
      err << "triangle " << t << ": repeated vertex";
      return err.str();
    }
    if (!tri.is_ghost()) {
      ++finite;
      if (orient2d(points_[static_cast<size_t>(tri.v[0])], points_[static_cast<size_t>(tri.v[1])], points_[static_cast<size_t>(tri.v[2])]) <= 0) {
        err << "triangle " << t << " (" << tri.v[0] << "," << tri.v[1] << "," << tri.v[2] << ") is not counter-clockwise";
        return err.str();
      }
    }
    for (int k = 0; k < 3; ++k) {
      const int u = tri.v[next3(k)], w = tri.v[prev3(k)];
      directed.emplace_back(u, w);
      const int n = tri.nb[k];
      if (n < 0) {
        if (!outside_removed_) {
          err << "triangle " << t << ": missing neighbour " << k << " before remove_outside";
          return err.str();
        }
        continue;
      }
      if (n >= n_tris) {
        err << "triangle " << t << ": neighbour index " << n << " out of range";
        return err.str();
      }
      const Tri& other = tris_[n];
      const int j = slot_pointing_to(other, t);
      if (j < 0 || other.v[next3(j)] != w || other.v[prev3(j)] != u) {
        err << "triangles " << t << " and " << n << ": neighbour links not symmetric";
        return err.str();
      }
      if ((other.edge[j] & kEdgeConstrained) != (tri.edge[k] & kEdgeConstrained)) {
        err << "triangles " << t << " and " << n << ": constrained flag differs";
        return err.str();
      }
    }
  }
  if (finite != finite_count_) {
    err << "finite triangle count " << finite << " != recorded " << finite_count_;
    return err.str();
  }
  // Each directed edge once: an undirected edge then has at most two triangles.
  std::sort(directed.begin(), directed.end());
  if (std::adjacent_find(directed.begin(), directed.end()) != directed.end()) {
    err << "a directed edge is used by two triangles";
    return err.str();
  }
  int vertices = 0;
  for (int v = 0; v < n_points; ++v) {
    if (point_state_[static_cast<size_t>(v)] != kVertex) continue;
    const int t = vertex_tri_[static_cast<size_t>(v)];
    if (t < 0 || t >= n_tris || slot_of(tris_[t], v) < 0) {
      if (outside_removed_ && t < 0) continue;  // a vertex left outside the domain
      err << "vertex " << v << ": incident triangle link is wrong";
      return err.str();
    }
    ++vertices;
  }
  // Euler characteristic. Before remove_outside the ghosts close the plane into a sphere:
  // V + 1 - E + F = 2. Afterwards V' - E + F = 2C - B, with C the edge-connected components,
  // B the boundary cycles, and V' counting a boundary vertex once per boundary edge leaving it
  // (so pinched vertices are counted per fan).
  long long edges_twice = 0, boundary_edges = 0;
  for (const Tri& tri : tris_)
    for (int k = 0; k < 3; ++k) {
      edges_twice += tri.nb[k] >= 0 ? 1 : 2;
      if (tri.nb[k] < 0) ++boundary_edges;
    }
  const long long edges = edges_twice / 2;
  if (tris_.empty()) return "";
  if (!outside_removed_) {
    const long long chi = vertices + 1 - edges + n_tris;
    if (chi != 2) {
      err << "Euler characteristic " << chi << " != 2";
      return err.str();
    }
    return "";
  }
  std::vector<int> component(tris_.size(), -1);
  int components = 0;
  for (int s = 0; s < n_tris; ++s) {
    if (component[s] >= 0) continue;
    std::vector<int> stack{s};
    component[s] = components;
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      for (int n : tris_[t].nb)
        if (n >= 0 && component[n] < 0) {
          component[n] = components;
          stack.push_back(n);
        }
    }
    ++components;
  }
  std::vector<uint8_t> on_boundary(points_.size(), 0);
  std::vector<uint8_t> seen(3 * tris_.size(), 0);  // boundary edge slot 3t + k visited
  int cycles = 0;
  for (int t0 = 0; t0 < n_tris; ++t0) {
    for (int k0 = 0; k0 < 3; ++k0) {
      if (tris_[t0].nb[k0] >= 0 || seen[static_cast<size_t>(3 * t0 + k0)]) continue;
      ++cycles;
      int t = t0, k = k0;
      while (!seen[static_cast<size_t>(3 * t + k)]) {
        seen[static_cast<size_t>(3 * t + k)] = 1;
        const int b = tris_[t].v[prev3(k)];
        on_boundary[static_cast<size_t>(b)] = 1;
        // Next boundary edge leaving b: turn around b through the triangles on the left.
        int s = t, i = slot_of(tris_[s], b);
        while (tris_[s].nb[prev3(i)] >= 0) {
          s = tris_[s].nb[prev3(i)];
          i = slot_of(tris_[s], b);
        }
        t = s;
        k = prev3(i);
      }
    }
  }
  long long fans = 0;
  for (int v = 0; v < n_points; ++v)
    if (point_state_[static_cast<size_t>(v)] == kVertex && vertex_tri_[static_cast<size_t>(v)] >= 0 && !on_boundary[static_cast<size_t>(v)]) ++fans;
  fans += boundary_edges;
  const long long chi = fans - edges + n_tris;
  if (chi != 2LL * components - cycles) {
    err << "Euler characteristic " << chi << " != 2C - B = " << 2LL * components - cycles;
    return err.str();
  }
  return "";
}

bool Triangulation::is_locally_delaunay(bool ignore_constrained) const {
  for (int t = 0; t < static_cast<int>(tris_.size()); ++t) {
    const Tri& tri = tris_[t];
    if (tri.is_ghost()) {
      // Hull convexity at v[1]: the next ghost (v[1], c, G) must not turn the hull inwards.
      const int n = tri.nb[0];
      if (n >= 0 && orient2d(points_[static_cast<size_t>(tri.v[0])], points_[static_cast<size_t>(tri.v[1])],
                             points_[static_cast<size_t>(tris_[n].v[1])]) > 0)
        return false;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const int n = tri.nb[k];
      if (n < 0 || n < t || tris_[n].is_ghost()) continue;
      if (ignore_constrained && (tri.edge[k] & kEdgeConstrained)) continue;
      const int q = tris_[n].v[slot_pointing_to(tris_[n], t)];
      if (incircle(points_[static_cast<size_t>(tri.v[0])], points_[static_cast<size_t>(tri.v[1])],
                   points_[static_cast<size_t>(tri.v[2])], points_[static_cast<size_t>(q)]) > 0)
        return false;
    }
  }
  return true;
}

}  // namespace hymesh
