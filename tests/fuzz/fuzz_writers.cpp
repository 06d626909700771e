// libFuzzer target: the writers (io/mesh_writers.hpp MSH 4.1 and VTU, io/svg.hpp) on a small
// valid mesh whose loop and zone names, and a Scene whose title and labels, come from the input
// (split at byte 0xff). A name that breaks the rules (io/names.hpp) must be refused by the MSH
// writer with std::invalid_argument; otherwise the MSH file's $PhysicalNames section must hold
// exactly the names given, one quoted name per line, and every VTU and SVG document must be
// well-formed XML (a minimal checker below: balanced tags, quoted attributes, entities only for
// '&', no character XML forbids). Anything else is a finding.
#include "io/mesh_writers.hpp"
#include "io/names.hpp"
#include "io/svg.hpp"
#include "mesh/hybrid_mesh.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace {

using namespace hymesh;

// Well-formedness of the XML the writers make: every '<' opens a tag, a declaration or a
// comment; tags nest; attribute values are quoted; '&' starts one of the five entities or a
// numeric reference; no byte below 0x20 but tab, newline, carriage return.
bool well_formed_xml(std::string_view x) {
  std::vector<std::string> open;
  size_t i = 0;
  auto entity_ok = [&](size_t at) {
    const size_t semi = x.find(';', at);
    if (semi == std::string_view::npos || semi - at > 10) return false;
    const std::string_view e = x.substr(at + 1, semi - at - 1);
    if (e == "amp" || e == "lt" || e == "gt" || e == "quot" || e == "apos") return true;
    if (e.size() >= 2 && e[0] == '#') {
      for (size_t k = (e[1] == 'x' ? 2 : 1); k < e.size(); ++k)
        if (!std::isxdigit(static_cast<unsigned char>(e[k]))) return false;
      return true;
    }
    return false;
  };
  while (i < x.size()) {
    const unsigned char c = static_cast<unsigned char>(x[i]);
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') return false;
    if (c == '&' && !entity_ok(i)) return false;
    if (c == '>') return false;  // the writers escape '>' in text
    if (c != '<') { ++i; continue; }
    if (x.substr(i, 2) == "<?" || x.substr(i, 4) == "<!--") {
      const size_t end = x.find(x[i + 1] == '?' ? "?>" : "-->", i);
      if (end == std::string_view::npos) return false;
      i = end + 2;
      continue;
    }
    const bool closing = i + 1 < x.size() && x[i + 1] == '/';
    size_t j = i + (closing ? 2 : 1);
    const size_t name_start = j;
    while (j < x.size() && (std::isalnum(static_cast<unsigned char>(x[j])) || x[j] == '_' || x[j] == ':' || x[j] == '-')) ++j;
    if (j == name_start) return false;
    const std::string name(x.substr(name_start, j - name_start));
    // Attributes: name="value" with no '<' inside the value.
    while (j < x.size() && x[j] != '>' && !(x[j] == '/' && j + 1 < x.size() && x[j + 1] == '>')) {
      if (x[j] == '"' || x[j] == '\'') {
        const size_t end = x.find(x[j], j + 1);
        if (end == std::string_view::npos) return false;
        const std::string_view value = x.substr(j + 1, end - j - 1);
        if (value.find('<') != std::string_view::npos) return false;
        for (size_t k = value.find('&'); k != std::string_view::npos; k = value.find('&', k + 1))
          if (!entity_ok(j + 1 + k)) return false;
        j = end + 1;
      } else {
        const unsigned char a = static_cast<unsigned char>(x[j]);
        if (a < 0x20 && a != '\t' && a != '\n' && a != '\r') return false;
        ++j;
      }
    }
    if (j >= x.size()) return false;
    const bool self_closing = x[j] == '/';
    i = j + (self_closing ? 2 : 1);
    if (closing) {
      if (open.empty() || open.back() != name) return false;
      open.pop_back();
    } else if (!self_closing) {
      open.push_back(name);
    }
  }
  return open.empty();
}

HybridMesh small_mesh(const std::vector<std::string>& names) {
  HybridMesh m;
  m.nodes = {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {2, 1}};
  m.quads = {{0, 1, 4, 3}};
  m.quad_zone = {0};
  m.triangles = {{1, 2, 5}, {1, 5, 4}};
  m.triangle_zone = {1, 1};
  m.loop_names = {names[0], names[1]};
  m.zone_names = {names[2], names[3]};
  m.boundary_edges = {{0, 1, 0, 0}, {1, 2, 0, 0}, {2, 5, 0, 0}, {5, 4, 1, 0}, {4, 3, 1, 0}, {3, 0, 1, 0}};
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
