// Property tests over random domains (issue 7/7): every random domain document (random_domain.hpp)
// is either refused with a clear InputError, or stopped by a stage with an error message, or
// meshed into a valid hybrid mesh (check_mesh: conforming, positive elements, boundary edges
// present; paper §3, step 6) whose area equals the area enclosed by the sampled boundary polygons
// within 1e-9 relative. The element estimate (element_estimate.hpp) is compared with the real
// counts on the same domains.
// Environment: HYMESH_RANDOM_DOMAINS=N sets the number of domains (default 2500; the sanitizer
// build uses fewer), HYMESH_RANDOM_SEED=S replays the one domain of seed S and writes it to
// random-S.json in the working directory (for `hymesh mesh random-S.json -o x.svg`).
#include "io/domain_json.hpp"
#include "io/input_error.hpp"
#include "mesh/hybrid_mesh.hpp"
#include "random_domain.hpp"
#include "sizing/element_estimate.hpp"
#include "stages/assemble.hpp"
#include "stages/pipeline.hpp"
#include "stages/sample_boundary.hpp"
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

using namespace hymesh;
using hymesh::testing::random_domain;
using hymesh::testing::SeededSource;

namespace {

std::uint64_t env_number(const char* name, std::uint64_t dflt) {
  const char* v = std::getenv(name);
  return v && *v ? std::strtoull(v, nullptr, 10) : dflt;
}

double sampled_area(const PipelineState& s) {
  double a = 0;
  for (size_t l = 0; l < s.domain->loops.size(); ++l)
    if (s.domain->loops[l].kind != LoopKind::Interior) a += polygon_signed_area(s.get<SampleState>().loops[l].points);
  return a;
}

enum class Outcome { Rejected, StageError, Meshed };

struct Result {
  Outcome outcome = Outcome::Rejected;
  std::string message;
  std::size_t triangles = 0, quads = 0;
  double estimate = 0;
};

// Runs one document; every property violation is a Catch2 failure with the seed in its INFO.
Result run_document(const nlohmann::json& doc) {
  Result res;
  std::shared_ptr<Domain> d;
  try {
    d = std::make_shared<Domain>(parse_domain(doc, "random.json", "."));
  } catch (const InputError& e) {
    res.message = e.what();
    CHECK(res.message.rfind("random.json", 0) == 0);
    CHECK(res.message.find('\n') == std::string::npos);
    return res;
  }
  res.estimate = estimate_elements(*d).elements;
  Pipeline p(d, PipelineOptions{false});
  // A bound far above what these small domains need: a stage that never finishes is a failure.
  const std::uint64_t step_limit = 2000000;
  while (!p.finished() && p.step_count() < step_limit) p.step();
  REQUIRE(p.finished());
  if (p.failed()) {
    res.outcome = Outcome::StageError;
    res.message = p.state().error;
    CHECK(res.message.rfind("random.json: ", 0) == 0);
    CHECK(res.message.find('\n') == std::string::npos);
    return res;
  }
  res.outcome = Outcome::Meshed;
  HybridMesh m = assemble_mesh(p.state());
  CHECK(check_mesh(m) == "");
  double area = mesh_area(m), expected = sampled_area(p.state());
  CHECK(std::abs(area - expected) <= 1e-9 * std::abs(expected));
  CHECK(m.element_count() > 0);
  res.triangles = m.triangles.size();
  res.quads = m.quads.size();
  return res;
}

}  // namespace

TEST_CASE("random domains: a clear error or a valid mesh that fills the sampled domain", "[property]") {
  const std::uint64_t replay = env_number("HYMESH_RANDOM_SEED", 0);
  const std::uint64_t count = replay ? 1 : env_number("HYMESH_RANDOM_DOMAINS", 2500);
  const std::uint64_t first = replay ? replay : 1;
  int rejected = 0, stage_errors = 0, meshed = 0;
  double worst_low = 1e300, worst_high = 0;
  for (std::uint64_t seed = first; seed < first + count; ++seed) {
    SeededSource source(seed);
    nlohmann::json doc = random_domain(source);
    INFO("seed " << seed << " (replay: HYMESH_RANDOM_SEED=" << seed << " hymesh_property_tests)");
    if (replay) {
      std::string name = "random-" + std::to_string(seed) + ".json";
      std::ofstream(name) << doc.dump(1) << "\n";
      std::printf("seed %llu: domain written to %s\n", static_cast<unsigned long long>(seed), name.c_str());
    }
    Result r;
    try {
      r = run_document(doc);
    } catch (const std::exception& e) {
      FAIL("unexpected exception: " << e.what() << "\ndomain: " << doc.dump());
    }
    if (replay) std::printf("outcome %d: %s (%zu triangles, %zu quads, estimate %.4g)\n", int(r.outcome),
                            r.message.c_str(), r.triangles, r.quads, r.estimate);
    if (r.outcome == Outcome::Rejected) ++rejected;
    if (r.outcome == Outcome::StageError) {
      ++stage_errors;
      if (std::getenv("HYMESH_RANDOM_LIST")) std::printf("seed %llu: %s\n", static_cast<unsigned long long>(seed), r.message.c_str());
    }
    if (r.outcome == Outcome::Meshed) {
      ++meshed;
      // The budget estimate on unstructured meshes: a real bound would need exact sampling, but
      // it must be the right size.
      if (r.quads == 0 && r.triangles >= 200) {
        double ratio = r.estimate / double(r.triangles);
        INFO("estimate " << r.estimate << " for " << r.triangles << " triangles");
        CHECK(ratio > 0.5);
        CHECK(ratio < 2.0);
        worst_low = std::min(worst_low, ratio), worst_high = std::max(worst_high, ratio);
      }
    }
  }
  std::printf("random domains: %llu run, %d meshed, %d refused on input, %d stopped by a stage",
              static_cast<unsigned long long>(count), meshed, rejected, stage_errors);
  if (worst_high > 0) std::printf("; estimate / triangles in [%.3f, %.3f]", worst_low, worst_high);
  std::printf("\n");
  if (!replay && count >= 500) {
    // The generator must mostly produce meshable domains, or the test tests only the validator.
    CHECK(meshed > int(count) / 2);
    CHECK(rejected > 0);
  }
}

