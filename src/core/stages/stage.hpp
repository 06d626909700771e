// The stage interface (README "The pipeline" and "Adding a stage"). A stage is a resumable state
// machine whose progress lives entirely in its state struct inside PipelineState: the stage
// object holds configuration only (it is made once from the PipelineOptions by its factory in
// the registry) and every member function takes the state. step() performs one atomic,
// explainable operation: the first step of every stage is its named set-up (set_up()), every
// later one an operation (advance(): one point placed, one grid node mapped, one point inserted,
// one edge flipped, ...). A step records typed events (step_events.hpp) from which narration()
// formats one line, and draw() shows the state with the last step's operation highlighted.
//
// A concrete stage derives from StageWithState<S>, S being its state struct (stage_state.hpp).
#pragma once
#include "scene/scene.hpp"
#include "stages/pipeline_state.hpp"
#include <fmt/format.h>
#include <memory>
#include <string>
#include <string_view>

namespace hymesh {

class Stage {
 public:
  virtual ~Stage() = default;
  virtual std::string_view name() const = 0;   // short id: "sample", "structured", ...
  virtual std::string_view title() const = 0;  // "Sample boundary", ...
  // A fresh state of this stage (the pipeline keeps it in PipelineState::stage_states).
  virtual StageStateBox initial_state() const = 0;
  // Whether the stage has anything to do, asked when it becomes current (the earlier stages
  // done): one that does not apply takes no step (no structured zone, no unstructured zone, ...).
  virtual bool applies(const PipelineState&) const { return true; }

  // One step: the set-up the first time, then one operation. Precondition: !done(state).
  void step(PipelineState& state) const;
  bool done(const PipelineState& state) const { return cursor(state).done; }
  virtual double progress(const PipelineState& state) const = 0;  // 0..1
  // One line on what this stage's last step did and why, formatted from state.events (the error
  // when the step failed; "" in batch mode, which records no events).
  std::string narration(const PipelineState& state) const;
  virtual void draw(const PipelineState& state, SceneBuilder& out) const = 0;

  // Sub-steps (README "Sub-steps"). The atomic unit stays the step: a step's sub-steps are its
  // recorded events (its walk, each in-circle test, each candidate tested, ...), so they exist
  // only in narrate mode and cost nothing in batch mode, and the state only ever changes by
  // whole steps, which keeps checkpoints, seek and the final mesh exactly as they were. Sub-step
  // k of a step (1 <= k < count) is the state before the step with the step's first k events
  // drawn over it; sub-step `count` is the step itself. `after` is the state the step left (its
  // events, its records), `before` the state it started from.
  // How many sub-steps the step that left `after` has: 1 (the default) when it is not divided.
  virtual std::size_t sub_step_count(const PipelineState& after) const {
    (void)after;
    return 1;
  }
  // Draws sub-step k (1 <= k < sub_step_count(after)); the default draws `before`.
  virtual void draw_sub_step(const PipelineState& before, const PipelineState& after, std::size_t k,
                             SceneBuilder& out) const {
    (void)after, (void)k;
    draw(before, out);
  }
  // One line on sub-step k (1 <= k <= sub_step_count(after)): its event, described.
  std::string sub_step_narration(const PipelineState& after, std::size_t k) const;

 protected:
  virtual void set_up(PipelineState& state) const = 0;   // the first step
  virtual void advance(PipelineState& state) const = 0;  // every later step
  // The narration of a successful step from its events (called only when there are some).
  virtual std::string describe(const PipelineState& state) const = 0;
  virtual StageCursor& cursor(PipelineState& state) const = 0;
  virtual const StageCursor& cursor(const PipelineState& state) const = 0;
};

template <class S>
class StageWithState : public Stage {
 public:
  using State = S;
  StageStateBox initial_state() const override { return StageStateBox(S{}); }

 protected:
  static S& own(PipelineState& s) { return s.get<S>(); }
  static const S& own(const PipelineState& s) { return s.get<S>(); }
  StageCursor& cursor(PipelineState& s) const override { return own(s).cursor; }
  const StageCursor& cursor(const PipelineState& s) const override { return own(s).cursor; }
};

// Formats narration (and any other message) with {fmt} specifications: narrate("{:.4g}", x).
template <class... Args>
std::string narrate(fmt::format_string<Args...> format, Args&&... args) {
  return fmt::format(format, std::forward<Args>(args)...);
}

}  // namespace hymesh
