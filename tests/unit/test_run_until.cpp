// "Run until the next event" (stages/run_until.hpp) on shipped domains: each kind of event is
// found at the first step that has it (checked against a step-by-step scan of the events), the
// end of the pipeline without one is reported, the search needs narration on, the names parse,
// and searching does not change the mesh.
#include "io/domain_json.hpp"
#include "stages/pipeline.hpp"
#include "stages/run_until.hpp"
#include <catch2/catch.hpp>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

using namespace hymesh;

namespace {

const std::string kSrc = HYMESH_SOURCE_DIR;

std::shared_ptr<const Domain> domain(const std::string& name, const std::vector<std::string>& overrides = {}) {
  const std::string path = kSrc + "/lessons/domains/" + name;
  if (overrides.empty()) return std::make_shared<Domain>(read_domain_file(path));
  std::ifstream in(path);
  nlohmann::json doc = nlohmann::json::parse(in);
  for (const std::string& o : overrides) apply_override(doc, o, path);
  return std::make_shared<Domain>(parse_domain(doc, path, kSrc + "/lessons/domains"));
}

// The first step (from step `from`) whose events satisfy pred, by stepping a fresh pipeline one
// step at a time; 0 when none.
std::uint64_t first_step_with(std::shared_ptr<const Domain> d, PipelineOptions o, std::uint64_t from,
                              const std::function<bool(const Pipeline&)>& pred) {
  Pipeline p(std::move(d), o);
  p.seek(from);
  while (p.step())
    if (pred(p)) return p.step_count();
  return 0;
}

template <class E, class F>
bool any_event(const Pipeline& p, F f) {
  for (const StepEvent& e : p.events())
    if (const E* x = std::get_if<E>(&e); x && f(*x)) return true;
  return false;
}

}  // namespace

TEST_CASE("until names: the fixed list, stage names, unknown names refused", "[run_until]") {
  const std::vector<std::string>& names = until_target_names();
  REQUIRE(names.size() == 4 + Pipeline::stage_names().size());
  CHECK(names[0] == "rejection");
  CHECK(names[3] == "refusal");
  for (const std::string& n : names) {
    auto t = parse_until_target(n);
    REQUIRE(t);
    CHECK(until_target_name(*t) == n);
  }
  CHECK(parse_until_target("smooth")->kind == UntilKind::Stage);
  CHECK_FALSE(parse_until_target("flips"));
  CHECK_FALSE(parse_until_target(""));
  CHECK(until_target_list().find("rejection, flip, fold, refusal") != std::string::npos);
}

TEST_CASE("until rejection: the first rejected candidate of the advancing front, then of Lo's front",
          "[run_until]") {
  auto d = domain("naca0012.json");
  PipelineOptions o;
  const std::uint64_t expected = first_step_with(d, o, 0, [](const Pipeline& x) {
    return any_event<event::CandidateTested>(x, [](auto& c) { return c.outcome != CandidateOutcome::Accepted; });
  });
  REQUIRE(expected > 0);
  Pipeline p(d, o);
  const RunUntilResult r = run_until(p, {UntilKind::Rejection, {}});
  CHECK(r.found);
  CHECK(r.from == 0);
  CHECK(r.at == expected);
  CHECK(p.step_count() == expected);
  CHECK(p.stages()[size_t(p.state().last_step_stage)].name == "front");
  // The next one is strictly later.
  const RunUntilResult again = run_until(p, {UntilKind::Rejection, {}});
  CHECK(again.found);
  CHECK(again.at > expected);

  o.triangulator = PipelineOptions::Triangulator::DelaunayFront;
  Pipeline q(d, o);
  q.run_to_stage("delaunay");
  const std::uint64_t start = q.step_count();
  const std::uint64_t lo = first_step_with(d, o, start, [](const Pipeline& x) {
    return any_event<event::DelaunayCandidate>(x, [](auto& c) { return c.outcome != DelaunayFrontOutcome::Chosen; });
  });
  REQUIRE(lo > start);
  const RunUntilResult rl = run_until(q, {UntilKind::Rejection, {}});
  CHECK(rl.found);
  CHECK(rl.at == lo);
  CHECK(q.stages()[size_t(q.state().last_step_stage)].name == "delaunay");
}

TEST_CASE("until fold: the ring check that finds folded cells, where the pipeline stops", "[run_until]") {
  // Lesson 5 beat 4's ring: the outer loop started at another point folds H(u,v).
  auto d = domain("naca0012-structured.json", {"zones[0].outer_start=21"});
  PipelineOptions o;
  const std::uint64_t expected = first_step_with(d, o, 0, [](const Pipeline& x) {
    return any_event<event::RingChecked>(x, [](auto& c) { return c.folded > 0; });
  });
  REQUIRE(expected > 0);
  Pipeline p(d, o);
  const RunUntilResult r = run_until(p, {UntilKind::Fold, {}});
  CHECK(r.found);
  CHECK(r.at == expected);
  CHECK(p.failed());
  // The same domain without the override does not fold: the search ends at the pipeline's end.
  Pipeline good(domain("naca0012-structured.json"), o);
  const RunUntilResult none = run_until(good, {UntilKind::Fold, {}});
  CHECK_FALSE(none.found);
  CHECK(good.finished());
  CHECK(none.at == good.step_count());
}

