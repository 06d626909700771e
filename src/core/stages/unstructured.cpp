// The unstructured-zone stages (see unstructured.hpp; paper §3.2). Point generation follows the
// advancing front of advancing_front.hpp; triangulation is Bowyer-Watson insertion with exact
// predicates (mesh/delaunay.hpp), the standard alternative to the Lo (1989) Delaunay advancing
// front the paper uses: both give the Delaunay triangulation of the points on a convex region.
#include "stages/unstructured.hpp"
#include "geometry/predicates.hpp"
#include "mesh/hilbert.hpp"
#include "mesh/hybrid_mesh.hpp"
#include "mesh/star_optimisation.hpp"
#include "stages/structured_zones.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hymesh {

namespace {

void draw_boundary(const PipelineState& state, SceneBuilder& out) {
  for (const Loop& l : state.domain->loops)
    for (const Curve& c : l.curves) out.polyline(flatten(c, 32), Role::Boundary);
}

// Which loops bound the unstructured zone, with the zone on their left, and where their points
// come from. Rings reaching the domain's outer loop leave no unstructured zone.
void build_zone(PipelineState& state) {
  UnstructuredZone& u = state.unstructured;
  const Domain& d = *state.domain;
  for (const RingZone& r : state.rings)
    if (r.outer_is_domain_boundary) return;  // pure structured mode
  u.exists = true;
  std::vector<bool> has_ring(d.loops.size(), false), is_ring_outer(d.loops.size(), false);
  for (const RingZone& r : state.rings) {
    has_ring[size_t(d.zones[size_t(r.zone)].inner_loop)] = true;
    if (d.zones[size_t(r.zone)].outer_loop >= 0) is_ring_outer[size_t(d.zones[size_t(r.zone)].outer_loop)] = true;
  }
  for (size_t l = 0; l < d.loops.size(); ++l) {
    if (has_ring[l] || is_ring_outer[l]) continue;
    if (d.loops[l].kind == LoopKind::Interior) {
      state.warnings.push_back(d.source_file + ": " + d.loops[l].json_path + ": interior loop '" + d.loops[l].name +
                               "' is the outer loop of no ring; it is left out of the mesh");
      continue;
    }
    u.zone.loops.push_back(state.samples[l].points);
    u.loop_tag.push_back(int(l));
    for (size_t k = 0; k < state.samples[l].points.size(); ++k) u.ring_node.emplace_back(-1, -1);
  }
  for (size_t r = 0; r < state.rings.size(); ++r) {
    const StructuredGrid& g = state.rings[r].grid;
    // Row k runs like the inner loop (clockwise round a hole): the zone outside is on its left.
    std::vector<Vec2> row;
    for (int i = 0; i < g.ni; ++i) {
      row.push_back(g.node(i, g.nk));
      u.ring_node.emplace_back(int(r), g.index(i, g.nk));
    }
    u.zone.loops.push_back(std::move(row));
    u.loop_tag.push_back(-1 - int(r));
  }
  for (const auto& loop : u.zone.loops) u.boundary_points += loop.size();
}

}  // namespace

// ---------------------------------------------------------------- front
FrontStage::FrontStage(const PipelineState& state) {
  for (const RingZone& r : state.rings) done_ |= r.outer_is_domain_boundary;
}

