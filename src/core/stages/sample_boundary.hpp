// Stage 1 (paper §3, step 1): points on every curve from the mesh density function h.
// On a curve c the number of segments is n = max(1, round(∫ ds/h)) and the points sit at equal
// increments of ∫ ds/h, so the spacing follows h. Curve ends are always kept; a corner shared by
// two curves is stored once. Each loop (interior loops included) is sampled once, and its points
// serve every zone that borders it.
// One step places one point.
#pragma once
#include "stages/stage.hpp"
#include <vector>

namespace hymesh {

// ∫ ds / h(c(t)) from 0 to each t of a fine table on the curve, and its inverse.
class CurveDensityIntegral {
 public:
  CurveDensityIntegral(const Curve& c, const DensityFunction& h);
  double total() const { return cumulative_.back(); }
  // t with ∫_0^t ds/h = value (0 <= value <= total()).
  double parameter_at(double value) const;

 private:
  double integrand(double t) const;
  double integrate(double t0, double t1) const;  // 5-point Gauss-Legendre
  const Curve* curve_;
  const DensityFunction* density_;
  std::vector<double> breaks_, cumulative_;
};

// The parameters where the points of one curve go: n + 1 values from 0 to 1, with
// n = max(min_segments, round(∫ ds/h)).
std::vector<double> sample_parameters(const Curve& c, const DensityFunction& h, int min_segments = 1);

class SampleBoundaryStage final : public Stage {
 public:
  explicit SampleBoundaryStage(const PipelineState& state);
  std::string_view name() const override { return "sample"; }
  std::string_view title() const override { return "Sample boundary"; }
  void step(PipelineState& state) override;
  bool done() const override { return done_; }
  double progress() const override;
  const std::string& narration() const override { return narration_; }
  void draw(const PipelineState& state, SceneBuilder& out) const override;
  std::unique_ptr<Stage> clone() const override { return std::make_unique<SampleBoundaryStage>(*this); }

 private:
  void start_curve(const PipelineState& state);
  void advance_to_next_curve(const PipelineState& state);

  int loop_ = 0, curve_ = 0;
  std::vector<double> params_;  // of the current curve
  size_t next_ = 0;             // index into params_ of the next point to place
  size_t last_index_ = 0;       // index into params_ after the last point to place
  bool done_ = false;
  size_t placed_ = 0, total_curves_ = 0, curves_done_ = 0;
  std::string narration_;
  Vec2 last_point_{0, 0};
  bool has_last_ = false;
};

}  // namespace hymesh
