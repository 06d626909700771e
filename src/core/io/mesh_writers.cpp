// Gmsh MSH 4.1 and VTK .vtu writers (see mesh_writers.hpp). MSH 4.1 layout: $MeshFormat,
// $PhysicalNames, $Entities (one curve entity per boundary name, one surface entity per zone),
// $Nodes (one block in the first surface entity: element connectivity uses global node tags),
// $Elements (line blocks per boundary name, triangle and quad blocks per zone). SU2 native: NDIME,
// NELEM (quads then triangles, the order of .vtu), NPOIN, NMARK with one marker of line elements
// per boundary name.
#include "io/mesh_writers.hpp"
#include "io/atomic_file.hpp"
#include "io/names.hpp"
#include "io/svg.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"
#include "mesh/quality.hpp"
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace hymesh {

namespace {

// Numbers only (user text is appended as std::string): the longest line, six %.17g, fits buf;
// a longer one would still be formatted whole by a second call.
void append(std::string& out, const char* fmt, auto... args) {
  char buf[256];
  const int n = std::snprintf(buf, sizeof buf, fmt, args...);
  if (n < 0) throw std::runtime_error("mesh writer: cannot format a number");
  if (size_t(n) < sizeof buf) return void(out.append(buf, size_t(n)));
  const size_t at = out.size();
  out.resize(at + size_t(n) + 1);
  std::snprintf(out.data() + at, size_t(n) + 1, fmt, args...);
  out.resize(at + size_t(n));
}

BBox mesh_box(const HybridMesh& m) {
  BBox b;
  for (Vec2 p : m.nodes) b.add(p);
  return b;
}

}  // namespace

std::string mesh_to_msh41(const HybridMesh& m) {
  std::string out = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  const size_t nloops = m.boundary_names.size(), nzones = m.zone_names.size();
  out += "$PhysicalNames\n" + std::to_string(nloops + nzones) + "\n";
  for (size_t l = 0; l < nloops; ++l) out += "1 " + std::to_string(l + 1) + " " + msh_quoted_name(m.boundary_names[l]) + "\n";
  for (size_t z = 0; z < nzones; ++z)
    out += "2 " + std::to_string(nloops + z + 1) + " " + msh_quoted_name(m.zone_names[z]) + "\n";
  out += "$EndPhysicalNames\n";

  BBox box = mesh_box(m);
  out += "$Entities\n";
  append(out, "0 %zu %zu 0\n", nloops, nzones);
  for (size_t l = 0; l < nloops; ++l)
    append(out, "%zu %.17g %.17g 0 %.17g %.17g 0 1 %zu 0\n", l + 1, box.lo.x, box.lo.y, box.hi.x, box.hi.y, l + 1);
  for (size_t z = 0; z < nzones; ++z)
    append(out, "%zu %.17g %.17g 0 %.17g %.17g 0 1 %zu 0\n", z + 1, box.lo.x, box.lo.y, box.hi.x, box.hi.y,
           nloops + z + 1);
  out += "$EndEntities\n";

  const size_t nn = m.nodes.size();
  out += "$Nodes\n";
  append(out, "1 %zu 1 %zu\n", nn, nn);
  append(out, "2 1 0 %zu\n", nn);
  for (size_t i = 0; i < nn; ++i) append(out, "%zu\n", i + 1);
  for (Vec2 p : m.nodes) append(out, "%.17g %.17g 0\n", p.x, p.y);
  out += "$EndNodes\n";

  // Blocks: lines per loop, then triangles and quads per zone.
  std::vector<std::vector<size_t>> lines(nloops), tris(nzones), quads(nzones);
  for (size_t e = 0; e < m.boundary_edges.size(); ++e) lines[size_t(m.boundary_edges[e].boundary)].push_back(e);
  for (size_t t = 0; t < m.triangles.size(); ++t) tris[size_t(m.triangle_zone[t])].push_back(t);
  for (size_t q = 0; q < m.quads.size(); ++q) quads[size_t(m.quad_zone[q])].push_back(q);
  size_t blocks = 0, total = m.boundary_edges.size() + m.triangles.size() + m.quads.size();
  for (auto* group : {&lines, &tris, &quads})
    for (const auto& b : *group) blocks += !b.empty();
  out += "$Elements\n";
  append(out, "%zu %zu 1 %zu\n", blocks, total, total);
  size_t tag = 1;
  for (size_t l = 0; l < nloops; ++l) {
    if (lines[l].empty()) continue;
    append(out, "1 %zu 1 %zu\n", l + 1, lines[l].size());
    for (size_t e : lines[l]) append(out, "%zu %d %d\n", tag++, m.boundary_edges[e].a + 1, m.boundary_edges[e].b + 1);
  }
  for (size_t z = 0; z < nzones; ++z) {
    if (!tris[z].empty()) {
      append(out, "2 %zu 2 %zu\n", z + 1, tris[z].size());
      for (size_t t : tris[z]) {
        const auto& v = m.triangles[t];
        append(out, "%zu %d %d %d\n", tag++, v[0] + 1, v[1] + 1, v[2] + 1);
      }
    }
    if (!quads[z].empty()) {
      append(out, "2 %zu 3 %zu\n", z + 1, quads[z].size());
      for (size_t q : quads[z]) {
        const auto& v = m.quads[q];
        append(out, "%zu %d %d %d %d\n", tag++, v[0] + 1, v[1] + 1, v[2] + 1, v[3] + 1);
      }
    }
  }
  out += "$EndElements\n";
  return out;
}

std::string mesh_to_vtu(const HybridMesh& m) {
  const size_t ncells = m.quads.size() + m.triangles.size();
  std::string out =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "<UnstructuredGrid>\n";
  append(out, "<Piece NumberOfPoints=\"%zu\" NumberOfCells=\"%zu\">\n", m.nodes.size(), ncells);
  out += "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (Vec2 p : m.nodes) append(out, "%.17g %.17g 0\n", p.x, p.y);
  out += "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& q : m.quads) append(out, "%d %d %d %d\n", q[0], q[1], q[2], q[3]);
  for (const auto& t : m.triangles) append(out, "%d %d %d\n", t[0], t[1], t[2]);
  out += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  size_t off = 0;
  for (size_t q = 0; q < m.quads.size(); ++q) append(out, "%zu\n", off += 4);
  for (size_t t = 0; t < m.triangles.size(); ++t) append(out, "%zu\n", off += 3);
  out += "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (size_t q = 0; q < m.quads.size(); ++q) out += "9\n";
  for (size_t t = 0; t < m.triangles.size(); ++t) out += "5\n";
  out += "</DataArray>\n</Cells>\n<CellData Scalars=\"zone\">\n<DataArray type=\"Int32\" Name=\"zone\" format=\"ascii\">\n";
  for (int z : m.quad_zone) append(out, "%d\n", z);
  for (int z : m.triangle_zone) append(out, "%d\n", z);
  out += "</DataArray>\n<DataArray type=\"Float64\" Name=\"quality\" format=\"ascii\">\n";
  for (const auto& q : m.quads)
    append(out, "%.9g\n", quad_quality(m.nodes[size_t(q[0])], m.nodes[size_t(q[1])], m.nodes[size_t(q[2])], m.nodes[size_t(q[3])], 1).scaled_jacobian);
  for (const auto& t : m.triangles)
    append(out, "%.9g\n", triangle_quality(m.nodes[size_t(t[0])], m.nodes[size_t(t[1])], m.nodes[size_t(t[2])]).radius_ratio);
  out += "</DataArray>\n</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return out;
}

std::vector<std::string> su2_marker_tags(const std::vector<std::string>& boundary_names) {
  std::vector<std::string> tags;
  for (const std::string& name : boundary_names) {
    std::string tag;
    for (unsigned char c : name)
      tag += std::isalnum(c) || c == '_' || c == '-' || c == '.' ? char(c) : '_';
    if (tag.empty()) tag = "loop";
    const std::string base = tag;
    for (int k = 2; std::find(tags.begin(), tags.end(), tag) != tags.end(); ++k) tag = base + "_" + std::to_string(k);
    tags.push_back(tag);
  }
  return tags;
}

std::string mesh_to_su2(const HybridMesh& m) {
  // SU2 element types (VTK numbering): 3 line, 5 triangle, 9 quadrilateral; indices from 0.
  std::string out = "% hymesh: 2-D hybrid mesh, one marker per boundary name\nNDIME= 2\n";
  append(out, "NELEM= %zu\n", m.quads.size() + m.triangles.size());
  size_t element = 0;
  for (const auto& q : m.quads) append(out, "9 %d %d %d %d %zu\n", q[0], q[1], q[2], q[3], element++);
  for (const auto& t : m.triangles) append(out, "5 %d %d %d %zu\n", t[0], t[1], t[2], element++);
  append(out, "NPOIN= %zu\n", m.nodes.size());
  for (size_t i = 0; i < m.nodes.size(); ++i) append(out, "%.17g %.17g %zu\n", m.nodes[i].x, m.nodes[i].y, i);
  const std::vector<std::string> tags = su2_marker_tags(m.boundary_names);
  std::vector<std::vector<size_t>> edges(tags.size());
  for (size_t e = 0; e < m.boundary_edges.size(); ++e) edges[size_t(m.boundary_edges[e].boundary)].push_back(e);
  size_t markers = 0;
  for (const auto& list : edges) markers += !list.empty();
  append(out, "NMARK= %zu\n", markers);
  for (size_t l = 0; l < tags.size(); ++l) {
    if (edges[l].empty()) continue;
    out += "MARKER_TAG= " + tags[l] + "\n";
    append(out, "MARKER_ELEMS= %zu\n", edges[l].size());
    for (size_t e : edges[l]) append(out, "3 %d %d\n", m.boundary_edges[e].a, m.boundary_edges[e].b);
  }
  return out;
}

void write_mesh_file(const HybridMesh& m, const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".msh") return write_file_atomically(path, mesh_to_msh41(m));
  if (ext == ".vtu") return write_file_atomically(path, mesh_to_vtu(m));
  if (ext == ".su2") return write_file_atomically(path, mesh_to_su2(m));
  if (ext == ".svg") {
    SceneBuilder b;
    for (size_t q = 0; q < m.quads.size(); ++q) {
      const auto& v = m.quads[q];
      b.quad(m.nodes[size_t(v[0])], m.nodes[size_t(v[1])], m.nodes[size_t(v[2])], m.nodes[size_t(v[3])], Role::Quad);
    }
    for (const auto& t : m.triangles) b.triangle(m.nodes[size_t(t[0])], m.nodes[size_t(t[1])], m.nodes[size_t(t[2])], Role::Triangle);
    for (const BoundaryEdge& e : m.boundary_edges) b.segment(m.nodes[size_t(e.a)], m.nodes[size_t(e.b)], Role::Boundary);
    Scene s = std::move(b).build();
    return write_file_atomically(path, scene_to_svg(s, Camera::fit(mesh_box(m), 1600, 1200), light_palette()));
  }
  throw std::invalid_argument(path + ": unknown mesh format '" + ext + "' (expected .msh, .vtu, .su2 or .svg)");
}

}  // namespace hymesh
