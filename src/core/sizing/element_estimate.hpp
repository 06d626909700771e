// Element budget: the number of elements a domain's density asks for, estimated before any
// meshing, so that a density that would need a billion elements is refused at once instead of
// running for hours. An equilateral triangle of side h has area (sqrt 3 / 4) h^2, so the domain
// holds about  N = ∫∫ 4 / (sqrt(3) h(x, y)^2) dA  triangles (about half as many nodes); a
// structured ring's quads count as the triangles they would be split into, so N is an upper-side
// figure for hybrid meshes. The integral is a midpoint sum over a quadtree on the domain's
// bounding box: a cell is split while h could change by more than a quarter of its value across
// it (h is Lipschitz with constant max |growth| over the density terms), so the small cells sit
// where h is small. A term's growth is capped at the advancing front's gradation limit (about
// 0.35 per unit distance), as the front meshes it. Inside tests use the polygons of the outer loop and the holes (interior loops
// do not cut the domain).
// Two counts the integral misses are added: the boundary points, ∫ ds / h along every loop (a
// long thin strip has few triangles by area but one per boundary point), and the quads of each
// ring, its layers times the points of its two loops (a ring of many layers covers little area).
#pragma once
#include "domain/domain.hpp"
#include <cstddef>

namespace hymesh {

struct ElementEstimate {
  double elements = 0;          // the estimate: area_elements + boundary_points + ring_quads
  double area_elements = 0;     // the integral of 4 / (sqrt(3) h^2) over the domain
  double boundary_points = 0;   // the points the sampler puts on all loops
  double ring_quads = 0;        // the quads of the structured rings
  double area = 0;              // area of the inside cells (about domain_area)
  std::size_t evaluations = 0;  // h evaluations made
};

// The element budget of every command and of the viewer unless --max-elements says otherwise.
inline constexpr double kDefaultMaxElements = 2e7;

// max_evaluations bounds the work (a few thousand for smooth densities; the refinement stops,
// level by level, once the bound would be passed).
ElementEstimate estimate_elements(const Domain& d, std::size_t max_evaluations = 100000);

// Throws InputError "FILE: density: about N elements ... more than the limit of M ..." when
// the estimate exceeds max_elements; returns the estimate otherwise.
ElementEstimate enforce_element_budget(const Domain& d, double max_elements);

}  // namespace hymesh
