// The reveal of a predict-the-next-step exercise (stages/exercise.hpp) as snapshots (Scene text
// and pixels): on square-hole, a guess of the front's next point a third of h off, drawn beside
// the accepted point and its circle of radius h; and a guessed cavity (two of the true triangles
// and a wrong neighbour) beside the true cavity's outline, over the step revealed.
#include "io/domain_json.hpp"
#include "scene/camera.hpp"
#include "snapshot_check.hpp"
#include "stages/exercise.hpp"
#include "stages/pipeline.hpp"
#include <catch2/catch.hpp>

using namespace hymesh;

namespace {

std::shared_ptr<const Domain> square_hole() {
  return std::make_shared<Domain>(read_domain_file(std::string(HYMESH_SOURCE_DIR) + "/lessons/domains/square-hole.json"));
}

}  // namespace

TEST_CASE("exercise reveal: the next front point, guess beside the truth", "[snapshot][exercise]") {
  Pipeline p(square_hole());
  p.run_to_stage("front");
  for (int k = 0; k < 120; ++k) p.step();
  p.seek(*find_next_question(p, ExerciseKind::NextPoint));
  const ExerciseTruth truth = *next_step_truth(p, ExerciseKind::NextPoint);
  ExerciseGuess guess;
  guess.point = truth.point + Vec2{truth.h / 3, 0};
  const ExerciseResult result = score_exercise(truth, guess);
  CHECK(result.score == Approx(2.0 / 3.0));
  p.step();
  const Scene scene = exercise_answer_scene(p.draw(), truth, &guess, &result);
  snapshot::check_snapshot("exercise-next-point-reveal", scene, 480, 360, light_palette(),
                           follow_view(scene.focus, scene.bounds()));
}

TEST_CASE("exercise reveal: a guessed cavity beside the true one", "[snapshot][exercise]") {
  Pipeline p(square_hole());
  p.run_to_stage("delaunay");
  for (int k = 0; k < 200; ++k) p.step();
  const ExerciseTruth truth = *next_step_truth(p, ExerciseKind::Cavity);
  REQUIRE(truth.cavity.size() >= 3);
  ExerciseGuess guess;
  guess.triangles = {truth.cavity[0], truth.cavity[1]};
  // A wrong one: a triangle beside the cavity, across an edge of its first triangle.
  const PickedTriangle& t = truth.cavity[0];
  const Vec2 c = (1.0 / 3.0) * (t.at[0] + t.at[1] + t.at[2]);
  for (double f : {0.2, 0.4, 0.6})
    for (int e = 0; e < 3 && guess.triangles.size() < 3; ++e) {
      const Vec2 m = 0.5 * (t.at[size_t(e)] + t.at[size_t((e + 1) % 3)]);
      const Vec2 out = m + f * (m - c);
      if (auto picked = pick_triangle(p.state(), out)) {
        bool in_cavity = false;
        for (const PickedTriangle& x : truth.cavity) in_cavity |= x.v == picked->v;
        if (!in_cavity) guess.triangles.push_back(*picked);
      }
    }
  REQUIRE(guess.triangles.size() == 3);
  const ExerciseResult result = score_exercise(truth, guess);
  CHECK(result.score == Approx(2.0 / double(truth.cavity.size() + 1)));
  const Scene question = exercise_question_scene(p.draw(), truth, &guess);
  p.step();
  const Scene scene = exercise_answer_scene(p.draw(), truth, &guess, &result);
  const std::optional<BBox> view = follow_view(question.focus, question.bounds());
  snapshot::check_snapshot("exercise-cavity-question", question, 480, 360, light_palette(), view);
  snapshot::check_snapshot("exercise-cavity-reveal", scene, 480, 360, light_palette(), view);
}
