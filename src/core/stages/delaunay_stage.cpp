// The Delaunay stage (see delaunay_stage.hpp; paper §3.2). Both triangulators give the Delaunay
// triangulation of the points on a convex region; the zone's boundary is then recovered.
#include "stages/delaunay_stage.hpp"
#include "mesh/hilbert.hpp"
#include "stages/front_stage.hpp"
#include "stages/sample_boundary.hpp"
#include "stages/structured_zones.hpp"

namespace hymesh {

void TriangulationState::fingerprint(StateHasher& h) const {
  h.put(cursor), h.put(triangulation.points());
  h.put(triangulation.raw_triangles().size());
  for (const Tri& t : triangulation.raw_triangles()) h.put(t.v), h.put(t.nb), h.put(t.edge);
  h.put(insert_order), h.put(inserted);
  h.put(int(delaunay_front.has_value()));
  if (delaunay_front) {
    h.put(delaunay_front->points());
    h.put(delaunay_front->triangles());
    for (const DelaunayFrontEdge& e : delaunay_front->front_edges()) h.put(e.a), h.put(e.b), h.put(e.id);
  }
  h.put(result);
}

std::size_t TriangulationState::bytes() const {
  std::size_t b = triangulation.points().size() * sizeof(Vec2) + triangulation.raw_triangles().size() * sizeof(Tri) +
                  heap_bytes(insert_order) + result.bytes();
  if (delaunay_front)
    b += delaunay_front->points().size() * sizeof(Vec2) + delaunay_front->triangles().size() * 12;
  return b;
}

void TriangulationState::release() {
  triangulation = Triangulation();
  last_insert = InsertResult{};
  std::vector<int>().swap(insert_order);  // swap: assigning {} would keep the capacity
  delaunay_front.reset();
}
static_assert(sizeof(void*) != 8 || sizeof(TriangulationState) == 8 + sizeof(Triangulation) + 24 + 8 + sizeof(InsertResult) +
                                                sizeof(std::optional<DelaunayFront>) + sizeof(ZoneMesh),
              "TriangulationState changed: hash the new field in fingerprint(), count it in bytes()");

bool DelaunayStage::applies(const PipelineState& state) const {
  const ZoneBoundary* b = zone_boundary(state);
  return b && b->exists;
}

void DelaunayStage::set_up(PipelineState& state) const {
  TriangulationState& t = own(state);
  const AdvancingFront& f = *state.get<FrontState>().front;
  if (lo_front_) {
    t.delaunay_front.emplace(f.points(), f.boundary_point_count(), f.loop_offsets());
    t.cursor.done = t.delaunay_front->done();
  } else {
    t.triangulation = Triangulation(f.points());
    t.triangulation.set_batch(!state.recording());
    t.insert_order = brio_order(f.points(), state.options.seed);
    t.cursor.done = t.insert_order.empty();
  }
  state.record(event::SetUp{name()});
}

void DelaunayStage::advance(PipelineState& state) const {
  if (lo_front_) return advance_delaunay_front(state);
  TriangulationState& t = own(state);
  const int k = t.insert_order[t.inserted++];
  t.last_insert = t.triangulation.insert(k);
  t.cursor.done = t.inserted == t.insert_order.size();
  if (!state.recording()) return;
  const InsertResult& r = t.last_insert;
  const Vec2 p = t.triangulation.points()[size_t(k)];
  if (r.status == InsertStatus::Duplicate) {
    state.record(event::PointSkipped{k, r.duplicate_of, p});
  } else if (r.status == InsertStatus::Deferred) {
    state.record(event::PointDeferred{k, p});
  } else {
    for (const auto& tri : r.walk) state.record(event::WalkVisited{k, tri});
    state.record(event::Located{k, p, r.located});
    for (const ConflictTest& c : r.tests) state.record(event::InCircleTested{k, c.v, c.in_conflict, c.circle});
    state.record(event::CavityFound{r.cavity.size(), r.outside_hull});
    state.record(event::PointInserted{k, r.created.size()});
  }
}

// Lo's Delaunay advancing front (paper §3.2): for each front edge, the visible point on its left
// whose circle through the edge holds no other visible point; one step makes one triangle.
void DelaunayStage::advance_delaunay_front(PipelineState& state) const {
  TriangulationState& t = own(state);
  DelaunayFront& df = *t.delaunay_front;
  df.step();  // one triangle per step in batch mode too, so step counts agree in both modes
  t.cursor.done = df.done();
  if (t.cursor.done) {
    if (df.status() != DelaunayFrontStatus::Done)
      return state.fail(narrate("{}: the Delaunay front stopped at edge {}-{}: {}", state.domain->source_file,
                                df.failed_edge().a, df.failed_edge().b, delaunay_front_status_name(df.status())),
                        true);
    // Constrained to the zone by construction: the result goes straight to smoothing.
    t.result.points = df.points();
    t.result.triangles.clear();
    for (const auto& tri : df.triangles()) t.result.triangles.push_back({int(tri[0]), int(tri[1]), int(tri[2])});
    t.result.complete = true;
  }
  if (!state.recording()) return;
  const DelaunayFrontStep& r = df.last_step();
  state.record(event::EdgeTaken{r.edge.id, r.edge.a, r.edge.b, dist(df.points()[r.edge.a], df.points()[r.edge.b]), 0});
  for (const DelaunayFrontCandidate& c : r.candidates) state.record(event::DelaunayCandidate{c.point, c.outcome});
  state.record(event::TriangleMade{r.triangle, r.edges_added, r.edges_cancelled});
}

std::string DelaunayStage::describe(const PipelineState& state) const {
  const TriangulationState& t = own(state);
  const std::size_t boundary_points = zone_boundary(state)->boundary_points;
  if (find_event<event::SetUp>(state.events)) {
    if (lo_front_)
      return narrate("Delaunay front set up: {} points, {} front edges (the zone's boundary), about {} triangles to make",
                     t.delaunay_front->points().size(), t.delaunay_front->front_size(),
                     t.delaunay_front->expected_triangle_count());
    return narrate("Delaunay set up: {} points ({} on the boundary) in BRIO order (Hilbert-sorted rounds)",
                   t.insert_order.size(), boundary_points);
  }
  if (const auto* made = find_event<event::TriangleMade>(state.events)) {
    const auto* edge = find_event<event::EdgeTaken>(state.events);
    const std::size_t candidates = count_events<event::DelaunayCandidate>(state.events);
    return narrate("front edge {} ({}-{}): {} candidate{} examined; point {} makes the empty-circle triangle ({}, {}, {}); "
                   "{} edge{} joined the front, {} cancelled",
                   edge->id, edge->a, edge->b, candidates, candidates == 1 ? "" : "s", made->v[2], made->v[0], made->v[1],
                   made->v[2], made->edges_added, made->edges_added == 1 ? "" : "s", made->edges_cancelled);
  }
  if (const auto* e = find_event<event::PointSkipped>(state.events))
    return narrate("point {} ({:.6g}, {:.6g}) coincides with point {}: skipped", e->point, e->at.x, e->at.y, e->duplicate_of);
  if (const auto* e = find_event<event::PointDeferred>(state.events))
    return narrate("point {} ({:.6g}, {:.6g}): all points so far collinear, deferred", e->point, e->at.x, e->at.y);
  const auto* located = find_event<event::Located>(state.events);
  const auto* cavity = find_event<event::CavityFound>(state.events);
  const auto* inserted = find_event<event::PointInserted>(state.events);
  if (!located || !cavity || !inserted) return {};
  return narrate("point {} ({:.6g}, {:.6g}): in triangle ({}, {}, {}); {} circumcircle{} contain it{} -> cavity removed, "
                 "{} new triangles",
                 located->point, located->at.x, located->at.y, located->triangle[0], located->triangle[1],
                 located->triangle[2], cavity->triangles, cavity->triangles == 1 ? "" : "s",
                 cavity->outside_hull ? " (and it lies outside the hull)" : "", inserted->created);
}

double DelaunayStage::progress(const PipelineState& state) const {
  const TriangulationState& t = own(state);
  if (t.cursor.done) return 1.0;
  if (t.delaunay_front) return t.delaunay_front->progress();
  return t.insert_order.empty() ? 0.0 : double(t.inserted) / double(t.insert_order.size());
}

void draw_triangulation(const Triangulation& t, SceneBuilder& out, Role role) {
  const auto& pts = t.points();
  for (const Tri& tri : t.raw_triangles())
    if (!tri.is_ghost()) out.triangle(pts[size_t(tri.v[0])], pts[size_t(tri.v[1])], pts[size_t(tri.v[2])], role);
}

void DelaunayStage::draw(const PipelineState& state, SceneBuilder& out) const {
  const TriangulationState& t = own(state);
  draw_rings(state, out);
  if (t.delaunay_front) {
    const DelaunayFront& df = *t.delaunay_front;
    const auto& pts = df.points();
    for (const auto& tri : df.triangles()) out.triangle(pts[tri[0]], pts[tri[1]], pts[tri[2]], Role::Triangle);
    for (const DelaunayFrontEdge& e : df.front_edges()) out.segment(pts[e.a], pts[e.b], Role::FrontEdge);
    const DelaunayFrontStep& r = df.last_step();
    if (find_event<event::TriangleMade>(state.events) && r.found && !t.cursor.done) {
      out.triangle(pts[r.triangle[0]], pts[r.triangle[1]], pts[r.triangle[2]], Role::NewTriangle);
      out.circle(r.circle.center, r.circle.radius, Role::Circumcircle);
      out.segment(pts[r.edge.a], pts[r.edge.b], Role::ActiveEdge);
      for (int k = 0; k < 3; ++k) out.focus(pts[r.triangle[size_t(k)]]);
      for (const StepEvent& e : state.events)
        if (const auto* c = std::get_if<event::DelaunayCandidate>(&e)) {
          out.point(pts[c->point], c->outcome == DelaunayFrontOutcome::Chosen ? Role::NewPoint : Role::Rejected);
          out.focus(pts[c->point]);
        }
    }
    draw_boundary(state, out);
    return;
  }
  const auto& pts = t.triangulation.points();
  draw_triangulation(t.triangulation, out, Role::Triangle);
  const InsertResult& r = t.last_insert;
  if (t.cursor.set_up && t.inserted > 0 && !t.cursor.done) {
    for (const auto& c : r.cavity) out.triangle(pts[size_t(c[0])], pts[size_t(c[1])], pts[size_t(c[2])], Role::Cavity);
    for (const auto& c : r.created) {
      out.triangle(pts[size_t(c[0])], pts[size_t(c[1])], pts[size_t(c[2])], Role::NewTriangle);
      for (int k = 0; k < 3; ++k) out.focus(pts[size_t(c[size_t(k)])]);  // the created fan covers the cavity
    }
    for (const Circle& c : r.cavity_circles) out.circle(c.center, c.radius, Role::Circumcircle);
    out.point(pts[size_t(t.insert_order[t.inserted - 1])], Role::NewPoint);
  }
  for (size_t i = t.inserted; i < t.insert_order.size(); ++i) out.point(pts[size_t(t.insert_order[i])], Role::Candidate);
  draw_boundary(state, out);
}

// ---------------------------------------------------------------------------------------------
// Sub-steps (Stage::sub_step_count): the events of one step, drawn one more at a time over the
// state before it. The step itself is never divided: its events were recorded when it was taken
// (on a copy of the state, Pipeline::look_ahead), so the mesh is the same at either granularity.

std::size_t DelaunayStage::sub_step_count(const PipelineState& after) const {
  const bool divided = find_event<event::PointInserted>(after.events) || find_event<event::TriangleMade>(after.events);
  return divided ? after.events.size() : 1;
}

namespace {

Vec2 centroid(const std::array<Vec2, 3>& v) { return (v[0] + v[1] + v[2]) / 3.0; }

}  // namespace

void DelaunayStage::draw_sub_step(const PipelineState& before, const PipelineState& after, std::size_t k,
                                  SceneBuilder& out) const {
  const TriangulationState& t = own(before);
  const std::vector<StepEvent>& events = after.events;
  k = std::min(k, events.size());
  draw_rings(before, out);
  if (t.delaunay_front) {  // Lo's front: the edge, then one candidate's in-circle test at a time
    const DelaunayFront& df = *t.delaunay_front;
    const auto& pts = df.points();
    for (const auto& tri : df.triangles()) out.triangle(pts[tri[0]], pts[tri[1]], pts[tri[2]], Role::Triangle);
    for (const DelaunayFrontEdge& e : df.front_edges()) out.segment(pts[e.a], pts[e.b], Role::FrontEdge);
    const auto* edge = find_event<event::EdgeTaken>(events);
    if (edge) {
      const Vec2 a = pts[edge->a], b = pts[edge->b];
      out.segment(a, b, Role::ActiveEdge);
      out.focus(a, b);
      for (std::size_t i = 0; i < k; ++i) {
        const auto* c = std::get_if<event::DelaunayCandidate>(&events[i]);
        if (!c) continue;
        const bool last = i + 1 == k;
        const Vec2 q = pts[c->point];
        out.focus(q);
        if (!last) {  // an earlier candidate: its verdict only
          out.point(q, c->outcome == DelaunayFrontOutcome::Chosen ? Role::Accepted : Role::Rejected);
          continue;
        }
        out.point(q, Role::Candidate);
        if (c->outcome != DelaunayFrontOutcome::NotLeft) {  // the circle through a, b and the candidate
          const Vec2 u = b - a, w = q - a;
          const double d = 2.0 * cross(u, w);
          if (d != 0) {
            const double u2 = dot2(u, u), w2 = dot2(w, w);
            const Vec2 offset{(w.y * u2 - u.y * w2) / d, (u.x * w2 - w.x * u2) / d};
            out.circle(a + offset, norm(offset), Role::Circumcircle);
          }
        }
        out.segment(a, q, Role::Candidate);
        out.segment(b, q, Role::Candidate);
        out.label(q, narrate("point {}: {}", c->point, delaunay_front_outcome_name(c->outcome)));
      }
    }
    draw_boundary(before, out);
    return;
  }
  const auto& pts = t.triangulation.points();
  auto corners = [&](const std::array<int, 3>& v) {
    return std::array<Vec2, 3>{pts[size_t(v[0])], pts[size_t(v[1])], pts[size_t(v[2])]};
  };
  auto triangle = [&](const std::array<int, 3>& v, Role role) {
    const auto c = corners(v);
    out.triangle(c[0], c[1], c[2], role);
    for (const Vec2& p : c) out.focus(p);
  };
  draw_triangulation(t.triangulation, out, Role::Triangle);
  const auto* located = find_event<event::Located>(events);
  std::vector<std::array<int, 3>> cavity;  // so far (finite triangles)
  std::optional<Vec2> walk_from;
  // The walk is drawn while it is the sub-step shown (once the cavity search starts, the cavity is).
  const bool walking = k > 0 && (std::holds_alternative<event::WalkVisited>(events[k - 1]) ||
                                 std::holds_alternative<event::Located>(events[k - 1]));
  for (std::size_t i = 0; i < k; ++i) {
    const StepEvent& e = events[i];
    const bool last = i + 1 == k;
    if (const auto* w = std::get_if<event::WalkVisited>(&e)) {  // the walk so far, with its path
      if (w->triangle[2] < 0 || !walking) continue;
      triangle(w->triangle, last ? Role::Located : Role::Highlight);
      const Vec2 c = centroid(corners(w->triangle));
      if (walk_from) out.arrow(*walk_from, c, Role::Candidate);
      walk_from = c;
    } else if (const auto* l = std::get_if<event::Located>(&e)) {
      if (l->triangle[2] < 0) continue;  // outside the hull: the cavity starts at a ghost
      if (last) {
        triangle(l->triangle, Role::Located);
        if (walk_from) out.arrow(*walk_from, centroid(corners(l->triangle)), Role::Candidate);
        out.label(centroid(corners(l->triangle)), narrate("point {} is in this triangle", l->point));
      } else {
        cavity.push_back(l->triangle);  // the located triangle is the cavity's first
      }
    } else if (const auto* c = std::get_if<event::InCircleTested>(&e)) {
      const bool ghost = c->triangle[2] < 0;
      if (c->inside && !ghost && !last) cavity.push_back(c->triangle);
      if (!last) continue;
      for (const auto& v : cavity) triangle(v, Role::Cavity);
      if (ghost) {
        const Vec2 a = pts[size_t(c->triangle[0])], b = pts[size_t(c->triangle[1])];
        out.segment(a, b, c->inside ? Role::ActiveEdge : Role::FrontEdge);
        out.focus(a, b);
        out.label((a + b) / 2.0, c->inside ? "beyond this hull edge: the outside joins" : "not beyond this hull edge");
        continue;
      }
      triangle(c->triangle, c->inside ? Role::Cavity : Role::Highlight);
      out.circle(c->circle.center, c->circle.radius, Role::Circumcircle);
      out.label(centroid(corners(c->triangle)), c->inside ? "inside the circle: joins the cavity" : "outside the circle: stays");
    } else if (std::holds_alternative<event::CavityFound>(e)) {  // the hole the new triangles fill
      const InsertResult& r = own(after).last_insert;
      for (const auto& v : r.cavity) triangle(v, Role::Cavity);
      for (const Circle& circle : r.cavity_circles) out.circle(circle.center, circle.radius, Role::Circumcircle);
      for (const auto& v : r.created)  // the cavity's boundary: each new triangle's edge opposite the point
        out.segment(pts[size_t(v[0])], pts[size_t(v[1])], Role::ActiveEdge);
    }
  }
  if (located) out.point(located->at, Role::NewPoint), out.focus(located->at);
  for (size_t i = t.inserted + 1; i < t.insert_order.size(); ++i) out.point(pts[size_t(t.insert_order[i])], Role::Candidate);
  draw_boundary(before, out);
}

}  // namespace hymesh
