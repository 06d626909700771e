// The recovery stage (see recovery_stage.hpp; paper §3.2).
#include "stages/recovery_stage.hpp"
#include "geometry/predicates.hpp"
#include "stages/delaunay_stage.hpp"
#include "stages/front_stage.hpp"
#include "stages/sample_boundary.hpp"
#include "stages/structured_zones.hpp"

namespace hymesh {

void RecoveryState::fingerprint(StateHasher& h) const {
  h.put(cursor), h.put(segments), h.put(segments_done), h.put(int(active.has_value()));
  if (active) {
    h.put(active->a()), h.put(active->b()), h.put(int(active->done()));
    for (const auto& e : active->crossing()) h.put(e);
  }
  h.put(flips), h.put(int(delaunay_restored));
}
static_assert(sizeof(void*) != 8 || sizeof(RecoveryState) == 8 + 24 + 8 + sizeof(std::optional<EdgeRecovery>) + 8,
              "RecoveryState changed: hash the new field in fingerprint(), count it in bytes()");

namespace {

// Whether some edge between two finite triangles fails the exact empty-circle test, tried from
// the triangle and in the argument order restore_delaunay_except_constraints() uses (the one in
// which the edge runs from its smaller end point to its larger). That pass flips only such edges,
// so when there is none it would change nothing and is skipped. This is the usual case: the front
// keeps its points clear of the boundary, so no recovery flip is needed, and Bowyer-Watson with
// exact predicates leaves every edge locally Delaunay. One scan of the adjacency decides, several
// times cheaper than the pass, which walks round an end point of every edge to find it.
bool has_non_delaunay_edge(const Triangulation& t) {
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

const char* recover_status_reason(RecoverStatus s) {
  return s == RecoverStatus::VertexOnSegment     ? "a point lies on it"
         : s == RecoverStatus::CrossesConstraint ? "it crosses another boundary segment"
         : s == RecoverStatus::NotInserted       ? "an end point is not a vertex"
                                                 : "no flip was possible";
}

}  // namespace

// The Delaunay front triangulates the zone itself: nothing to recover or remove.
bool RecoveryStage::applies(const PipelineState& state) const {
  const ZoneBoundary* b = zone_boundary(state);
  return b && b->exists && !state.get<TriangulationState>().result.complete;
}

void RecoveryStage::set_up(PipelineState& state) const {
  RecoveryState& r = own(state);
  int base = 0;
  for (const auto& loop : zone_boundary(state)->zone.loops) {
    const int n = int(loop.size());
    for (int k = 0; k < n; ++k) r.segments.push_back({base + k, base + (k + 1) % n});
    base += n;
  }
  state.record(event::SetUp{name()});
}

void RecoveryStage::advance(PipelineState& state) const {
  RecoveryState& r = own(state);
  TriangulationState& ts = state.get<TriangulationState>();
  Triangulation& t = ts.triangulation;
  if (r.segments_done < r.segments.size()) {
    auto [a, b] = r.segments[r.segments_done];
    if (!r.active) {
      r.active = t.begin_recovery(a, b);
      if (r.active->done())
        state.record(event::SegmentPresent{r.segments_done, a, b});
      else
        state.record(event::SegmentMissing{r.segments_done, a, b, r.active->crossing().size()});
    } else {
      FlipEvent flip;
      t.step_recovery(*r.active, &flip);
      ++r.flips;
      state.record(event::EdgeFlipped{r.segments_done, flip.removed, flip.added});
    }
    if (r.active->done()) {
      const RecoverResult& res = r.active->result();
      if (res.status != RecoverStatus::Recovered)
        // Cannot happen for our zones (front points keep clear of boundary segments); reported, not hidden.
        return state.fail(narrate("{}: boundary segment {}-{} of the unstructured zone could not be recovered: {} (point {}, "
                                  "edge {}-{})",
                                  state.domain->source_file, a, b, recover_status_reason(res.status), res.vertex,
                                  res.blocking_edge[0], res.blocking_edge[1]),
                          true);
      r.active.reset();
      ++r.segments_done;
    }
    return;
  }
  if (!r.delaunay_restored) {
    r.delaunay_restored = true;
    const int flips = has_non_delaunay_edge(t) ? t.restore_delaunay_except_constraints() : 0;
    state.record(event::DelaunayRestored{r.flips, flips});
    return;
  }
  const int removed = t.remove_outside();
  ZoneMesh& m = ts.result;
  m.points = t.points();
  m.triangles.clear();
  m.triangles.reserve(size_t(t.triangle_count()));
  // The storage itself, compacted by remove_outside (no ghost left): triangles() would copy it
  // whole, adjacency included, to hand out the same triangles in the same order.
  for (const Tri& tri : t.raw_triangles())
    if (!tri.is_ghost()) m.triangles.push_back(tri.v);
  m.complete = true;
  state.record(event::OutsideRemoved{removed, m.triangles.size()});
  r.cursor.done = true;
}

std::string RecoveryStage::describe(const PipelineState& state) const {
  const RecoveryState& r = own(state);
  if (find_event<event::SetUp>(state.events))
    return narrate("recovery set up: {} boundary segments of the zone to find among the triangulation's edges",
                   r.segments.size());
  if (const auto* e = find_event<event::SegmentPresent>(state.events))
    return narrate("segment {} ({}-{}): already an edge, marked as a constraint", e->segment, e->a, e->b);
  if (const auto* e = find_event<event::SegmentMissing>(state.events))
    return narrate("segment {} ({}-{}): {} edges cross it: flipping", e->segment, e->a, e->b, e->crossing);
  if (const auto* e = find_event<event::EdgeFlipped>(state.events)) {
    auto [a, b] = r.segments[e->segment];
    return narrate("segment {} ({}-{}): flipped edge {}-{} to {}-{}", e->segment, a, b, e->removed[0], e->removed[1],
                   e->added[0], e->added[1]);
  }
  if (const auto* e = find_event<event::DelaunayRestored>(state.events))
    return narrate("every boundary segment is an edge ({} flips); {} Lawson flips restore the constrained Delaunay property",
                   e->recovery_flips, e->lawson_flips);
  if (const auto* e = find_event<event::OutsideRemoved>(state.events))
    return narrate("{} triangles outside the zone (beyond the outer loop, in holes and rings) removed; {} remain",
                   e->removed, e->kept);
  return {};
}

double RecoveryStage::progress(const PipelineState& state) const {
  const RecoveryState& r = own(state);
  if (r.cursor.done) return 1;
  if (r.segments_done < r.segments.size() || r.segments.empty())
    return r.segments.empty() ? 0 : 0.9 * double(r.segments_done) / double(r.segments.size());
  return r.delaunay_restored ? 0.95 : 0.9;
}

namespace {

// A segment as world-space dashes (pieces 0, 2, 4, ... of 2 * dashes - 1 equal pieces): the
// Scene has no dashed line style, and an edge a flip removed is short enough to dash this way.
void dashed_segment(Vec2 a, Vec2 b, Role role, SceneBuilder& out, int dashes = 5) {
  const int pieces = 2 * dashes - 1;
  for (int k = 0; k < pieces; k += 2)
    out.segment(a + (b - a) * (double(k) / pieces), a + (b - a) * (double(k + 1) / pieces), role);
}

}  // namespace

void RecoveryStage::draw(const PipelineState& state, SceneBuilder& out) const {
  const RecoveryState& r = own(state);
  const Triangulation& t = state.get<TriangulationState>().triangulation;
  draw_rings(state, out);
  const auto& pts = t.points();
  if (r.delaunay_restored && !r.cursor.done) {
    // The next step removes what lies outside the zone: those triangles are marked first.
    const std::vector<uint8_t> outside = t.outside_marks();
    const std::vector<Tri>& tris = t.raw_triangles();
    for (size_t i = 0; i < tris.size(); ++i)
      if (!tris[i].is_ghost())
        out.triangle(pts[size_t(tris[i].v[0])], pts[size_t(tris[i].v[1])], pts[size_t(tris[i].v[2])],
                     outside[i] ? Role::Removed : Role::Triangle);
  } else {
    draw_triangulation(t, out, Role::Triangle);
  }
  // The boundary first: the segment at work is drawn over its line, never under it.
  draw_boundary(state, out);
  const auto* flip = r.cursor.done ? nullptr : find_event<event::EdgeFlipped>(state.events);
  // A note on the segment, beside it on its right (outside the zone), clear of the crossing edges.
  auto beside = [&](int a, int b) {
    const Vec2 p = pts[size_t(a)], q = pts[size_t(b)];
    return 0.5 * (p + q) - 0.6 * perp_left(q - p);
  };
  if (r.active) {
    auto [a, b] = r.segments[r.segments_done];
    for (const auto& e : r.active->crossing()) {
      out.segment(pts[size_t(e[0])], pts[size_t(e[1])], Role::Highlight);
      out.focus(pts[size_t(e[0])], pts[size_t(e[1])]);
    }
    out.segment(pts[size_t(a)], pts[size_t(b)], Role::ActiveEdge);
    out.focus(pts[size_t(a)], pts[size_t(b)]);
    if (find_event<event::SegmentMissing>(state.events))
      out.label(beside(a, b),
                narrate("segment {} missing: {} edge{} cross{} it", r.segments_done, r.active->crossing().size(),
                        r.active->crossing().size() == 1 ? "" : "s", r.active->crossing().size() == 1 ? "es" : ""),
                Role::Annotation);
  } else if (const auto* present = find_event<event::SegmentPresent>(state.events)) {
    // The segment just checked, found to be an edge already: the common case is shown too.
    out.segment(pts[size_t(present->a)], pts[size_t(present->b)], Role::ActiveEdge);
    out.focus(pts[size_t(present->a)], pts[size_t(present->b)]);
  } else if (flip) {
    // The flip that recovered the segment: the segment is an edge now.
    auto [a, b] = r.segments[flip->segment];
    out.segment(pts[size_t(a)], pts[size_t(b)], Role::ActiveEdge);
    out.focus(pts[size_t(a)], pts[size_t(b)]);
    out.label(beside(a, b), narrate("segment {} recovered", flip->segment), Role::Annotation);
  }
  if (flip && flip->added[0] >= 0) {
    const Vec2 p = pts[size_t(flip->removed[0])], q = pts[size_t(flip->removed[1])];
    dashed_segment(p, q, Role::FlipRemoved, out);
    out.segment(pts[size_t(flip->added[0])], pts[size_t(flip->added[1])], Role::FlipAdded);
    out.focus(p, q);
    out.focus(pts[size_t(flip->added[0])], pts[size_t(flip->added[1])]);
  }
}

}  // namespace hymesh
