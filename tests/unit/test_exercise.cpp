// Predict-the-next-step exercises (stages/exercise.hpp): the scores (an exact guess scores 1,
// disjoint sets 0, ...), the CSV of a session's scores, and the truth read from the next step on
// a shipped domain: the front's next point and the next cavity on square-hole; the pipeline is
// where it was afterwards; the next recovery flip on slot-plate. Lesson beats marked as
// exercises: parsed, checked against the next step, drawn as question and answer.
#include "io/input_error.hpp"
#include "io/domain_json.hpp"
#include "io/lesson.hpp"
#include "stages/delaunay_stage.hpp"
#include "stages/exercise.hpp"
#include "stages/pipeline.hpp"
#include <catch2/catch.hpp>

using namespace hymesh;
using nlohmann::json;

namespace {

const std::string kSource = HYMESH_SOURCE_DIR;

std::shared_ptr<const Domain> domain(const std::string& path) {
  return std::make_shared<Domain>(read_domain_file(kSource + "/" + path));
}

Vec2 centroid(const PickedTriangle& t) { return (1.0 / 3.0) * (t.at[0] + t.at[1] + t.at[2]); }

}  // namespace

TEST_CASE("exercise scores: a point by its distance over h, a cavity by set overlap, a flip right or wrong", "[exercise]") {
  CHECK(point_score({1, 2}, {1, 2}, 0.1) == 1.0);
  CHECK(point_score({1.05, 2}, {1, 2}, 0.1) == Approx(0.5));
  CHECK(point_score({1.1, 2}, {1, 2}, 0.1) == 0.0);
  CHECK(point_score({5, 5}, {1, 2}, 0.1) == 0.0);

  using T = std::array<int, 3>;
  CHECK(set_overlap({T{0, 1, 2}, T{1, 2, 3}}, {T{1, 2, 3}, T{0, 1, 2}}) == 1.0);
  CHECK(set_overlap({T{0, 1, 2}}, {T{3, 4, 5}}) == 0.0);
  CHECK(set_overlap({T{0, 1, 2}, T{1, 2, 3}}, {T{1, 2, 3}, T{2, 3, 4}}) == Approx(1.0 / 3.0));
  CHECK(set_overlap({}, {T{3, 4, 5}}) == 0.0);
  CHECK(set_overlap({}, {}) == 1.0);

  ExerciseTruth flip;
  flip.kind = ExerciseKind::Flip;
  flip.removed.v = {3, 7};
  flip.added.v = {2, 9};
  ExerciseGuess g;
  CHECK(score_exercise(flip, g).score == 0.0);
  CHECK(score_exercise(flip, g).details == "no guess; flipped 3-7 to 2-9");
  g.edge = PickedEdge{{3, 7}, {}};
  CHECK(score_exercise(flip, g).score == 1.0);
  CHECK(score_exercise(flip, g).details == "guessed edge 3-7, flipped 3-7 to 2-9: right");
  g.edge = PickedEdge{{3, 8}, {}};
  CHECK(score_exercise(flip, g).score == 0.0);

  ExerciseTruth cavity;
  cavity.kind = ExerciseKind::Cavity;
  cavity.cavity = {PickedTriangle{{0, 1, 2}, {}}, PickedTriangle{{1, 2, 3}, {}}};
  g = ExerciseGuess{};
  g.triangles = {PickedTriangle{{1, 2, 3}, {}}, PickedTriangle{{5, 6, 7}, {}}};
  const ExerciseResult r = score_exercise(cavity, g);
  CHECK(r.score == Approx(1.0 / 3.0));
  CHECK(r.details == "1 of the 2 cavity triangles found, 1 missed, 1 extra");
}

