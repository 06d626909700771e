// The stage contract (README "The pipeline" and "Adding a stage"), on every shipped domain found by
// glob and with both triangulators: stepping one at a time, seeking (backwards through
// checkpoints and forwards) and running in batch mode reach bit-identical states mid-stage, with
// the same narration; every stage's first step is its set-up; the steps carry typed events; and a
// stage added by following the README's recipe (one class, one state struct, one registry line)
// steps, seeks and narrates like the built-in ones.
#include "io/domain_json.hpp"
#include "mesh/hybrid_mesh.hpp"
#include "stages/pipeline.hpp"
#include "stages/sample_boundary.hpp"
#include "stages/smooth_stage.hpp"
#include <catch2/catch.hpp>
#include <algorithm>
#include <filesystem>
#include <map>

using namespace hymesh;

static const std::string kSrc = HYMESH_SOURCE_DIR;

static std::vector<std::string> shipped_domains() {
  std::vector<std::string> paths;
  for (const auto& e : std::filesystem::directory_iterator(kSrc + "/lessons/domains"))
    if (e.path().extension() == ".json") paths.push_back(e.path().string());
  std::sort(paths.begin(), paths.end());
  return paths;
}

TEST_CASE("step by step, seek, back and batch agree mid-stage on every shipped domain, both triangulators",
          "[pipeline][determinism]") {
  const auto domains = shipped_domains();
  REQUIRE(domains.size() >= 10);
  for (const std::string& path : domains) {
    for (auto triangulator : {PipelineOptions::Triangulator::BowyerWatson, PipelineOptions::Triangulator::DelaunayFront}) {
      INFO(path << (triangulator == PipelineOptions::Triangulator::DelaunayFront ? " (Lo's front)" : " (Bowyer-Watson)"));
      auto d = std::make_shared<Domain>(read_domain_file(path));
      PipelineOptions stepping;
      stepping.triangulator = triangulator;
      PipelineOptions batch = stepping;
      batch.narrate = false;

      Pipeline reference(d, batch);
      reference.run_to_end();
      const std::uint64_t total = reference.step_count();
      // The middle of every stage that took steps, its first step (the set-up) and its last.
      std::vector<std::uint64_t> marks;
      for (const StageInfo& s : reference.stages())
        if (s.steps > 0) marks.insert(marks.end(), {s.first_step + 1, s.first_step + s.steps / 2, s.first_step + s.steps});
      std::sort(marks.begin(), marks.end());
      marks.erase(std::unique(marks.begin(), marks.end()), marks.end());

      // One step at a time, recording the state and narration at each mark.
      Pipeline one_by_one(d, stepping);
      std::map<std::uint64_t, std::pair<std::string, std::string>> at;
      for (std::uint64_t m : marks) {
        while (one_by_one.step_count() < m) REQUIRE(one_by_one.step());
        at[m] = {fingerprint(one_by_one.state()), one_by_one.narration()};
      }
      one_by_one.run_to_end();
      CHECK(fingerprint(one_by_one.state()) == fingerprint(reference.state()));

      // Seeking backwards from the end (through checkpoints), then forwards.
      Pipeline seeking(d, stepping);
      seeking.run_to_end();
      for (auto it = marks.rbegin(); it != marks.rend(); ++it) {
        seeking.seek(*it);
        REQUIRE(seeking.step_count() == *it);
        CHECK(fingerprint(seeking.state()) == at[*it].first);
        CHECK(seeking.narration() == at[*it].second);
      }
      seeking.seek(total);
      seeking.back(1);
      seeking.step();
      CHECK(fingerprint(seeking.state()) == fingerprint(reference.state()));

      // Batch mode, seeking forwards: the same results (batch records no events, which the
      // fingerprint leaves out).
      Pipeline batch_seek(d, batch);
      for (std::uint64_t m : marks) {
        batch_seek.seek(m);
        CHECK(fingerprint(batch_seek.state()) == at[m].first);
      }
    }
  }
}

