// Names of the step events (see step_events.hpp).
#include "stages/step_events.hpp"

namespace hymesh {

namespace {
template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;
}  // namespace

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
      },
      e);
}

const char* refusal_name(event::Refusal r) {
  return r == event::Refusal::Inverted ? "it would invert a triangle" : "it would make an angle below 30 deg worse";
}

}  // namespace hymesh
