// The hybrid mesh (paper §3, step 6): one node numbering for quadrilaterals and triangles, so the
// nodes that the structured rings and the unstructured zone share carry the same numbers, ready
// for a finite element solver. Boundary edges are tagged with the loop and curve they lie on and
// with their boundary name (a curve's or loop's), which become the physical groups of the Gmsh
// file and the markers of the SU2 file.
#pragma once
#include "geometry/vec.hpp"
#include "mesh/quality.hpp"
#include <array>
#include <string>
#include <vector>

namespace hymesh {

struct BoundaryEdge {
  int a, b;      // node indices, the domain on the left of a -> b
  int loop;      // index into HybridMesh::loop_names
  int curve;     // curve of that loop
  int boundary;  // index into HybridMesh::boundary_names
};

struct HybridMesh {
  std::vector<Vec2> nodes;
  std::vector<std::array<int, 4>> quads;   // counter-clockwise
  std::vector<int> quad_zone;              // index into zone_names
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise
  std::vector<int> triangle_zone;
  std::vector<BoundaryEdge> boundary_edges;
  std::vector<std::string> loop_names;     // e.g. "farfield", "airfoil"
  // The solver's boundary groups (Loop::boundary_of_curve), each once, in loop and curve order:
  // the MSH physical curve groups and the SU2 markers.
  std::vector<std::string> boundary_names;
  std::vector<std::string> zone_names;     // e.g. "ring0", "unstructured"

  std::size_t element_count() const { return quads.size() + triangles.size(); }
};

// Validity: every interior edge shared by exactly two elements and every other edge by one, the
// edges used once are exactly the boundary edges, no two nodes coincide, every element positively
// oriented (exact orientation test at each corner). Returns "" when valid, else the first problem.
std::string check_mesh(const HybridMesh& m);

// Sum of element areas.
double mesh_area(const HybridMesh& m);

struct MeshStats {
  std::size_t nodes = 0, quads = 0, triangles = 0;
  double min_scaled_jacobian = 1, max_aspect_ratio = 1, max_skewness = 0;
  double min_angle_deg = 180, max_angle_deg = 0, mean_radius_ratio = 1;
  // Triangles by smallest angle in make_histogram's bins over [0, 60]: [0,10), [10,20), ... [50,60] degrees.
  std::array<std::size_t, 6> min_angle_histogram{};
  // The smallest triangle angle of each zone (indexed as zone_names; 180 for a zone without
  // triangles): the unstructured zone's apart from a normal-column ring's fan triangles.
  std::vector<double> zone_min_angle_deg;
  bool conforming = false;
  std::string problem;  // check_mesh's message when not conforming
};
MeshStats mesh_stats(const HybridMesh& m);

// An equal-width histogram over [lo, hi]. The edges are lo + (hi - lo) k / bins (so 0.7 of ten
// bins over [0, 1] is exactly the double 0.7), bin k holds edge(k) <= v < edge(k + 1); values
// below lo (a folded quad's negative Jacobian) fall in the first bin and values at or above hi
// (an equilateral triangle's 60 degrees) in the last, as in the viewer's Quality panel.
struct Histogram {
  double lo = 0, hi = 1;
  std::vector<std::size_t> counts;  // one per bin
  std::size_t total = 0;            // the sum of counts: every value is counted once
  double min = 0, max = 0, mean = 0;  // of the values; valid when total > 0
  int bins() const { return int(counts.size()); }
  double edge(int k) const;  // k = 0 .. bins(); edge(0) == lo, edge(bins()) == hi
  int bin_of(double v) const;
};
Histogram make_histogram(const std::vector<double>& values, double lo, double hi, int bins);

// The element quality measures that can be drawn as a histogram (`hymesh render --histogram
// NAME`; the names extend the viewer's "min-angle" and "jacobian").
enum class QualityMeasure { MinAngle, MaxAngle, RadiusRatio, Jacobian };
struct QualityMeasureInfo {
  QualityMeasure measure;
  const char* name;      // "min-angle", "max-angle", "radius-ratio", "jacobian"
  const char* title;     // "Triangle minimum angle"
  const char* axis;      // "smallest angle of each triangle"
  const char* elements;  // "triangles" or "quads"
  bool degrees;          // values in degrees
  double lo, hi;
  int bins;
  // The thresholds of `--quality`: below poor red, below good yellow, else green; NaN when the
  // measure has none (max angle, radius ratio).
  double poor, good;
};
const std::vector<QualityMeasureInfo>& quality_measures();
const QualityMeasureInfo* find_quality_measure(const std::string& name);  // nullptr if unknown
std::string quality_measure_names();  // "min-angle, max-angle, radius-ratio or jacobian"
// The measure of every triangle (or quad, for Jacobian) of m, in element order.
std::vector<double> quality_values(const HybridMesh& m, QualityMeasure q);

}  // namespace hymesh
