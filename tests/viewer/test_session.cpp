// The viewer's GUI-free session (src/viewer/session/session.hpp), driven without a window: every
// way of moving (step, seek, back, run to a stage, run all, a parameter change, a lesson beat)
// gives the same Scene text as a fresh Pipeline taken to the same step; the narration ring
// follows the moves; a bad file or value keeps the last good state; the domain's and the
// pipeline's warnings are kept.
#include "io/domain_json.hpp"
#include "scene/scene.hpp"
#include "stages/pipeline.hpp"
#include "stages/step_events.hpp"
#include "viewer/session/inspector.hpp"
#include "viewer/session/layers.hpp"
#include "viewer/session/session.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>

using namespace hymesh;
using hymesh::viewer::PipelinePosition;
using hymesh::viewer::Session;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const std::string kSrc = HYMESH_SOURCE_DIR;
const std::string kSquare = kSrc + "/lessons/domains/square-hole.json";

// A fresh pipeline of doc, taken to step n by one seek, as text.
std::string fresh_scene(const json& doc, const std::string& file, std::uint64_t n, PipelineOptions options = {}) {
  auto domain = std::make_shared<const Domain>(parse_domain(doc, file, fs::path(file).parent_path().string()));
  Pipeline p(domain, options);
  p.seek(n);
  return to_text(p.draw());
}

std::string fresh_scene(const std::string& file, std::uint64_t n) { return fresh_scene(read_json_file(file), file, n); }

std::string session_scene(const Session& s) { return to_text(s.draw(false)); }

// A scratch directory of its own per test case, removed afterwards.
struct TempDir {
  fs::path dir;
  explicit TempDir(const std::string& name) : dir(fs::temp_directory_path() / ("hymesh-viewer-test-" + name)) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~TempDir() { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = dir / name;
    std::ofstream(p) << text;
    return p.string();
  }
};

std::uint64_t total_steps(const std::string& file) {
  Pipeline p(std::make_shared<const Domain>(read_domain_file(file)));
  return p.run_to_end();
}

}  // namespace

TEST_CASE("opening a domain starts at step 0 of the first stage", "[session]") {
  Session s;
  int loads = 0;
  s.on_load = [&](const std::string& path, bool ok, bool new_file) {
    ++loads;
    CHECK(path == kSquare);
    CHECK(ok);
    CHECK(new_file);
  };
  CHECK_FALSE(s.loaded());
  CHECK(s.summary() == "no domain loaded");
  s.open(kSquare);
  REQUIRE(s.loaded());
  CHECK(loads == 1);
  CHECK(s.error().empty());
  CHECK(s.path() == kSquare);
  CHECK(s.domain_name() == "square with a circular hole");
  CHECK(s.step() == 0);
  CHECK(s.summary() == "step 0, " + Pipeline::stage_names().front());
  CHECK(session_scene(s) == fresh_scene(kSquare, 0));
  CHECK(s.narration().empty());
}

TEST_CASE("step, seek, back and run to a stage give the Scene of a fresh run to that step", "[session]") {
  Session s;
  s.open(kSquare);
  s.step_forward(37);
  CHECK(s.step() == 37);
  CHECK(session_scene(s) == fresh_scene(kSquare, 37));
  s.seek(1300);  // far: one seek, not step by step
  CHECK(s.step() == 1300);
  CHECK(session_scene(s) == fresh_scene(kSquare, 1300));
  s.step_back(800);
  CHECK(s.step() == 500);
  CHECK(session_scene(s) == fresh_scene(kSquare, 500));
  s.seek(12);
  CHECK(session_scene(s) == fresh_scene(kSquare, 12));
  s.step_back(100);  // clamped at 0
  CHECK(s.step() == 0);
  CHECK(session_scene(s) == fresh_scene(kSquare, 0));

  const std::string stage = Pipeline::stage_names().back();
  s.run_to_stage(stage);
  const PipelinePosition at = s.position();
  CHECK_FALSE(at.finished);
  CHECK(at.stage_name == stage);
  CHECK(s.stages()[size_t(at.stage_index)].first_step == s.step());
  CHECK(session_scene(s) == fresh_scene(kSquare, s.step()));
  s.run_to_stage(Pipeline::stage_names().front());  // behind: back to its first step
  CHECK(s.step() == 0);

  s.run_all();
  const std::uint64_t total = total_steps(kSquare);
  CHECK(s.step() == total);
  CHECK(s.position().finished);
  CHECK(s.summary() == "step " + std::to_string(total) + ", finished");
  CHECK(session_scene(s) == fresh_scene(kSquare, total));
  s.step_forward(5);  // nothing left to do
  CHECK(s.step() == total);
}

