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
static_assert(sizeof(TriangulationState) == 8 + sizeof(Triangulation) + 24 + 8 + sizeof(InsertResult) +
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
    state.record(event::Located{k, p, r.located});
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

}  // namespace hymesh
