// The session's "run until the next event", the timeline's event marks and the items of the
// current step for the inspector (session.hpp). The marks are found on a copy of the pipeline
// (same domain and options, narration on), once per pipeline and kind, bounded in steps and,
// interactive, in time, so a huge pipeline's bar is marked as far as the scan got. No paper equation.
#include "viewer/session/session.hpp"

#include <chrono>

namespace hymesh::viewer {

bool Session::run_until(const UntilTarget& target) {
  if (!pipeline_) return false;
  set_playing(false);
  const std::uint64_t from = pipeline_->step_count();
  RunUntilResult r;
  try {
    r = hymesh::run_until(*pipeline_, target);
  } catch (const std::exception& e) {
    status_ = std::string("run until failed: ") + e.what();
    return false;
  }
  if (!r.found) {
    pipeline_->seek(from);
    status_ = "no " + until_target_noun(target) + " after step " + std::to_string(from) + " (the pipeline ends at step " +
              std::to_string(r.at) + ")";
  } else {
    status_ = "next " + until_target_noun(target) + ": step " + std::to_string(r.at);
  }
  after_move(from);
  return r.found;
}

const Session::EventMarks& Session::event_marks(const UntilTarget& target) {
  if (marks_ && marks_serial_ == pipeline_serial_ && marks_->target == target) return *marks_;
  marks_serial_ = pipeline_serial_;
  marks_.emplace();
  marks_->target = target;
  if (!pipeline_) return *marks_;
  PipelineOptions options = pipeline_->state().options;
  options.narrate = true;
  Pipeline copy(pipeline_->state().domain, options);
  const double stop = scripted_ ? 0 : clock_() + kMarkScanSeconds;
  for (std::uint64_t k = 0; k < kMarkScanSteps && copy.step(); ++k) {
    if (last_step_matches(copy, target)) {
      ++marks_->count;
      if (marks_->steps.size() < kMaxMarks) marks_->steps.push_back(copy.step_count());
    }
    if (!scripted_ && (k & 255) == 0 && clock_() > stop) break;
  }
  marks_->scanned_to = copy.step_count();
  marks_->complete = copy.finished();
  marks_->stages = copy.stages();
  return *marks_;
}

std::vector<StepItem> Session::step_items() const {
  return pipeline_ ? hymesh::viewer::step_items(pipeline_->shown_state()) : std::vector<StepItem>{};
}

std::optional<StepItem> Session::pinned_step_item() const {
  if (!pinned_ || !pipeline_) return std::nullopt;
  const std::vector<StepItem> items = step_items();
  if (auto k = step_item_at(items, *pinned_, pin_tolerance_)) return items[*k];
  return std::nullopt;
}

}  // namespace hymesh::viewer
