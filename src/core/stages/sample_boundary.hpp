// Stage 1 (paper §3, step 1): points on every curve from the mesh density function h.
// On a curve c the number of segments is n = max(1, round(∫ ds/h)) and the points sit at equal
// increments of ∫ ds/h, so the spacing follows h. Curve ends are always kept; a corner shared by
// two curves is stored once. Each loop (interior loops included) is sampled once, and its points
// serve every zone that borders it.
// The set-up step computes every curve's parameters; then one step places one point.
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

// Points placed on one loop, in loop order (closed: the edge back.. -> front is implied).
// Edge k runs from points[k] to points[(k + 1) % n] along curve edge_curve[k].
struct LoopSamples {
  std::vector<Vec2> points;
  std::vector<int> point_curve;   // curve the point was placed on
  std::vector<double> point_t;    // its parameter on that curve
  std::vector<bool> is_corner;    // a curve end point
  std::vector<int> edge_curve;

  void fingerprint(StateHasher& h) const {
    h.put(points), h.put(point_curve), h.put(point_t), h.put(is_corner), h.put(edge_curve);
  }
  std::size_t bytes() const {
    return heap_bytes(points) + heap_bytes(point_curve) + heap_bytes(point_t) + heap_bytes(is_corner) +
           heap_bytes(edge_curve);
  }
};
static_assert(sizeof(void*) != 8 || sizeof(LoopSamples) == 136, "LoopSamples changed: hash the new field in fingerprint(), count it in bytes()");

// The sampling stage's state: the result (one LoopSamples per domain loop) and the cursor.
struct SampleState {
  StageCursor cursor;
  std::vector<LoopSamples> loops;  // one per domain loop, same order
  // Set up: the n + 1 parameters of every curve, params[loop][curve].
  std::vector<std::vector<std::vector<double>>> params;
  std::size_t total_points = 0, total_curves = 0;
  // The curve being sampled and the next of its parameters to place, up to last_index.
  int loop = 0, curve = 0;
  std::size_t next = 0, last_index = 0;
  std::size_t curves_done = 0;

  void fingerprint(StateHasher& h) const {
    h.put(cursor), h.put(loops), h.put(params), h.put(total_points), h.put(total_curves);
    h.put(loop), h.put(curve), h.put(next), h.put(last_index), h.put(curves_done);
  }
  std::size_t bytes() const {
    std::size_t b = heap_bytes(params);
    for (const LoopSamples& l : loops) b += sizeof(LoopSamples) + l.bytes();
    return b;
  }
};
static_assert(sizeof(void*) != 8 || sizeof(SampleState) == 104, "SampleState changed: hash the new field in fingerprint(), count it in bytes()");

class SampleBoundaryStage final : public StageWithState<SampleState> {
 public:
  std::string_view name() const override { return "sample"; }
  std::string_view title() const override { return "Sample boundary"; }
  double progress(const PipelineState& state) const override;
  void draw(const PipelineState& state, SceneBuilder& out) const override;

 protected:
  void set_up(PipelineState& state) const override;
  void advance(PipelineState& state) const override;
  std::string describe(const PipelineState& state) const override;
};

// The domain's curves, and the points sampled so far (corners apart), for every stage's drawing.
void draw_boundary(const PipelineState& state, SceneBuilder& out);
void draw_sample_points(const PipelineState& state, SceneBuilder& out);
// A B-spline's construction (nothing for other curves): its control polygon and control points
// (Role::ControlPolygon; closed for a periodic spline) and a Role::Knot mark on the curve at each
// distinct knot of its parameter domain, for the sampling stage and the ring's s'(u).
void draw_bspline_construction(const Curve& c, SceneBuilder& out);

}  // namespace hymesh