TEST_CASE("the narration ring holds the last steps, newest first, and follows back and seek", "[session]") {
  Session s;
  s.open(kSquare);
  s.step_forward(10);
  REQUIRE(s.narration().size() == 10);
  CHECK(s.narration().front().step == 10);
  CHECK(s.narration().back().step == 1);
  s.step_back(4);
  REQUIRE(s.narration().size() == 6);
  CHECK(s.narration().front().step == 6);
  s.step_forward(Session::kNarrationLines + 20);
  CHECK(s.narration().size() == Session::kNarrationLines);
  CHECK(s.narration().front().step == s.step());
  s.seek(1400);  // a jump: only the step reached
  REQUIRE(s.narration().size() == 1);
  CHECK(s.narration().front().step == 1400);
}

TEST_CASE("playing steps at the speed per frame of the scripted clock", "[session]") {
  Session s(true);
  s.open(kSquare);
  s.set_speed(120, false);  // 2 steps a 1/60 s frame
  s.set_playing(true);
  for (int i = 0; i < 5; ++i) s.advance_play();
  const std::uint64_t played = s.step();
  CHECK(played >= 9);  // 10 but for the rounding of 1/60
  CHECK(played <= 10);
  s.set_playing(false);
  s.advance_play();
  CHECK(s.step() == played);
  CHECK(session_scene(s) == fresh_scene(kSquare, played));
  s.set_speed(30, true);  // 2000 steps a frame: past the end, which stops the play
  s.set_playing(true);
  s.advance_play();
  CHECK(s.position().finished);
  CHECK_FALSE(s.playing());
  CHECK(s.step() == total_steps(kSquare));
}

TEST_CASE("a parameter change re-runs to the same step, a bad value keeps the last good state", "[session]") {
  Session s;
  s.open(kSquare);
  s.seek(600);
  const std::vector<viewer::Parameter> params = s.parameters();
  auto h0 = std::find_if(params.begin(), params.end(), [](const viewer::Parameter& p) { return p.name == "density.h0"; });
  REQUIRE(h0 != params.end());
  CHECK(h0->value == Approx(0.12));

  REQUIRE(s.set_parameter("density.h0", "0.2"));
  json edited = read_json_file(kSquare);
  edited["density"]["h0"] = 0.2;
  CHECK(s.step() == 600);
  CHECK(s.error().empty());
  CHECK(s.changed_parameter_count() == 1);
  CHECK(session_scene(s) == fresh_scene(edited, kSquare, 600));
  CHECK(session_scene(s) != fresh_scene(kSquare, 600));

  const std::string good = session_scene(s);
  CHECK_FALSE(s.set_parameter("density.h0", "-1"));
  CHECK(s.error_is_parameter());
  CHECK(s.error().find("density") != std::string::npos);
  CHECK(s.step() == 600);
  CHECK(session_scene(s) == good);
  // A density over the element budget is refused at once, with the estimate, like `hymesh mesh`.
  CHECK_FALSE(s.set_parameter("density.h0", "1e-12"));
  CHECK(s.error_is_parameter());
  CHECK(s.error().find("asks for about") != std::string::npos);
  CHECK(session_scene(s) == good);
  CHECK_FALSE(s.set_parameter("smoothing_sweeps", "many"));
  CHECK(s.error() == "smoothing_sweeps: expected a number, got 'many'");
  CHECK(session_scene(s) == good);

  // A pipeline option, at the end: clamped to the new run's end.
  s.run_all();
  REQUIRE(s.set_parameter("smoothing_sweeps", "0"));
  PipelineOptions no_smoothing;
  no_smoothing.smoothing_sweeps = 0;
  CHECK(s.position().finished);
  CHECK(session_scene(s) == fresh_scene(edited, kSquare, ~0ull, no_smoothing));

  const std::uint64_t end = s.step();  // the changed domain's end: the reset re-runs to it
  s.reset_parameters();
  CHECK(s.changed_parameter_count() == 0);
  CHECK(s.error().empty());
  CHECK(s.step() == end);
  CHECK(session_scene(s) == fresh_scene(kSquare, end));
}

