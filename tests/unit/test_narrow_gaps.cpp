// Gaps narrower than h / (2 sqrt 3) between loops of the unstructured zone are warned about, with
// the place (issue 16/5: a slot narrower than h gave 6.4° triangles silently), and only those.
#include "io/domain_json.hpp"
#include "stages/assemble.hpp"
#include "stages/narrow_gaps.hpp"
#include "stages/pipeline.hpp"
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>

using namespace hymesh;

namespace {

std::vector<Vec2> circle(Vec2 c, double r, int n, bool clockwise) {
  std::vector<Vec2> out;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n * (clockwise ? -1 : 1);
    out.push_back(c + r * Vec2{std::cos(a), std::sin(a)});
  }
  return out;
}

DensityFunction constant(double h) {
  DensityFunction f;
  DensityTerm t;
  t.kind = DensityTerm::Kind::Constant;
  t.h0 = h;
  f.terms.push_back(t);
  return f;
}

}  // namespace

TEST_CASE("the narrowest place between two loops, measured in h", "[narrow-gaps]") {
  const auto loops = std::vector<std::vector<Vec2>>{circle({0, 0}, 0.5, 64, true), circle({1.01, 0}, 0.5, 64, true)};
  auto gaps = find_narrow_gaps(loops, constant(0.1));
  REQUIRE(gaps.size() == 1);
  CHECK(gaps[0].loop_a == 0);
  CHECK(gaps[0].loop_b == 1);
  CHECK(gaps[0].width == Approx(0.01).margin(1e-3));
  CHECK(std::abs(gaps[0].at.x - 0.505) < 0.01);
  CHECK(gaps[0].h == 0.1);
  // Wider than h / (2 sqrt 3) = 0.0289 for h = 0.1: no warning; the same gap with h = 0.02: none.
  CHECK(find_narrow_gaps({circle({0, 0}, 0.5, 64, true), circle({1.04, 0}, 0.5, 64, true)}, constant(0.1)).empty());
  CHECK(find_narrow_gaps(loops, constant(0.02)).empty());
  CHECK(find_narrow_gaps({loops[0]}, constant(0.1)).empty());  // one loop: nothing to compare
}

TEST_CASE("the front stage warns of a narrow slot and names both loops and the place", "[narrow-gaps]") {
  const std::string src = HYMESH_SOURCE_DIR;
  auto d = std::make_shared<Domain>(read_domain_file(src + "/tests/data/narrow-slot.json"));
  Pipeline p(d);
  p.run_to_stage_end("front");
  REQUIRE_FALSE(p.failed());
  std::vector<std::string> gap_warnings;
  for (const std::string& w : p.state().warnings)
    if (w.find("triangles below 30") != std::string::npos) gap_warnings.push_back(w);
  REQUIRE(gap_warnings.size() == 1);
  // The sampled circles' polylines, not the circles, are 0.0126 apart there.
  CHECK(gap_warnings[0].find("narrow-slot.json: loop 'left' (loops[1]) and loop 'right' (loops[2]) are 0.01") != std::string::npos);
  CHECK(gap_warnings[0].find(" near (0.5, 0), where h = 0.1:") != std::string::npos);
  CHECK(p.state().warnings.size() == 1);  // and nothing else (the holes are given clockwise)
}

TEST_CASE("no shipped domain has a gap narrower than its density", "[narrow-gaps]") {
  const std::string src = HYMESH_SOURCE_DIR;
  for (const auto& entry : std::filesystem::directory_iterator(src + "/lessons/domains")) {
    if (entry.path().extension() != ".json") continue;
    auto d = std::make_shared<Domain>(read_domain_file(entry.path().string()));
    Pipeline p(d);
    p.run_to_stage("delaunay");
    for (const std::string& w : p.state().warnings) {
      INFO(entry.path().filename().string() << ": " << w);
      CHECK(w.find("triangles below 30") == std::string::npos);
    }
  }
}
