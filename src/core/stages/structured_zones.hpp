// Stage 2 (paper §3.1): structured quadrilateral rings between two loops by the map
// H(u,v) = r'(u)(1-v) + s'(u)v (see structured_map.hpp for the mathematics).
// Steps, per zone: one set-up step (r' through the inner loop's sampled points, s' through the
// outer loop's, u = 0 matched, layer parameters chosen), then one step per grid node P_ij (row by
// row, j = 0 .. k), then one check step: every quad's corner Jacobians positive (a folded zone
// stops the pipeline with an error naming its cells), the outer row crossing no other loop and no
// other ring, and the zone's quality. The density is controlled on the inner loop only: the
// outer row is s'(u_i) at the inner loop's parameters u_i = t_i / m.
#pragma once
#include "stages/stage.hpp"

namespace hymesh {

class StructuredZonesStage final : public Stage {
 public:
  explicit StructuredZonesStage(const PipelineState& state);
  std::string_view name() const override { return "structured"; }
  std::string_view title() const override { return "Structured zones H(u,v)"; }
  void step(PipelineState& state) override;
  bool done() const override { return done_; }
  double progress() const override;
  const std::string& narration() const override { return narration_; }
  void draw(const PipelineState& state, SceneBuilder& out) const override;
  std::unique_ptr<Stage> clone() const override { return std::make_unique<StructuredZonesStage>(*this); }

 private:
  void set_up_zone(PipelineState& state);
  void map_node(PipelineState& state);
  void check_zone(PipelineState& state);

  std::size_t zone_ = 0, zone_count_ = 0;
  bool done_ = false;
  std::string narration_;
};

// Draws every ring as far as it is built: finished quads, mapped nodes, folded cells highlighted.
void draw_rings(const PipelineState& state, SceneBuilder& out);

}  // namespace hymesh
