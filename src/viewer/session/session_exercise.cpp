// The exercise part of the viewer's session (see session.hpp): asking the next step of a kind,
// the guesses from clicks, the reveal with its score, the session's list of scores and its CSV.
// The truth, the picking, the scores and the drawings are the core's (stages/exercise.hpp); this
// file only keeps the state and moves the pipeline. No paper equation: presentation only.
#include "viewer/session/session.hpp"
#include "io/atomic_file.hpp"

namespace hymesh::viewer {

bool Session::start_exercise(ExerciseKind kind) {
  end_exercise();
  if (!pipeline_) {
    status_ = "exercise: no domain loaded";
    return false;
  }
  const LessonBeat* beat = lesson_ && step() == beat_step() ? &lesson_->beats[size_t(beat_)] : nullptr;
  const bool beat_asks = beat && beat->exercise == kind;
  std::optional<ExerciseTruth> truth = next_step_truth(*pipeline_, kind);
  if (!truth && !beat_asks) {
    if (std::optional<std::uint64_t> q = find_next_question(*pipeline_, kind)) {
      seek(*q);
      truth = next_step_truth(*pipeline_, kind);
    }
  }
  if (!truth) {
    status_ = std::string("exercise ") + exercise_kind_name(kind) + ": no such step ahead of step " + std::to_string(step());
    changed();
    return false;
  }
  exercise_ = Exercise{};
  exercise_->truth = std::move(*truth);
  exercise_->beat = beat_asks ? beat_ + 1 : 0;
  exercise_serial_ = pipeline_serial_;
  playing_ = false;
  status_ = std::string("exercise ") + exercise_kind_name(kind) + ": " + exercise_prompt(kind);
  changed();
  return true;
}

const Session::Exercise* Session::exercise() const {
  return exercise_ && exercise_serial_ == pipeline_serial_ && pipeline_ ? &*exercise_ : nullptr;
}

bool Session::exercise_asking() const {
  const Exercise* e = exercise();
  return e && !e->revealed && step() == e->truth.question_step;
}

bool Session::exercise_click(Vec2 world, double pick_distance) {
  if (!exercise_asking()) return false;
  if (!apply_click(pipeline_->state(), exercise_->truth.kind, world, pick_distance, exercise_->guess)) return false;
  changed();
  return true;
}

bool Session::reveal_exercise() {
  if (!exercise_asking()) return false;
  Exercise& e = *exercise_;
  e.result = score_exercise(e.truth, e.guess);
  e.revealed = true;
  seek(e.truth.question_step + 1);
  ExerciseRecord r;
  if (e.beat > 0) r.lesson = lesson_->file, r.beat = e.beat;
  r.kind = e.truth.kind;
  r.step = e.truth.question_step + 1;
  r.score = e.result.score;
  r.details = e.result.details;
  scores_.push_back(std::move(r));
  status_ = narrate("exercise {}: score {:.3f} ({})", exercise_kind_name(e.truth.kind), e.result.score, e.result.details);
  changed();
  return true;
}

void Session::end_exercise() {
  if (!exercise_) return;
  exercise_.reset();
  changed();
}

bool Session::export_scores(const std::string& path) {
  try {
    write_file_atomically(path, exercise_scores_csv(scores_));
    status_ = "wrote " + path + " (" + std::to_string(scores_.size()) + (scores_.size() == 1 ? " score)" : " scores)");
    return true;
  } catch (const std::exception& e) {
    status_ = std::string("export failed: ") + e.what();
    return false;
  }
}

Scene Session::with_exercise(Scene drawn) const {
  const Exercise* e = exercise();
  if (!e) return drawn;
  if (!e->revealed && step() == e->truth.question_step) return exercise_question_scene(std::move(drawn), e->truth, &e->guess);
  if (e->revealed && step() == e->truth.question_step + 1)
    return exercise_answer_scene(std::move(drawn), e->truth, &e->guess, &e->result);
  return drawn;
}

}  // namespace hymesh::viewer