TEST_CASE("element estimate: a square of constant density", "[property][budget]") {
  nlohmann::json doc = nlohmann::json::parse(R"({"loops": [{"name": "sq", "kind": "outer", "curves": [
      {"type": "segment", "from": [0, 0], "to": [3, 0]}, {"type": "segment", "from": [3, 0], "to": [3, 2]},
      {"type": "segment", "from": [3, 2], "to": [0, 2]}, {"type": "segment", "from": [0, 2], "to": [0, 0]}]}],
      "density": {"type": "constant", "h": 0.01}})");
  Domain d = parse_domain(doc, "sq.json", ".");
  ElementEstimate e = estimate_elements(d);
  double exact = 6 * 4 / (std::sqrt(3.0) * 1e-4);
  CHECK(std::abs(e.area_elements - exact) < 1e-6 * exact);
  CHECK(std::abs(e.boundary_points - 1000) < 1e-6 * 1000);  // a perimeter of 10 at h = 0.01
  CHECK(e.ring_quads == 0);
  CHECK(e.elements == e.area_elements + e.boundary_points + e.ring_quads);
  CHECK(std::abs(e.area - 6) < 1e-9);
  CHECK(e.evaluations < 5000);  // constant h: no refinement
  CHECK_NOTHROW(enforce_element_budget(d, 2 * e.elements));
  try {
    enforce_element_budget(d, exact / 2);
    FAIL("no error");
  } catch (const InputError& err) {
    std::string m = err.what();
    CHECK(m.rfind("sq.json: density: asks for about 1.4e+05 elements, more than the limit of 6.93e+04", 0) == 0);
  }
}

TEST_CASE("element estimate: a tiny h near a point source is found by refinement", "[property][budget]") {
  // h = 1e-4 + 0.5 d about the origin of a 2 x 2 square: the integral over the square is
  // about 2 pi / g^2 * ln(g R / h0) (R ~ 1), which the refinement must capture.
  nlohmann::json doc = nlohmann::json::parse(R"({"loops": [{"name": "sq", "kind": "outer", "curves": [
      {"type": "segment", "from": [-1, -1], "to": [1, -1]}, {"type": "segment", "from": [1, -1], "to": [1, 1]},
      {"type": "segment", "from": [1, 1], "to": [-1, 1]}, {"type": "segment", "from": [-1, 1], "to": [-1, -1]}]}],
      "density": {"type": "distance", "h0": 1e-4, "growth": 0.5, "points": [[0, 0]]}})");
  Domain d = parse_domain(doc, "pt.json", ".");
  ElementEstimate e = estimate_elements(d);
  // Reference: the radial integral over the inscribed disc (r <= 1), a lower bound of the square's.
  const double g = 0.5, h0 = 1e-4;
  double disc = 4 / std::sqrt(3.0) * 2 * std::acos(-1.0) / (g * g) * (std::log((h0 + g) / h0) - g / (h0 + g));
  CHECK(e.elements > disc);
  CHECK(e.elements < 1.6 * disc);
  CHECK(e.evaluations < 100000);
}

// Domains the random test found (tests/property/regressions/). The two boundary-recovery cases
// were a sampling bug (a loop whose last curve had no point of its own placed its first point
// twice) and must mesh now. The coarse-circle ring is still reported as folding: a circle sampled
// with 4 points gives an offset ring whose cells fold at the corners; it stays a clear error, and
// the [!mayfail] case turns green once the ring stage handles it.
static const char* kFixedRegressions[] = {"recover-small-hole-seed-51", "recover-seed-27"};
static const char* kOpenRegressions[] = {"ring-coarse-circle-seed-4"};

static Result run_regression(const char* name) {
  nlohmann::json doc = read_json_file(std::string(HYMESH_SOURCE_DIR) + "/tests/property/regressions/" + name + ".json");
  return run_document(doc);
}

TEST_CASE("random-domain regressions that were bugs now mesh", "[property][regression]") {
  for (const char* name : kFixedRegressions) {
    INFO(name);
    Result r = run_regression(name);
    INFO(r.message);
    CHECK(r.outcome == Outcome::Meshed);
  }
}

TEST_CASE("open random-domain regressions: a clear error, not a rejection of a valid domain", "[property][regression]") {
  for (const char* name : kOpenRegressions) {
    INFO(name);
    CHECK(run_regression(name).outcome != Outcome::Rejected);
  }
}

TEST_CASE("open random-domain regressions: valid domains that should mesh", "[property][regression][!mayfail]") {
  for (const char* name : kOpenRegressions) {
    INFO(name);
    Result r = run_regression(name);
    INFO(r.message);
    CHECK(r.outcome == Outcome::Meshed);
  }
}
