// The Stage base class: the set-up/advance dispatch and the narration of a failed step.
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

}  // namespace hymesh
