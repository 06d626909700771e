// Names of the step events (see step_events.hpp).
#include "stages/step_events.hpp"
#include "stages/overloaded.hpp"
#include <fmt/format.h>

namespace hymesh {

std::string_view event_name(const StepEvent& e) {
  return std::visit(
      Overloaded{
          [](const event::SetUp&) { return "set up"; },
          [](const event::PointPlaced&) { return "point placed"; },
          [](const event::RingSetUp&) { return "ring set up"; },
          [](const event::NodeMapped&) { return "node mapped"; },
          [](const event::RingChecked& c) { return c.folded ? "ring folded" : "ring checked"; },
          [](const event::EdgeTaken&) { return "edge taken"; },
          [](const event::CandidateTested& c) {
            return c.outcome == CandidateOutcome::Accepted ? "candidate accepted" : "candidate rejected";
          },
          [](const event::PointAccepted&) { return "point accepted"; },
          [](const event::EdgeClosed&) { return "edge closed"; },
          [](const event::EdgeRetired&) { return "edge retired"; },
          [](const event::Located&) { return "located"; },
          [](const event::CavityFound&) { return "cavity found"; },
          [](const event::PointInserted&) { return "point inserted"; },
          [](const event::PointSkipped&) { return "point skipped"; },
          [](const event::PointDeferred&) { return "point deferred"; },
          [](const event::DelaunayCandidate& c) {
            return c.outcome == DelaunayFrontOutcome::Chosen ? "candidate chosen" : "candidate rejected";
          },
          [](const event::TriangleMade&) { return "triangle made"; },
          [](const event::SegmentPresent&) { return "segment present"; },
          [](const event::SegmentMissing&) { return "segment missing"; },
          [](const event::EdgeFlipped&) { return "edge flipped"; },
          [](const event::DelaunayRestored&) { return "Delaunay restored"; },
          [](const event::OutsideRemoved&) { return "outside removed"; },
          [](const event::NodeMoved&) { return "node moved"; },
          [](const event::MoveRefused&) { return "move refused"; },
          [](const event::StarOptimised&) { return "star optimised"; },
          [](const event::SweepDone&) { return "sweep done"; },
          [](const event::Measured&) { return "measured"; },
          [](const event::Failed&) { return "failed"; },
          [](const event::WalkVisited&) { return "walk"; },
          [](const event::InCircleTested& t) { return t.inside ? "in circle" : "not in circle"; },
      },
      e);
}

const char* refusal_name(event::Refusal r) {
  return r == event::Refusal::Inverted ? "it would invert a triangle" : "it would make an angle below 30 deg worse";
}

std::string describe_event(const StepEvent& e) {
  using fmt::format;
  const std::string_view name = event_name(e);
  return std::visit(
      Overloaded{
          [&](const event::SetUp& x) { return format("{}: stage '{}'", name, x.stage); },
          [&](const event::PointPlaced& x) {
            return format("{}: loop {}, point {} at ({:.6g}, {:.6g}), t = {:.6f}{}", name, x.loop, x.point, x.at.x, x.at.y,
                          x.t, x.corner ? ", a curve end" : "");
          },
          [&](const event::RingSetUp& x) { return format("{}: zone {}", name, x.zone); },
          [&](const event::NodeMapped& x) {
            return format("{}: zone {} (i={}, j={}) at ({:.6g}, {:.6g})", name, x.zone, x.i, x.j, x.at.x, x.at.y);
          },
          [&](const event::RingChecked& x) { return format("{}: zone {}, {} folded cells", name, x.zone, x.folded); },
          [&](const event::EdgeTaken& x) { return format("{}: edge {} ({}-{}), length {:.4g}", name, x.id, x.a, x.b, x.length); },
          [&](const event::CandidateTested& x) {
            std::string s = format("{}: ({:.4g}, {:.4g}) at height x{:.1f}", name, x.at.x, x.at.y, x.height_factor);
            if (x.outcome != CandidateOutcome::Accepted) s += format(", {}", candidate_outcome_name(x.outcome));
            if (x.blocker >= 0) s += format(" {}", x.blocker);
            return s;
          },
          [&](const event::PointAccepted& x) { return format("{}: point {} at ({:.6g}, {:.6g})", name, x.point, x.at.x, x.at.y); },
          [&](const event::EdgeClosed& x) { return format("{}: by point {}, {} edges cancelled", name, x.point, x.cancelled); },
          [&](const event::EdgeRetired&) { return std::string(name) + ": every candidate rejected, no point closes it"; },
          [&](const event::Located& x) {
            return format("{}: point {} in triangle ({}, {}, {})", name, x.point, x.triangle[0], x.triangle[1], x.triangle[2]);
          },
          [&](const event::CavityFound& x) {
            return format("{}: {} triangles{}", name, x.triangles, x.outside_hull ? ", reaching outside the hull" : "");
          },
          [&](const event::PointInserted& x) { return format("{}: point {}, {} new triangles", name, x.point, x.created); },
          [&](const event::PointSkipped& x) { return format("{}: point {} coincides with point {}", name, x.point, x.duplicate_of); },
          [&](const event::PointDeferred& x) { return format("{}: point {}, all points so far collinear", name, x.point); },
          [&](const event::DelaunayCandidate& x) {
            return format("{}: point {}, {}", name, x.point, delaunay_front_outcome_name(x.outcome));
          },
          [&](const event::TriangleMade& x) { return format("{}: ({}, {}, {})", name, x.v[0], x.v[1], x.v[2]); },
          [&](const event::SegmentPresent& x) { return format("{}: segment {} ({}-{})", name, x.segment, x.a, x.b); },
          [&](const event::SegmentMissing& x) {
            return format("{}: segment {} ({}-{}), {} edges cross it", name, x.segment, x.a, x.b, x.crossing);
          },
          [&](const event::EdgeFlipped& x) {
            return format("{}: {}-{} -> {}-{}", name, x.removed[0], x.removed[1], x.added[0], x.added[1]);
          },
          [&](const event::DelaunayRestored& x) { return format("{}: {} Lawson flips", name, x.lawson_flips); },
          [&](const event::OutsideRemoved& x) { return format("{}: {} removed, {} kept", name, x.removed, x.kept); },
          [&](const event::NodeMoved& x) {
            return format("{}: node {} by {:.3g}", name, x.node, dist(x.from, x.to));
          },
          [&](const event::MoveRefused& x) { return format("{}: node {}, {}", name, x.node, refusal_name(x.why)); },
          [&](const event::StarOptimised& x) { return format("{}: node {} by {:.3g}", name, x.node, dist(x.from, x.to)); },
          [&](const event::SweepDone& x) {
            return format("{}: {} of {}, {} moved, {} refused, {} optimised", name, x.sweep, x.of, x.moved, x.refused,
                          x.optimised);
          },
          [&](const event::Measured& x) { return format("{}: {} of {} = {:.6g}", name, x.what, x.item, x.value); },
          [&](const event::Failed& x) { return format("{}{}: {}", name, x.internal ? " (internal)" : "", x.message); },
          [&](const event::WalkVisited& x) {
            return format("{}: point {} is not in triangle ({}, {}, {}); on across an edge it lies beyond", name,
                          x.point, x.triangle[0], x.triangle[1], x.triangle[2]);
          },
          [&](const event::InCircleTested& x) {
            if (x.triangle[2] < 0)
              return format("{}: point {} {} beyond hull edge {}-{}{}", name, x.point, x.inside ? "lies" : "does not lie",
                            x.triangle[0], x.triangle[1], x.inside ? ": the outside joins the cavity" : "");
            return format("{}: point {} {} the circumcircle of ({}, {}, {}){}", name, x.point,
                          x.inside ? "is inside" : "is not inside", x.triangle[0], x.triangle[1], x.triangle[2],
                          x.inside ? ": it joins the cavity" : ": it stays");
          },
      },
      e);
}

}  // namespace hymesh
