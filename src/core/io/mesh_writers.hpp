// Writers of the hybrid mesh for solvers and viewers:
//  - Gmsh MSH 4.1 ASCII: one physical curve group per loop (e.g. "airfoil", "farfield") holding
//    its boundary edges, one physical surface group per zone ("ring0", "unstructured");
//  - VTK XML unstructured grid (.vtu, ASCII) with cell data "zone" and "quality" (scaled
//    Jacobian for quads, radius ratio for triangles).
// Both are deterministic (fixed formatting) and written atomically (no partial file on failure).
#pragma once
#include "mesh/hybrid_mesh.hpp"
#include <string>

namespace hymesh {

std::string mesh_to_msh41(const HybridMesh& m);
std::string mesh_to_vtu(const HybridMesh& m);
// By extension: .msh, .vtu, or .svg (drawn through the Scene, light palette).
void write_mesh_file(const HybridMesh& m, const std::string& path);

}  // namespace hymesh