void FrontStage::step(PipelineState& state) {
  UnstructuredZone& u = state.unstructured;
  if (!set_up_) {
    set_up_ = true;
    build_zone(state);
    if (!u.exists) { done_ = true; return; }
    u.front.emplace(u.zone, state.domain->density);
    if (state.options.narrate) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "front set up: %zu loops, %zu boundary points, %zu front edges (shortest first)",
                    u.zone.loops.size(), u.boundary_points, u.front->front_size());
      narration_ = buf;
    }
    done_ = u.front->done();
    return;
  }
  AdvancingFront& f = *u.front;
  f.step(state.domain->density);
  progress_ = f.progress();
  if (f.limit_reached()) {
    state.error = state.domain->source_file + ": density: the advancing front reached its limit of " +
                  std::to_string(f.params().max_points) + " points";
    narration_ = state.error;
  }
  done_ = f.done();
  if (!state.options.narrate) return;
  const FrontStepRecord& r = f.last_step();
  char buf[400];
  int n = std::snprintf(buf, sizeof buf, "edge %u (%u-%u, length %.4g): ideal side s=%.4g; ", r.edge.id, r.edge.a,
                        r.edge.b, r.edge_length, r.size);
  for (const FrontCandidate& c : r.candidates) {
    if (n >= int(sizeof buf) - 80) break;
    n += std::snprintf(buf + n, sizeof buf - size_t(n), "(%.4g, %.4g) x%.1f %s", c.position.x, c.position.y, c.height_factor, candidate_outcome_name(c.outcome));
    if (c.blocker >= 0) n += std::snprintf(buf + n, sizeof buf - size_t(n), " %lld", static_cast<long long>(c.blocker));
    n += std::snprintf(buf + n, sizeof buf - size_t(n), "; ");
  }
  if (r.accepted)
    std::snprintf(buf + n, sizeof buf - size_t(n), "point %u added", r.new_point);
  else if (r.closing_point >= 0)
    std::snprintf(buf + n, sizeof buf - size_t(n), "closed with existing point %lld (%d front edges cancelled)",
                  static_cast<long long>(r.closing_point), int(r.cancelled_edges));
  else
    std::snprintf(buf + n, sizeof buf - size_t(n), "edge retired");
  narration_ = buf;
}

void FrontStage::draw(const PipelineState& state, SceneBuilder& out) const {
  draw_boundary(state, out);
  draw_rings(state, out);
  const UnstructuredZone& u = state.unstructured;
  if (!u.front) {  // not set up yet: the sampled boundary is what there is
    for (const LoopSamples& s : state.samples)
      for (size_t i = 0; i < s.points.size(); ++i) out.point(s.points[i], s.is_corner[i] ? Role::Corner : Role::Sample);
    return;
  }
  const AdvancingFront& f = *u.front;
  const auto& pts = f.points();
  for (const FrontEdge& e : f.front_edges()) out.segment(pts[e.a], pts[e.b], Role::FrontEdge);
  for (size_t i = 0; i < pts.size(); ++i) out.point(pts[i], i < f.boundary_point_count() ? Role::Sample : Role::Accepted);
  const FrontStepRecord& r = f.last_step();
  if (r.valid && !done_) {
    out.segment(pts[r.edge.a], pts[r.edge.b], Role::ActiveEdge);
    for (const FrontCandidate& c : r.candidates)
      out.point(c.position, c.outcome == CandidateOutcome::Accepted ? Role::NewPoint : Role::Rejected);
    if (r.circle_radius > 0) out.circle(r.circle_centre, r.circle_radius, Role::ProximityCircle);
    out.arrow(r.midpoint, r.candidates.empty() ? r.midpoint : r.candidates.back().position, Role::Candidate);
  }
}

// ---------------------------------------------------------------- delaunay
DelaunayStage::DelaunayStage(const PipelineState& state)
    : lo_front_(state.options.triangulator == PipelineOptions::Triangulator::DelaunayFront) {
  done_ = !state.unstructured.exists;
}