TEST_CASE("exercise scores as CSV: a header, one row per score, fields quoted where needed", "[exercise]") {
  std::vector<ExerciseRecord> records;
  records.push_back({"lessons/06-advancing-front.json", 6, ExerciseKind::NextPoint, 1234, 0.87654, "d = 0.01, 0.12 h"});
  records.push_back({"", 0, ExerciseKind::Flip, 99, 1, "say \"right\""});
  CHECK(exercise_scores_csv(records) ==
        "lesson,beat,kind,step,score,details\n"
        "lessons/06-advancing-front.json,6,next-point,1234,0.877,\"d = 0.01, 0.12 h\"\n"
        ",,flip,99,1.000,\"say \"\"right\"\"\"\n");
  CHECK(exercise_scores_csv({}) == "lesson,beat,kind,step,score,details\n");
}

TEST_CASE("exercise truth: the front's next point on square-hole, the pipeline sent back", "[exercise]") {
  Pipeline p(domain("lessons/domains/square-hole.json"));
  p.run_to_stage("front");
  for (int k = 0; k < 30; ++k) p.step();
  const std::uint64_t at = p.step_count();
  const std::string before = fingerprint(p.state());
  const std::optional<std::uint64_t> q = find_next_question(p, ExerciseKind::NextPoint);
  REQUIRE(q);
  CHECK(*q >= at);
  CHECK(p.step_count() == at);
  CHECK(fingerprint(p.state()) == before);
  p.seek(*q);
  const std::optional<ExerciseTruth> truth = next_step_truth(p, ExerciseKind::NextPoint);
  REQUIRE(truth);
  CHECK(p.step_count() == *q);
  CHECK(truth->question_step == *q);
  CHECK(truth->h > 0);
  // The truth is what the next step does.
  p.step();
  const auto* accepted = find_event<event::PointAccepted>(p.events());
  REQUIRE(accepted);
  CHECK(accepted->at == truth->point);
  CHECK(accepted->point == truth->point_index);
  // Guessing it exactly scores 1; half an h off scores 0.5.
  ExerciseGuess g;
  CHECK(apply_click(p.state(), ExerciseKind::NextPoint, truth->point, 0, g));
  CHECK(score_exercise(*truth, g).score == 1.0);
  g.point = truth->point + Vec2{0, 0.5 * truth->h};
  CHECK(score_exercise(*truth, g).score == Approx(0.5));
  // A step that accepts no point is no next-point question; nor is a step of another stage.
  Pipeline none(domain("lessons/domains/square-hole.json"));
  none.run_to_stage("delaunay");
  CHECK_FALSE(next_step_truth(none, ExerciseKind::NextPoint));
  CHECK_FALSE(find_next_question(none, ExerciseKind::NextPoint));
}

TEST_CASE("exercise truth: the next Bowyer-Watson cavity on square-hole, picked by clicks", "[exercise]") {
  Pipeline p(domain("lessons/domains/square-hole.json"));
  p.run_to_stage("delaunay");
  for (int k = 0; k < 200; ++k) p.step();
  const std::optional<ExerciseTruth> truth = next_step_truth(p, ExerciseKind::Cavity);
  REQUIRE(truth);
  REQUIRE(truth->cavity.size() >= 2);
  // Each cavity triangle is a triangle of the state asked about: a click at its centroid picks it.
  ExerciseGuess g;
  for (const PickedTriangle& t : truth->cavity) {
    const std::optional<PickedTriangle> picked = pick_triangle(p.state(), centroid(t));
    REQUIRE(picked);
    CHECK(picked->v == t.v);
    CHECK(apply_click(p.state(), ExerciseKind::Cavity, centroid(t), 0, g));
  }
  CHECK(score_exercise(*truth, g).score == 1.0);
  // A second click on a triangle takes it back out.
  CHECK(apply_click(p.state(), ExerciseKind::Cavity, centroid(truth->cavity[0]), 0, g));
  CHECK(g.triangles.size() == truth->cavity.size() - 1);
  CHECK(score_exercise(*truth, g).score == Approx(double(truth->cavity.size() - 1) / double(truth->cavity.size())));
  // The number of triangles is the one CavityFound reports.
  p.step();
  const auto* found = find_event<event::CavityFound>(p.events());
  REQUIRE(found);
  CHECK(found->triangles == truth->cavity.size());
  // Outside the triangulation nothing is picked.
  CHECK_FALSE(pick_triangle(p.state(), {-10, -10}));
}

