// The Stage base class: the set-up/advance dispatch, the narration of a failed step and of a
// sub-step.
#include "stages/stage.hpp"

namespace hymesh {

void Stage::step(PipelineState& state) const {
  StageCursor& c = cursor(state);
  if (!c.set_up) {
    c.set_up = true;
    set_up(state);
  } else {
    advance(state);
  }
}

std::string Stage::narration(const PipelineState& state) const {
  if (const auto* failed = find_event<event::Failed>(state.events)) return failed->message;
  if (!state.error.empty()) return state.error;
  if (state.events.empty()) return {};
  return describe(state);
}

std::string Stage::sub_step_narration(const PipelineState& after, std::size_t k) const {
  const std::size_t count = sub_step_count(after);
  if (k >= count || k == 0 || k > after.events.size()) return narration(after);
  return describe_event(after.events[k - 1]);
}

}  // namespace hymesh
