// Everything a run of the pipeline has produced and where it stands, in one copyable value: the
// domain (shared, read-only), the options, the global step counter and per-stage bookkeeping,
// one state struct per stage (its cursors, its working data and its results), the events of the
// last step, and the warnings and the error. A checkpoint of the Pipeline is a copy of this value
// and nothing else: stages hold configuration only.
//
// The stage states are kept type-erased, one per stage of the registry in its order, so that a
// stage added to the registry brings its own state struct without this file changing (README
// "Adding a stage"). A stage reads its own state and earlier stages' results with get<S>():
//   const SampleState& sample = state.get<SampleState>();
#pragma once
#include "domain/domain.hpp"
#include "stages/stage_state.hpp"
#include "stages/step_events.hpp"
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace hymesh {

struct PipelineOptions {
  bool narrate = true;  // batch mode sets false: no events are recorded, no narration is built
  int smoothing_sweeps = 5;  // Laplacian smoothing sweeps over the unstructured zone
  std::uint64_t seed = 1;    // of the randomised (BRIO) insertion order
  // bowyer-watson: incremental insertion, then boundary recovery (the standard alternative);
  // delaunay-front: Lo's Delaunay advancing-front triangulation, the paper's own (§3.2), which
  // is constrained to the zone from the start, so the recovery stage has nothing to do.
  enum class Triangulator { BowyerWatson, DelaunayFront };
  Triangulator triangulator = Triangulator::BowyerWatson;
};

// The pipeline's bookkeeping of one stage.
struct StageInfo {
  std::string name, title;
  std::uint64_t first_step = 0;  // global index of its first step (valid once it has started)
  std::uint64_t steps = 0;       // steps taken so far in it
  bool started = false, finished = false;
};

struct PipelineState {
  std::shared_ptr<const Domain> domain;
  PipelineOptions options;
  std::uint64_t step = 0;      // global steps taken
  int stage = 0;               // index of the current stage (== stage count at the end)
  int last_step_stage = -1;    // the stage that took the last step (its events are below)
  std::vector<StageInfo> stages;            // one per stage of the registry
  std::vector<StageStateBox> stage_states;  // likewise: each stage's own state
  std::vector<StepEvent> events;            // of the last step (none in batch mode)
  std::vector<std::string> warnings;        // found while running (e.g. a ring's outer loop reversed)
  std::string error;           // set by a stage that cannot go on; the pipeline stops there
  bool internal_error = false;  // the error is not the input's fault (an algorithm invariant broke)

  // The state of stage type S's state struct; throws std::logic_error when no stage of the
  // registry keeps one.
  template <class S>
  S& get() {
    for (StageStateBox& b : stage_states)
      if (S* s = b.get<S>()) return *s;
    throw std::logic_error("no stage of this pipeline keeps this state");
  }
  template <class S>
  const S& get() const {
    for (const StageStateBox& b : stage_states)
      if (const S* s = b.get<S>()) return *s;
    throw std::logic_error("no stage of this pipeline keeps this state");
  }
  template <class S>
  S* find() {
    for (StageStateBox& b : stage_states)
      if (S* s = b.get<S>()) return s;
    return nullptr;
  }
  template <class S>
  const S* find() const {
    for (const StageStateBox& b : stage_states)
      if (const S* s = b.get<S>()) return s;
    return nullptr;
  }
  // Whether stage type S's state is shared with a copy of this state (a checkpoint): a change
  // through get<S>() would copy it first.
  template <class S>
  bool shared() const {
    for (const StageStateBox& b : stage_states)
      if (b.get<S>()) return b.shared();
    return false;
  }
  // Puts `value` in place of stage type S's state, without copying the old one.
  template <class S>
  void replace(S value) {
    for (StageStateBox& b : stage_states)
      if (std::as_const(b).get<S>()) return b.replace(std::move(value));
    throw std::logic_error("no stage of this pipeline keeps this state");
  }
  bool recording() const { return options.narrate; }
  template <class E>
  void record(E&& e) {
    if (options.narrate) events.emplace_back(std::forward<E>(e));
  }
  // Stops the pipeline: the stage cannot go on.
  void fail(std::string message, bool internal = false) {
    error = std::move(message);
    internal_error = internal;
    events.emplace_back(event::Failed{error, internal});
  }
};

// Exact, byte-level fingerprint of everything produced so far (every stage state's fields,
// the counters and the error), for the determinism tests: two states with equal fingerprints
// hold bit-identical results.
std::string fingerprint(const PipelineState& s);
// The heap memory of a copy of the state (every stage state's bytes()), for the checkpoint budget.
std::size_t estimated_bytes(const PipelineState& s);

}  // namespace hymesh
