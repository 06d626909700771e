// The hybrid mesh (paper §3, step 6): one node numbering for quadrilaterals and triangles, so the
// nodes that the structured rings and the unstructured zone share carry the same numbers, ready
// for a finite element solver. Boundary edges are tagged with the loop (and curve) they lie on,
// which become the physical groups of the Gmsh file.
#pragma once
#include "geometry/vec.hpp"
#include <array>
#include <string>
#include <vector>

namespace hymesh {

struct BoundaryEdge {
  int a, b;   // node indices, the domain on the left of a -> b
  int loop;   // index into HybridMesh::loop_names
  int curve;  // curve of that loop
};

struct HybridMesh {
  std::vector<Vec2> nodes;
  std::vector<std::array<int, 4>> quads;   // counter-clockwise
  std::vector<int> quad_zone;              // index into zone_names
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise
  std::vector<int> triangle_zone;
  std::vector<BoundaryEdge> boundary_edges;
  std::vector<std::string> loop_names;     // e.g. "farfield", "airfoil"
  std::vector<std::string> zone_names;     // e.g. "ring0", "unstructured"

  std::size_t element_count() const { return quads.size() + triangles.size(); }
};

// Validity: every interior edge shared by exactly two elements and every other edge by one, the
// edges used once are exactly the boundary edges, no two nodes coincide, every element positively
// oriented (exact orientation test at each corner). Returns "" when valid, else the first problem.
std::string check_mesh(const HybridMesh& m);

// Sum of element areas.
double mesh_area(const HybridMesh& m);

// Quad quality (scaled Jacobian, edge ratio, skewness) is quad_quality() of structured_map.hpp.

struct TriangleQuality {
  double min_angle_deg;
  double max_angle_deg;
  double radius_ratio;  // 2 r_in / r_circ; 1 for equilateral
};
TriangleQuality triangle_quality(Vec2 a, Vec2 b, Vec2 c);

struct MeshStats {
  std::size_t nodes = 0, quads = 0, triangles = 0;
  double min_scaled_jacobian = 1, max_aspect_ratio = 1, max_skewness = 0;
  double min_angle_deg = 180, max_angle_deg = 0, mean_radius_ratio = 1;
  std::array<std::size_t, 6> min_angle_histogram{};  // triangles by smallest angle: [0,10), [10,20), ... [50,60] degrees
  bool conforming = false;
  std::string problem;  // check_mesh's message when not conforming
};
MeshStats mesh_stats(const HybridMesh& m);

}  // namespace hymesh
