// libFuzzer target: the writers (io/mesh_writers.hpp MSH 4.1 and VTU, io/svg.hpp) on a small
// valid mesh whose loop and zone names, and a Scene whose title and labels, come from the input
// (split at byte 0xff). A name that breaks the rules (io/names.hpp) must be refused by the MSH
// writer with std::invalid_argument; otherwise the MSH file's $PhysicalNames section must hold
// exactly the names given, one quoted name per line, and every VTU and SVG document must be
// well-formed XML (xml_check.hpp: balanced tags, quoted attributes, entities only for
// '&', no character XML forbids). Anything else is a finding.
#include "xml_check.hpp"
#include "io/mesh_writers.hpp"
#include "io/names.hpp"
#include "io/svg.hpp"
#include "mesh/hybrid_mesh.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace {

using namespace hymesh;
using fuzz::well_formed_xml;

HybridMesh small_mesh(const std::vector<std::string>& names) {
  HybridMesh m;
  m.nodes = {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {2, 1}};
  m.quads = {{0, 1, 4, 3}};
  m.quad_zone = {0};
  m.triangles = {{1, 2, 5}, {1, 5, 4}};
  m.triangle_zone = {1, 1};
  m.loop_names = m.boundary_names = {names[0], names[1]};
  m.zone_names = {names[2], names[3]};
  m.boundary_edges = {{0, 1, 0, 0, 0}, {1, 2, 0, 0, 0}, {2, 5, 0, 0, 0}, {5, 4, 1, 0, 1}, {4, 3, 1, 0, 1}, {3, 0, 1, 0, 1}};
  return m;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> names;
  for (size_t start = 0;;) {
    const size_t cut = text.find('\xff', start);
    names.emplace_back(text.substr(start, cut == std::string_view::npos ? std::string_view::npos : cut - start));
    if (cut == std::string_view::npos || names.size() == 4) break;
    start = cut + 1;
  }
  while (names.size() < 4) names.emplace_back("zone" + std::to_string(names.size()));
  const HybridMesh m = small_mesh(names);
  bool all_valid = true;
  for (const std::string& n : names) all_valid = all_valid && name_problem(n).empty();

  try {
    const std::string msh = mesh_to_msh41(m);
    if (!all_valid) std::abort();  // a name that breaks the rules was written
    // $PhysicalNames: the count, then one line per name, `dim tag "name"`, the names as given.
    std::istringstream in(msh.substr(msh.find("$PhysicalNames\n") + 15));
    std::string line;
    std::getline(in, line);
    if (line != "4") std::abort();
    for (size_t k = 0; k < 4; ++k) {
      if (!std::getline(in, line)) std::abort();
      const size_t q = line.find('"');
      if (q == std::string::npos || line.back() != '"') std::abort();
      if (line.substr(q + 1, line.size() - q - 2) != names[k]) std::abort();
    }
    if (!std::getline(in, line) || line != "$EndPhysicalNames") std::abort();
  } catch (const std::invalid_argument&) {
    if (all_valid) std::abort();  // a valid name refused
  }
  if (!well_formed_xml(mesh_to_vtu(m))) std::abort();
  // SU2 marker tags: any name becomes letters, digits, '_', '-', '.' only, and no two alike.
  const std::vector<std::string> tags = su2_marker_tags(m.boundary_names);
  for (size_t k = 0; k < tags.size(); ++k) {
    if (tags[k].empty()) std::abort();
    for (unsigned char c : tags[k])
      if (!std::isalnum(c) && c != '_' && c != '-' && c != '.') std::abort();
    for (size_t j = 0; j < k; ++j)
      if (tags[j] == tags[k]) std::abort();
  }
  if (mesh_to_su2(m).find("MARKER_TAG= " + tags.back() + "\n") == std::string::npos) std::abort();

  SceneBuilder b;
  b.title(names[0]);
  for (size_t k = 0; k < names.size(); ++k) b.label({double(k), 0.5}, names[k]);
  b.triangle({0, 0}, {1, 0}, {0, 1}, Role::Triangle);
  const Scene scene = std::move(b).build();
  BBox box;
  box.add({0, 0});
  box.add({4, 1});
  if (!well_formed_xml(scene_to_svg(scene, Camera::fit(box, 320, 240), light_palette()))) std::abort();
  return 0;
}
