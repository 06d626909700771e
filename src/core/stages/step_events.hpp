// Typed step events: what one step of a stage located, tested, accepted, rejected (and why),
// flipped, moved or refused. A stage appends them to PipelineState::events as it works (only
// when options.narrate is on: batch mode records none), and everything that explains a step
// reads them instead of the stage's internals: the narration (Stage::narration), the Scene's
// highlights (each stage's draw()) and the viewer's inspector. In the spirit of the callback
// handler of artem-ogre/CDT, but recorded rather than called back, so that a checkpoint of the
// state restores the explanation of its last step together with the step itself.
#pragma once
#include "geometry/vec.hpp"
#include "mesh/delaunay_front.hpp"
#include "front/advancing_front.hpp"
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace hymesh {

namespace event {

// The first, named step of every stage: its working data built, nothing decided yet.
struct SetUp {
  std::string_view stage;  // the stage's name()
};

// ---- sample: a point placed on a curve (loop, index in the loop's points).
struct PointPlaced {
  int loop = 0, curve = 0;
  std::size_t point = 0;          // index in the loop's points
  std::size_t on_curve = 0, of = 0;  // its place among the curve's n + 1 parameters
  double t = 0;
  Vec2 at{0, 0};
  bool corner = false;
};

// ---- structured: a ring set up, one grid node mapped, a ring checked (or found folded).
struct RingSetUp {
  int zone = 0;
};
struct NodeMapped {
  int zone = 0, i = 0, j = 0;
  double u = 0, v = 0;
  Vec2 r{0, 0}, s{0, 0}, at{0, 0};  // r'(u), s'(u) and P_ij = H(u, v)
  // With normal columns ("columns": "normal"): u is the inner point's index, v the wall-normal
  // height d_j, r the column's base and s its top.
};
struct RingChecked {
  int zone = 0;
  std::size_t folded = 0;  // cells with a non-positive corner Jacobian
};

// ---- front (advancing-front points) and Lo's Delaunay front: the front edge a step works on.
struct EdgeTaken {
  std::uint32_t id = 0, a = 0, b = 0;
  double length = 0, size = 0;  // size: the ideal side s (advancing front only)
};
// A candidate apex tested; outcome Accepted or the reason it was rejected (blocker: the point or
// boundary segment that rejected it, -1 if none).
struct CandidateTested {
  Vec2 at{0, 0};
  double height_factor = 1;
  CandidateOutcome outcome = CandidateOutcome::Accepted;
  std::int64_t blocker = -1;
};
struct PointAccepted {
  std::uint32_t point = 0;
  Vec2 at{0, 0};
};
struct EdgeClosed {  // by an existing point q (step 5 of the front)
  std::int64_t point = -1;
  std::uint32_t cancelled = 0;
};
struct EdgeRetired {};

// ---- delaunay, Bowyer-Watson: one point located, its cavity, the result.
struct Located {
  int point = 0;
  Vec2 at{0, 0};
  std::array<int, 3> triangle{-1, -1, -1};  // v[2] < 0: outside the hull
};
// Sub-steps of an insertion (recorded before Located and before CavityFound): a triangle the
// walk passed through on its way to the point, and one in-circle test of the cavity search.
struct WalkVisited {
  int point = 0;
  std::array<int, 3> triangle{-1, -1, -1};
};
struct InCircleTested {
  int point = 0;
  std::array<int, 3> triangle{-1, -1, -1};  // v[2] < 0: a ghost (the half-plane beyond a hull edge)
  bool inside = false;                      // strictly inside: the triangle joins the cavity
  Circle circle;                            // its circumcircle (unset for a ghost)
};
struct CavityFound {
  std::size_t triangles = 0;  // whose circumcircle contains the point
  bool outside_hull = false;
};
struct PointInserted {
  int point = 0;
  std::size_t created = 0;
};
struct PointSkipped {  // coincides with an inserted point
  int point = 0, duplicate_of = -1;
  Vec2 at{0, 0};
};
struct PointDeferred {  // all points so far collinear
  int point = 0;
  Vec2 at{0, 0};
};

// ---- delaunay, Lo's front: a point examined for the active edge, the triangle made.
struct DelaunayCandidate {
  std::uint32_t point = 0;
  DelaunayFrontOutcome outcome = DelaunayFrontOutcome::Chosen;
};
struct TriangleMade {
  std::array<std::uint32_t, 3> v{0, 0, 0};
  std::uint32_t edges_added = 0, edges_cancelled = 0;
};

// ---- recover: a boundary segment found present or missing, one flip, the Lawson pass, removal.
struct SegmentPresent {
  std::size_t segment = 0;
  int a = 0, b = 0;
};
struct SegmentMissing {
  std::size_t segment = 0;
  int a = 0, b = 0;
  std::size_t crossing = 0;  // edges crossing it
};
struct EdgeFlipped {
  std::size_t segment = 0;
  std::array<int, 2> removed{-1, -1}, added{-1, -1};
};
struct DelaunayRestored {
  int recovery_flips = 0, lawson_flips = 0;
};
struct OutsideRemoved {
  int removed = 0;
  std::size_t kept = 0;
};

// ---- smooth: one node moved, or its move refused (and why), a star optimised, the sweep.
enum class Refusal : std::uint8_t { Inverted, AngleWorse };
struct NodeMoved {
  int node = 0;
  Vec2 from{0, 0}, to{0, 0};
};
struct MoveRefused {
  int node = 0;
  Vec2 from{0, 0}, to{0, 0};  // to: where the Laplacian mean was
  Refusal why = Refusal::Inverted;
};
struct StarOptimised {  // the max-min angle search moved the node
  int node = 0;
  Vec2 from{0, 0}, to{0, 0};
};
// The zone's quality before and after the sweep is not recorded: the narration measures it when
// asked (the mesh after is the state's, the mesh before it that with every node visited put back
// at its recorded `from`), so a step shown costs two quality passes and a step not shown none.
struct SweepDone {
  int sweep = 0, of = 0;
  std::size_t moved = 0, refused = 0, optimised = 0;
  double largest_move = 0;
};

// ---- any stage: a measured item (for small stages with no events of their own) and a failure.
struct Measured {
  std::string_view what;
  std::int64_t item = -1;
  double value = 0;
};
struct Failed {
  std::string message;
  bool internal = false;  // not the input's fault (an invariant of the algorithm broke)
};

}  // namespace event

using StepEvent =
    std::variant<event::SetUp, event::PointPlaced, event::RingSetUp, event::NodeMapped, event::RingChecked,
                 event::EdgeTaken, event::CandidateTested, event::PointAccepted, event::EdgeClosed,
                 event::EdgeRetired, event::Located, event::CavityFound, event::PointInserted, event::PointSkipped,
                 event::PointDeferred, event::DelaunayCandidate, event::TriangleMade, event::SegmentPresent,
                 event::SegmentMissing, event::EdgeFlipped, event::DelaunayRestored, event::OutsideRemoved,
                 event::NodeMoved, event::MoveRefused, event::StarOptimised, event::SweepDone, event::Measured,
                 event::Failed, event::WalkVisited, event::InCircleTested>;

// A short, stable name of an event's type ("point placed", "edge flipped", ...), for the
// inspector and for "run until the next E".
std::string_view event_name(const StepEvent& e);
const char* refusal_name(event::Refusal r);
// One line on one event, with its numbers and, for a rejection or a refusal, the reason (the
// inspector's list of the last step's events).
std::string describe_event(const StepEvent& e);

// The first event of type E in a step's events, or nullptr.
template <class E>
const E* find_event(const std::vector<StepEvent>& events) {
  for (const StepEvent& e : events)
    if (const E* p = std::get_if<E>(&e)) return p;
  return nullptr;
}

template <class E>
std::size_t count_events(const std::vector<StepEvent>& events) {
  std::size_t n = 0;
  for (const StepEvent& e : events) n += std::holds_alternative<E>(e);
  return n;
}

}  // namespace hymesh
