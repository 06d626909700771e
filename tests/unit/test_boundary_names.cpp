// Boundary names for solvers (issue 16/5): a curve's `name`, a loop's `boundary` shared by several
// loops, else the loop's name, become the physical curve groups of the MSH file and the markers of
// the SU2 file; before, a channel's inlet, outlet and walls were one group and n holes n groups.
#include "io/domain_json.hpp"
#include "io/mesh_writers.hpp"
#include "mesh/hybrid_mesh.hpp"
#include "stages/assemble.hpp"
#include "stages/pipeline.hpp"
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

using namespace hymesh;

namespace {

HybridMesh mesh_of(const std::string& path) {
  auto d = std::make_shared<Domain>(read_domain_file(path));
  Pipeline p(d);
  p.run_to_end();
  REQUIRE_FALSE(p.failed());
  return assemble_mesh(p.state());
}

}  // namespace

TEST_CASE("named curves and grouped loops give one boundary group per name", "[mesh][boundary-names]") {
  const HybridMesh m = mesh_of(std::string(HYMESH_SOURCE_DIR) + "/tests/data/channel-named-boundaries.json");
  REQUIRE(check_mesh(m) == "");
  CHECK(m.boundary_names == std::vector<std::string>{"walls", "outlet", "inlet", "cylinders"});
  std::vector<int> edges(m.boundary_names.size(), 0);
  for (const BoundaryEdge& e : m.boundary_edges) {
    const Vec2 a = m.nodes[size_t(e.a)], b = m.nodes[size_t(e.b)];
    const std::string& name = m.boundary_names[size_t(e.boundary)];
    ++edges[size_t(e.boundary)];
    if (name == "inlet") CHECK((a.x == 0 && b.x == 0));
    if (name == "outlet") CHECK((a.x == 4 && b.x == 4));
    if (name == "walls") CHECK(((a.y == 0 && b.y == 0) || (a.y == 1 && b.y == 1)));
    if (name == "cylinders") CHECK(e.loop >= 1);
  }
  for (int n : edges) CHECK(n > 0);
  const std::string msh = mesh_to_msh41(m);
  CHECK(msh.find("$PhysicalNames\n5\n1 1 \"walls\"\n1 2 \"outlet\"\n1 3 \"inlet\"\n1 4 \"cylinders\"\n2 5 \"unstructured\"\n") !=
        std::string::npos);
  const std::string su2 = mesh_to_su2(m);
  CHECK(su2.find("NMARK= 4\nMARKER_TAG= walls\n") != std::string::npos);
  CHECK(su2.find("MARKER_TAG= cylinders\nMARKER_ELEMS= " + std::to_string(edges[3]) + "\n") != std::string::npos);
}

TEST_CASE("without names each loop is its own group, named after the loop", "[mesh][boundary-names]") {
  const HybridMesh m = mesh_of(std::string(HYMESH_SOURCE_DIR) + "/lessons/domains/naca0012-8-layers.json");
  CHECK(m.boundary_names == m.loop_names);
  for (const BoundaryEdge& e : m.boundary_edges) CHECK(e.boundary == e.loop);
}
