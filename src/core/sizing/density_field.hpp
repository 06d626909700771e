// The density function h(x, y) of a domain (paper §3) as a Scene field, for the "density" layer:
// h sampled at the vertices of a background triangulation of the domain, fine where h is small
// and coarse where it is large, so a colour map of it shows the size the mesh will have
// everywhere without costing more than the mesh. The triangulation is the domain's own: the
// boundary loops flattened finely (every vertex on the true curve), grid points inside, a
// constrained Delaunay triangulation of both (mesh/delaunay.hpp) with the outside and the holes
// removed, so nothing outside the outer loop or inside a hole is coloured. Interior loops (the
// outer edges of structured rings) are not boundaries of the field: h goes on across them.
// Drawing only: the mesh never reads this.
#pragma once
#include "domain/domain.hpp"
#include "scene/scene.hpp"

#include <cstddef>

namespace hymesh {

struct DensityFieldOptions {
  // A grid cell is split while it is wider than cell_per_h times h at its centre...
  double cell_per_h = 1.5;
  // ... and always down to 2^min_depth cells across the domain's longer side, never below
  // 2^max_depth across, and no more cells than max_cells (the finest level is then left unsplit).
  int min_depth = 5;
  int max_depth = 16;
  std::size_t max_cells = 60000;
};

// The field of d.density over d, titled "h(x, y)", on a log scale when h spans more than 10x.
SceneField density_field(const Domain& d, const DensityFieldOptions& options = {});

}  // namespace hymesh
