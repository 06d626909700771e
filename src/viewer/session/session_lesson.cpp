// The lesson part of the viewer's session (see session.hpp): opening a lesson with its domain,
// resolving its beats' stage-relative positions to global steps (one full run per set of beat
// overrides, each beat in the domain variant it shows), going to a beat (switching the pipeline
// to the beat's variant) and the beat's Scene and camera as `hymesh lesson` draws them.
// No paper equation: presentation only.
#include "viewer/session/session.hpp"
#include "sizing/element_estimate.hpp"
#include "sizing/memory_estimate.hpp"

#include <algorithm>
#include <set>

namespace hymesh::viewer {

// ---------------------------------------------------------------- lessons

void Session::open_lesson(const std::string& path) {
  try {
    Lesson lesson = read_lesson_file(path);
    // Every beat's domain (a beat's overrides give it its own) within the budgets before
    // resolve_beat_steps runs each of them to its end.
    std::set<const Domain*> checked;
    for (const LessonBeat& beat : lesson.beats)
      if (checked.insert(beat.domain.get()).second)
        enforce_run_budget(*beat.domain, kDefaultMaxElements, kSteppingBytesPerElement);
    std::vector<std::uint64_t> steps = resolve_beat_steps(lesson);
    lesson_.reset();
    beat_overrides_.clear();
    overrides_.clear();
    options_ = PipelineOptions{};
    load(lesson.domain_file, false, lesson.overrides);
    if (!pipeline_ || path_ != lesson.domain_file) return;  // load() shows why
    lesson_ = std::move(lesson);
    beat_steps_ = std::move(steps);
    status_ = "lesson " + path;
    go_to_beat(0);
  } catch (const std::exception& e) {
    error_ = error_text(e);
  }
}

void Session::resolve_beats() {
  // The beats name stage-relative positions: find their global steps for the current parameters,
  // one full run per set of beat overrides (each beat in the domain it shows).
  PipelineOptions batch = options_;
  batch.narrate = false;
  try {
    std::vector<bool> done(lesson_->beats.size(), false);
    for (size_t first = 0; first < lesson_->beats.size(); ++first) {
      if (done[first]) continue;
      const std::vector<std::string>& variant = lesson_->beats[first].overrides;
      std::unique_ptr<Pipeline> full = make_pipeline(variant, overrides_, batch, 0);
      full->run_to_end();
      for (size_t i = first; i < lesson_->beats.size(); ++i) {
        if (lesson_->beats[i].overrides != variant) continue;
        beat_steps_[i] = resolve_position(lesson_->beats[i].at, full->stages(), full->step_count(), full->failed(),
                                          lesson_->file + ": beats[" + std::to_string(i) + "].at");
        done[i] = true;
      }
    }
  } catch (const std::exception& e) {
    error_ = error_text(e);
  }
}

void Session::go_to_beat(int index) {
  if (!lesson_ || !pipeline_) return;
  beat_ = std::clamp(index, 0, int(lesson_->beats.size()) - 1);
  const LessonBeat& beat = lesson_->beats[size_t(beat_)];
  if (beat.overrides != beat_overrides_) {  // the beat shows another variant of the domain
    try {
      auto p = make_pipeline(beat.overrides, overrides_, options_, 0);
      beat_overrides_ = beat.overrides;
      pipeline_ = std::move(p);
      ++pipeline_serial_;
      parameters_ = domain_parameters(*pipeline_->state().domain);
      narration_.clear();
      select_histogram_bin(-1, -1);
    } catch (const std::exception& e) {  // the last good state stays, at its own step
      error_ = error_text(e);
      error_is_parameter_ = false;
      changed();
      return;
    }
  }
  // A compare beat compares with its own overrides; leaving it ends the comparison it began.
  if (!beat.compare.empty()) {
    std::string text;
    for (const CompareOverride& o : beat.compare) {
      if (!text.empty()) text += ' ';
      text += o.text();
    }
    if (set_compare(text)) compare_from_beat_ = true;
  } else if (compare_from_beat_) {
    set_compare("");
  }
  seek(beat_steps_[size_t(beat_)]);
  if (beat.at.sub) {  // a beat at a sub-step (STAGE:N.K)
    const std::size_t count = pipeline_->seek_sub_step(beat_steps_[size_t(beat_)], beat.at.sub);
    if (beat.at.sub >= count)
      error_ = lesson_->file + ": beats[" + std::to_string(beat_) + "].at: step " +
               std::to_string(beat_steps_[size_t(beat_)]) + " has no sub-step " + std::to_string(beat.at.sub);
  }
  playing_ = false;
  end_exercise();
  if (beat.exercise) start_exercise(*beat.exercise);  // at the beat's step (the lesson was checked)
  changed();
  if (on_beat) on_beat();
}

std::optional<BBox> Session::beat_view() const {
  if (pipeline_ && compare_) {  // the compare figure fills the canvas at one unit a pixel
    BBox b;
    b.add({0.05 * figure_w_, 0.05 * figure_h_});
    b.add({0.95 * figure_w_, 0.95 * figure_h_});
    return b;
  }
  if (!pipeline_ || !lesson_) return std::nullopt;
  return hymesh::beat_view(lesson_->beats[size_t(beat_)], beat_scene(), figure_w_, figure_h_);
}

Scene Session::beat_scene() const {
  if (!pipeline_ || !lesson_) return Scene{};
  return with_exercise(hymesh::beat_scene(*pipeline_, lesson_->beats[size_t(beat_)], figure_w_, figure_h_));
}

bool Session::at_chart_beat() const {
  if (pipeline_ && compare_) return true;
  return pipeline_ && lesson_ && lesson_->beats[size_t(beat_)].histogram && pipeline_->step_count() == beat_step();
}

}  // namespace hymesh::viewer
