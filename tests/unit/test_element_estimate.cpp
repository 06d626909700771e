// The element estimate bounds what the pipeline makes: a long thin strip, whose triangles follow
// its boundary points rather than its area, and a ring of many layers, whose quads cover little
// area. Small versions are meshed and compared with their estimate; large ones are refused by
// the budget at once.
#include "io/domain_json.hpp"
#include "io/input_error.hpp"
#include "mesh/hybrid_mesh.hpp"
#include "sizing/element_estimate.hpp"
#include "stages/assemble.hpp"
#include "stages/pipeline.hpp"
#include <catch2/catch.hpp>
#include <chrono>
#include <memory>
#include <string>

using namespace hymesh;

namespace {

std::shared_ptr<const Domain> domain_from(const std::string& text) {
  return std::make_shared<const Domain>(parse_domain(nlohmann::json::parse(text), "test.json", "."));
}

// A length x width rectangle with constant density h.
std::shared_ptr<const Domain> strip(double length, double width, double h) {
  const std::string l = std::to_string(length), w = std::to_string(width);
  return domain_from(R"({"name": "strip", "loops": [{"name": "box", "kind": "outer", "curves": [
      {"type": "segment", "from": [0, 0], "to": [)" + l + R"(, 0]},
      {"type": "segment", "from": [)" + l + ", 0], \"to\": [" + l + ", " + w + R"(]},
      {"type": "segment", "from": [)" + l + ", " + w + "], \"to\": [0, " + w + R"(]},
      {"type": "segment", "from": [0, )" + w + R"(], "to": [0, 0]}]}],
    "density": {"type": "constant", "h": )" + std::to_string(h) + "}}");
}

// A square with a circular hole and a ring of `layers` layers on it.
std::shared_ptr<const Domain> ring(int layers) {
  return domain_from(R"({"name": "ring", "loops": [
      {"name": "square", "kind": "outer", "curves": [
        {"type": "segment", "from": [0, 0], "to": [4, 0]}, {"type": "segment", "from": [4, 0], "to": [4, 4]},
        {"type": "segment", "from": [4, 4], "to": [0, 4]}, {"type": "segment", "from": [0, 4], "to": [0, 0]}]},
      {"name": "hole", "kind": "hole", "curves": [{"type": "circle", "center": [2, 2], "radius": 1, "ccw": false}]}],
    "density": {"type": "constant", "h": 0.2},
    "zones": [{"type": "ring", "inner": "hole", "offset": 0.3, "layers": )" + std::to_string(layers) + "}]}");
}

double element_count(const std::shared_ptr<const Domain>& d) {
  Pipeline p(d, PipelineOptions{false});
  p.run_to_end();
  REQUIRE_FALSE(p.failed());
  const HybridMesh m = assemble_mesh(p.state());
  return double(m.triangles.size() + m.quads.size());
}

double seconds_to_refuse(const Domain& d, double budget) {
  const auto t0 = std::chrono::steady_clock::now();
  CHECK_THROWS_AS(enforce_element_budget(d, budget), InputError);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST_CASE("the estimate counts the boundary points of a long thin strip", "[estimate]") {
  const auto d = strip(100, 0.001, 0.01);  // 1e4 points along each long side, area 0.1
  const ElementEstimate est = estimate_elements(*d);
  CHECK(est.area_elements < 3e3);
  CHECK(est.boundary_points > 1.9e4);
  const double actual = element_count(d);
  CHECK(est.elements >= actual / 2);
  CHECK(est.elements <= 4 * actual);
  // The strip of the report: 2e6 triangles, estimated by area at 2.3e4.
  CHECK(seconds_to_refuse(*strip(10000, 0.0001, 0.01), 1e5) < 2);
}

TEST_CASE("the estimate counts the quads of a ring of many layers", "[estimate]") {
  const auto d = ring(60);
  const ElementEstimate est = estimate_elements(*d);
  const double actual = element_count(d);
  CHECK(est.ring_quads > 0);
  CHECK(est.elements >= actual / 2);
  CHECK(est.elements <= 4 * actual);
  CHECK(seconds_to_refuse(*ring(10000), 1e5) < 2);
}