TEST_CASE("a lesson's beats land at their positions", "[session]") {
  TempDir tmp("lesson");
  json lesson = json::parse(R"({"title": "t", "beats": [
      {"title": "a", "text": "x", "at": {"stage": "sample", "end": true}},
      {"title": "b", "text": "y", "at": {"stage": "front", "step": 30}, "layers": {"hide": ["sample"]}},
      {"title": "c", "text": "z", "at": {"end": true}}]})");
  lesson["domain"] = kSquare;
  lesson["overrides"] = {{"density.h0", 0.2}};
  const std::string file = tmp.write("lesson.json", lesson.dump());

  Session s;
  int beats = 0;
  s.on_beat = [&] { ++beats; };
  s.open_lesson(file);
  REQUIRE(s.error().empty());
  REQUIRE(s.in_lesson());
  CHECK(beats == 1);
  CHECK(s.beat() == 0);

  // The positions, independently: a full run of the overridden domain.
  json edited = read_json_file(kSquare);
  edited["density"]["h0"] = 0.2;
  Pipeline full(std::make_shared<const Domain>(parse_domain(edited, kSquare, kSrc + "/lessons/domains")));
  full.run_to_end();
  auto stage = [&](const std::string& name) {
    for (const StageInfo& st : full.stages())
      if (st.name == name) return st;
    FAIL("no stage " << name);
    return StageInfo{};
  };
  const StageInfo sample = stage("sample"), front = stage("front");
  CHECK(s.step() == sample.first_step + sample.steps);
  CHECK(s.beat_step() == s.step());

  s.go_to_beat(1);
  CHECK(beats == 2);
  CHECK(s.step() == front.first_step + 30);
  CHECK(session_scene(s) == fresh_scene(edited, kSquare, front.first_step + 30));
  CHECK(s.lesson()->beats[1].hidden == std::set<Role>{Role::Sample});
  s.step_forward(7);
  s.go_to_beat(1);  // back to the beat
  CHECK(s.step() == front.first_step + 30);
  s.next_beat();
  CHECK(s.step() == full.step_count());
  s.next_beat();  // clamped
  CHECK(s.beat() == 2);
  s.go_to_beat(-3);
  CHECK(s.beat() == 0);
  CHECK(s.summary() == "step " + std::to_string(s.step()) + ", front; beat 1/3");

  s.open(kSquare);  // another document ends the lesson
  CHECK_FALSE(s.in_lesson());
}

TEST_CASE("a lesson beat over the element budget is refused before any run", "[session]") {
  // A beat's overrides give it a domain of its own, which resolve_beat_steps would run to its end:
  // the budget is checked on every beat's domain first, as on opening a file.
  TempDir tmp("lesson-budget");
  json lesson = json::parse(R"({"title": "t", "beats": [
      {"title": "a", "text": "x", "at": {"stage": "sample", "end": true}},
      {"title": "b", "text": "y", "at": {"end": true}, "overrides": {"density.h0": 1e-12}}]})");
  lesson["domain"] = kSquare;
  const std::string file = tmp.write("lesson.json", lesson.dump());
  Session s;
  s.open(kSquare);
  const std::string good = session_scene(s);
  const auto start = std::chrono::steady_clock::now();
  s.open_lesson(file);
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(20));
  CHECK(s.error().find("asks for about") != std::string::npos);
  CHECK_FALSE(s.in_lesson());
  CHECK(session_scene(s) == good);  // the last good state is kept
}

