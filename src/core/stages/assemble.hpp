// Paper §3, step 6: one output structure. The structured rings and the unstructured zone's
// triangles become one HybridMesh in one node numbering; the nodes a ring shares with
// its inner loop are the sampled points themselves.
#pragma once
#include "mesh/hybrid_mesh.hpp"
#include "stages/pipeline_state.hpp"

namespace hymesh {

// The mesh of everything the state holds. Boundary edges run with the mesh on their left and are
// tagged with their domain loop; a ring's outer row that is not on the domain boundary (the
// interface to the unstructured zone) is tagged "<inner loop>-ring" while no triangles meet it.
HybridMesh assemble_mesh(const PipelineState& state);

}  // namespace hymesh
