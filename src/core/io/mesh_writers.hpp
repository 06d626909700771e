// Writers of the hybrid mesh for solvers and viewers:
//  - Gmsh MSH 4.1 ASCII: one physical curve group per boundary name (HybridMesh::boundary_names:
//    a curve's `name`, a loop's `boundary`, else the loop's name, e.g. "airfoil", "farfield")
//    holding its boundary edges, one physical surface group per zone ("ring0", "unstructured");
//  - VTK XML unstructured grid (.vtu, ASCII) with cell data "zone" and "quality" (scaled
//    Jacobian for quads, radius ratio for triangles);
//  - SU2 native (.su2, ASCII): the elements, the points, and one marker per boundary name whose
//    tag is the name with every character but letters, digits, '_', '-' and '.' made '_' (SU2's
//    configuration files split marker lists at blanks and commas), made unique with "_2", "_3".
//  - Gmsh MSH 4.1 binary (--binary): the same sections, groups and blocks as the ASCII file, with
//    the numbers in native (little-endian) byte order, as gmsh itself writes them.
// All are deterministic (fixed formatting, the same bytes for any number of writer threads) and
// written atomically (no partial file on failure).
#pragma once
#include "mesh/hybrid_mesh.hpp"
#include <string>
#include <vector>

namespace hymesh {

std::string mesh_to_msh41(const HybridMesh& m);
std::string mesh_to_msh41_binary(const HybridMesh& m);
std::string mesh_to_vtu(const HybridMesh& m);
std::string mesh_to_su2(const HybridMesh& m);
// The SU2 marker tag of each boundary name (see above), in order.
std::vector<std::string> su2_marker_tags(const std::vector<std::string>& boundary_names);
struct MeshFileOptions {
  bool binary = false;  // MSH 4.1 binary; std::invalid_argument for another extension
};
// By extension: .msh, .vtu, .su2, or .svg (drawn through the Scene, light palette).
void write_mesh_file(const HybridMesh& m, const std::string& path, const MeshFileOptions& options = {});
// The writers format long lists with up to this many threads (0, the default: up to 4, as many as
// the machine has); the output does not depend on it.
void set_mesh_writer_threads(int threads);

}  // namespace hymesh
