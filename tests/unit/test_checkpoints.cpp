// The Pipeline's checkpoints (pipeline.hpp): stage states shared copy-on-write between the live
// state and the checkpoints, the checkpoints' memory held to their budget (a share of the live
// state's), and seeking to random steps in every stage of a mid-size hybrid run (thousands of
// steps, checkpoints thinned by that budget) giving exactly what stepping forward gave: the
// state's fingerprint, the narration, the caption and the Scene's text.
#include "io/domain_json.hpp"
#include "stages/pipeline.hpp"
#include "stages/sample_boundary.hpp"
#include <catch2/catch.hpp>
#include <algorithm>
#include <map>
#include <random>

using namespace hymesh;

static const std::string kSrc = HYMESH_SOURCE_DIR;

namespace {

// lessons/domains/naca0012-8-layers.json with its density scaled by `factor` (as pipeline_bench
// does): h becomes factor * h everywhere.
std::shared_ptr<const Domain> scaled_naca(double factor) {
  auto d = std::make_shared<Domain>(read_domain_file(kSrc + "/lessons/domains/naca0012-8-layers.json"));
  for (DensityTerm& t : d->density.terms) {
    t.h0 *= factor;
    t.growth *= factor;
    t.hmin *= factor;
    t.hmax *= factor;
  }
  return d;
}

struct Shown {
  std::string fingerprint, narration, caption, scene;
};
Shown shown(const Pipeline& p) { return {fingerprint(p.state()), p.narration(), p.caption(), to_text(p.draw())}; }

}  // namespace

TEST_CASE("a copied PipelineState shares its stage states until one side changes one", "[pipeline][checkpoints]") {
  auto d = std::make_shared<Domain>(read_domain_file(kSrc + "/lessons/domains/square-hole.json"));
  Pipeline p(d);
  p.run_to_stage("front");
  PipelineState copy = p.state();
  for (size_t k = 0; k < copy.stage_states.size(); ++k)
    CHECK(copy.stage_states[k].shares_state_with(p.state().stage_states[k]));
  const std::string before = fingerprint(copy);
  const std::size_t sampled = copy.get<SampleState>().loops.at(0).points.size();
  // A change through the non-const get() copies that one state first: the live state keeps its own.
  copy.get<SampleState>().loops.at(0).points.clear();
  CHECK_FALSE(copy.stage_states[0].shares_state_with(p.state().stage_states[0]));
  CHECK(p.state().get<SampleState>().loops.at(0).points.size() == sampled);
  for (size_t k = 1; k < copy.stage_states.size(); ++k)
    CHECK(copy.stage_states[k].shares_state_with(p.state().stage_states[k]));
  CHECK(fingerprint(copy) != before);
  CHECK(fingerprint(p.state()) == before);
}

TEST_CASE("seeking to random steps across every stage of a mid-size run shows what stepping forward showed",
          "[pipeline][checkpoints][determinism]") {
  const auto d = scaled_naca(0.45);
  Pipeline forward(d);
  // The steps to compare: random ones over the whole run, and each stage's first, second and last.
  Pipeline counter(d, PipelineOptions{false});
  const std::uint64_t total = counter.run_to_end();
  REQUIRE(total > 20000);
  std::mt19937_64 random(18);
  std::vector<std::uint64_t> targets;
  for (int k = 0; k < 24; ++k) targets.push_back(std::uniform_int_distribution<std::uint64_t>(0, total)(random));
  for (const StageInfo& s : counter.stages())
    if (s.steps > 0) targets.insert(targets.end(), {s.first_step + 1, s.first_step + 2, s.first_step + s.steps});
  std::sort(targets.begin(), targets.end());
  targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
  std::map<std::uint64_t, Shown> at;
  for (std::uint64_t t : targets) {
    while (forward.step_count() < t) REQUIRE(forward.step());
    at[t] = shown(forward);
  }
  forward.run_to_end();
  REQUIRE(forward.step_count() == total);

  // The checkpoints of the whole run: several, thinned to their budget, the states of finished
  // stages shared between them rather than copied into each.
  CHECK(forward.checkpoint_count() >= 3);
  CHECK(forward.checkpoint_bytes() <= forward.checkpoint_budget());

  // Seeking in a random order (back and forth), from the end of the forward run.
  std::vector<std::uint64_t> order = targets;
  std::shuffle(order.begin(), order.end(), random);
  bool replayed_from_checkpoint = false;
  for (std::uint64_t t : order) {
    INFO("step " << t << " of " << total);
    const std::uint64_t from = forward.step_count();
    forward.seek(t);
    REQUIRE(forward.step_count() == t);
    if (t < from && forward.last_seek_replayed() < t) replayed_from_checkpoint = true;
    const Shown s = shown(forward);
    CHECK(s.fingerprint == at[t].fingerprint);
    CHECK(s.narration == at[t].narration);
    CHECK(s.caption == at[t].caption);
    CHECK(s.scene == at[t].scene);
    // One step back and forward again: the same.
    if (t > 0) {
      forward.back(1);
      forward.step();
      CHECK(fingerprint(forward.state()) == at[t].fingerprint);
      CHECK(forward.narration() == at[t].narration);
    }
  }
  CHECK(replayed_from_checkpoint);
  // The checkpoints are unchanged by all that seeking: the end again, as it was.
  forward.seek(total);
  Pipeline batch(d, PipelineOptions{false});
  batch.run_to_end();
  CHECK(fingerprint(forward.state()) == fingerprint(batch.state()));
}
