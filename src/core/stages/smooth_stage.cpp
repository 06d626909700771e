// The smoothing stage (see smooth_stage.hpp; paper §3.2, step 5).
#include "stages/smooth_stage.hpp"
#include "mesh/hybrid_mesh.hpp"
#include "stages/front_stage.hpp"
#include "stages/recovery_stage.hpp"
#include "stages/sample_boundary.hpp"
#include "stages/structured_zones.hpp"
#include <algorithm>

namespace hymesh {

const ZoneMesh* zone_mesh(const PipelineState& state) {
  if (const SmoothingState* s = state.find<SmoothingState>(); s && s->cursor.set_up) return &s->mesh;
  if (const TriangulationState* t = state.find<TriangulationState>(); t && t->result.complete) return &t->result;
  return nullptr;
}

bool SmoothStage::applies(const PipelineState& state) const {
  return state.options.smoothing_sweeps > 0 && zone_mesh(state) != nullptr;
}

void SmoothStage::set_up(PipelineState& state) const {
  SmoothingState& s = own(state);
  // The working data of the earlier stages is dropped; a state a checkpoint still shares is
  // replaced by what release() would leave of it rather than copied first just to be released.
  const PipelineState& read = state;
  if (state.shared<TriangulationState>()) {
    s.mesh = read.get<TriangulationState>().result;
    state.replace(read.get<TriangulationState>().released());
  } else {
    TriangulationState& t = state.get<TriangulationState>();
    s.mesh = std::move(t.result);
    t.result = ZoneMesh{};
    t.release();
  }
  if (state.shared<FrontState>()) state.replace(read.get<FrontState>().released());
  else state.get<FrontState>().release();
  if (const RecoveryState* r = read.find<RecoveryState>()) {
    if (state.shared<RecoveryState>()) state.replace(r->released());
    else state.get<RecoveryState>().release();
  }
  s.stars = build_star_rows(s.mesh.triangles, zone_boundary(state)->boundary_points, s.mesh.points.size());
  state.record(event::SetUp{name()});
}

namespace {

struct ZoneQuality {
  double min_angle = 180, mean_radius_ratio = 1;
};
ZoneQuality zone_quality(const std::vector<Vec2>& points, const std::vector<std::array<int, 3>>& triangles) {
  ZoneQuality q;
  double rr = 0;
  for (const auto& t : triangles) {
    TriangleQuality tq = triangle_quality(points[size_t(t[0])], points[size_t(t[1])], points[size_t(t[2])]);
    q.min_angle = std::min(q.min_angle, tq.min_angle_deg);
    rr += tq.radius_ratio;
  }
  if (!triangles.empty()) q.mean_radius_ratio = rr / double(triangles.size());
  return q;
}

}  // namespace

void SmoothStage::advance(PipelineState& state) const {
  SmoothingState& s = own(state);
  const bool recording = state.recording();
  std::vector<NodeMoveRecord> moves;
  // One record a node, and one event each (two for a star optimised): reserved exactly rather
  // than grown by doubling, which at a million elements would hold twice the memory.
  if (recording) moves.reserve(s.mesh.points.size() - zone_boundary(state)->boundary_points);
  const SweepSummary sum =
      laplacian_sweep(s.mesh.points, s.stars, zone_boundary(state)->boundary_points, recording ? &moves : nullptr);
  ++s.sweeps_done;
  // Stop early once nothing moves any more (relative to the domain's size).
  const double tolerance = 1e-9 * state.domain->bounds().diagonal();
  s.cursor.done = s.sweeps_done >= state.options.smoothing_sweeps || sum.largest_move <= tolerance;
  if (s.cursor.done) s.stars = StarRows{};
  if (!recording) return;
  state.events.reserve(state.events.size() + moves.size() + sum.optimised + 1);
  for (const NodeMoveRecord& m : moves) {
    if (m.move == SmoothingMove::Moved)
      state.record(event::NodeMoved{m.node, m.from, m.mean});
    else
      state.record(event::MoveRefused{m.node, m.from, m.mean,
                                      m.move == SmoothingMove::RefusedInverted ? event::Refusal::Inverted
                                                                               : event::Refusal::AngleWorse});
    if (m.optimised) state.record(event::StarOptimised{m.node, m.move == SmoothingMove::Moved ? m.mean : m.from, m.to});
  }
  state.record(
      event::SweepDone{s.sweeps_done, state.options.smoothing_sweeps, sum.moved, sum.refused, sum.optimised, sum.largest_move});
}

std::string SmoothStage::describe(const PipelineState& state) const {
  const SmoothingState& s = own(state);
  if (find_event<event::SetUp>(state.events))
    return narrate("smoothing set up: {} triangles, {} interior nodes (the {} boundary and ring nodes never move), their "
                   "stars built; the front and the triangulation's adjacency released",
                   s.mesh.triangles.size(), s.mesh.points.size() - zone_boundary(state)->boundary_points,
                   zone_boundary(state)->boundary_points);
  const auto* e = find_event<event::SweepDone>(state.events);
  if (!e) return {};
  // The mesh before the sweep: every node the sweep visited has an event with its old position
  // (the sweep visits each node once), every other node stayed where it was.
  std::vector<Vec2> before_points = s.mesh.points;
  for (const StepEvent& ev : state.events) {
    if (const auto* mv = std::get_if<event::NodeMoved>(&ev)) before_points[size_t(mv->node)] = mv->from;
    else if (const auto* rf = std::get_if<event::MoveRefused>(&ev)) before_points[size_t(rf->node)] = rf->from;
  }
  const ZoneQuality before = zone_quality(before_points, s.mesh.triangles);
  const ZoneQuality after = zone_quality(s.mesh.points, s.mesh.triangles);
  return narrate("sweep {} of {}: {} interior nodes moved to the mean of their neighbours (largest move {:.3g}), {} kept "
                 "(the move would invert a triangle or make an angle worse below {:.0f} deg), {} still below it moved by "
                 "max-min angle search; min angle {:.2f} -> {:.2f} deg, mean radius ratio {:.4f} -> {:.4f}",
                 e->sweep, e->of, e->moved, e->largest_move, e->refused, kSmoothingAngleBound, e->optimised,
                 before.min_angle, after.min_angle, before.mean_radius_ratio, after.mean_radius_ratio);
}

double SmoothStage::progress(const PipelineState& state) const {
  const SmoothingState& s = own(state);
  return s.cursor.done ? 1.0 : double(s.sweeps_done) / double(std::max(1, state.options.smoothing_sweeps));
}

void draw_unstructured(const PipelineState& state, SceneBuilder& out) {
  if (const ZoneMesh* m = zone_mesh(state))
    for (const auto& t : m->triangles)
      out.triangle(m->points[size_t(t[0])], m->points[size_t(t[1])], m->points[size_t(t[2])], Role::Triangle);
}

void SmoothStage::draw(const PipelineState& state, SceneBuilder& out) const {
  draw_rings(state, out);
  draw_unstructured(state, out);
  draw_boundary(state, out);
  // After the last sweep the picture is the final mesh (the figure `render` makes of a finished
  // pipeline): no sweep drawn over it.
  if (!find_event<event::SweepDone>(state.events) || own(state).cursor.done) return;
  // The sweep just done: each node's move as an arrow from its old position to the mean of its
  // neighbours, each refused move to where the mean was (a cross there, and why), and for each
  // node the max-min angle search moved, its star (the triangles round it, as they are now)
  // with its position before the search and after.
  const ZoneMesh& m = own(state).mesh;
  std::vector<int> optimised;
  for (const StepEvent& e : state.events)
    if (const auto* o = std::get_if<event::StarOptimised>(&e)) optimised.push_back(o->node);
  std::sort(optimised.begin(), optimised.end());
  for (const auto& t : m.triangles)
    if (std::any_of(t.begin(), t.end(), [&](int v) { return std::binary_search(optimised.begin(), optimised.end(), v); }))
      out.triangle(m.points[size_t(t[0])], m.points[size_t(t[1])], m.points[size_t(t[2])], Role::Star);
  for (const StepEvent& e : state.events) {
    if (const auto* mv = std::get_if<event::NodeMoved>(&e)) {
      out.arrow(mv->from, mv->to, Role::Displacement);
    } else if (const auto* rf = std::get_if<event::MoveRefused>(&e)) {
      out.arrow(rf->from, rf->to, Role::Refused);
      out.point(rf->to, Role::Refused);
      out.label(rf->to, rf->why == event::Refusal::Inverted ? "refused: inverts" : "refused: < 30°",
                Role::Annotation);
    } else if (const auto* o = std::get_if<event::StarOptimised>(&e)) {
      out.arrow(o->from, o->to, Role::Displacement);
      out.point(o->from, Role::Candidate);
      out.point(o->to, Role::NewPoint);
    }
  }
}

}  // namespace hymesh
