// Stage 6 (paper §3.2, step 5): Laplacian smoothing of the zone's interior nodes (the algorithm,
// with its safeguards: mesh/laplacian_smoothing.hpp). The set-up step takes over the zone's mesh
// from the triangulation stages, releases their working data (the advancing front, the
// triangulation with its adjacency, the recovery's segments: about half the memory at a million
// elements; a checkpoint taken before holds them for seeking back) and builds every interior
// node's star; then one step is one sweep, until the sweep count or until nothing moves.
#pragma once
#include "mesh/laplacian_smoothing.hpp"
#include "stages/delaunay_stage.hpp"
#include "stages/stage.hpp"

namespace hymesh {

struct SmoothingState {
  StageCursor cursor;
  ZoneMesh mesh;       // taken over at the set-up; boundary points never move
  int sweeps_done = 0;
  StarRows stars;      // built at the set-up, dropped after the last sweep

  void fingerprint(StateHasher& h) const {
    h.put(cursor), h.put(mesh), h.put(sweeps_done);
    h.put(stars.neighbour_start), h.put(stars.neighbours), h.put(stars.corner_start), h.put(stars.corners);
  }
  std::size_t bytes() const {
    return mesh.bytes() + heap_bytes(stars.neighbour_start) + heap_bytes(stars.neighbours) +
           heap_bytes(stars.corner_start) + heap_bytes(stars.corners);
  }
};
static_assert(sizeof(void*) != 8 || sizeof(SmoothingState) == 8 + sizeof(ZoneMesh) + 8 + sizeof(StarRows),
              "SmoothingState changed: hash the new field in fingerprint(), count it in bytes()");

class SmoothStage final : public StageWithState<SmoothingState> {
 public:
  std::string_view name() const override { return "smooth"; }
  std::string_view title() const override { return "Laplacian smoothing"; }
  bool applies(const PipelineState& state) const override;
  double progress(const PipelineState& state) const override;
  void draw(const PipelineState& state, SceneBuilder& out) const override;

 protected:
  void set_up(PipelineState& state) const override;
  void advance(PipelineState& state) const override;
  std::string describe(const PipelineState& state) const override;
};

// The zone's finished triangles as they stand (smoothed as far as smoothing has gone), or
// nullptr while they are not constrained to the zone yet.
const ZoneMesh* zone_mesh(const PipelineState& state);
// Draws them (for the later stages' drawings and the assembly).
void draw_unstructured(const PipelineState& state, SceneBuilder& out);

}  // namespace hymesh