void DelaunayStage::step(PipelineState& state) {
  UnstructuredZone& u = state.unstructured;
  if (lo_front_) return step_delaunay_front(state);
  if (!set_up_) {
    set_up_ = true;
    u.triangulation = Triangulation(u.front->points());
    u.triangulation.set_batch(!state.options.narrate);
    u.insert_order = brio_order(u.front->points(), state.options.seed);
    if (state.options.narrate) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "Delaunay set up: %zu points (%zu on the boundary) in BRIO order (Hilbert-sorted rounds)",
                    u.insert_order.size(), u.boundary_points);
      narration_ = buf;
    }
    done_ = u.insert_order.empty();
    return;
  }
  int k = u.insert_order[u.inserted++];
  u.last_insert = u.triangulation.insert(k);
  progress_ = double(u.inserted) / double(u.insert_order.size());
  done_ = u.inserted == u.insert_order.size();
  if (!state.options.narrate) return;
  const InsertResult& r = u.last_insert;
  Vec2 p = u.triangulation.points()[size_t(k)];
  char buf[300];
  if (r.status == InsertStatus::Duplicate)
    std::snprintf(buf, sizeof buf, "point %d (%.6g, %.6g) coincides with point %d: skipped", k, p.x, p.y, r.duplicate_of);
  else if (r.status == InsertStatus::Deferred)
    std::snprintf(buf, sizeof buf, "point %d (%.6g, %.6g): all points so far collinear, deferred", k, p.x, p.y);
  else
    std::snprintf(buf, sizeof buf,
                  "point %d (%.6g, %.6g): in triangle (%d, %d, %d); %zu circumcircle%s contain it%s -> cavity removed, "
                  "%zu new triangles",
                  k, p.x, p.y, r.located[0], r.located[1], r.located[2], r.cavity.size(), r.cavity.size() == 1 ? "" : "s",
                  r.outside_hull ? " (and it lies outside the hull)" : "", r.created.size());
  narration_ = buf;
}

// Lo's Delaunay advancing front (paper §3.2): for each front edge, the visible point on its left
// whose circle through the edge holds no other visible point; one step makes one triangle.
void DelaunayStage::step_delaunay_front(PipelineState& state) {
  UnstructuredZone& u = state.unstructured;
  char buf[320];
  if (!set_up_) {
    set_up_ = true;
    const AdvancingFront& f = *u.front;
    u.delaunay_front.emplace(f.points(), f.boundary_point_count(), f.loop_offsets());
    if (state.options.narrate) {
      std::snprintf(buf, sizeof buf, "Delaunay front set up: %zu points, %zu front edges (the zone's boundary), about %zu triangles to make",
                    f.points().size(), u.delaunay_front->front_size(), u.delaunay_front->expected_triangle_count());
      narration_ = buf;
    }
    done_ = u.delaunay_front->done();
    return;
  }
  DelaunayFront& df = *u.delaunay_front;
  df.step();  // one triangle per step in batch mode too, so step counts agree in both modes
  progress_ = df.progress();
  done_ = df.done();
  if (done_) {
    if (df.status() != DelaunayFrontStatus::Done) {
      std::snprintf(buf, sizeof buf, "the Delaunay front stopped at edge %u-%u: %s", df.failed_edge().a, df.failed_edge().b,
                    delaunay_front_status_name(df.status()));
      state.error = state.domain->source_file + ": " + buf;
      narration_ = state.error;
      return;
    }
    // Constrained to the zone by construction: the result goes straight to smoothing.
    u.points = df.points();
    u.triangles.clear();
    for (const auto& t : df.triangles()) u.triangles.push_back({int(t[0]), int(t[1]), int(t[2])});
    u.outside_removed = true;
  }
  if (!state.options.narrate) return;
  const DelaunayFrontStep& r = df.last_step();
  std::snprintf(buf, sizeof buf, "front edge %u (%u-%u): %zu candidate%s examined; point %u makes the empty-circle triangle (%u, %u, %u); %u edge%s joined the front, %u cancelled",
                r.edge.id, r.edge.a, r.edge.b, r.candidates.size(), r.candidates.size() == 1 ? "" : "s", r.chosen,
                r.triangle[0], r.triangle[1], r.triangle[2], r.edges_added, r.edges_added == 1 ? "" : "s", r.edges_cancelled);
  narration_ = buf;
}

static void draw_triangulation(const Triangulation& t, SceneBuilder& out, Role role) {
  const auto& pts = t.points();
  for (const Tri& tri : t.raw_triangles())
    if (!tri.is_ghost()) out.triangle(pts[size_t(tri.v[0])], pts[size_t(tri.v[1])], pts[size_t(tri.v[2])], role);
}

