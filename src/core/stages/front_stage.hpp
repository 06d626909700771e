// Stage 3 (paper §3.2): advancing-front point generation in the unstructured zone with the
// density h, the domain minus the rings (the algorithm: front/advancing_front.hpp). The set-up step
// finds the zone's boundary (the domain's outer loop, every hole without a ring, and the outer row
// of every ring, whose nodes are shared with the ring) and builds the initial front; then one step
// processes one front edge. In pure structured mode (a ring reaching the domain's outer loop)
// there is no unstructured zone and this stage and the later ones take no step.
#pragma once
#include "front/advancing_front.hpp"
#include "stages/stage.hpp"
#include <optional>
#include <utility>
#include <vector>

namespace hymesh {

// The unstructured zone's boundary. Its points come first in every point list of the later
// stages, loop by loop; boundary point k is node ring_node[k].second of ring ring_node[k].first
// when it is a ring node (shared, not copied), (-1, -1) otherwise.
struct ZoneBoundary {
  bool exists = false;
  FrontZone zone;                        // loops with the zone on their left
  std::vector<int> loop_tag;             // per zone loop: the domain loop, or -1 - ring for a ring's outer row
  std::vector<std::pair<int, int>> ring_node;
  std::size_t boundary_points = 0;

  void fingerprint(StateHasher& h) const {
    h.put(int(exists)), h.put(zone.loops), h.put(loop_tag), h.put(ring_node), h.put(boundary_points);
  }
  std::size_t bytes() const { return heap_bytes(zone.loops) + heap_bytes(loop_tag) + heap_bytes(ring_node); }
};
static_assert(sizeof(void*) != 8 || sizeof(ZoneBoundary) == 88, "ZoneBoundary changed: hash the new field in fingerprint(), count it in bytes()");

struct FrontState {
  StageCursor cursor;
  ZoneBoundary boundary;
  std::optional<AdvancingFront> front;  // from the set-up on; released when smoothing starts

  void fingerprint(StateHasher& h) const;
  std::size_t bytes() const;
  void release() { front.reset(); }  // the points live on in the triangulation
  // What release() leaves, built without copying the front (for a state a checkpoint shares).
  FrontState released() const { return {cursor, boundary, std::nullopt}; }
};

class FrontStage final : public StageWithState<FrontState> {
 public:
  std::string_view name() const override { return "front"; }
  std::string_view title() const override { return "Advancing-front points"; }
  bool applies(const PipelineState& state) const override;
  double progress(const PipelineState& state) const override;
  void draw(const PipelineState& state, SceneBuilder& out) const override;
  // One front edge as sub-steps: the edge taken, each candidate tested, the decision.
  std::size_t sub_step_count(const PipelineState& after) const override;
  void draw_sub_step(const PipelineState& before, const PipelineState& after, std::size_t k,
                     SceneBuilder& out) const override;

 protected:
  void set_up(PipelineState& state) const override;
  void advance(PipelineState& state) const override;
  std::string describe(const PipelineState& state) const override;
};

// The zone's boundary of a state past the front's set-up (nullptr before).
const ZoneBoundary* zone_boundary(const PipelineState& state);

}  // namespace hymesh
