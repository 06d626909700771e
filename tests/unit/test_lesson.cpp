// Lesson files (io/lesson.hpp): parsing with errors naming the file and JSON path, resolution of
// beat positions against a finished pipeline, the layer filter and the Markdown-lite text.
#include "io/input_error.hpp"
#include "io/lesson.hpp"
#include "scene/camera.hpp"
#include "stages/structured_zones.hpp"
#include <catch2/catch.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>

using namespace hymesh;
using nlohmann::json;

namespace {

const std::string kDomains = std::string(HYMESH_SOURCE_DIR) + "/lessons/domains";

json minimal_lesson() {
  return json::parse(R"({"title": "t", "domain": "square-hole.json",
    "beats": [{"title": "b", "text": "x", "at": {"stage": "sample", "step": 3}}]})");
}

std::string error_of(const json& doc) {
  try {
    parse_lesson(doc, "l.json", kDomains);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a lesson parses and its beats resolve to global steps", "[lesson]") {
  json doc = minimal_lesson();
  doc["beats"].push_back(json::parse(R"({"title": "c", "at": {"stage": "front", "end": true},
                                         "layers": {"hide": ["sample"]}, "view": [0, 0, 2, 1]})"));
  doc["beats"].push_back(json::parse(R"({"title": "d", "at": {"step": 5}})"));
  doc["beats"].push_back(json::parse(R"({"title": "e", "at": {"end": true}})"));
  Lesson l = parse_lesson(doc, "l.json", kDomains);
  REQUIRE(l.beats.size() == 4);
  CHECK(l.beats[1].hidden == std::set<Role>{Role::Sample});
  REQUIRE(l.beats[1].view);
  CHECK(l.beats[1].view->hi.x == 2);
  CHECK(l.beats[0].domain == l.domain);

  Pipeline p(l.domain);
  p.run_to_end();
  auto steps = resolve_beat_steps(l);
  const auto& front = p.stages()[2];
  REQUIRE(front.name == "front");
  CHECK(steps[0] == 3);  // the sample stage starts at global step 0
  CHECK(steps[1] == front.first_step + front.steps);
  CHECK(steps[2] == 5);
  CHECK(steps[3] == p.step_count());
}

TEST_CASE("lesson errors name the file, the JSON path and the reason", "[lesson]") {
  json doc = minimal_lesson();
  doc["beats"][0]["at"]["stage"] = "triangulate";
  CHECK_THAT(error_of(doc), Catch::StartsWith("l.json: beats[0].at.stage: unknown stage 'triangulate'"));

  doc = minimal_lesson();
  doc["domain"] = "no-such-domain.json";
  CHECK_THAT(error_of(doc), Catch::StartsWith("l.json: domain: no such domain file"));

  doc = minimal_lesson();
  doc.erase("domain");
  CHECK_THAT(error_of(doc), Catch::StartsWith("l.json: missing \"domain\""));

  doc = minimal_lesson();
  doc["beats"][0]["layers"] = json::parse(R"({"show": ["boundary", "grid"]})");
  CHECK_THAT(error_of(doc), Catch::StartsWith("l.json: beats[0].layers.show[1]: unknown layer 'grid'"));

  doc = minimal_lesson();
  doc["beats"][0]["at"] = json::parse(R"({"stage": "sample", "step": 2, "end": true})");
  CHECK_THAT(error_of(doc), Catch::StartsWith("l.json: beats[0].at: give either"));

  doc = minimal_lesson();
  doc["beats"][0]["view"] = json::parse("[1, 0, 0, 1]");
  CHECK_THAT(error_of(doc), Catch::StartsWith("l.json: beats[0].view: expected x0 < x1"));

  doc = minimal_lesson();
  doc["beats"][0]["colour"] = "red";
  CHECK_THAT(error_of(doc), Catch::StartsWith("l.json: beats[0].colour: unknown key"));

  doc = minimal_lesson();
  doc["overrides"] = json::parse(R"({"zones[3].layers": 2})");
  CHECK_THAT(error_of(doc), Catch::StartsWith("l.json: overrides.zones[3].layers: "));
}

TEST_CASE("a step beyond the end of its stage is an error naming the stage length", "[lesson]") {
  json doc = minimal_lesson();
  doc["beats"][0]["at"]["step"] = 100000;
  Lesson l = parse_lesson(doc, "l.json", kDomains);
  Pipeline p(l.domain);
  p.run_to_end();
  const std::uint64_t sample_steps = p.stages()[0].steps;
  try {
    resolve_beat_steps(l);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "l.json: beats[0].at.step: step 100000 is beyond the end of stage 'sample' (" +
                                       std::to_string(sample_steps) + " steps)");
  }
  LessonPosition global;
  global.step = p.step_count() + 1;
  CHECK_THROWS_AS(resolve_position(global, p.stages(), p.step_count(), false, "x"), InputError);
  global.step = p.step_count();
  CHECK(resolve_position(global, p.stages(), p.step_count(), false, "x") == p.step_count());
}