void DelaunayStage::draw(const PipelineState& state, SceneBuilder& out) const {
  const UnstructuredZone& u = state.unstructured;
  draw_rings(state, out);
  if (u.delaunay_front) {
    const DelaunayFront& df = *u.delaunay_front;
    const auto& pts = df.points();
    for (const auto& t : df.triangles()) out.triangle(pts[t[0]], pts[t[1]], pts[t[2]], Role::Triangle);
    for (const DelaunayFrontEdge& e : df.front_edges()) out.segment(pts[e.a], pts[e.b], Role::FrontEdge);
    const DelaunayFrontStep& r = df.last_step();
    if (r.valid && r.found && !done_) {
      out.triangle(pts[r.triangle[0]], pts[r.triangle[1]], pts[r.triangle[2]], Role::NewTriangle);
      out.circle(r.circle.center, r.circle.radius, Role::Circumcircle);
      out.segment(pts[r.edge.a], pts[r.edge.b], Role::ActiveEdge);
      for (const DelaunayFrontCandidate& c : r.candidates)
        out.point(pts[c.point], c.outcome == DelaunayFrontOutcome::Chosen ? Role::NewPoint : Role::Rejected);
    }
    draw_boundary(state, out);
    return;
  }
  if (u.exists) {
    const auto& pts = u.triangulation.points();
    draw_triangulation(u.triangulation, out, Role::Triangle);
    const InsertResult& r = u.last_insert;
    if (set_up_ && u.inserted > 0 && !done_) {
      for (const auto& c : r.cavity) out.triangle(pts[size_t(c[0])], pts[size_t(c[1])], pts[size_t(c[2])], Role::Cavity);
      for (const auto& c : r.created) out.triangle(pts[size_t(c[0])], pts[size_t(c[1])], pts[size_t(c[2])], Role::NewTriangle);
      for (const Circle& c : r.cavity_circles) out.circle(c.center, c.radius, Role::Circumcircle);
      out.point(pts[size_t(u.insert_order[u.inserted - 1])], Role::NewPoint);
    }
    for (size_t i = u.inserted; i < u.insert_order.size(); ++i) out.point(pts[size_t(u.insert_order[i])], Role::Candidate);
  }
  draw_boundary(state, out);
}

// ---------------------------------------------------------------- recover
// Whether some edge between two finite triangles fails the exact empty-circle test, tried from
// the triangle and in the argument order restore_delaunay_except_constraints() uses (the one in
// which the edge runs from its smaller end point to its larger). That pass flips only such edges,
// so when there is none it would change nothing and is skipped. This is the usual case: the front
// keeps its points clear of the boundary, so no recovery flip is needed, and Bowyer-Watson with
// exact predicates leaves every edge locally Delaunay. One scan of the adjacency decides, several
// times cheaper than the pass, which walks round an end point of every edge to find it.
static bool has_non_delaunay_edge(const Triangulation& t) {
  const std::vector<Tri>& tris = t.raw_triangles();
  const std::vector<Vec2>& p = t.points();
  constexpr size_t kAhead = 8;
  for (size_t i = 0; i < tris.size(); ++i) {
    if (i + kAhead < tris.size())  // the neighbours are where the cache misses are
      for (int nb : tris[i + kAhead].nb)
        if (nb >= 0) __builtin_prefetch(&tris[size_t(nb)]);
    const Tri& tri = tris[i];
    if (tri.is_ghost()) continue;
    for (int k = 0; k < 3; ++k) {
      const int u = tri.v[size_t((k + 1) % 3)], w = tri.v[size_t((k + 2) % 3)], n = tri.nb[size_t(k)];
      if (u > w || n < 0 || tris[size_t(n)].is_ghost()) continue;
      const Tri& other = tris[size_t(n)];
      int q = other.v[0];
      for (int v : other.v)
        if (v != u && v != w) q = v;
      if (incircle(p[size_t(tri.v[0])], p[size_t(tri.v[1])], p[size_t(tri.v[2])], p[size_t(q)]) > 0) return true;
    }
  }
  return false;
}