TEST_CASE("a bad file keeps the last good state, a bad first file leaves nothing loaded", "[session]") {
  const std::string bad = kSrc + "/tests/data/bad/open-loop.json";
  Session s;
  s.open(bad);
  CHECK_FALSE(s.loaded());
  CHECK(s.error().find("open-loop.json") != std::string::npos);
  CHECK(s.summary().rfind("no domain loaded; error: ", 0) == 0);

  s.open(kSquare);
  CHECK(s.error().empty());
  s.seek(40);
  const std::string good = session_scene(s);
  bool last_ok = true;
  s.on_load = [&](const std::string&, bool ok, bool) { last_ok = ok; };
  s.open(bad);
  CHECK_FALSE(last_ok);
  CHECK(s.error().find("open-loop.json") != std::string::npos);
  CHECK_FALSE(s.error_is_parameter());
  CHECK(s.path() == kSquare);
  CHECK(s.step() == 40);
  CHECK(session_scene(s) == good);
  s.open(kSrc + "/no/such/file.json");
  CHECK(s.error().find("file.json") != std::string::npos);
  CHECK(s.step() == 40);
  CHECK(session_scene(s) == good);

  // A file edited on disk: a broken version keeps the state, a fixed one reloads at the step.
  TempDir tmp("reload");
  const std::string file = tmp.write("domain.json", read_json_file(kSquare).dump());
  s.open(file);
  s.seek(300);
  const std::string before = session_scene(s);
  tmp.write("domain.json", "{ \"loops\": [");
  s.reload();
  CHECK_FALSE(s.error().empty());
  CHECK(s.step() == 300);
  CHECK(session_scene(s) == before);
  json edited = read_json_file(kSquare);
  edited["density"]["h0"] = 0.3;
  tmp.write("domain.json", edited.dump());
  s.reload();
  CHECK(last_ok);
  CHECK(s.error().empty());
  CHECK(s.step() == 300);
  CHECK(session_scene(s) == fresh_scene(edited, file, 300));
}

TEST_CASE("the domain reader's and the pipeline's warnings are kept", "[session]") {
  TempDir tmp("warnings");
  json doc = read_json_file(kSquare);
  doc["loops"][1]["curves"][0]["ccw"] = true;  // a hole running the wrong way: reversed, with a warning
  doc["loops"].push_back(json::parse(R"({"name": "lonely", "kind": "interior", "curves": [
      {"type": "circle", "center": [0.6, 0.6], "radius": 0.3, "ccw": false}]})"));
  const std::string file = tmp.write("warned.json", doc.dump());

  Session s;
  s.open(file);
  REQUIRE(s.error().empty());
  std::vector<std::string> w = s.warnings();
  REQUIRE(w.size() == 1);
  CHECK(w[0].find("loop 'hole' ran counter-clockwise; reversed") != std::string::npos);
  CHECK(s.summary() == "step 0, " + Pipeline::stage_names().front() + "; 1 warning");
  s.run_all();
  w = s.warnings();
  CHECK(s.summary() == "step " + std::to_string(s.step()) + ", finished; 2 warnings");
  REQUIRE(w.size() == 2);
  CHECK(w[0].find("reversed") != std::string::npos);
  CHECK(w[1].find("interior loop 'lonely' is the outer loop of no ring") != std::string::npos);

  s.open(kSrc + "/tests/data/bad/open-loop.json");  // the last good state's warnings stay
  CHECK(s.warnings() == w);
  s.open(kSquare);
  CHECK(s.warnings().empty());
}

TEST_CASE("a histogram bar and a pin select elements of the assembled mesh", "[session]") {
  Session s;
  s.open(kSquare);
  s.run_all();
  const std::uint64_t rev = s.revision();
  const int angles = viewer::MeshInspector::find_histogram("min-angle");
  REQUIRE(angles >= 0);
  const auto& h = s.inspector().histogram(angles);
  REQUIRE(h.total > 0);
  const int bin = int(std::max_element(h.counts.begin(), h.counts.end()) - h.counts.begin());
  s.select_histogram_bin(angles, bin);
  CHECK(s.revision() > rev);
  CHECK(s.selected_elements().size() == h.counts[size_t(bin)]);
  CHECK(s.summary().find("; highlighted " + std::to_string(h.counts[size_t(bin)]) + " elements of min-angle bar " +
                         std::to_string(bin)) != std::string::npos);
  s.pin(Vec2{0.3, 0.3});
  REQUIRE(s.pinned_element());
  CHECK(s.pinned_element()->kind == viewer::ElementRef::Kind::Triangle);
  CHECK(s.summary().find("; pinned (0.3, 0.3) in triangle ") != std::string::npos);
  s.select_histogram_bin(-1, -1);
  CHECK(s.selected_elements().empty());
  s.pin(std::nullopt);
  CHECK(s.summary() == "step " + std::to_string(s.step()) + ", finished");
}