TEST_CASE("beat overrides give a variant domain, shared by beats with the same overrides", "[lesson]") {
  json doc = json::parse(R"({"title": "t", "domain": "naca0012-8-layers.json", "beats": [
      {"title": "a", "at": {"stage": "structured", "end": true}},
      {"title": "b", "at": {"stage": "structured", "end": true}, "overrides": {"zones[0].layers": 3}},
      {"title": "c", "at": {"end": true}, "overrides": {"zones[0].layers": 3}}]})");
  Lesson l = parse_lesson(doc, "l.json", kDomains);
  CHECK(l.beats[0].domain == l.domain);
  CHECK(l.beats[1].domain != l.domain);
  CHECK(l.beats[1].domain == l.beats[2].domain);
  CHECK(l.domain->zones.at(0).layers == 8);
  CHECK(l.beats[1].domain->zones.at(0).layers == 3);
  auto steps = resolve_beat_steps(l);
  CHECK(steps[0] != steps[1]);  // 8 layers map more nodes than 3
}

TEST_CASE("filter_scene drops exactly the hidden roles", "[lesson]") {
  SceneBuilder b;
  b.title("t");
  b.point({0, 0}, Role::Sample);
  b.point({1, 0}, Role::Corner);
  b.segment({0, 0}, {1, 1}, Role::Boundary);
  b.triangle({0, 0}, {1, 0}, {0, 1}, Role::Triangle);
  b.label({0, 0}, "0");
  Scene s = std::move(b).build();
  Scene f = filter_scene(s, {Role::Sample, Role::Triangle});
  CHECK(f.title == "t");
  REQUIRE(f.points.size() == 1);
  CHECK(f.points[0].role == Role::Corner);
  CHECK(f.segments.size() == 1);
  CHECK(f.triangles.empty());
  CHECK(f.labels.size() == 1);
  CHECK(to_text(filter_scene(s, {})) == to_text(s));
}

TEST_CASE("role names round-trip", "[lesson]") {
  for (int k = 0; k < int(Role::Count); ++k) CHECK(role_from_name(role_name(Role(k))) == Role(k));
  CHECK(!role_from_name("nonsense"));
}

TEST_CASE("Markdown-lite: paragraphs, lists, emphasis, code, escaping", "[lesson]") {
  CHECK(markdown_lite_to_html("one\ntwo\n\n*three*  `a<b`") ==
        "<p>one two</p>\n<p><em>three</em>  <code>a&lt;b</code></p>\n");
  CHECK(markdown_lite_to_html("- a\n- **b**") == "<ul>\n<li>a</li>\n<li><strong>b</strong></li>\n</ul>\n");
  CHECK(markdown_lite_to_html("a * b and c*") == "<p>a * b and c*</p>\n");
  CHECK(markdown_lite_paragraphs("x\n  \ny\nz\n\n\n") == std::vector<std::string>{"x", "y z"});
}

TEST_CASE("Markdown-lite escapes through the one XML escaper, in bounded time and depth", "[lesson]") {
  // Quotes, apostrophes and control characters as in every other XML/HTML text (io/names.hpp).
  CHECK(markdown_lite_to_html("it's \"q\" & <x>\x01") == "<p>it&#39;s &quot;q&quot; &amp; &lt;x&gt;\xef\xbf\xbd</p>\n");
  CHECK(markdown_lite_to_html("`'&'`") == "<p><code>&#39;&amp;&#39;</code></p>\n");
  CHECK(markdown_lite_to_html("*a*\xff") == "<p><em>a</em>\xef\xbf\xbd</p>\n");  // invalid UTF-8 replaced
  // Nesting stops at four levels: deeper stars are literal.
  CHECK(markdown_lite_to_html("*1 *2 *3 *4 *5 x* y* z* w* v*").find("<em>") != std::string::npos);
  std::string deep;
  for (int k = 0; k < 10000; ++k) deep += "**a ";
  for (int k = 0; k < 10000; ++k) deep += "b** ";
  const std::string html = markdown_lite_to_html(deep);  // neither a stack overflow nor quadratic
  CHECK(html.size() > deep.size());
  std::string unclosed;
  for (int k = 0; k < 200000; ++k) unclosed += "*a ";
  CHECK(markdown_lite_to_html(unclosed).size() == unclosed.size() + 7);  // literal: <p>...</p>\n, the last space kept
}

