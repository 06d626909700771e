// The Pipeline runs the stages in order over one PipelineState and keeps a global step counter
// (see README "Architecture: stages"). It supports step, run to the end, run to a stage, seek(n)
// and back(k). Seeking backwards restores the nearest checkpoint (a copy of the state and of the
// current stage) and replays from there, so it costs at most one checkpoint interval of steps.
// Determinism is a contract: any path to step n gives a bit-identical state.
#pragma once
#include "stages/stage.hpp"
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace hymesh {

struct StageInfo {
  std::string name, title;
  std::uint64_t first_step = 0;  // global index of its first step (valid once it has started)
  std::uint64_t steps = 0;       // steps taken so far in it
  bool started = false, finished = false;
};

class Pipeline {
 public:
  Pipeline(std::shared_ptr<const Domain> domain, PipelineOptions options = {});
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  // Names of the stages, in order.
  static const std::vector<std::string>& stage_names();

  bool finished() const { return current_ == nullptr; }
  // A stage stopped with an error (state().error says why); finished() is then true as well.
  bool failed() const { return !state_.error.empty(); }
  std::uint64_t step_count() const { return step_; }
  bool step();                       // one step; false when already finished
  std::uint64_t run_to_end();        // returns steps taken
  void run_to_stage(const std::string& name);      // until that stage is current (or finished)
  void run_to_stage_end(const std::string& name);  // until that stage has finished
  void seek(std::uint64_t n);        // to global step n (or the end, when n is past it)
  void back(std::uint64_t k = 1) { seek(step_ >= k ? step_ - k : 0); }

  const PipelineState& state() const { return state_; }
  const Stage* current_stage() const { return current_.get(); }
  int current_stage_index() const { return stage_index_; }
  const std::vector<StageInfo>& stages() const { return info_; }
  const std::string& narration() const { return narration_; }  // of the last step
  // The Scene of the current state: the current stage's drawing, or the last stage's at the end.
  // With labels, every boundary point is labelled with its index in its loop.
  // With quality, the elements are coloured by their quality: triangles by their smallest angle
  // (>= 30, 20..30, < 20 degrees), quads by their scaled Jacobian (>= 0.7, 0.4..0.7, < 0.4).
  struct DrawOptions {
    bool labels = false;
    bool quality = false;
  };
  Scene draw(const DrawOptions& options) const;
  Scene draw() const { return draw(DrawOptions{}); }

  std::size_t checkpoint_count() const { return checkpoints_.size(); }
  // Steps the last seek() (or back()) had to execute after restoring a checkpoint.
  std::uint64_t last_seek_replayed() const { return last_seek_replayed_; }

 private:
  struct Checkpoint {
    std::uint64_t step;
    int stage_index;
    PipelineState state;
    std::unique_ptr<Stage> stage;
    std::unique_ptr<Stage> last_finished;
    std::vector<StageInfo> info;
    std::string narration;
  };
  void enter_stage(int index);  // constructs stages from index on, skipping ones with no steps
  void maybe_checkpoint();
  void restore(const Checkpoint& c);

  PipelineState state_;
  std::unique_ptr<Stage> current_;
  std::unique_ptr<Stage> last_finished_;  // kept to draw the final state
  int stage_index_ = 0;
  std::uint64_t step_ = 0;
  std::vector<StageInfo> info_;
  std::string narration_;
  std::vector<Checkpoint> checkpoints_;
  std::uint64_t checkpoint_interval_ = 256;
  std::uint64_t last_seek_replayed_ = 0;
};

}  // namespace hymesh