RecoveryStage::RecoveryStage(const PipelineState& state) {
  // The Delaunay front triangulates the zone itself: nothing to recover or remove.
  done_ = !state.unstructured.exists || state.unstructured.outside_removed;
}

void RecoveryStage::step(PipelineState& state) {
  UnstructuredZone& u = state.unstructured;
  Triangulation& t = u.triangulation;
  char buf[300];
  if (u.segments.empty()) {
    int base = 0;
    for (const auto& loop : u.zone.loops) {
      int n = int(loop.size());
      for (int k = 0; k < n; ++k) u.segments.push_back({base + k, base + (k + 1) % n});
      base += n;
    }
  }
  if (u.segments_done < u.segments.size()) {
    auto [a, b] = u.segments[u.segments_done];
    if (!u.recovery) {
      u.recovery = t.begin_recovery(a, b);
      if (state.options.narrate) {
        std::snprintf(buf, sizeof buf, "segment %zu (%d-%d): %s", u.segments_done, a, b,
                      u.recovery->done() ? "already an edge, marked as a constraint"
                                         : (std::to_string(u.recovery->crossing().size()) + " edges cross it: flipping").c_str());
        narration_ = buf;
      }
    } else {
      last_flip_ = FlipEvent{};
      t.step_recovery(*u.recovery, &last_flip_);
      ++u.recovery_flips;
      if (state.options.narrate) {
        std::snprintf(buf, sizeof buf, "segment %zu (%d-%d): flipped edge %d-%d to %d-%d", u.segments_done, a, b,
                      last_flip_.removed[0], last_flip_.removed[1], last_flip_.added[0], last_flip_.added[1]);
        narration_ = buf;
      }
    }
    if (u.recovery->done()) {
      const RecoverResult& r = u.recovery->result();
      if (r.status != RecoverStatus::Recovered) {
        // Cannot happen for our zones (front points keep clear of boundary segments); reported, not hidden.
        const char* why = r.status == RecoverStatus::VertexOnSegment     ? "a point lies on it"
                          : r.status == RecoverStatus::CrossesConstraint ? "it crosses another boundary segment"
                          : r.status == RecoverStatus::NotInserted       ? "an end point is not a vertex"
                                                                         : "no flip was possible";
        std::snprintf(buf, sizeof buf, "boundary segment %d-%d of the unstructured zone could not be recovered: %s (point %d, edge %d-%d)",
                      a, b, why, r.vertex, r.blocking_edge[0], r.blocking_edge[1]);
        state.error = state.domain->source_file + ": " + buf;
        narration_ = state.error;
        return;
      }
      u.recovery.reset();
      ++u.segments_done;
    }
    progress_ = 0.9 * double(u.segments_done) / double(u.segments.size());
    return;
  }
  if (!u.delaunay_restored) {
    u.delaunay_restored = true;
    int flips = has_non_delaunay_edge(t) ? t.restore_delaunay_except_constraints() : 0;
    if (state.options.narrate) {
      std::snprintf(buf, sizeof buf, "every boundary segment is an edge (%d flips); %d Lawson flips restore the constrained Delaunay property",
                    u.recovery_flips, flips);
      narration_ = buf;
    }
    progress_ = 0.95;
    return;
  }
  int removed = t.remove_outside();
  u.outside_removed = true;
  u.points = t.points();
  u.triangles.clear();
  u.triangles.reserve(size_t(t.triangle_count()));
  // The storage itself, compacted by remove_outside (no ghost left): triangles() would copy it
  // whole, adjacency included, to hand out the same triangles in the same order.
  for (const Tri& tri : t.raw_triangles())
    if (!tri.is_ghost()) u.triangles.push_back(tri.v);
  if (state.options.narrate) {
    std::snprintf(buf, sizeof buf, "%d triangles outside the zone (beyond the outer loop, in holes and rings) removed; %zu remain",
                  removed, u.triangles.size());
    narration_ = buf;
  }
  progress_ = 1;
  done_ = true;
}