TEST_CASE("the layer toggles hide their groups' roles, and no toggle for the structured grid lines (no stage draws them)", "[session]") {
  viewer::LayerSet layers;
  CHECK(layers.hidden_roles() == std::set<Role>{Role::Label, Role::Density});  // labels and h(x, y) are opt-in
  layers.set(viewer::find_layer("samples"), false);
  CHECK(layers.hidden_roles() == std::set<Role>{Role::Label, Role::Sample, Role::NewPoint, Role::Density});
  CHECK_FALSE(layers.role_visible(Role::Sample));
  CHECK(layers.role_visible(Role::Highlight));
  CHECK(viewer::find_layer("grid") < 0);
}

TEST_CASE("the viewer's layer filter keeps the H mapping's unit-square inset, labels off", "[session]") {
  Session s;
  s.open(kSrc + "/lessons/domains/naca0012-8-layers.json");
  s.run_to_stage("structured");
  s.step_forward(300);
  const viewer::LayerSet layers;  // the default: labels hidden
  const Scene shown = filter_scene(s.draw(layers.labels_on()), layers.hidden_roles());
  REQUIRE(shown.insets.size() == 1);
  CHECK(shown.insets[0].caption.find("unit square") != std::string::npos);
  CHECK(to_text(shown.insets[0].content) == to_text(s.draw(false).insets[0].content));
}

TEST_CASE("lesson 9 beat 4 draws its quality histogram in the viewer, as its page does", "[session][lesson]") {
  Session s;
  s.open_lesson(kSrc + "/lessons/09-smoothing-and-quality.json");
  REQUIRE(s.error().empty());
  s.go_to_beat(3);
  const Scene drawn = s.draw(true);
  CHECK(to_text(drawn) == to_text(s.beat_scene()));
  CHECK(std::any_of(drawn.segments.begin(), drawn.segments.end(), [](const SceneSegment& g) { return g.role == Role::Axis; }));
  CHECK(drawn.triangles.empty());
  REQUIRE(s.beat_view());
  // Shown in a canvas of another size, the chart is laid out for that canvas (at 720x480 in a
  // 514 px wide view its legend ran off the left edge and overlapped itself).
  CHECK(s.at_chart_beat());
  s.set_figure_size(514, 486);
  const std::optional<BBox> small = s.beat_view();
  REQUIRE(small);
  CHECK(small->size().x / small->size().y == Approx(514.0 / 486.0));  // 720 / 480 before
  CHECK(to_text(s.draw(true)) == to_text(beat_scene(*s.pipeline(), s.lesson()->beats[3], 514, 486)));
  s.go_to_beat(1);  // the mesh again
  CHECK_FALSE(s.at_chart_beat());
  CHECK_FALSE(s.draw(false).triangles.empty());
}

TEST_CASE("the inspector's step events are the last step's typed events, with the reasons of rejections", "[session]") {
  Session s;
  s.open(kSquare);
  CHECK(s.step_events().empty());
  s.step_forward(1);  // the sampling's set-up
  REQUIRE(s.step_events().size() == 1);
  CHECK(s.step_events()[0] == "set up: stage 'sample'");
  s.run_to_stage("front");
  // Step through the front until a candidate is rejected: its line names the reason.
  bool rejected = false;
  for (int k = 0; k < 400 && !rejected; ++k) {
    s.step_forward(1);
    for (const std::string& line : s.step_events())
      if (line.rfind("candidate rejected:", 0) == 0) {
        rejected = true;
        CHECK((line.find("too close") != std::string::npos || line.find("outside") != std::string::npos));
      }
  }
  CHECK(rejected);
  CHECK(s.step_event_count() == s.pipeline()->events().size());
  CHECK(s.step_events().front().rfind("edge taken:", 0) == 0);
}

