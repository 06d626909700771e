// Stage positions (io/stage_position.hpp), the one syntax of render, steps, animate and the
// lessons: parsing, resolution on a pipeline run only as far as needed, and the errors for a step
// beyond its stage, a stage without steps and a failed pipeline; and the program's classification
// of a pipeline failure as bad input or internal error (src/cli/report.hpp).
#include "cli/report.hpp"
#include "io/domain_json.hpp"
#include "io/input_error.hpp"
#include "io/stage_position.hpp"
#include <catch2/catch.hpp>

using namespace hymesh;

namespace {

const std::string kDomains = std::string(HYMESH_SOURCE_DIR) + "/lessons/domains/";

std::shared_ptr<const Domain> domain(const std::string& name, const std::vector<std::string>& overrides = {}) {
  const std::string file = kDomains + name + ".json";
  nlohmann::json doc = read_json_file(file);
  for (const std::string& o : overrides) apply_override(doc, o, file);
  return std::make_shared<Domain>(parse_domain(doc, file, kDomains));
}

std::string error_of(Pipeline& p, const std::string& text) {
  try {
    resolve_position(p, parse_stage_position(text, "--at"), "--at");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("stage positions parse from text and print back", "[position]") {
  const StagePosition a = parse_stage_position("delaunay:40", "--from");
  CHECK((a.stage == std::string("delaunay") && a.step == 40 && !a.end));
  const StagePosition b = parse_stage_position("smooth", "--to");
  CHECK((b.stage == std::string("smooth") && b.end));
  CHECK(parse_stage_position("smooth:end", "--to").end);
  const StagePosition c = parse_stage_position("123", "--to");
  CHECK((!c.stage && c.step == 123 && !c.end));
  const StagePosition d = parse_stage_position("end", "--to");
  CHECK((!d.stage && d.end));
  for (const char* text : {"delaunay:40", "smooth", "123", "end", "front:0"})
    CHECK(stage_position_text(parse_stage_position(text, "x")) == text);
  CHECK_THROWS_WITH(parse_stage_position("mesh:3", "--from"),
                    "--from: unknown stage 'mesh' (stages: sample, structured, front, delaunay, recover, smooth)");
  CHECK_THROWS_WITH(parse_stage_position("front:x", "--from"), "--from: expected STAGE, STAGE:N or N, got 'front:x'");
  CHECK_THROWS_AS(parse_stage_position("", "--from"), InputError);
}

TEST_CASE("a position resolves on a pipeline run only as far as it needs", "[position]") {
  auto d = domain("square-hole");
  Pipeline full(d, PipelineOptions{false});
  full.run_to_end();
  const StageInfo& sample = full.stages()[0];
  const StageInfo& front = full.stages()[2];

  Pipeline p(d);
  CHECK(resolve_position(p, parse_stage_position("sample", "x"), "x") == sample.steps);
  CHECK(!p.finished());  // the sampling's end needed no later stage
  CHECK(resolve_position(p, parse_stage_position("front:5", "x"), "x") == front.first_step + 5);
  CHECK(resolve_position(p, parse_stage_position("17", "x"), "x") == 17);
  seek_position(p, parse_stage_position("front", "x"), "x");
  CHECK(p.step_count() == front.first_step + front.steps);
  CHECK(resolve_position(p, parse_stage_position("end", "x"), "x") == full.step_count());
  // The table form (lessons, the viewer) agrees.
  CHECK(resolve_position(parse_stage_position("front:5", "x"), full.stages(), full.step_count(), false, "x") ==
        front.first_step + 5);
}

TEST_CASE("a position beyond its stage, past the end, or in a stage without steps is an error", "[position]") {
  Pipeline p(domain("square-hole"));
  const std::string sample = error_of(p, "sample:999999");
  CHECK(sample.rfind("--at: step 999999 is beyond the end of stage 'sample' (", 0) == 0);
  CHECK(error_of(p, "999999999").rfind("--at: step 999999999 is beyond the end of the pipeline (", 0) == 0);
  CHECK(error_of(p, "structured") == "--at: stage 'structured' has no step on this domain (nothing to do: no structured zone)");
  CHECK(error_of(p, "structured:0") == error_of(p, "structured"));
  CHECK(error_of(p, "front:3").empty());
  // The lesson form names the JSON key.
  p.run_to_end();
  StagePosition at{"sample", 999999, false};
  CHECK_THROWS_WITH(resolve_position(at, p.stages(), p.step_count(), false, "l.json: beats[0].at"),
                    Catch::StartsWith("l.json: beats[0].at.step: step 999999 is beyond the end of stage 'sample'"));
}

TEST_CASE("a position after a failure is an error; the failure is the input's in a structured zone", "[position]") {
  Pipeline p(domain("naca0012-structured", {"zones[0].outer_start=21"}));
  CHECK(error_of(p, "front").rfind("--at: the pipeline never reaches stage 'front' (the pipeline stopped with an error at step ", 0) == 0);
  CHECK(error_of(p, "end").rfind("--at: the pipeline does not reach its end", 0) == 0);
  REQUIRE(p.failed());
  CHECK(failed_stage(p) == "structured");
  CHECK_THROWS_AS(throw_if_failed(p), InputError);
  CHECK_NOTHROW(throw_if_failed_internally(p));
}

namespace {
// A stage whose every step breaks an invariant: the pipeline's word that it is not the input's fault.
struct BrokenState {
  StageCursor cursor;
  void fingerprint(StateHasher& h) const { h.put(cursor); }
  std::size_t bytes() const { return 0; }
};
class BrokenStage final : public StageWithState<BrokenState> {
 public:
  std::string_view name() const override { return "broken"; }
  std::string_view title() const override { return "Broken"; }
  double progress(const PipelineState&) const override { return 0; }
  void draw(const PipelineState&, SceneBuilder&) const override {}

 protected:
  void set_up(PipelineState& state) const override { state.fail("an invariant broke", true); }
  void advance(PipelineState&) const override {}
  std::string describe(const PipelineState&) const override { return {}; }
};
}  // namespace

TEST_CASE("a failure that is not the input's fault is an internal error, exit status 3", "[position]") {
  std::vector<StageFactory> registry = {default_stage_registry()[0],
                                        [](const PipelineOptions&) { return std::make_unique<BrokenStage>(); }};
  Pipeline broken(domain("square-hole"), PipelineOptions{false}, registry);
  broken.run_to_end();
  REQUIRE(broken.failed());
  CHECK(failed_stage(broken) == "broken");
  CHECK_FALSE(failure_is_input_fault(broken));
  CHECK_THROWS_AS(throw_if_failed(broken), InternalError);
  CHECK_THROWS_AS(throw_if_failed_internally(broken), InternalError);
  CHECK(int(kExitInternal) == 3);
  CHECK(int(kExitBadInput) == 2);
  Pipeline ok(domain("square-hole"), PipelineOptions{false});
  ok.run_to_end();
  CHECK(failed_stage(ok).empty());
  CHECK_NOTHROW(throw_if_failed(ok));
  CHECK(current_stage_title(ok) == "pipeline finished");
  Pipeline start(domain("square-hole"));
  CHECK(current_stage(start) == &start.stages()[0]);
  CHECK(current_stage_title(start) == start.stages()[0].title);
}
