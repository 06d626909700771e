// The viewer's mesh inspector: the hybrid mesh of the current state (stages/assemble.hpp, paper
// §3 step 6) with each element's quality, the two histograms of the Quality panel (triangle
// minimum angle; quadrilateral scaled Jacobian, the min over corners of cross(e1, e2)/(|e1||e2|)),
// the elements of a histogram bar (to highlight them) and the element under a world point (for
// hover and pin), found through a uniform grid of element boxes. Built once per pipeline step.
// While a stage is at work the assembled mesh may still be empty (mid-Delaunay there is no
// element yet): the items of the current step (step_items: the point being inserted, the
// triangle it was located in, the front edge, the candidates, the flipped diagonals, the moved
// node), read from the step's typed events with the indices the narration uses, are what a
// click pins then. No paper equation of its own.
#pragma once
#include "mesh/hybrid_mesh.hpp"
#include "stages/pipeline_state.hpp"

#include <optional>
#include <string>
#include <vector>

namespace hymesh::viewer {

struct ElementRef {
  enum class Kind { Quad, Triangle };
  Kind kind = Kind::Quad;
  int index = 0;  // into HybridMesh::quads or ::triangles
  bool operator==(const ElementRef&) const = default;
};

// A Quality-panel histogram: the core's binning (mesh/hybrid_mesh.hpp, the same bins as
// `hymesh render --histogram`) with the panel's names.
struct QualityHistogram : Histogram {
  std::string name;   // script name: "min-angle", "jacobian"
  std::string title;  // "Triangle minimum angle (degrees)"
};

// One thing the current step works on, labelled as the narration names it: "point 2001",
// "triangle (2044, 1902, 2079)", "front edge 17 (3-4)", "candidate (0.41, 0.2): too close to point
// 12". at: its place (1 point), its ends (2) or its corners (3).
struct StepItem {
  enum class Kind { Point, Edge, Triangle };
  Kind kind = Kind::Point;
  std::string label;
  std::vector<Vec2> at;
};
// The items of the last step of `state` (none before the first step, or with narration off).
std::vector<StepItem> step_items(const PipelineState& state);
// The item under p: a point or an edge within `tolerance` (world units; points first, then
// edges), else a triangle holding p (or within tolerance of it); nullopt when none.
std::optional<std::size_t> step_item_at(const std::vector<StepItem>& items, Vec2 p, double tolerance);

class MeshInspector {
 public:
  static constexpr int kHistogramCount = 2;  // 0: triangle min angle, 1: quad scaled Jacobian

  MeshInspector();
  void build(const PipelineState& state);
  void clear();

  const HybridMesh& mesh() const { return mesh_; }
  const QualityHistogram& histogram(int which) const { return histograms_[size_t(which)]; }
  // Index of the histogram with that script name, or -1.
  static int find_histogram(const std::string& name);
  std::vector<ElementRef> elements_in_bin(int which, int bin) const;
  // The element whose closed area holds p (the first by index when several touch it).
  std::optional<ElementRef> element_at(Vec2 p) const;
  std::vector<Vec2> corners(ElementRef e) const;
  // "triangle 12 of unstructured (nodes 4 9 10): min angle 31.2 deg, radius ratio 0.874".
  std::string describe(ElementRef e) const;

 private:
  double quality_value(ElementRef e) const;  // the histogram's value for the element
  void build_locator();

  HybridMesh mesh_;
  std::vector<double> quad_jacobian_;
  std::vector<double> tri_min_angle_, tri_radius_ratio_;
  std::vector<QualityHistogram> histograms_;
  // Locator: grid of cells over the mesh box; each cell lists the elements whose box meets it.
  BBox box_;
  int grid_nx_ = 0, grid_ny_ = 0;
  double cell_w_ = 1, cell_h_ = 1;
  std::vector<int> cell_start_;
  std::vector<ElementRef> cell_items_;
};

}  // namespace hymesh::viewer