TEST_CASE("until refusal: the first smoothing sweep that refuses a move", "[run_until]") {
  auto d = domain("square-hole.json");
  PipelineOptions o;
  const std::uint64_t expected = first_step_with(d, o, 0, [](const Pipeline& x) {
    return any_event<event::MoveRefused>(x, [](auto&) { return true; });
  });
  REQUIRE(expected > 0);
  Pipeline p(d, o);
  const RunUntilResult r = run_until(p, {UntilKind::Refusal, {}});
  CHECK(r.found);
  CHECK(r.at == expected);
  CHECK(p.stages()[size_t(p.state().last_step_stage)].name == "smooth");
}

// No shipped domain makes Bowyer-Watson miss a boundary segment (`hymesh steps D --until flip`
// finds none on any), so the flip predicate is checked on the events a recovery flip records.
TEST_CASE("until flip: a step with an edge flipped matches, the Lawson pass and others do not", "[run_until]") {
  const std::vector<StageInfo> stages = {{"delaunay", "D"}, {"recover", "R"}};
  const UntilTarget flip{UntilKind::Flip, {}};
  CHECK(step_matches({event::SegmentMissing{3, 1, 2, 1}, event::EdgeFlipped{3, {4, 5}, {1, 2}}}, 1, stages, flip));
  CHECK_FALSE(step_matches({event::SegmentMissing{3, 1, 2, 1}}, 1, stages, flip));
  CHECK_FALSE(step_matches({event::DelaunayRestored{0, 7}}, 1, stages, flip));
  // On square-hole there is none: the search ends at the pipeline's end.
  Pipeline p(domain("square-hole.json"));
  const RunUntilResult r = run_until(p, flip);
  CHECK_FALSE(r.found);
  CHECK(p.finished());
  CHECK(r.at == p.step_count());
  // A Failed counts as a fold only in the structured stage.
  const UntilTarget fold{UntilKind::Fold, {}};
  const std::vector<StageInfo> two = {{"structured", "S"}, {"front", "F"}};
  CHECK(step_matches({event::Failed{"folds", false}}, 0, two, fold));
  CHECK_FALSE(step_matches({event::Failed{"density limit", false}}, 1, two, fold));
  CHECK_FALSE(step_matches({event::RingChecked{0, 0}}, 0, two, fold));
}

TEST_CASE("until a stage: its next step; at the end, nothing found", "[run_until]") {
  auto d = domain("square-hole.json");
  Pipeline p(d);
  const RunUntilResult r = run_until(p, {UntilKind::Stage, "smooth"});
  REQUIRE(r.found);
  const StageInfo& smooth = p.stages().back();
  CHECK(smooth.name == "smooth");
  CHECK(r.at == smooth.first_step + 1);
  CHECK(smooth.steps == 1);
  // Within the stage, the next step is the next one.
  CHECK(run_until(p, {UntilKind::Stage, "smooth"}).at == r.at + 1);
  // A stage that is over is not found again: the end is reached.
  const RunUntilResult past = run_until(p, {UntilKind::Stage, "front"});
  CHECK_FALSE(past.found);
  CHECK_FALSE(past.limited);
  CHECK(p.finished());
  // At the end nothing more is taken.
  const RunUntilResult at_end = run_until(p, {UntilKind::Rejection, {}});
  CHECK_FALSE(at_end.found);
  CHECK(at_end.from == at_end.at);
  // max_steps bounds the search.
  Pipeline q(d);
  const RunUntilResult bounded = run_until(q, {UntilKind::Stage, "smooth"}, 10);
  CHECK_FALSE(bounded.found);
  CHECK(bounded.limited);
  CHECK(bounded.at == 10);
  CHECK_THROWS_AS(run_until(q, {UntilKind::Stage, "nonsense"}), std::invalid_argument);
}

TEST_CASE("until needs narration on, and leaves the mesh as a plain run makes it", "[run_until]") {
  auto d = domain("square-hole.json");
  PipelineOptions batch;
  batch.narrate = false;
  Pipeline b(d, batch);
  CHECK_THROWS_AS(run_until(b, {UntilKind::Rejection, {}}), std::logic_error);
  Pipeline plain(d);
  plain.run_to_end();
  Pipeline searched(d);
  for (const std::string& n : until_target_names()) run_until(searched, *parse_until_target(n));
  searched.run_to_end();
  CHECK(fingerprint(searched.state()) == fingerprint(plain.state()));
}

TEST_CASE("until flip on slot-plate: the first of Sloan's flips on a real domain", "[run_until]") {
  // lessons/domains/slot-plate.json: a slot sampled so that Bowyer-Watson misses its sides.
  PipelineOptions o;
  o.narrate = true;
  const auto d = domain("slot-plate.json");
  const std::uint64_t expected = first_step_with(d, o, 0, [](const Pipeline& p) {
    return any_event<event::EdgeFlipped>(p, [](const event::EdgeFlipped&) { return true; });
  });
  REQUIRE(expected > 0);
  Pipeline p(d, o);
  const RunUntilResult r = run_until(p, {UntilKind::Flip, {}});
  CHECK(r.found);
  CHECK(r.at == expected);
  CHECK(p.current_stage()->name() == "recover");
  // And the next one after it is later still.
  const RunUntilResult next = run_until(p, {UntilKind::Flip, {}});
  CHECK(next.found);
  CHECK(next.at > r.at);
}
