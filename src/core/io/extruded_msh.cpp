// The one-cell extrusion written as MSH 2.2 (see extruded_msh.hpp). Element types of MSH 2.2:
// 3 quadrangle, 5 hexahedron, 6 prism; every element carries two tags, its physical group and an
// elementary entity of the same number. Physical tags: 1..B the boundary names, B+1 "front",
// B+2 "back", B+3 "fluid" (unique across dimensions, as gmshToFoam only reads the number).
#include "io/extruded_msh.hpp"
#include "io/atomic_file.hpp"
#include "io/names.hpp"
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace hymesh {

namespace {

void append(std::string& out, const char* fmt, auto... args) {
  char buf[256];
  const int n = std::snprintf(buf, sizeof buf, fmt, args...);
  if (n < 0 || size_t(n) >= sizeof buf) throw std::runtime_error("extruded mesh writer: cannot format a line");
  out.append(buf, size_t(n));
}

}  // namespace

std::string extrusion_name_clash(const HybridMesh& m) {
  for (const std::string& name : m.boundary_names)
    if (name == "front" || name == "back") return name;
  return "";
}

std::string mesh_to_extruded_msh22(const HybridMesh& m, double dz) {
  if (!(std::isfinite(dz) && dz > 0)) throw std::invalid_argument("the extrusion thickness must be positive and finite");
  if (std::string clash = extrusion_name_clash(m); !clash.empty())
    throw std::invalid_argument("the boundary name '" + clash + "' is taken by the extrusion's " + clash + " patch");
  const size_t nb = m.boundary_names.size(), front = nb + 1, back = nb + 2, fluid = nb + 3;
  const size_t n = m.nodes.size();
  std::string out = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n";
  append(out, "%zu\n", nb + 3);
  for (size_t b = 0; b < nb; ++b) out += "2 " + std::to_string(b + 1) + " " + msh_quoted_name(m.boundary_names[b]) + "\n";
  append(out, "2 %zu \"front\"\n2 %zu \"back\"\n3 %zu \"fluid\"\n", front, back, fluid);
  out += "$EndPhysicalNames\n$Nodes\n";
  append(out, "%zu\n", 2 * n);
  for (size_t i = 0; i < n; ++i) append(out, "%zu %.17g %.17g 0\n", i + 1, m.nodes[i].x, m.nodes[i].y);
  for (size_t i = 0; i < n; ++i) append(out, "%zu %.17g %.17g %.17g\n", n + i + 1, m.nodes[i].x, m.nodes[i].y, dz);
  out += "$EndNodes\n$Elements\n";
  const size_t cells = m.quads.size() + m.triangles.size();
  append(out, "%zu\n", m.boundary_edges.size() + 3 * cells);
  size_t tag = 1;
  const long long up = static_cast<long long>(n);
  auto lo = [](int v) { return static_cast<long long>(v) + 1; };
  // Side faces: over edge a -> b (the domain on its left), a b b' a' points outwards.
  for (const BoundaryEdge& e : m.boundary_edges) {
    const size_t g = size_t(e.boundary) + 1;
    append(out, "%zu 3 2 %zu %zu %lld %lld %lld %lld\n", tag++, g, g, lo(e.a), lo(e.b), lo(e.b) + up, lo(e.a) + up);
  }
  // Back (z = 0) faces reversed, so that their normals point to -z; front faces as they are.
  for (const auto& q : m.quads)
    append(out, "%zu 3 2 %zu %zu %lld %lld %lld %lld\n", tag++, back, back, lo(q[0]), lo(q[3]), lo(q[2]), lo(q[1]));
  for (const auto& t : m.triangles)
    append(out, "%zu 2 2 %zu %zu %lld %lld %lld\n", tag++, back, back, lo(t[0]), lo(t[2]), lo(t[1]));
  for (const auto& q : m.quads)
    append(out, "%zu 3 2 %zu %zu %lld %lld %lld %lld\n", tag++, front, front, lo(q[0]) + up, lo(q[1]) + up,
           lo(q[2]) + up, lo(q[3]) + up);
  for (const auto& t : m.triangles)
    append(out, "%zu 2 2 %zu %zu %lld %lld %lld\n", tag++, front, front, lo(t[0]) + up, lo(t[1]) + up, lo(t[2]) + up);
  for (const auto& q : m.quads)
    append(out, "%zu 5 2 %zu %zu %lld %lld %lld %lld %lld %lld %lld %lld\n", tag++, fluid, fluid, lo(q[0]), lo(q[1]),
           lo(q[2]), lo(q[3]), lo(q[0]) + up, lo(q[1]) + up, lo(q[2]) + up, lo(q[3]) + up);
  for (const auto& t : m.triangles)
    append(out, "%zu 6 2 %zu %zu %lld %lld %lld %lld %lld %lld\n", tag++, fluid, fluid, lo(t[0]), lo(t[1]), lo(t[2]),
           lo(t[0]) + up, lo(t[1]) + up, lo(t[2]) + up);
  out += "$EndElements\n";
  return out;
}

void write_extruded_msh_file(const HybridMesh& m, double dz, const std::string& path) {
  write_file_atomically(path, mesh_to_extruded_msh22(m, dz));
}

}  // namespace hymesh
