// Stages 3-6 of the pipeline (paper §3.2): the unstructured zone, i.e. the domain minus the
// structured rings, filled with triangles.
//  3. "front"     advancing-front point generation with the density h (one step: one front edge);
//  4. "delaunay"  Bowyer-Watson insertion of all the zone's points (one step: one point), or with
//                 Triangulator::DelaunayFront Lo's Delaunay advancing front (one step: one triangle);
//  5. "recover"   boundary recovery by flips (one step: one flip or one segment found present),
//                 then Lawson flips back to constrained Delaunay and removal of the triangles
//                 outside the zone, inside holes and rings (one step each);
//  6. "smooth"    Laplacian smoothing of the zone's interior nodes (one step: one sweep); its
//                 first step drops the front and the triangulation, which nothing later needs.
// The zone's boundary is the domain's outer loop, every hole without a ring, and the outer row of
// every ring, whose nodes are shared with the ring. In pure structured mode (a ring reaching the
// domain's outer loop) there is no unstructured zone and these stages take no step.
#pragma once
#include "stages/stage.hpp"

namespace hymesh {

class FrontStage final : public Stage {
 public:
  explicit FrontStage(const PipelineState& state);
  std::string_view name() const override { return "front"; }
  std::string_view title() const override { return "Advancing-front points"; }
  void step(PipelineState& state) override;
  bool done() const override { return done_; }
  double progress() const override { return progress_; }
  const std::string& narration() const override { return narration_; }
  void draw(const PipelineState& state, SceneBuilder& out) const override;
  std::unique_ptr<Stage> clone() const override { return std::make_unique<FrontStage>(*this); }

 private:
  bool done_ = false, set_up_ = false;
  double progress_ = 0;
  std::string narration_;
};

class DelaunayStage final : public Stage {
 public:
  explicit DelaunayStage(const PipelineState& state);
  std::string_view name() const override { return "delaunay"; }
  std::string_view title() const override { return lo_front_ ? "Delaunay front (Lo)" : "Delaunay insertion"; }
  void step(PipelineState& state) override;
  bool done() const override { return done_; }
  double progress() const override { return progress_; }
  const std::string& narration() const override { return narration_; }
  void draw(const PipelineState& state, SceneBuilder& out) const override;
  std::unique_ptr<Stage> clone() const override { return std::make_unique<DelaunayStage>(*this); }

 private:
  void step_delaunay_front(PipelineState& state);
  bool lo_front_ = false;  // Lo's Delaunay advancing front instead of Bowyer-Watson
  bool done_ = false, set_up_ = false;
  double progress_ = 0;
  std::string narration_;
};

class RecoveryStage final : public Stage {
 public:
  explicit RecoveryStage(const PipelineState& state);
  std::string_view name() const override { return "recover"; }
  std::string_view title() const override { return "Boundary recovery and hole removal"; }
  void step(PipelineState& state) override;
  bool done() const override { return done_; }
  double progress() const override { return progress_; }
  const std::string& narration() const override { return narration_; }
  void draw(const PipelineState& state, SceneBuilder& out) const override;
  std::unique_ptr<Stage> clone() const override { return std::make_unique<RecoveryStage>(*this); }

 private:
  bool done_ = false;
  double progress_ = 0;
  FlipEvent last_flip_;
  std::string narration_;
};

class SmoothStage final : public Stage {
 public:
  explicit SmoothStage(const PipelineState& state);
  std::string_view name() const override { return "smooth"; }
  std::string_view title() const override { return "Laplacian smoothing"; }
  void step(PipelineState& state) override;
  bool done() const override { return done_; }
  double progress() const override { return progress_; }
  const std::string& narration() const override { return narration_; }
  void draw(const PipelineState& state, SceneBuilder& out) const override;
  std::unique_ptr<Stage> clone() const override { return std::make_unique<SmoothStage>(*this); }

 private:
  void build_stars(const UnstructuredZone& u);
  void release_stars();
  bool done_ = false;
  double progress_ = 0;
  // The star of every interior node (points boundary_points.. of the zone), built on the first
  // sweep, dropped after the last, as compressed rows: node i's neighbours (ascending, the order
  // of the Laplacian sum) are neighbours_[neighbour_start_[r] .. neighbour_start_[r + 1]) and its
  // triangles' vertices (copied, so a visit reads no triangle list) corners_[corner_start_[r] ..
  // corner_start_[r + 1]), with r = i - boundary_points.
  std::vector<int> neighbour_start_, neighbours_;
  std::vector<int> corner_start_;
  std::vector<std::array<int, 3>> corners_;
  std::string narration_;
};

// The zone's triangles as they stand (for drawing by later stages and the assembly).
void draw_unstructured(const PipelineState& state, SceneBuilder& out);

}  // namespace hymesh
