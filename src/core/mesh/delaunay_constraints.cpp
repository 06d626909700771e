// Constrained edges of the Delaunay kernel (paper §3.2: the boundary segments are made edges of
// the mesh, everything outside the domain and inside the holes is removed): edge flips, Sloan's
// recovery of a segment by flipping the edges it crosses (Sloan 1993), Lawson flips restoring
// the constrained Delaunay property, and the flood that removes the outside.
#include "mesh/delaunay.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "geometry/predicates.hpp"
#include "mesh/delaunay_detail.hpp"

namespace hymesh {

using namespace delaunay_detail;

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

std::vector<uint8_t> Triangulation::outside_marks(const std::vector<Vec2>& hole_seeds) const {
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
  return dead;
}

int Triangulation::remove_outside(const std::vector<Vec2>& hole_seeds) {
  const std::vector<uint8_t> dead = outside_marks(hole_seeds);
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

}  // namespace hymesh
