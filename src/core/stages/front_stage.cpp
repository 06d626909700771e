// The advancing-front stage (see front_stage.hpp; paper §3.2).
#include "stages/front_stage.hpp"
#include "stages/sample_boundary.hpp"
#include "stages/narrow_gaps.hpp"
#include "stages/structured_zones.hpp"
#include <algorithm>

namespace hymesh {

void FrontState::fingerprint(StateHasher& h) const {
  h.put(cursor), h.put(boundary);
  h.put(int(front.has_value()));
  if (!front) return;
  h.put(front->points());
  for (const FrontEdge& e : front->front_edges()) h.put(e.a), h.put(e.b), h.put(e.id);
  h.put(front->edges_processed()), h.put(front->edges_retired()), h.put(front->edges_closed());
}

std::size_t FrontState::bytes() const {
  // Front: point (16), grid link (4), out edge target and id (8), two heap entries (2 x 24).
  return boundary.bytes() + (front ? front->points().size() * (16 + 4 + 8 + 48) : 0);
}
static_assert(sizeof(void*) != 8 || sizeof(FrontState) == 8 + sizeof(ZoneBoundary) + sizeof(std::optional<AdvancingFront>),
              "FrontState changed: hash the new field in fingerprint(), count it in bytes()");

const ZoneBoundary* zone_boundary(const PipelineState& state) {
  const FrontState* f = state.find<FrontState>();
  return f && f->cursor.set_up ? &f->boundary : nullptr;
}

namespace {

// Which loops bound the unstructured zone, with the zone on their left, and where their points
// come from.
ZoneBoundary build_zone(PipelineState& state) {
  ZoneBoundary u;
  const Domain& d = *state.domain;
  const std::vector<LoopSamples>& samples = state.get<SampleState>().loops;
  const std::vector<RingZone>& rings = state.get<StructuredState>().rings;
  u.exists = true;
  std::vector<bool> has_ring(d.loops.size(), false), is_ring_outer(d.loops.size(), false);
  for (const RingZone& r : rings) {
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
    u.zone.loops.push_back(samples[l].points);
    u.loop_tag.push_back(int(l));
    for (size_t k = 0; k < samples[l].points.size(); ++k) u.ring_node.emplace_back(-1, -1);
  }
  for (size_t r = 0; r < rings.size(); ++r) {
    const StructuredGrid& g = rings[r].grid;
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
  return u;
}

}  // namespace

// Rings reaching the domain's outer loop leave no unstructured zone.
bool FrontStage::applies(const PipelineState& state) const {
  if (const StructuredState* s = state.find<StructuredState>())
    for (const RingZone& r : s->rings)
      if (r.outer_is_domain_boundary) return false;
  return true;
}

namespace {

// A warning per pair of zone loops closer than the density allows without slivers.
void warn_of_narrow_gaps(PipelineState& state, const ZoneBoundary& u) {
  const Domain& d = *state.domain;
  const std::vector<RingZone>& rings = state.get<StructuredState>().rings;
  auto loop_name = [&](int zone_loop) {
    const int tag = u.loop_tag[size_t(zone_loop)];
    if (tag >= 0) return "loop '" + d.loops[size_t(tag)].name + "' (" + d.loops[size_t(tag)].json_path + ")";
    const ZoneSpec& z = d.zones[size_t(rings[size_t(-1 - tag)].zone)];
    return "the ring around '" + d.loops[size_t(z.inner_loop)].name + "' (" + z.json_path + ")";
  };
  for (const NarrowGap& g : find_narrow_gaps(u.zone.loops, d.density))
    state.warnings.push_back(narrate("{}: {} and {} are {:.3g} apart near ({:.6g}, {:.6g}), where h = {:.3g}: narrower than "
                                     "h / (2 sqrt 3), so triangles below 30° are unavoidable there (a smaller h near "
                                     "the gap avoids them)",
                                     d.source_file, loop_name(g.loop_a), loop_name(g.loop_b), g.width, g.at.x, g.at.y, g.h));
}

}  // namespace

void FrontStage::set_up(PipelineState& state) const {
  FrontState& f = own(state);
  f.boundary = build_zone(state);
  warn_of_narrow_gaps(state, f.boundary);
  f.front.emplace(f.boundary.zone, state.domain->density);
  f.cursor.done = f.front->done();
  state.record(event::SetUp{name()});
}

void FrontStage::advance(PipelineState& state) const {
  FrontState& fs = own(state);
  AdvancingFront& f = *fs.front;
  f.step(state.domain->density);
  fs.cursor.done = f.done();
  if (f.limit_reached())
    return state.fail(state.domain->source_file + ": density: the advancing front reached its limit of " +
                      std::to_string(f.params().max_points) + " points");
  if (!state.recording()) return;
  const FrontStepRecord& r = f.last_step();
  state.record(event::EdgeTaken{r.edge.id, r.edge.a, r.edge.b, r.edge_length, r.size});
  for (const FrontCandidate& c : r.candidates)
    state.record(event::CandidateTested{c.position, c.height_factor, c.outcome, c.blocker});
  if (r.accepted)
    state.record(event::PointAccepted{r.new_point, f.points()[r.new_point]});
  else if (r.closing_point >= 0)
    state.record(event::EdgeClosed{r.closing_point, r.cancelled_edges});
  else
    state.record(event::EdgeRetired{});
}

std::string FrontStage::describe(const PipelineState& state) const {
  const FrontState& fs = own(state);
  if (find_event<event::SetUp>(state.events))
    return narrate("front set up: {} loops, {} boundary points, {} front edges (shortest first)",
                   fs.boundary.zone.loops.size(), fs.boundary.boundary_points, fs.front->front_size());
  const auto* edge = find_event<event::EdgeTaken>(state.events);
  if (!edge) return {};
  std::string out = narrate("edge {} ({}-{}, length {:.4g}): ideal side s={:.4g}; ", edge->id, edge->a, edge->b,
                            edge->length, edge->size);
  for (const StepEvent& e : state.events) {
    if (const auto* c = std::get_if<event::CandidateTested>(&e)) {
      out += narrate("({:.4g}, {:.4g}) x{:.1f} {}", c->at.x, c->at.y, c->height_factor, candidate_outcome_name(c->outcome));
      if (c->blocker >= 0) out += narrate(" {}", c->blocker);
      out += "; ";
    } else if (const auto* a = std::get_if<event::PointAccepted>(&e)) {
      out += narrate("point {} added", a->point);
    } else if (const auto* cl = std::get_if<event::EdgeClosed>(&e)) {
      out += narrate("closed with existing point {} ({} front edges cancelled)", cl->point, cl->cancelled);
    } else if (std::holds_alternative<event::EdgeRetired>(e)) {
      out += "edge retired";
    }
  }
  return out;
}

double FrontStage::progress(const PipelineState& state) const {
  const FrontState& fs = own(state);
  return fs.cursor.done ? 1.0 : fs.front ? fs.front->progress() : 0.0;
}

namespace {

// Why a candidate was rejected, with what rejected it: "too close to point 52".
std::string rejection_text(const event::CandidateTested& c) {
  switch (c.outcome) {
    case CandidateOutcome::TooCloseToPoint: return narrate("x{:.1f}: too close to point {}", c.height_factor, c.blocker);
    case CandidateOutcome::TooCloseToBoundary:
      return narrate("x{:.1f}: too close to boundary segment {}", c.height_factor, c.blocker);
    default: return narrate("x{:.1f}: {}", c.height_factor, candidate_outcome_name(c.outcome));
  }
}

}  // namespace

void FrontStage::draw(const PipelineState& state, SceneBuilder& out) const {
  const FrontState& fs = own(state);
  draw_boundary(state, out);
  draw_rings(state, out);
  if (!fs.front) {  // not set up yet: the sampled boundary is what there is
    draw_sample_points(state, out);
    return;
  }
  const AdvancingFront& f = *fs.front;
  const auto& pts = f.points();
  // The crowd's markers follow the zoom (figure_geometry.hpp spaced_markers): the typical spacing
  // is the median length of the zone's boundary segments, fixed for the whole stage.
  std::vector<double> lengths;
  for (const auto& loop : fs.boundary.zone.loops)
    for (size_t k = 0; k < loop.size(); ++k) lengths.push_back(dist(loop[k], loop[(k + 1) % loop.size()]));
  if (!lengths.empty()) {
    std::nth_element(lengths.begin(), lengths.begin() + std::ptrdiff_t(lengths.size() / 2), lengths.end());
    out.point_spacing(lengths[lengths.size() / 2]);
  }
  // Front edges are drawn over the points (figure::drawn_over_points), whatever the order here.
  for (const FrontEdge& e : f.front_edges()) out.segment(pts[e.a], pts[e.b], Role::FrontEdge);
  for (size_t i = 0; i < pts.size(); ++i) out.point(pts[i], i < f.boundary_point_count() ? Role::Sample : Role::Accepted);
  const auto* edge = find_event<event::EdgeTaken>(state.events);
  const FrontStepRecord& r = f.last_step();
  if (edge && !fs.cursor.done) {
    out.segment(pts[edge->a], pts[edge->b], Role::ActiveEdge);
    out.focus(pts[edge->a], pts[edge->b]);
    Vec2 last = r.midpoint;
    for (const StepEvent& e : state.events)
      if (const auto* c = std::get_if<event::CandidateTested>(&e)) {
        out.point(c->at, c->outcome == CandidateOutcome::Accepted ? Role::NewPoint : Role::Rejected);
        out.focus(c->at);
        if (c->outcome != CandidateOutcome::Accepted) out.label(c->at, rejection_text(*c), Role::Annotation);
        if (c->outcome == CandidateOutcome::TooCloseToPoint && c->blocker >= 0 && size_t(c->blocker) < pts.size()) {
          out.point(pts[size_t(c->blocker)], Role::Highlight);  // the point that rejected it
          out.focus(pts[size_t(c->blocker)]);
        }
        last = c->at;
      }
    if (r.circle_radius > 0) {
      out.circle(r.circle_centre, r.circle_radius, Role::ProximityCircle);
      out.focus(r.circle_centre - Vec2{r.circle_radius, r.circle_radius}, r.circle_centre + Vec2{r.circle_radius, r.circle_radius});
    }
    out.arrow(r.midpoint, last, Role::Candidate);
  }
}

// Sub-steps (Stage::sub_step_count): the edge taken, then one candidate's tests at a time (its
// proximity circle and verdict), over the front as it was before the step; the decision is the
// step itself.
std::size_t FrontStage::sub_step_count(const PipelineState& after) const {
  return find_event<event::EdgeTaken>(after.events) ? after.events.size() : 1;
}

void FrontStage::draw_sub_step(const PipelineState& before, const PipelineState& after, std::size_t k,
                               SceneBuilder& out) const {
  const FrontState& fs = own(before);
  draw_boundary(before, out);
  draw_rings(before, out);
  if (!fs.front) return draw_sample_points(before, out);
  const AdvancingFront& f = *fs.front;
  const auto& pts = f.points();
  for (const FrontEdge& e : f.front_edges()) out.segment(pts[e.a], pts[e.b], Role::FrontEdge);
  for (size_t i = 0; i < pts.size(); ++i) out.point(pts[i], i < f.boundary_point_count() ? Role::Sample : Role::Accepted);
  const auto* edge = find_event<event::EdgeTaken>(after.events);
  if (!edge) return;
  const FrontStepRecord& r = own(after).front->last_step();
  out.segment(pts[edge->a], pts[edge->b], Role::ActiveEdge);
  out.focus(pts[edge->a], pts[edge->b]);
  std::size_t candidate = 0;
  for (std::size_t i = 0; i < std::min(k, after.events.size()); ++i) {
    const auto* c = std::get_if<event::CandidateTested>(&after.events[i]);
    if (!c) continue;
    const bool last = i + 1 == k;
    const bool accepted = c->outcome == CandidateOutcome::Accepted;
    out.focus(c->at);
    if (last) {
      out.arrow(r.midpoint, c->at, Role::Candidate);
      out.point(c->at, accepted ? Role::NewPoint : Role::Rejected);
      if (candidate < r.candidates.size() && r.candidates[candidate].h > 0) {
        const double radius = f.params().alpha * r.candidates[candidate].h;
        out.circle(c->at, radius, Role::ProximityCircle);
        out.focus(c->at - Vec2{radius, radius}, c->at + Vec2{radius, radius});
      }
      std::string verdict = accepted ? "passes every test" : candidate_outcome_name(c->outcome);
      if (c->blocker >= 0) verdict += narrate(" {}", c->blocker);
      out.label(c->at, narrate("x{:.1f}: {}", c->height_factor, verdict));
    } else {
      out.point(c->at, accepted ? Role::Accepted : Role::Rejected);
    }
    ++candidate;
  }
}

}  // namespace hymesh
