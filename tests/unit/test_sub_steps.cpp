// Sub-steps (Stage::sub_step_count, Pipeline::sub_step_forward/back/seek_sub_step, positions
// STAGE:N.K): a Bowyer-Watson insertion seen as its walk, its in-circle tests, its cavity and
// its new triangles; Lo's front and the advancing front as candidates and decision. Seeking to a
// sub-step forwards or backwards draws exactly what stepping there draws, and stepping a whole
// pipeline by sub-steps ends in the same mesh, byte for byte, as the batch run.
#include "io/domain_json.hpp"
#include "io/input_error.hpp"
#include "io/mesh_writers.hpp"
#include "io/stage_position.hpp"
#include "mesh/hybrid_mesh.hpp"
#include "stages/assemble.hpp"
#include "stages/pipeline.hpp"
#include <catch2/catch.hpp>
#include <memory>
#include <string>
#include <vector>

using namespace hymesh;

namespace {

std::shared_ptr<const Domain> domain(const std::string& name) {
  return std::make_shared<Domain>(read_domain_file(std::string(HYMESH_SOURCE_DIR) + "/lessons/domains/" + name));
}

PipelineOptions options(bool narrate, bool lo_front = false) {
  PipelineOptions o;
  o.narrate = narrate;
  if (lo_front) o.triangulator = PipelineOptions::Triangulator::DelaunayFront;
  return o;
}

std::uint64_t global_step(Pipeline& p, const std::string& position) {
  return resolve_position(p, parse_stage_position(position, "test"), "test");
}

// The Scene texts of every sub-step of step n reached by stepping, then of step n itself.
std::vector<std::string> stepped_texts(Pipeline& p, std::uint64_t n) {
  p.seek(n - 1);
  std::vector<std::string> texts;
  do {
    REQUIRE(p.sub_step_forward());
    texts.push_back(to_text(p.draw()));
  } while (p.sub_step() != 0);
  REQUIRE(p.step_count() == n);
  return texts;
}

std::string msh_of(Pipeline& p) {
  REQUIRE(!p.failed());
  return mesh_to_msh41(assemble_mesh(p.state()));
}

}  // namespace

TEST_CASE("sub-steps: a Bowyer-Watson insertion is its walk, its in-circle tests, its cavity, its triangles", "[substeps]") {
  Pipeline p(domain("square-hole.json"), options(true));
  const std::uint64_t n = global_step(p, "delaunay:200");
  p.seek(n);
  const std::vector<StepEvent> ev = p.events();  // a copy: the seeks below replace the events
  std::size_t i = 0;
  while (i < ev.size() && std::holds_alternative<event::WalkVisited>(ev[i])) ++i;
  REQUIRE(i < ev.size());
  CHECK(std::holds_alternative<event::Located>(ev[i++]));
  const std::size_t tests_from = i;
  while (i < ev.size() && std::holds_alternative<event::InCircleTested>(ev[i])) ++i;
  CHECK(i > tests_from);  // the located triangle's neighbours are always tested
  REQUIRE(i + 2 == ev.size());
  CHECK(std::holds_alternative<event::CavityFound>(ev[i]));
  CHECK(std::holds_alternative<event::PointInserted>(ev[i + 1]));
  // The cavity is the located triangle and exactly the finite triangles found inside.
  std::size_t inside = 0;
  for (std::size_t k = tests_from; k < i; ++k) {
    const auto& t = std::get<event::InCircleTested>(ev[k]);
    inside += t.inside && t.triangle[2] >= 0;
  }
  CHECK(inside + 1 == std::get<event::CavityFound>(ev[i]).triangles);
  // A walk from the last insertion's triangle usually crosses some triangles; over the stage it must.
  std::size_t walked = 0;
  for (std::uint64_t s = n - 50; s < n; ++s) {
    p.seek(s);
    walked += count_events<event::WalkVisited>(p.events());
  }
  CHECK(walked > 0);
  p.seek(n - 1);
  CHECK(p.seek_sub_step(n, 1) == ev.size());
}

