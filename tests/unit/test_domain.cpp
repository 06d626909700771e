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

TEST_CASE("an override keeps a string a string when the value looks like a number", "[domain]") {
  json doc = json::parse(R"({"loops": [{}, {"airfoil": {"naca": "0012", "chord": 1}}]})");
  apply_override(doc, "loops[1].airfoil.naca=2412", "d.json");
  CHECK(doc["loops"][1]["airfoil"]["naca"] == "2412");
  apply_override(doc, "loops[1].airfoil.naca=true", "d.json");
  CHECK(doc["loops"][1]["airfoil"]["naca"] == "true");
  apply_override(doc, "loops[1].airfoil.chord=2", "d.json");  // a number stays a number
  CHECK(doc["loops"][1]["airfoil"]["chord"] == 2);
}

namespace {

json square_domain(double side, double ox = 0, double oy = 0) {
  json curves = json::array();
  const double xs[5] = {0, 1, 1, 0, 0}, ys[5] = {0, 0, 1, 1, 0};
  for (int i = 0; i < 4; ++i)
    curves.push_back({{"type", "segment"},
                      {"from", {ox + side * xs[i], oy + side * ys[i]}},
                      {"to", {ox + side * xs[i + 1], oy + side * ys[i + 1]}}});
  return {{"loops", {{{"name", "square"}, {"kind", "outer"}, {"curves", curves}}}}, {"density", {{"h", 0.1 * side}}}};
}

std::string error_of(const json& doc) {
  try {
    parse_domain(doc, "t.json", ".");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("domains inside the coordinate range read without warnings, others are refused", "[domain][range]") {
  // kMaxCoordinate, kMinExtent and kMinRelativeExtent (domain.hpp); the square keeps its
  // counter-clockwise orientation at every accepted scale and place.
  for (double side : {1e-30, 1e-20, 1e-8, 1.0, 1e8, 1e20, 9.9e29}) {
    INFO(side);
    const Domain d = parse_domain(square_domain(side), "t.json", ".");
    CHECK(d.warnings.empty());
  }
  for (double side : {1e-8, 1e-9}) {
    INFO(side);
    CHECK(parse_domain(square_domain(side, 1, 1), "t.json", ".").warnings.empty());
  }
  CHECK(error_of(square_domain(1e-31)).find("less than the smallest extent of 1e-30") != std::string::npos);
  CHECK(error_of(square_domain(1e-320)).find("less than the smallest extent") != std::string::npos);
  CHECK(error_of(square_domain(1e31)).find("loops[0].curves[0].to[0]: 1e+31 is out of range") != std::string::npos);
  CHECK(error_of(square_domain(1e-11, 1e3, 0)).find("less than 1e-09 of that distance") != std::string::npos);
  json zone = square_domain(1);
  zone["density"]["h"] = -2e30;
  CHECK(error_of(zone).find("density.h: -2e+30 is out of range") != std::string::npos);
}

TEST_CASE("a hole tangent to the outer loop between the vertices of its polyline is refused", "[domain][touch]") {
  // The tangent points are no polyline vertices (start angles 10 and 77 degrees), so the exact
  // crossing test on the polylines sees a gap of a sagitta; the curves themselves touch.
  for (double start : {10.0, 33.0, 77.0}) {
    json doc = square_domain(4);
    doc["loops"].push_back(json::parse(R"({"name": "hole", "kind": "hole", "curves": [{"type": "circle", "center": [3.5, 2.3], "radius": 0.5}]})"));
    doc["loops"][1]["curves"][0]["start_angle"] = start;
    INFO(start);
    CHECK(error_of(doc).find("loops[0]: loops 'square' and 'hole' touch: loops[0].curves[1] comes within") !=
          std::string::npos);
    // 1e-5 apart (more than the gap that closes a loop, 1e-6 of the domain's size): accepted.
    doc["loops"][1]["curves"][0]["center"] = {3.5 - 1e-5, 2.3};
    CHECK(error_of(doc).empty());
  }
}

TEST_CASE("two rings round one hole and an offset that reaches another loop are refused when read", "[domain][zones]") {
  json doc = square_domain(4);
  doc["loops"].push_back(json::parse(R"({"name": "hole", "kind": "hole", "curves": [{"type": "circle", "center": [2, 2], "radius": 0.5}]})"));
  doc["zones"] = json::parse(R"([{"type": "ring", "inner": "hole", "offset": 0.5, "layers": 3}])");
  CHECK(error_of(doc).empty());
  doc["zones"].push_back(json::parse(R"({"type": "ring", "inner": "hole", "offset": 0.25, "layers": 2})"));
  CHECK(error_of(doc).find("zones[1]: a second ring around 'hole' (zones[0] has one)") != std::string::npos);
  doc["zones"] = json::parse(R"([{"type": "ring", "inner": "hole", "offset": 1e6, "layers": 3}])");
  CHECK(error_of(doc).find("zones[0].offset: the offset 1e+06 reaches loop 'square' (loops[0])") != std::string::npos);
}

TEST_CASE("outer_start on an offset ring is refused instead of ignored", "[domain][zones]") {
  json doc = square_domain(4);
  doc["loops"].push_back(json::parse(R"({"name": "hole", "kind": "hole", "curves": [{"type": "circle", "center": [2, 2], "radius": 0.5}]})"));
  doc["zones"] = json::parse(R"([{"type": "ring", "inner": "hole", "offset": 0.5, "layers": 3, "outer_start": 5000}])");
  CHECK(error_of(doc).find("zones[0].outer_start: applies to a ring with an 'outer' loop only") != std::string::npos);
  doc["zones"][0].erase("outer_start");
  CHECK(error_of(doc).empty());
}

TEST_CASE("first_height and ratio together over-determine a ring and are refused", "[domain][zones]") {
  json doc = square_domain(4);
  doc["loops"].push_back(json::parse(R"({"name": "hole", "kind": "hole", "curves": [{"type": "circle", "center": [2, 2], "radius": 0.5}]})"));
  doc["zones"] = json::parse(R"([{"type": "ring", "inner": "hole", "offset": 0.5, "layers": 4, "distribution": "geometric",
                                  "first_height": 0.05, "ratio": 1.3}])");
  CHECK(error_of(doc).find("zones[0].ratio: give first_height or ratio, not both") != std::string::npos);
  doc["zones"][0].erase("ratio");
  CHECK(error_of(doc).empty());
  doc["zones"][0]["first_height"] = 0;  // "0: use the ratio", as the viewer's parameter says
  doc["zones"][0]["ratio"] = 1.3;
  CHECK(error_of(doc).empty());
}
