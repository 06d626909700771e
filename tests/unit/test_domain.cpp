// Domain files, validation and orientation (paper §2), density functions: the shipped domains
// load; every broken file of tests/data/bad/ gives its expected one-line message.
#include "io/domain_json.hpp"
#include "io/input_error.hpp"
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

using namespace hymesh;
using nlohmann::json;

static const std::string kSrc = HYMESH_SOURCE_DIR;

TEST_CASE("shipped domains load with the domain on the left of every loop", "[domain]") {
  for (const char* name : {"square-hole", "annulus", "naca0012", "binaca0012", "e211"}) {
    INFO(name);
    Domain d = read_domain_file(kSrc + "/lessons/domains/" + name + ".json");
    REQUIRE(d.outer_index() >= 0);
    CHECK(d.warnings.empty());
    for (const Loop& l : d.loops) {
      double a = polygon_signed_area(loop_polygon(l, 64));
      if (l.kind == LoopKind::Outer) CHECK(a > 0);
      else CHECK(a < 0);
    }
    CHECK(domain_area(d) > 0);
  }
}

TEST_CASE("square with a hole has the expected area", "[domain]") {
  Domain d = read_domain_file(kSrc + "/lessons/domains/square-hole.json");
  CHECK(domain_area(d) == Approx(16.0 - M_PI).epsilon(1e-3));
}

TEST_CASE("a loop given the wrong way round is reversed with a warning", "[domain]") {
  json doc = json::parse(R"({
    "loops": [
      {"name": "sq", "kind": "outer", "curves": [
        {"type": "segment", "from": [0, 0], "to": [0, 1]},
        {"type": "segment", "from": [0, 1], "to": [1, 1]},
        {"type": "segment", "from": [1, 1], "to": [1, 0]},
        {"type": "segment", "from": [1, 0], "to": [0, 0]}]},
      {"name": "h", "kind": "hole", "curves": [{"type": "circle", "center": [0.5, 0.5], "radius": 0.2}]}],
    "density": {"h": 0.1}})");
  Domain d = parse_domain(doc, "cw.json", ".");
  REQUIRE(d.warnings.size() == 2);
  CHECK(d.warnings[0].find("cw.json: loops[0]: outer loop 'sq' ran clockwise; reversed") != std::string::npos);
  CHECK(d.warnings[1].find("hole loop 'h' ran counter-clockwise") != std::string::npos);
  CHECK(polygon_signed_area(loop_polygon(d.loops[0])) > 0);
  CHECK(polygon_signed_area(loop_polygon(d.loops[1])) < 0);
  // The reversed loop is still closed and starts where the last curve ends.
  const auto& cs = d.loops[0].curves;
  for (size_t i = 0; i < cs.size(); ++i) CHECK(dist(end_point(cs[i]), start_point(cs[(i + 1) % cs.size()])) < 1e-12);
}

TEST_CASE("every broken domain file gives its expected error", "[domain]") {
  std::ifstream in(kSrc + "/tests/data/bad/expected.txt");
  REQUIRE(in);
  std::string line;
  int checked = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    auto tab = line.find('\t');
    std::string file = line.substr(0, tab), fragment = line.substr(tab + 1);
    INFO(file);
    std::string path = kSrc + "/tests/data/bad/" + file;
    std::string message;
    try {
      read_domain_file(path);
    } catch (const InputError& e) {
      message = e.what();
    }
    INFO(message);
    CHECK(message.find(fragment) != std::string::npos);
    CHECK(message.rfind(path, 0) == 0);  // names the file first
    CHECK(message.find('\n') == std::string::npos);
    ++checked;
  }
  CHECK(checked >= 20);
}

TEST_CASE("density: constant, affine in distance, clamped, minimum of terms", "[density]") {
  DensityFunction f;
  DensityTerm a;
  a.kind = DensityTerm::Kind::Distance;
  a.h0 = 0.1, a.growth = 0.5, a.hmax = 1.0, a.points = {{0, 0}};
  DensityTerm c;
  c.h0 = 0.4;
  f.terms = {a, c};
  CHECK(f({0, 0}) == Approx(0.1));
  CHECK(f({0.4, 0}) == Approx(0.3));
  CHECK(f({3, 4}) == Approx(0.4));  // the constant term is smaller there
  f.terms = {a};
  CHECK(f({30, 40}) == Approx(1.0));  // clamped at hmax
  CHECK_NOTHROW(f.validate("x.json"));
  f.terms[0].growth = -0.1;
  CHECK_THROWS_WITH(f.validate("x.json"), Catch::Contains("growth is negative"));
  f.terms[0].hmin = 0.05;
  CHECK_NOTHROW(f.validate("x.json"));
  CHECK(f({100, 0}) == Approx(0.05));
}

TEST_CASE("overrides given with --set replace a scalar by its JSON path", "[domain]") {
  json doc = json::parse(R"({"density": {"h": 0.1}, "zones": [{"layers": 2}]})");
  apply_override(doc, "zones[0].layers=12", "d.json");
  apply_override(doc, "density.h=0.05", "d.json");
  CHECK(doc["zones"][0]["layers"] == 12);
  CHECK(doc["density"]["h"] == 0.05);
  CHECK_THROWS_WITH(apply_override(doc, "zones[3].layers=1", "d.json"), Catch::Contains("zones[3]: no such element"));
  apply_override(doc, "zones[0].outer_start=4", "d.json");  // a key the file leaves at its default
  CHECK(doc["zones"][0]["outer_start"] == 4);
  CHECK_THROWS_WITH(apply_override(doc, "zonez.x=1", "d.json"), Catch::Contains("zonez: no such key"));
  CHECK_THROWS_WITH(apply_override(doc, "density=1", "d.json"), Catch::Contains("replaces scalars only"));
}