TEST_CASE("sub-steps: seeking to a sub-step forwards and backwards draws what stepping draws", "[substeps]") {
  for (const bool lo : {false, true}) {
    INFO((lo ? "Lo's front" : "Bowyer-Watson"));
    Pipeline p(domain("square-hole.json"), options(true, lo));
    for (const std::string& at : {std::string("delaunay:120"), std::string("front:30")}) {
      INFO(at);
      const std::uint64_t n = global_step(p, at);
      const std::vector<std::string> texts = stepped_texts(p, n);
      REQUIRE(texts.size() >= 3);
      // Whole steps are drawn as they always were.
      p.seek(n);
      CHECK(texts.back() == to_text(p.draw()));
      // Each sub-step drawn differs from the state before it (it shows something more).
      p.seek(n - 1);
      CHECK(texts.front() != to_text(p.draw()));
      // Forward seeks from far behind, and back from far ahead.
      for (std::size_t k = 1; k < texts.size(); ++k) {
        p.seek(0);
        CHECK(p.seek_sub_step(n, k) == texts.size());
        CHECK(p.sub_step() == k);
        CHECK(p.step_count() == n - 1);
        CHECK(to_text(p.draw()) == texts[k - 1]);
        p.seek(n + 40);
        p.seek_sub_step(n, k);
        CHECK(to_text(p.draw()) == texts[k - 1]);
      }
      // Stepping back by sub-steps from step n retraces them.
      p.seek(n);
      for (std::size_t k = texts.size() - 1; k >= 1; --k) {
        REQUIRE(p.sub_step_back());
        CHECK(p.sub_step() == k);
        CHECK(to_text(p.draw()) == texts[k - 1]);
      }
      REQUIRE(p.sub_step_back());
      CHECK(p.sub_step() == 0);
      CHECK(p.step_count() == n - 1);
      // A whole step back from a sub-step goes to the step under it; forward to the step.
      p.seek_sub_step(n, 2);
      p.back();
      CHECK(p.step_count() == n - 1);
      CHECK(p.sub_step() == 0);
      p.seek_sub_step(n, 2);
      p.step();
      CHECK(p.step_count() == n);
      CHECK(to_text(p.draw()) == texts.back());
    }
  }
}

TEST_CASE("sub-steps: a pipeline stepped by sub-steps ends in the batch run's mesh, byte for byte", "[substeps]") {
  for (const bool lo : {false, true}) {
    INFO((lo ? "Lo's front" : "Bowyer-Watson"));
    Pipeline batch(domain("square-hole.json"), options(false, lo));
    batch.run_to_end();
    Pipeline fine(domain("square-hole.json"), options(true, lo));
    std::uint64_t sub_steps = 0;
    while (fine.sub_step_forward()) sub_steps += fine.sub_step() != 0;
    CHECK(sub_steps > 2 * fine.step_count());  // most steps were divided
    CHECK(fine.step_count() == batch.step_count());
    CHECK(msh_of(fine) == msh_of(batch));
    // And after seeking about among sub-steps.
    fine.seek_sub_step(global_step(fine, "delaunay:50"), 2);
    fine.sub_step_back();
    fine.run_to_end();
    CHECK(msh_of(fine) == msh_of(batch));
  }
}

TEST_CASE("sub-steps: batch mode records none and steps whole", "[substeps]") {
  Pipeline p(domain("square-hole.json"), options(false));
  const std::uint64_t n = global_step(p, "delaunay:100");
  p.seek(n - 1);
  CHECK(p.sub_step_forward());
  CHECK(p.sub_step() == 0);
  CHECK(p.step_count() == n);
  CHECK(p.events().empty());
  CHECK(p.seek_sub_step(n, 1) == 1);
  CHECK(p.step_count() == n);
  CHECK_THROWS_AS(seek_resolved(p, n, parse_stage_position("delaunay:100.1", "--at"), "--at"), InputError);
}

TEST_CASE("sub-steps: positions STAGE:N.K and N.K", "[substeps]") {
  const StagePosition a = parse_stage_position("delaunay:120.3", "--at");
  CHECK(a.stage == std::optional<std::string>("delaunay"));
  CHECK(a.step == 120);
  CHECK(a.sub == 3);
  CHECK_FALSE(a.end);
  CHECK(stage_position_text(a) == "delaunay:120.3");
  const StagePosition g = parse_stage_position("5000.2", "--at");
  CHECK((!g.stage && g.step == 5000 && g.sub == 2));
  CHECK(stage_position_text(g) == "5000.2");
  CHECK(parse_stage_position("delaunay:120", "--at").sub == 0);
  for (const char* bad : {"delaunay:0.1", "delaunay:end.2", "12.0", "0.3", "delaunay.3", "end.1", "delaunay:1.x", "1.2.3"}) {
    INFO(bad);
    CHECK_THROWS_AS(parse_stage_position(bad, "--at"), InputError);
  }
  // Seeking to a sub-step that the step does not have names the step and its count.
  Pipeline p(domain("square-hole.json"), options(true));
  seek_position(p, parse_stage_position("delaunay:200.2", "--at"), "--at");
  CHECK(p.sub_step() == 2);
  const std::size_t count = p.sub_step_count();
  try {
    seek_position(p, parse_stage_position("delaunay:200." + std::to_string(count), "--at"), "--at");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("has no sub-step " + std::to_string(count)) != std::string::npos);
  }
  // The sampling stage's steps are not divided.
  CHECK_THROWS_AS(seek_position(p, parse_stage_position("sample:5.1", "--at"), "--at"), InputError);
}