void RecoveryStage::draw(const PipelineState& state, SceneBuilder& out) const {
  const UnstructuredZone& u = state.unstructured;
  draw_rings(state, out);
  if (u.exists) {
    draw_triangulation(u.triangulation, out, Role::Triangle);
    const auto& pts = u.triangulation.points();
    if (u.recovery) {
      auto [a, b] = u.segments[u.segments_done];
      out.segment(pts[size_t(a)], pts[size_t(b)], Role::ActiveEdge);
      for (const auto& e : u.recovery->crossing()) out.segment(pts[size_t(e[0])], pts[size_t(e[1])], Role::Highlight);
    }
    if (last_flip_.added[0] >= 0 && !done_)
      out.segment(pts[size_t(last_flip_.added[0])], pts[size_t(last_flip_.added[1])], Role::NewTriangle);
  }
  draw_boundary(state, out);
}

// ---------------------------------------------------------------- smooth
SmoothStage::SmoothStage(const PipelineState& state) {
  done_ = !state.unstructured.exists || state.options.smoothing_sweeps <= 0;
}

// The zone's points and triangles are all that smoothing and the assembly need: the advancing
// front, the triangulation (with its adjacency, about 30 bytes a triangle) and the Delaunay front
// are dropped on the first sweep, in stepping and batch mode alike, so both modes still reach the
// same state (a checkpoint taken before holds them for seeking back). Dropped here rather than
// when the recovery ends so that the state at the end of recovery can still be inspected whole.
static void drop_triangulation(UnstructuredZone& u) {
  u.front.reset();
  u.delaunay_front.reset();
  u.recovery.reset();
  u.triangulation = Triangulation();
  u.last_insert = InsertResult{};
  std::vector<int>().swap(u.insert_order);  // swap: assigning {} would keep the capacity
}

// Two passes over the triangles (count, then fill) make the compressed rows with no vector per
// node. A node's corners come in triangle order; its neighbours are the other vertices of its
// triangles, sorted and without repeats.
void SmoothStage::build_stars(const UnstructuredZone& u) {
  const size_t first = u.boundary_points, rows = u.points.size() > first ? u.points.size() - first : 0;
  corner_start_.assign(rows + 1, 0);
  for (const auto& t : u.triangles)
    for (int v : t)
      if (size_t(v) >= first) ++corner_start_[size_t(v) - first + 1];
  for (size_t r = 0; r < rows; ++r) corner_start_[r + 1] += corner_start_[r];
  corners_.resize(size_t(corner_start_[rows]));
  std::vector<std::uint8_t> slot(corners_.size());  // where the node is in each corner's triangle
  {
    std::vector<int> next(corner_start_.begin(), corner_start_.end() - 1);
    for (const auto& t : u.triangles)
      for (int k = 0; k < 3; ++k)
        if (size_t(t[size_t(k)]) >= first) {
          const size_t c = size_t(next[size_t(t[size_t(k)]) - first]++);
          corners_[c] = t;
          slot[c] = std::uint8_t(k);
        }
  }
  neighbour_start_.assign(rows + 1, 0);
  neighbours_.clear();
  neighbours_.reserve(corners_.size());  // an interior node's star is closed: one neighbour per triangle
  // Round a closed star the vertex after i in each triangle (counter-clockwise) is every neighbour
  // once, and so is the vertex before i: the first are sorted, the second only checked against
  // them (a mark per node; half the sorting), unless one is missing (an open star), when both are
  // sorted together.
  std::vector<int> star, mark(u.points.size(), -1);
  for (size_t r = 0; r < rows; ++r) {
    const int i = int(first + r);
    const int c0 = corner_start_[r], c1 = corner_start_[r + 1];
    auto after = [&](int c) { return corners_[size_t(c)][(slot[size_t(c)] + 1u) % 3u]; };
    auto before = [&](int c) { return corners_[size_t(c)][(slot[size_t(c)] + 2u) % 3u]; };
    star.clear();
    for (int c = c0; c < c1; ++c) star.push_back(after(c));
    std::sort(star.begin(), star.end());
    star.erase(std::unique(star.begin(), star.end()), star.end());
    for (int v : star) mark[size_t(v)] = i;
    bool closed = true;
    for (int c = c0; c < c1; ++c) closed &= mark[size_t(before(c))] == i;
    if (!closed) {
      for (int c = c0; c < c1; ++c) star.push_back(before(c));
      std::sort(star.begin(), star.end());
      star.erase(std::unique(star.begin(), star.end()), star.end());
    }
    neighbours_.insert(neighbours_.end(), star.begin(), star.end());
    neighbour_start_[r + 1] = int(neighbours_.size());
  }
}