TEST_CASE("every beat of every shipped lesson shows in the session the Scene its lesson page shows", "[session][lesson]") {
  // `hymesh lesson` draws each beat from a pipeline of the beat's own domain (the lesson's, or a
  // variant with the beat's overrides) seeked to the beat's step: the viewer must match it,
  // overrides included (lesson 05 compares layer distributions that way).
  int lessons = 0, beats_with_overrides = 0;
  for (const auto& e : fs::directory_iterator(kSrc + "/lessons")) {
    if (e.path().extension() != ".json") continue;
    ++lessons;
    const Lesson lesson = read_lesson_file(e.path().string());
    const std::vector<std::uint64_t> steps = resolve_beat_steps(lesson);
    Session s;
    s.open_lesson(e.path().string());
    REQUIRE(s.error().empty());
    for (std::size_t k = 0; k < lesson.beats.size(); ++k) {
      INFO(e.path().filename().string() << " beat " << k + 1 << " '" << lesson.beats[k].title << "'");
      Pipeline page(lesson.beats[k].domain);
      seek_resolved(page, steps[k], lesson.beats[k].at, "beat");  // a beat may be at a sub-step (N.K)
      s.go_to_beat(int(k));
      CHECK(s.error().empty());
      CHECK(s.pipeline()->shown_step() == steps[k]);
      CHECK(s.pipeline()->sub_step() == lesson.beats[k].at.sub);
      CHECK(s.beat_overrides() == lesson.beats[k].overrides);
      // An exercise beat's page shows its question (the answer hidden): so does the viewer.
      const Scene shown = lesson.beats[k].exercise ? exercise_beat_figures(page, lesson, k).question
                                                   : beat_scene(page, lesson.beats[k]);
      CHECK(to_text(s.beat_scene()) == to_text(shown));
      beats_with_overrides += !lesson.beats[k].overrides.empty();
    }
    // And back again: leaving a beat with overrides restores the lesson's own domain.
    s.go_to_beat(0);
    CHECK(s.beat_overrides() == lesson.beats[0].overrides);
  }
  CHECK(lessons == 10);
  CHECK(beats_with_overrides > 0);
}

TEST_CASE("a stage's progress is its steps so far over its step count", "[session][timeline]") {
  // The step counts, independently: a full run of the same domain.
  const std::string file = kSrc + "/lessons/domains/naca0012-8-layers.json";
  Pipeline full(std::make_shared<const Domain>(parse_domain(read_json_file(file), file, fs::path(file).parent_path().string())));
  full.run_to_end();
  const std::vector<StageInfo> totals = full.stages();
  Session s;
  s.open(file);
  REQUIRE(s.loaded());
  // 466 of the structured stage (once shown as 0 %) and 2645 of the front (once 95 %), then a
  // few more in every stage that takes steps, forwards and backwards.
  for (std::uint64_t n : {466ull, 2645ull, 3ull, 8000ull, 1000ull, 5000ull, 200ull, 7000ull}) {
    s.seek(n);
    const PipelinePosition at = s.position();
    if (at.finished) continue;
    const StageInfo& st = s.stages()[size_t(at.stage_index)];
    const StageInfo& total = totals[size_t(at.stage_index)];
    INFO("step " << n << ", " << st.name << ": " << st.steps << " of " << total.steps << " steps");
    CHECK(st.first_step + st.steps == n);
    CHECK(at.progress == Approx(double(st.steps) / double(total.steps)));
    CHECK(s.stage_progress(at.stage_index) == Approx(at.progress));
  }
  s.seek(466);
  const StageInfo& structured = s.stages()[1];
  char pct[16];
  std::snprintf(pct, sizeof pct, "%.0f%%", 100.0 * double(structured.steps) / double(totals[1].steps));
  CHECK(s.status_line() == "Structured zones H(u,v): step 466   stage 2/6, " + std::string(pct));
  // A parameter change gives another pipeline, whose stages are counted again.
  REQUIRE(s.set_parameter("zones[0].layers", "5"));
  const PipelinePosition at = s.position();
  Pipeline five(std::make_shared<const Domain>(*s.pipeline()->state().domain));
  five.run_to_end();
  CHECK(at.progress == Approx(double(s.stages()[size_t(at.stage_index)].steps) / double(five.stages()[size_t(at.stage_index)].steps)));
}