TEST_CASE("a lesson's size is bounded: beats, text, override variants", "[lesson]") {
  json doc = minimal_lesson();
  doc["beats"][0]["text"] = std::string(16385, 'x');
  CHECK(error_of(doc) == "l.json: beats[0].text: longer than 16384 bytes (16385)");
  doc = minimal_lesson();
  for (int k = 0; k < 200; ++k) doc["beats"].push_back(doc["beats"][0]);
  CHECK(error_of(doc) == "l.json: beats: 201 beats; a lesson has at most 200");
  doc = minimal_lesson();
  for (int k = 0; k < 17; ++k) {
    json beat = doc["beats"][0];
    beat["overrides"] = json::object({{"density.h0", 0.12 + 0.01 * k}});
    doc["beats"].push_back(beat);
  }
  CHECK(error_of(doc).find("l.json: beats[17].overrides: more than 16 different sets of beat overrides") == 0);
}

TEST_CASE("every shipped lesson parses and reaches every beat", "[lesson]") {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(HYMESH_SOURCE_DIR) + "/lessons")) {
    if (e.path().extension() != ".json") continue;
    INFO(e.path().string());
    Lesson l = read_lesson_file(e.path().string());
    CHECK(l.beats.size() >= 3);
    CHECK(l.beats.size() <= 6);
    CHECK_NOTHROW(resolve_beat_steps(l));
    ++count;
  }
  CHECK(count == 10);
}

TEST_CASE("every beat's camera holds its current operation, large enough to see", "[lesson][camera]") {
  // The beat's figure must show what its text speaks of: the focus of the Scene (the point placed,
  // the column mapped, the front edge and its candidates, the cavity, the segment recovered) lies
  // inside the camera box, and, unless it is a single point, fills a fair part of it.
  int framed = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(HYMESH_SOURCE_DIR) + "/lessons")) {
    if (e.path().extension() != ".json") continue;
    const Lesson lesson = read_lesson_file(e.path().string());
    const std::vector<std::uint64_t> steps = resolve_beat_steps(lesson);
    for (std::size_t k = 0; k < lesson.beats.size(); ++k) {
      const LessonBeat& beat = lesson.beats[k];
      INFO(e.path().filename().string() << " beat " << k + 1 << " '" << beat.title << "'");
      Pipeline p(beat.domain);
      p.seek(steps[k]);
      const Scene scene = beat_scene(p, beat);
      const std::optional<BBox> view = beat_view(beat, scene);
      if (!view || scene.focus.empty()) continue;
      ++framed;
      CHECK(view->contains(scene.focus.lo));
      CHECK(view->contains(scene.focus.hi));
      const double focus_side = std::max(scene.focus.size().x, scene.focus.size().y);
      const double view_side = std::max(view->size().x, view->size().y);
      if (focus_side > 0.05 * scene.bounds().diagonal()) CHECK(focus_side >= view_side / 8);
    }
  }
  CHECK(framed >= 6);  // 8 beats of the shipped lessons: the test is not vacuous
}

TEST_CASE("a beat with no camera follows its operation; at a stage's end or with \"all\" it shows everything", "[lesson][camera]") {
  Scene scene;
  scene.points.push_back({{0, 0}, Role::Sample});
  scene.points.push_back({{100, 0}, Role::Sample});
  scene.focus.add({10, 0});
  scene.focus.add({12, 1});
  LessonBeat beat;
  beat.at.step = 5;
  const auto follow = beat_view(beat, scene);
  REQUIRE(follow);
  CHECK(follow->contains({10, 0}));
  CHECK(follow->contains({12, 1}));
  CHECK(follow->size().x == Approx(6));  // three times the focus's larger side, centred on it
  beat.at.end = true;
  CHECK(!beat_view(beat, scene));
  beat.at.end = false;
  beat.view_all = true;
  CHECK(!beat_view(beat, scene));
  beat.view_all = false;
  scene.focus = BBox{};
  CHECK(!beat_view(beat, scene));  // nothing going on: the whole scene
  scene.focus.add({50, 0});        // a single point: 1.5 % of the scene's diagonal round it
  CHECK(beat_view(beat, scene)->size().x == Approx(kFollowMinimumFraction * 100));
}

