// The name rules and the escaping of user text for the writers (io/names.hpp), and the MSH
// writer refusing a name that would break its $PhysicalNames section.
#include "io/mesh_writers.hpp"
#include "io/names.hpp"

#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>

using namespace hymesh;

TEST_CASE("names: UTF-8 without control characters or quotes, at most 127 bytes", "[names]") {
  CHECK(name_problem("outer ring \xe2\x9c\x88 na\xc3\xafve").empty());
  CHECK(name_problem(std::string(127, 'n')).empty());
  CHECK(name_problem(std::string(128, 'n')) == "is 128 bytes long, more than 127");
  CHECK(name_problem("two\nlines") == "holds the control character \\x0a at byte 4");
  CHECK(name_problem(std::string("a\0b", 3)) == "holds the control character \\x00 at byte 2");
  CHECK(name_problem("a\"b") == "holds a '\"' at byte 2");
  CHECK(name_problem("caf\xc3") == "is not valid UTF-8 at byte 4");
  CHECK(name_problem("\xed\xa0\x80") == "is not valid UTF-8 at byte 1");  // a surrogate
  CHECK(name_problem("\xc0\xaf") == "is not valid UTF-8 at byte 1");      // overlong '/'
}

TEST_CASE("XML escaping: markup characters escaped, forbidden bytes replaced", "[names]") {
  CHECK(xml_escaped("a<b & c'd\">") == "a&lt;b &amp; c&#39;d&quot;&gt;");
  CHECK(xml_escaped("tab\tnew\nline") == "tab\tnew\nline");
  CHECK(xml_escaped(std::string("nul\0bell\x07", 9)) == "nul\xef\xbf\xbd" "bell\xef\xbf\xbd");
  CHECK(xml_escaped("bad \xff utf-8") == "bad \xef\xbf\xbd utf-8");
  CHECK(xml_escaped("\xe2\x9c\x88") == "\xe2\x9c\x88");
}

TEST_CASE("the MSH writer writes long names whole and refuses names that would inject lines", "[names]") {
  HybridMesh m;
  m.nodes = {{0, 0}, {1, 0}, {0, 1}};
  m.triangles = {{0, 1, 2}};
  m.triangle_zone = {0};
  m.zone_names = {"unstructured"};
  m.boundary_edges = {{0, 1, 0, 0, 0}, {1, 2, 0, 0, 0}, {2, 0, 0, 0, 0}};
  m.loop_names = m.boundary_names = {std::string(127, 'x')};
  const std::string msh = mesh_to_msh41(m);
  CHECK(msh.find("1 1 \"" + std::string(127, 'x') + "\"\n2 2 \"unstructured\"\n$EndPhysicalNames\n") != std::string::npos);
  m.boundary_names = {"a\"\n$EndPhysicalNames"};
  CHECK_THROWS_AS(mesh_to_msh41(m), std::invalid_argument);
  m.boundary_names = {std::string(100000, 'x')};
  CHECK_THROWS_AS(mesh_to_msh41(m), std::invalid_argument);
}

TEST_CASE("SU2 markers: one per loop, tags safe for SU2 configuration lists and unique", "[names][su2]") {
  CHECK(su2_marker_tags({"farfield", "airfoil"}) == std::vector<std::string>{"farfield", "airfoil"});
  CHECK(su2_marker_tags({"main wing", "main,wing", "flap (1)", ""}) ==
        std::vector<std::string>{"main_wing", "main_wing_2", "flap__1_", "loop"});
  CHECK(su2_marker_tags({"\xce\xb1"}) == std::vector<std::string>{"__"});  // bytes of UTF-8 letters too
  HybridMesh m;
  m.nodes = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {2, 0}};
  m.quads = {{0, 1, 2, 3}};
  m.quad_zone = {0};
  m.triangles = {{1, 4, 2}};
  m.triangle_zone = {1};
  m.zone_names = {"ring0", "unstructured"};
  m.boundary_edges = {{0, 1, 0, 0, 0}, {1, 4, 0, 0, 0}, {4, 2, 0, 0, 0}, {2, 3, 0, 1, 1}, {3, 0, 0, 1, 1}};
  m.loop_names = {"box"};
  m.boundary_names = {"outer wall", "lid"};
  const std::string su2 = mesh_to_su2(m);
  CHECK(su2.find("NDIME= 2\nNELEM= 2\n9 0 1 2 3 0\n5 1 4 2 1\nNPOIN= 5\n0 0 0\n1 0 1\n") != std::string::npos);
  CHECK(su2.find("NMARK= 2\nMARKER_TAG= outer_wall\nMARKER_ELEMS= 3\n3 0 1\n3 1 4\n3 4 2\n"
                 "MARKER_TAG= lid\nMARKER_ELEMS= 2\n3 2 3\n3 3 0\n") != std::string::npos);
}