TEST_CASE("the status line names the stage the view's title names", "[session][timeline]") {
  Session s;
  s.open(kSquare);
  REQUIRE(s.loaded());
  // Every step of the way, including the first step of each stage and the step before it, where
  // the drawn stage and the current one differ.
  std::vector<std::uint64_t> steps = {0, 1, 2};
  {
    Pipeline full(std::make_shared<const Domain>(*s.pipeline()->state().domain));
    full.run_to_end();
    for (const StageInfo& st : full.stages())
      if (st.started) steps.insert(steps.end(), {st.first_step, st.first_step + 1, st.first_step + st.steps});
  }
  for (std::uint64_t n : steps) {
    s.seek(n);
    const std::string title = s.draw(false).title;
    INFO("step " << n << ": title '" << title << "', status '" << s.status_line() << "'");
    REQUIRE_FALSE(title.empty());
    CHECK(s.status_line().rfind(title, 0) == 0);
    CHECK(s.status_line().rfind(s.pipeline()->caption(), 0) == 0);
    const PipelinePosition at = s.position();
    if (!at.finished && s.pipeline()->drawn_stage_index() != at.stage_index)
      CHECK(s.status_line().find("done, next: " + at.stage_title) != std::string::npos);
  }
  s.run_all();
  CHECK(s.status_line() == s.pipeline()->caption());
  CHECK(s.status_line().ends_with(", the final mesh"));
}

TEST_CASE("the window title names the file or the lesson, the beat and the step", "[session][timeline]") {
  Session s;
  CHECK(s.window_title() == "hymesh-view");
  s.open(kSquare);
  s.seek(12);
  CHECK(s.window_title() == "hymesh-view - square-hole.json - step 12");
  s.open_lesson(kSrc + "/lessons/06-advancing-front.json");
  REQUIRE(s.in_lesson());
  s.go_to_beat(1);
  const Lesson& l = *s.lesson();
  CHECK(s.window_title() == "hymesh-view - " + l.title + " - beat 2/" + std::to_string(l.beats.size()) + " " + l.beats[1].title +
                                " - step " + std::to_string(s.step()));
}

TEST_CASE("sub-step granularity: step and back move by sub-steps, drawn as the pipeline draws them", "[session][substeps]") {
  Session s;
  s.open(kSquare);
  s.run_to_stage("delaunay");
  s.step_forward(120);
  const std::uint64_t at = s.step();
  s.set_sub_steps(true);
  CHECK(s.sub_steps());
  s.step_forward(2);
  CHECK(s.step() == at);  // the mesh is still that of the whole step
  REQUIRE(s.pipeline()->sub_step() == 2);
  CHECK(s.sub_step_text().rfind("step " + std::to_string(at + 1) + ", sub-step 2 of ", 0) == 0);
  Pipeline fresh(std::make_shared<Domain>(read_domain_file(kSquare)));
  fresh.seek_sub_step(at + 1, 2);
  CHECK(to_text(s.pipeline()->draw()) == to_text(fresh.draw()));
  // The panels follow the picture: the events and inspector items are those of step at + 1 (the
  // step being shown), not of the whole step at under it; the narration ring marks no line current.
  CHECK(s.shown_step() == at + 1);
  Pipeline whole(std::make_shared<Domain>(read_domain_file(kSquare)));
  whole.seek(at + 1);
  REQUIRE(s.step_event_count() == whole.events().size());
  CHECK(s.step_events() == [&] {
    std::vector<std::string> lines;
    for (const StepEvent& e : whole.events()) lines.push_back(describe_event(e));
    return lines;
  }());
  CHECK(s.step_items().size() == hymesh::viewer::step_items(whole.state()).size());
  REQUIRE_FALSE(s.step_items().empty());
  CHECK(s.step_items()[0].label == hymesh::viewer::step_items(whole.state())[0].label);
  for (const auto& line : s.narration()) CHECK(line.step != s.shown_step());
  s.step_back(2);
  CHECK(s.pipeline()->sub_step() == 0);
  CHECK(s.step() == at);
  CHECK(s.sub_step_text().empty());
  s.step_forward(1);
  s.set_sub_steps(false);  // back to the whole step under the sub-step
  CHECK(s.pipeline()->sub_step() == 0);
  CHECK(s.step() == at);
  s.step_forward(1);
  CHECK(s.step() == at + 1);
}
