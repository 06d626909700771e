// The Pipeline runs the stages of a registry in order over one PipelineState (README "The
// pipeline"): step, run to the end, run to a stage, seek(n) and back(k). Seeking backwards
// restores the nearest checkpoint (a copy of the PipelineState, nothing else; its stage states are
// shared copy-on-write, so a checkpoint stores only what changed since the one before) and
// replays from there, so it costs at most one checkpoint interval of steps. Determinism is a contract: any
// path to step n gives a bit-identical state.
#pragma once
#include "stages/stage.hpp"
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hymesh {

// Makes a stage from the options (its configuration). The registry is the list of them, in order.
using StageFactory = std::function<std::unique_ptr<Stage>(const PipelineOptions&)>;
// sample, structured, front, delaunay, recover, smooth (stages/registry.cpp).
const std::vector<StageFactory>& default_stage_registry();

class Pipeline {
 public:
  Pipeline(std::shared_ptr<const Domain> domain, PipelineOptions options = {});
  Pipeline(std::shared_ptr<const Domain> domain, PipelineOptions options, const std::vector<StageFactory>& registry);
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  // Names of the default registry's stages, in order.
  static const std::vector<std::string>& stage_names();

  // At the end, or stopped by an error (failed()).
  bool finished() const { return state_.stage >= int(stages_.size()) || failed(); }
  // A stage stopped with an error (state().error says why); finished() is then true as well.
  bool failed() const { return !state_.error.empty(); }
  std::uint64_t step_count() const { return state_.step; }
  bool step();                       // one step; false when already finished
  std::uint64_t run_to_end();        // returns steps taken
  void run_to_stage(const std::string& name);      // until that stage is current (or finished)
  void run_to_stage_end(const std::string& name);  // until that stage has finished
  void seek(std::uint64_t n);        // to global step n (or the end, when n is past it)
  // k steps back; at a sub-step, the first of them goes to the whole step under it.
  void back(std::uint64_t k = 1);

  // Sub-steps (Stage::sub_step_count, README "Sub-steps"): position (n, k) is global step n
  // taken k sub-steps in: the state stays that of step n - 1 (step_count() is n - 1) and the
  // step n, computed on a copy, has its first k sub-steps drawn over it. The state changes only
  // at whole steps, so any path of sub-steps ends in the same state as whole steps do. Every
  // whole-step move (step, seek, back, run_to_*) leaves the sub-step first.
  // The sub-step shown (0: none, at the whole step step_count()).
  std::size_t sub_step() const { return sub_; }
  // The number of sub-steps of the step being shown in sub-steps (0 when sub_step() is 0).
  std::size_t sub_step_count() const { return sub_ ? sub_count_ : 0; }
  // The global step a sub-step belongs to: step_count() + 1 at a sub-step, else step_count().
  std::uint64_t shown_step() const { return state_.step + (sub_ ? 1 : 0); }
  // The state whose last step is the one shown: at a sub-step the step shown_step() as computed
  // ahead on a copy (its events are that step's, not the previous whole step's), else state().
  const PipelineState& shown_state() const { return sub_ ? *ahead_ : state_; }
  // One sub-step forward: into the next step's sub-steps, or to that whole step after its last
  // (a step with one sub-step is taken whole). False when already finished.
  bool sub_step_forward();
  // One sub-step back: to the previous sub-step, or from a whole step n to the last sub-step of
  // step n (or to step n - 1 when step n has none). False at step 0.
  bool sub_step_back();
  // To position (n, k): seek(n) for k == 0 (returns 0), else returns how many sub-steps step n
  // has (1: undivided, as every step in batch mode; 0: n is 0 or past the end) and, when k is
  // below that count, shows the state after step n - 1 with k sub-steps of step n; otherwise the
  // pipeline is left at whole step n (or the end).
  std::size_t seek_sub_step(std::uint64_t n, std::size_t k);
  // The narration of the sub-step shown (narration() when none is).
  std::string sub_step_narration() const;

  const PipelineState& state() const { return state_; }
  // The current stage (nullptr when finished), its index, title and progress.
  const Stage* current_stage() const { return finished() ? nullptr : stages_[size_t(state_.stage)].get(); }
  int current_stage_index() const { return state_.stage; }
  double current_progress() const { return finished() ? 1.0 : current_stage()->progress(state_); }
  const std::vector<StageInfo>& stages() const { return state_.stages; }
  // The last step's events, and its narration (formatted from them on first request).
  const std::vector<StepEvent>& events() const { return state_.events; }
  const std::string& narration() const;
  // The Scene of the current state: the current stage's drawing, or the last stage's at the end.
  // With stage_start, asked at a stage's start (the position STAGE:0: that stage current, no step
  // of it taken), the stage draws the state as its first step, the set-up, leaves it (run on a
  // copy): the set-up only prepares (orders the points, makes the empty triangulation, ...), so
  // STAGE:0 is that stage's picture of its input, alike STAGE:1, not the previous stage's last
  // picture. The same global step is also the previous stage's end (`front` is `delaunay:0`),
  // which without stage_start draws that previous stage, as every global position does.
  // With labels, every boundary point is labelled with its index in its loop.
  // With quality, the elements are coloured by their quality: triangles by their smallest angle
  // (>= 30, 20..30, < 20 degrees), quads by their scaled Jacobian (>= 0.7, 0.4..0.7, < 0.4).
  struct DrawOptions {
    bool labels = false;
    bool quality = false;
    bool stage_start = false;  // the position is STAGE:0 (is_stage_start in io/stage_position.hpp)
  };
  Scene draw(const DrawOptions& options) const;
  Scene draw() const { return draw(DrawOptions{}); }
  // What draw(options) shows, in words: the stage whose work is drawn (at a stage's start with
  // stage_start, that stage) and the global step, "Structured zones: step 155"; "..., the final
  // mesh" at the end; "...: stopped at step N" in the stage that failed. The lesson pages'
  // captions say this; the Scene's title is the same without the two suffixes.
  std::string caption(const DrawOptions& options) const;
  std::string caption() const { return caption(DrawOptions{}); }
  // The index of the stage whose work draw() and caption() show without stage_start: the current
  // stage once it has taken a step, else the last stage before it that did (the last at the end).
  int drawn_stage_index() const;

  std::size_t checkpoint_count() const { return checkpoints_.size(); }
  // The memory the checkpoints hold beyond the live state: each stage state they store counted
  // once, those the live state still shares not at all. Held to checkpoint_budget() whenever a
  // checkpoint is taken and when the run reaches its end.
  std::size_t checkpoint_bytes() const;
  // What they may hold: a share of the largest live state seen at a checkpoint (at least a floor),
  // so that stepping needs a bounded multiple of batch mode's memory.
  std::size_t checkpoint_budget() const;
  // Steps between checkpoints (doubled each time they are thinned): a seek replays fewer.
  std::uint64_t checkpoint_interval() const { return checkpoint_interval_; }
  // Steps the last seek() (or back()) had to execute after restoring a checkpoint.
  std::uint64_t last_seek_replayed() const { return last_seek_replayed_; }

 private:
  void enter_stage(int index);  // makes stage `index` current, skipping those that do not apply
  void maybe_checkpoint();
  const Stage* drawn_stage() const;
  bool at_stage_start() const;  // the current stage has taken no step yet (STAGE:0)
  std::optional<PipelineState> set_up_preview(const DrawOptions& options) const;

  std::vector<std::unique_ptr<Stage>> stages_;  // configuration only
  PipelineState state_;
  mutable std::optional<std::string> narration_;  // of state_'s last step, once asked for
  // A checkpoint, with the bytes of each of its stage states (fixed once taken: a shared state is
  // copied before it changes).
  struct Checkpoint {
    PipelineState state;
    std::vector<std::size_t> box_bytes;
    std::size_t own_bytes = 0;  // its events and bookkeeping
  };
  std::vector<Checkpoint> checkpoints_;
  std::uint64_t checkpoint_interval_ = 256;
  std::size_t peak_state_bytes_ = 0;  // the largest estimated_bytes(state_) at a checkpoint
  std::uint64_t last_seek_replayed_ = 0;
  // The sub-step shown: sub_ of sub_count_ of the step that leads from state_ to *ahead_.
  std::size_t sub_ = 0, sub_count_ = 0;
  std::shared_ptr<const PipelineState> ahead_;
  void leave_sub_step() { sub_ = sub_count_ = 0, ahead_.reset(); }
  std::size_t look_ahead();  // computes ahead_ (the next step on a copy); returns its sub-step count
};

}  // namespace hymesh