TEST_CASE("every stage's first step is its set-up, and steps carry typed events", "[pipeline][events]") {
  auto d = std::make_shared<Domain>(read_domain_file(kSrc + "/lessons/domains/square-hole.json"));
  Pipeline p(d);
  std::map<std::string, std::map<std::string, int>> seen;  // stage -> event name -> count
  int current = -1;
  while (!p.finished()) {
    const int stage = p.current_stage_index();
    const bool first = stage != current;
    current = stage;
    REQUIRE(p.step());
    const std::string name = p.stages()[size_t(stage)].name;
    if (first) {
      INFO(name);
      const auto* set_up = find_event<event::SetUp>(p.events());
      REQUIRE(set_up);
      CHECK(set_up->stage == name);
      CHECK(p.narration().find("set up") != std::string::npos);
    }
    CHECK_FALSE(p.narration().empty());
    for (const StepEvent& e : p.events()) ++seen[name][std::string(event_name(e))];
  }
  CHECK(seen["sample"]["point placed"] > 0);
  CHECK(seen["front"]["edge taken"] > 0);
  CHECK(seen["front"]["candidate rejected"] > 0);  // this domain's front rejects candidates
  CHECK(seen["front"]["point accepted"] > 0);
  CHECK(seen["delaunay"]["located"] > 0);
  CHECK(seen["delaunay"]["cavity found"] == seen["delaunay"]["point inserted"]);
  CHECK(seen["recover"]["segment present"] > 0);
  CHECK(seen["recover"]["outside removed"] == 1);
  CHECK(seen["smooth"]["node moved"] > 0);
  CHECK(seen["smooth"]["sweep done"] > 0);

  // Batch mode records none.
  Pipeline batch(d, PipelineOptions{false});
  while (batch.step()) REQUIRE(batch.events().empty());
}

// ---- The README's "Adding a stage" recipe, followed for a trivial stage: after smoothing, one
// step per triangle measures its smallest angle and keeps the worst. ----
namespace {

struct AngleSurveyState {  // 2. one state struct, with its fingerprint() and bytes()
  StageCursor cursor;
  std::size_t measured = 0;
  double worst = 180;

  void fingerprint(StateHasher& h) const { h.put(cursor), h.put(measured), h.put(worst); }
  std::size_t bytes() const { return 0; }
};

class AngleSurveyStage final : public StageWithState<AngleSurveyState> {  // 1. one class
 public:
  std::string_view name() const override { return "survey"; }
  std::string_view title() const override { return "Angle survey"; }
  bool applies(const PipelineState& state) const override { return zone_mesh(state) != nullptr; }
  double progress(const PipelineState& state) const override {
    const ZoneMesh* m = zone_mesh(state);
    return m->triangles.empty() ? 1.0 : double(own(state).measured) / double(m->triangles.size());
  }
  void draw(const PipelineState& state, SceneBuilder& out) const override { draw_unstructured(state, out); }

 protected:
  void set_up(PipelineState& state) const override {
    own(state).cursor.done = zone_mesh(state)->triangles.empty();
    state.record(event::SetUp{name()});
  }
  void advance(PipelineState& state) const override {
    AngleSurveyState& s = own(state);
    const ZoneMesh& m = *zone_mesh(state);
    const auto& t = m.triangles[s.measured];
    const double angle = triangle_quality(m.points[size_t(t[0])], m.points[size_t(t[1])], m.points[size_t(t[2])]).min_angle_deg;
    s.worst = std::min(s.worst, angle);
    state.record(event::Measured{"smallest angle", std::int64_t(s.measured), angle});
    s.cursor.done = ++s.measured == m.triangles.size();
  }
  std::string describe(const PipelineState& state) const override {
    if (find_event<event::SetUp>(state.events)) return "angle survey set up";
    const auto* e = find_event<event::Measured>(state.events);
    return narrate("triangle {}: smallest angle {:.2f} deg (worst so far {:.2f})", e->item, e->value, own(state).worst);
  }
};

}  // namespace

TEST_CASE("a stage added by the README's recipe steps, seeks and narrates like the others", "[pipeline][recipe]") {
  std::vector<StageFactory> registry = default_stage_registry();
  registry.push_back([](const PipelineOptions&) { return std::make_unique<AngleSurveyStage>(); });  // 3. one line
  auto d = std::make_shared<Domain>(read_domain_file(kSrc + "/lessons/domains/square-hole.json"));
  Pipeline p(d, PipelineOptions{}, registry);
  REQUIRE(p.stages().size() == default_stage_registry().size() + 1);
  CHECK(p.stages().back().name == "survey");
  p.run_to_stage("survey");
  REQUIRE(p.current_stage());
  CHECK(p.current_stage()->name() == "survey");
  p.step();
  CHECK(p.narration() == "angle survey set up");
  p.run_to_end();
  const StageInfo& survey = p.stages().back();
  const std::size_t triangles = zone_mesh(p.state())->triangles.size();
  CHECK(survey.steps == triangles + 1);
  const double worst = p.state().get<AngleSurveyState>().worst;
  CHECK(worst >= 30);  // the smoothing's quality target holds on this domain
  const std::string end = fingerprint(p.state());
  p.seek(survey.first_step + survey.steps / 2);
  CHECK(p.narration().rfind("triangle ", 0) == 0);
  p.run_to_end();
  CHECK(fingerprint(p.state()) == end);
}