void SmoothStage::release_stars() {
  std::vector<int>().swap(neighbour_start_);
  std::vector<int>().swap(neighbours_);
  std::vector<int>().swap(corner_start_);
  std::vector<std::array<int, 3>>().swap(corners_);
}

void SmoothStage::step(PipelineState& state) {
  UnstructuredZone& u = state.unstructured;
  const size_t n = u.points.size(), first = u.boundary_points;
  if (u.sweeps_done == 0) drop_triangulation(u);
  if (corner_start_.empty()) build_stars(u);
  // One Gauss-Seidel sweep in point order: each interior node moves to the mean of its
  // neighbours, unless that would turn one of its triangles over, or would make the smallest
  // angle round it both smaller than before and smaller than kAngleBound degrees (30: the
  // quality target, so smoothing never takes a triangle below it that was above it).
  // Angles are compared through their sines (the smallest angle of a triangle is at most 60
  // degrees, where the sine grows with the angle): sin = 2 area / (product of the two longer edges).
  constexpr double kAngleBound = 30.0;
  const double sine_bound = std::sin(kAngleBound * M_PI / 180.0);
  // A move is decided by whether the worst sine is below the bound and, only then, by its value
  // (see the loop below). So a triangle whose sine is clearly above the bound is left out of the
  // minimum, which spares the two divisions and the square root of most triangles: with
  // sin = |cross| / sqrt(P), P = e0 e1 e2 / shortest, "sin >= bound (1 + 1e-9)" is
  // "cross^2 shortest >= bound^2 (1 + 1e-9)^2 e0 e1 e2", and the few roundings of either side
  // (relative 1e-15 while the squared edges lie in [1e-90, 1e90], where nothing that passes can
  // underflow or overflow) cannot make the computed sine fall below the bound. Every other
  // triangle takes the exact expression, smallest_angle_sine (star_optimisation.hpp, shared with the
  // max-min angle search), so the result is bit for bit the full minimum whenever
  // that is below the bound, and at least the bound otherwise.
  const double clear_factor = sine_bound * sine_bound * (1 + 1e-9) * (1 + 1e-9);
  auto worst_sine_round = [&](size_t r) {
    double worst = 1;
    for (int k = corner_start_[r], end = corner_start_[r + 1]; k < end; ++k) {
      const auto& v = corners_[size_t(k)];
      const Vec2 a = u.points[size_t(v[0])], b = u.points[size_t(v[1])], c = u.points[size_t(v[2])];
      if (orient2d(a, b, c) <= 0) return -1.0;  // inverted
      double e0 = dot2(b - c, b - c), e1 = dot2(c - a, c - a), e2 = dot2(a - b, a - b);
      double shortest = std::min({e0, e1, e2});
      const double twice_area = std::abs(cross(b - a, c - a)), product = e0 * e1 * e2;
      if (shortest >= 1e-90 && std::max({e0, e1, e2}) <= 1e90 &&
          twice_area * twice_area * shortest >= clear_factor * product)
        continue;  // clearly above the bound
      worst = std::min(worst, smallest_angle_sine(a, b, c));
    }
    return worst;
  };
  auto zone_quality = [&]() {
    double min_angle = 180, rr = 0;
    for (const auto& t : u.triangles) {
      TriangleQuality q = triangle_quality(u.points[size_t(t[0])], u.points[size_t(t[1])], u.points[size_t(t[2])]);
      min_angle = std::min(min_angle, q.min_angle_deg);
      rr += q.radius_ratio;
    }
    return std::pair<double, double>{min_angle, u.triangles.empty() ? 1.0 : rr / double(u.triangles.size())};
  };
  const bool narrate = state.options.narrate;
  std::pair<double, double> before{0, 0};
  if (narrate) before = zone_quality();
  size_t moved = 0, refused = 0, optimised = 0;
  double max_move = 0;
  // The neighbours' points are the cache misses of a sweep (the points are in front order, the
  // triangles' vertices in any): those of the node kAhead on are fetched while this one is done.
  constexpr size_t kAhead = 4;
  for (size_t i = first; i < n; ++i) {
    const size_t r = i - first;
    const int* nb = neighbours_.data() + neighbour_start_[r];
    const int count = neighbour_start_[r + 1] - neighbour_start_[r];
    if (r + kAhead < neighbour_start_.size() - 1)
      for (int k = neighbour_start_[r + kAhead], end = neighbour_start_[r + kAhead + 1]; k < end; ++k)
        __builtin_prefetch(&u.points[size_t(neighbours_[size_t(k)])]);
    if (count == 0) continue;
    Vec2 mean{0, 0};
    for (int k = 0; k < count; ++k) mean += u.points[size_t(nb[k])];
    mean /= double(count);
    Vec2 old = u.points[i];
    u.points[i] = mean;
    double new_worst = worst_sine_round(r);
    bool refuse = new_worst < 0;
    double old_worst = 1;
    if (new_worst < sine_bound) {  // only then does the old worst angle matter
      u.points[i] = old;
      old_worst = worst_sine_round(r);
      u.points[i] = mean;
      refuse = refuse || new_worst < old_worst;
    }
    if (refuse) {
      u.points[i] = old;
      ++refused;
    } else {
      ++moved;
    }
    // Still below the bound: the max-min angle search of star_optimisation.hpp for this node.
    if ((refuse ? old_worst : new_worst) < sine_bound && improve_star(u.points, std::span<const std::array<int, 3>>(corners_.data() + corner_start_[r], size_t(corner_start_[r + 1] - corner_start_[r])), i)) ++optimised;
    max_move = std::max(max_move, dist(old, u.points[i]));
  }
  ++u.sweeps_done;
  // Stop early once nothing moves any more (relative to the domain's size).
  const double tolerance = 1e-9 * state.domain->bounds().diagonal();
  done_ = u.sweeps_done >= state.options.smoothing_sweeps || max_move <= tolerance;
  if (done_) release_stars();
  progress_ = done_ ? 1.0 : double(u.sweeps_done) / double(state.options.smoothing_sweeps);
  if (narrate) {
    auto after = zone_quality();
    char buf[480];
    std::snprintf(buf, sizeof buf,
                  "sweep %d of %d: %zu interior nodes moved to the mean of their neighbours (largest move %.3g), %zu kept "
                  "(the move would invert a triangle or make an angle worse below %.0f deg), %zu still below it moved by "
                  "max-min angle search; min angle %.2f -> %.2f deg, mean radius ratio %.4f -> %.4f",
                  u.sweeps_done, state.options.smoothing_sweeps, moved, max_move, refused, kAngleBound, optimised,
                  before.first, after.first, before.second, after.second);
    narration_ = buf;
  }
}

void draw_unstructured(const PipelineState& state, SceneBuilder& out) {
  const UnstructuredZone& u = state.unstructured;
  for (const auto& t : u.triangles) out.triangle(u.points[size_t(t[0])], u.points[size_t(t[1])], u.points[size_t(t[2])], Role::Triangle);
}

void SmoothStage::draw(const PipelineState& state, SceneBuilder& out) const {
  draw_rings(state, out);
  draw_unstructured(state, out);
  draw_boundary(state, out);
}

}  // namespace hymesh