TEST_CASE("lesson beats marked as exercises: parsed, checked against the next step, drawn", "[exercise][lesson]") {
  const std::string dir = kSource + "/lessons/domains";
  json doc = json::parse(R"({"title": "t", "domain": "square-hole.json",
    "beats": [{"title": "b", "at": {"stage": "front", "step": 2}, "exercise": "next-point"}]})");
  Lesson l = parse_lesson(doc, "l.json", dir);
  REQUIRE(l.beats[0].exercise == ExerciseKind::NextPoint);

  auto error_of = [&](const json& d) {
    try {
      parse_lesson(d, "l.json", dir);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  json bad = doc;
  bad["beats"][0]["exercise"] = "guess";
  CHECK(error_of(bad) == "l.json: beats[0].exercise: expected one of next-point, cavity, flip, got 'guess'");
  bad = doc;
  bad["beats"][0]["at"] = json::parse(R"({"stage": "front", "end": true})");
  CHECK(error_of(bad).find("beats[0].exercise: an exercise asks about the next step") != std::string::npos);

  Pipeline p(l.domain);
  p.seek(resolve_beat_steps(l)[0]);
  const ExerciseBeatFigures f = exercise_beat_figures(p, l, 0);
  CHECK(p.step_count() == resolve_beat_steps(l)[0]);
  CHECK(f.truth.question_step == p.step_count());
  // The question marks the edge and hides the last step's candidates; the answer shows the truth.
  auto count = [](const Scene& s, Role r) {
    std::size_t n = 0;
    for (const auto& x : s.points) n += x.role == r;
    for (const auto& x : s.segments) n += x.role == r;
    for (const auto& x : s.circles) n += x.role == r;
    return n;
  };
  CHECK(count(f.question, Role::Highlight) == 1);
  CHECK(count(f.question, Role::Answer) == 0);
  CHECK(count(f.question, Role::Candidate) == 0);
  CHECK(count(f.answer, Role::Answer) == 2);  // the point and its circle of radius h

  // A beat whose next step is of another kind names the next step that would do.
  doc["beats"][0]["exercise"] = "cavity";
  l = parse_lesson(doc, "l.json", dir);
  try {
    exercise_beat_figures(p, l, 0);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).rfind("l.json: beats[0].exercise: the step after this position", 0) == 0);
    CHECK(std::string(e.what()).find("inserts no point; the next one that does is step") != std::string::npos);
  }
}

TEST_CASE("exercise truth: the next recovery flip on slot-plate, scored by the edge picked", "[exercise]") {
  PipelineOptions o;
  o.narrate = true;
  Pipeline p(domain("lessons/domains/slot-plate.json"), o);
  const std::optional<std::uint64_t> q = find_next_question(p, ExerciseKind::Flip);
  REQUIRE(q);
  p.seek(*q);
  const std::optional<ExerciseTruth> truth = next_step_truth(p, ExerciseKind::Flip);
  REQUIRE(truth);
  CHECK(p.step_count() == *q);  // sent back where it was asked
  CHECK(truth->removed.v[0] >= 0);
  CHECK(truth->added.v[0] >= 0);
  // The edge under a click at the removed diagonal's midpoint is that edge, and scores 1.
  const Vec2 mid = 0.5 * (truth->removed.at[0] + truth->removed.at[1]);
  const std::optional<PickedEdge> picked = pick_edge(p.state(), mid, 1e-9 + 0.01 * dist(truth->removed.at[0], truth->removed.at[1]));
  REQUIRE(picked);
  ExerciseGuess right;
  right.edge = picked;
  CHECK(score_exercise(*truth, right).score == 1.0);
  // The truth matches what the step then does.
  p.step();
  const auto* flip = find_event<event::EdgeFlipped>(p.events());
  REQUIRE(flip);
  CHECK(std::minmax(flip->removed[0], flip->removed[1]) == std::minmax(truth->removed.v[0], truth->removed.v[1]));
}
