// Stage 5 (paper §3.2, non-convex and multiply-connected zones): boundary recovery and hole
// removal on the Bowyer-Watson triangulation. The set-up step lists the zone's boundary segments
// (oriented, the zone on their left); then one step finds a segment present, or performs one of
// Sloan's flips that recover a missing one; then one step of Lawson flips restores the constrained
// Delaunay property, and a last step removes the triangles outside the zone (beyond the outer
// loop, inside holes and rings). Lo's Delaunay front needs none of it: the stage does not apply.
#pragma once
#include "mesh/delaunay.hpp"
#include "stages/stage.hpp"
#include <array>
#include <optional>
#include <vector>

namespace hymesh {

struct RecoveryState {
  StageCursor cursor;
  std::vector<std::array<int, 2>> segments;  // oriented, the zone on their left
  std::size_t segments_done = 0;
  std::optional<EdgeRecovery> active;  // the segment being recovered
  int flips = 0;                       // recovery flips so far
  bool delaunay_restored = false;

  void fingerprint(StateHasher& h) const;
  std::size_t bytes() const { return heap_bytes(segments); }
  void release() {
    std::vector<std::array<int, 2>>().swap(segments);
    active.reset();
  }
  // What release() leaves, built without copying the rest (for a state a checkpoint shares).
  RecoveryState released() const { return {cursor, {}, segments_done, std::nullopt, flips, delaunay_restored}; }
};

class RecoveryStage final : public StageWithState<RecoveryState> {
 public:
  std::string_view name() const override { return "recover"; }
  std::string_view title() const override { return "Boundary recovery and hole removal"; }
  bool applies(const PipelineState& state) const override;
  double progress(const PipelineState& state) const override;
  void draw(const PipelineState& state, SceneBuilder& out) const override;

 protected:
  void set_up(PipelineState& state) const override;
  void advance(PipelineState& state) const override;
  std::string describe(const PipelineState& state) const override;
};

}  // namespace hymesh