TEST_CASE("lesson 9 beat 4 'What the histograms say' shows the quality histogram, not the mesh", "[lesson]") {
  const Lesson lesson = read_lesson_file(std::string(HYMESH_SOURCE_DIR) + "/lessons/09-smoothing-and-quality.json");
  REQUIRE(lesson.beats.size() >= 4);
  const LessonBeat& beat = lesson.beats[3];
  REQUIRE(beat.title == "What the histograms say");
  REQUIRE(beat.histogram != nullptr);
  CHECK(std::string(beat.histogram->name) == "min-angle");
  const std::vector<std::uint64_t> steps = resolve_beat_steps(lesson);
  Pipeline p(beat.domain);
  p.seek(steps[3]);
  const Scene scene = beat_scene(p, beat);
  auto has = [&](Role r) {
    return std::any_of(scene.quads.begin(), scene.quads.end(), [&](const SceneQuad& q) { return q.role == r; }) ||
           std::any_of(scene.segments.begin(), scene.segments.end(), [&](const SceneSegment& s) { return s.role == r; });
  };
  CHECK(has(Role::Axis));
  CHECK((has(Role::QualityGood) || has(Role::Bar)));  // min-angle bars are in the --quality colours
  CHECK(scene.triangles.empty());                     // no mesh element
  CHECK_FALSE(scene.labels.empty());                  // the chart's text, kept: its labels are on
  CHECK(scene.title.find("Triangle minimum angle") != std::string::npos);
  // The chart's own view, laid out for the size asked.
  const std::optional<BBox> view = beat_view(beat, scene, 800, 600);
  REQUIRE(view);
  CHECK(view->lo == Vec2{40, 30});
  CHECK(view->hi == Vec2{760, 570});
}

TEST_CASE("a beat's figure is mesh, histogram or histogram:NAME", "[lesson]") {
  json doc = minimal_lesson();
  doc["beats"][0]["figure"] = "histogram:jacobian";
  const Lesson l = parse_lesson(doc, "l.json", kDomains);
  REQUIRE(l.beats[0].histogram);
  CHECK(std::string(l.beats[0].histogram->name) == "jacobian");
  CHECK(l.beats[0].labels);
  doc["beats"][0]["figure"] = "mesh";
  CHECK(parse_lesson(doc, "l.json", kDomains).beats[0].histogram == nullptr);
  doc["beats"][0]["figure"] = "pie";
  CHECK_THAT(error_of(doc), Catch::StartsWith("l.json: beats[0].figure: expected \"mesh\", \"histogram\""));
  doc["beats"][0]["figure"] = "histogram:angles";
  CHECK_THAT(error_of(doc), Catch::Contains("got 'histogram:angles'"));
}

TEST_CASE("lesson 4 beat 5 shows both column correspondences on one trailing edge, and their quality", "[lesson]") {
  const Lesson lesson = read_lesson_file(std::string(HYMESH_SOURCE_DIR) + "/lessons/04-the-h-mapping.json");
  REQUIRE(lesson.beats.size() >= 5);
  const LessonBeat& beat = lesson.beats[4];
  REQUIRE(beat.title == "The correspondence decides the quality");
  CHECK(beat.text.find("chord-length correspondence") != std::string::npos);
  CHECK(beat.text.find("columns normal to the wall") != std::string::npos);
  REQUIRE(beat.compare_domain != nullptr);
  REQUIRE(beat.domain->zones.size() == 1);
  CHECK(beat.domain->zones[0].columns == "chord");
  CHECK(beat.compare_domain->zones[0].columns == "normal");
  const std::vector<std::uint64_t> steps = resolve_beat_steps(lesson);
  Pipeline a(beat.domain);
  a.run_to_end();
  a.seek(steps[4]);
  Pipeline b(beat.compare_domain, beat_compare_options(beat, PipelineOptions{}));
  b.run_to_end();
  b.seek(compare_step(beat.at, b, "beat 5"));
  // The point of the beat: the chord map shears at the trailing edge, the normal columns do not.
  const RingZone& chord = a.state().get<StructuredState>().rings.at(0);
  const RingZone& normal = b.state().get<StructuredState>().rings.at(0);
  CHECK(chord.quality.scaled_jacobian.min < 0.3);
  CHECK(normal.quality.scaled_jacobian.min > 0.9);
  CHECK(chord.grid.cell_counts().triangles == 0);
  CHECK(normal.grid.cell_counts().triangles > 0);  // the fan at the trailing edge
  // Its figure: both panels, each labelled with its correspondence, the fan's triangles drawn.
  const Scene scene = beat_compare_scene(a, b, beat);
  const std::string text = to_text(scene);
  CHECK(text.find("zones[0].columns=chord") != std::string::npos);
  CHECK(text.find("zones[0].columns=normal") != std::string::npos);
  REQUIRE(scene.insets.size() >= 2);  // the two panels
  CHECK(scene.insets[0].content.triangles.empty());
  CHECK_FALSE(scene.insets[0].content.quads.empty());
  CHECK_FALSE(scene.insets[1].content.triangles.empty());
  CHECK_FALSE(scene.insets[1].content.quads.empty());
}
