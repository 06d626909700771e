// The viewer session's exercises ("predict the next step", session_exercise.cpp), driven without
// a window: a lesson's exercise beat asks at its own step; a guess on the truth scores 1 and the
// reveal shows the answer step with the guess beside the truth; an exercise started by hand
// seeks to the next question of its kind; clicks after the reveal are not taken; the scores are
// written as CSV; a new pipeline (a parameter change) drops the exercise.
#include "stages/exercise.hpp"
#include "viewer/session/session.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace hymesh;
using hymesh::viewer::Session;
namespace fs = std::filesystem;

namespace {

const std::string kSrc = HYMESH_SOURCE_DIR;

std::size_t count_role(const Scene& s, Role r) {
  std::size_t n = 0;
  for (const auto& x : s.points) n += x.role == r;
  for (const auto& x : s.segments) n += x.role == r;
  for (const auto& x : s.triangles) n += x.role == r;
  for (const auto& x : s.circles) n += x.role == r;
  for (const auto& x : s.labels) n += x.role == r;
  return n;
}

}  // namespace

TEST_CASE("session: a lesson's exercise beat, guessed, revealed, scored and exported", "[session][exercise]") {
  Session s;
  const std::string lesson = kSrc + "/lessons/06-advancing-front.json";
  s.open_lesson(lesson);
  REQUIRE(s.error().empty());
  const int last = int(s.lesson()->beats.size()) - 1;
  REQUIRE(s.lesson()->beats[size_t(last)].exercise == ExerciseKind::NextPoint);
  s.go_to_beat(last);
  const Session::Exercise* e = s.exercise();
  REQUIRE(e);
  CHECK(e->beat == last + 1);
  CHECK(s.exercise_asking());
  CHECK(e->truth.question_step == s.beat_step());
  CHECK(count_role(s.draw(false), Role::Answer) == 0);

  CHECK(s.exercise_click(e->truth.point, 0));
  CHECK(count_role(s.draw(false), Role::Guess) == 1);
  const std::uint64_t q = s.step();
  REQUIRE(s.reveal_exercise());
  CHECK(s.step() == q + 1);
  CHECK_FALSE(s.exercise_asking());
  CHECK_FALSE(s.exercise_click({0, 0}, 0));  // the guess is final once revealed
  CHECK(e->result.score == 1.0);
  const Scene reveal = s.draw(false);
  CHECK(count_role(reveal, Role::Answer) == 2);
  CHECK(count_role(reveal, Role::Guess) == 3);  // the point, the segment to the truth, the score
  CHECK(s.summary().find("; exercise next-point revealed, score 1.000") != std::string::npos);

  // By hand: the next cavity, far ahead; the pipeline seeks to the state before it.
  REQUIRE(s.start_exercise(ExerciseKind::Cavity));
  CHECK(s.position().stage_name == "delaunay");
  CHECK(s.exercise()->beat == 0);
  CHECK(s.exercise()->truth.question_step == s.step());
  REQUIRE(s.reveal_exercise());  // no guess: 0
  CHECK(s.exercise()->result.score == 0.0);

  const fs::path csv = fs::temp_directory_path() / "hymesh-session-exercise.csv";
  REQUIRE(s.export_scores(csv.string()));
  std::ifstream in(csv);
  std::stringstream text;
  text << in.rdbuf();
  fs::remove(csv);
  CHECK(text.str() == exercise_scores_csv(s.exercise_scores()));
  std::istringstream lines(text.str());
  std::string header, row1, row2, extra;
  std::getline(lines, header), std::getline(lines, row1), std::getline(lines, row2);
  CHECK(header == "lesson,beat,kind,step,score,details");
  CHECK(row1.rfind(lesson + "," + std::to_string(last + 1) + ",next-point," + std::to_string(q + 1) + ",1.000,", 0) == 0);
  CHECK(row2.rfind(",,cavity,", 0) == 0);
  CHECK(row2.find(",0.000,\"0 of the ") != std::string::npos);  // quoted: the details hold commas
  CHECK_FALSE(std::getline(lines, extra));

  // A parameter change makes a new pipeline: the exercise is gone, the scores stay.
  REQUIRE(s.start_exercise(ExerciseKind::Cavity));
  REQUIRE(s.set_parameter("seed", "7"));
  CHECK_FALSE(s.exercise());
  CHECK(s.exercise_scores().size() == 2);
}

TEST_CASE("session: no exercise of a kind ahead leaves the state and says so", "[session][exercise]") {
  Session s;
  s.open(kSrc + "/lessons/domains/square-hole.json");
  s.run_to_stage("smooth");
  const std::uint64_t at = s.step();
  CHECK_FALSE(s.start_exercise(ExerciseKind::NextPoint));
  CHECK(s.step() == at);
  CHECK(s.status().find("no such step ahead") != std::string::npos);
  CHECK_FALSE(s.exercise());
}
