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
#pragma once
#include "domain/domain.hpp"
#include <cstddef>

namespace hymesh {

struct ElementEstimate {
  double elements = 0;          // estimated triangle count
  double area = 0;              // area of the inside cells (about domain_area)
  std::size_t evaluations = 0;  // h evaluations made
};

// max_evaluations bounds the work (a few thousand for smooth densities; the refinement stops,
// level by level, once the bound would be passed).
ElementEstimate estimate_elements(const Domain& d, std::size_t max_evaluations = 100000);

// Throws InputError "FILE: density: about N elements ... more than the limit of M ..." when
// the estimate exceeds max_elements; returns the estimate otherwise.
ElementEstimate enforce_element_budget(const Domain& d, double max_elements);

}  // namespace hymesh
