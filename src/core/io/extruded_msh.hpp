// The OpenFOAM route: the 2-D hybrid mesh extruded by one cell of thickness dz along +z and
// written as a 3-D Gmsh MSH 2.2 ASCII file, the format OpenFOAM's gmshToFoam reads. Quads become
// hexahedra and triangles prisms (z = 0 below, z = dz above, node i at z = 0 is node i + N at
// z = dz); the physical volume "fluid" holds them all; the physical surfaces are "back" (the
// z = 0 faces, normals -z), "front" (z = dz, normals +z) and one per boundary name holding the
// side faces over its edges (normals outwards), so each becomes one OpenFOAM patch. The file is
// deterministic (fixed formatting) and, through write_extruded_msh_file, written atomically.
#pragma once
#include "mesh/hybrid_mesh.hpp"
#include <string>

namespace hymesh {

// The boundary name that would clash with the "front" or "back" patch, or "" if none does.
std::string extrusion_name_clash(const HybridMesh& m);
// dz must be finite and positive and no boundary may be named "front" or "back"
// (std::invalid_argument otherwise).
std::string mesh_to_extruded_msh22(const HybridMesh& m, double dz);
void write_extruded_msh_file(const HybridMesh& m, double dz, const std::string& path);

}  // namespace hymesh
