// Pipeline: stage order, global step counter, checkpoints for seek/back (see pipeline.hpp).
// Checkpoints are copies of the PipelineState taken every checkpoint_interval_ steps; while more
// than kMaxCheckpoints exist or their memory exceeds checkpoint_budget() (a share of the largest
// live state), the one whose neighbours are closest is dropped (step 0 always stays) and the
// interval grows to the kept ones' mean spacing, so memory stays bounded on long runs while
// seeking replays at most the longest gap between two checkpoints. That memory is what they do not share: a checkpoint
// is a copy of the state whose stage states are shared copy-on-write (StageStateBox), so each
// stores only the stage states that changed after it was taken (within a stage, the working
// stage's own), and the finished stages' states exist once however many checkpoints there are. In batch mode (options.narrate == false, nobody steps back) only the
// step-0 checkpoint is kept: later copies of the state would only cost memory and time.
#include "stages/pipeline.hpp"
#include "mesh/hybrid_mesh.hpp"
#include "stages/sample_boundary.hpp"
#include "mesh/quality.hpp"
#include <algorithm>
#include <stdexcept>

namespace hymesh {

namespace {
constexpr std::size_t kMaxCheckpoints = 64;
// The checkpoints may hold this share of the largest live state's memory beyond the live state
// (at least the floor).
constexpr double kCheckpointShareOfState = 1.5;
constexpr std::size_t kCheckpointFloorBytes = std::size_t{4} << 20;
}  // namespace

const std::vector<std::string>& Pipeline::stage_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const StageFactory& make : default_stage_registry()) n.emplace_back(make(PipelineOptions{})->name());
    return n;
  }();
  return names;
}

Pipeline::Pipeline(std::shared_ptr<const Domain> domain, PipelineOptions options)
    : Pipeline(std::move(domain), options, default_stage_registry()) {}

Pipeline::Pipeline(std::shared_ptr<const Domain> domain, PipelineOptions options,
                   const std::vector<StageFactory>& registry) {
  state_.domain = std::move(domain);
  state_.options = options;
  for (const StageFactory& make : registry) {
    stages_.push_back(make(options));
    state_.stages.push_back({std::string(stages_.back()->name()), std::string(stages_.back()->title())});
    state_.stage_states.push_back(stages_.back()->initial_state());
  }
  enter_stage(0);
  maybe_checkpoint();
}

void Pipeline::enter_stage(int index) {
  for (state_.stage = index; state_.stage < int(stages_.size()); ++state_.stage) {
    StageInfo& info = state_.stages[size_t(state_.stage)];
    info.started = true;
    info.first_step = state_.step;
    if (stages_[size_t(state_.stage)]->applies(state_)) return;
    info.finished = true;  // nothing to do (e.g. no structured zone): the last drawing stays
  }
}

bool Pipeline::step() {
  leave_sub_step();
  if (finished()) return false;
  const Stage& stage = *stages_[size_t(state_.stage)];
  state_.events.clear();
  narration_.reset();
  stage.step(state_);
  ++state_.step;
  state_.last_step_stage = state_.stage;
  StageInfo& info = state_.stages[size_t(state_.stage)];
  ++info.steps;
  if (!failed() && stage.done(state_)) {
    info.finished = true;
    enter_stage(state_.stage + 1);
  }
  maybe_checkpoint();
  return true;
}

const std::string& Pipeline::narration() const {
  if (!narration_) {
    const int s = state_.last_step_stage;
    narration_ = s >= 0 ? stages_[size_t(s)]->narration(state_) : std::string();
  }
  return *narration_;
}

std::uint64_t Pipeline::run_to_end() {
  std::uint64_t start = state_.step;
  while (step()) {}
  return state_.step - start;
}

static int stage_position(const std::vector<StageInfo>& stages, const std::string& name) {
  auto it = std::find_if(stages.begin(), stages.end(), [&](const StageInfo& s) { return s.name == name; });
  if (it == stages.end()) throw std::invalid_argument("unknown stage '" + name + "'");
  return int(it - stages.begin());
}

// Stages with nothing to do are skipped, so "until that stage" means "until the current stage
// is that one or a later one".
void Pipeline::run_to_stage(const std::string& name) {
  int target = stage_position(state_.stages, name);
  while (!finished() && state_.stage < target) step();
}

void Pipeline::run_to_stage_end(const std::string& name) {
  int target = stage_position(state_.stages, name);
  while (!finished() && state_.stage <= target) step();
}

std::size_t Pipeline::checkpoint_bytes() const {
  std::vector<const void*> seen;
  for (const StageStateBox& b : state_.stage_states) seen.push_back(b.identity());
  std::size_t bytes = 0;
  for (const Checkpoint& c : checkpoints_) {
    bytes += c.own_bytes;
    for (size_t k = 0; k < c.state.stage_states.size(); ++k) {
      const void* id = c.state.stage_states[k].identity();
      if (std::find(seen.begin(), seen.end(), id) != seen.end()) continue;
      seen.push_back(id);
      bytes += c.box_bytes[k];
    }
  }
  return bytes;
}

std::size_t Pipeline::checkpoint_budget() const {
  return std::max(kCheckpointFloorBytes, std::size_t(kCheckpointShareOfState * double(peak_state_bytes_)));
}

void Pipeline::maybe_checkpoint() {
  if (!state_.options.narrate && !checkpoints_.empty()) return;  // batch mode: step 0 only
  if (checkpoints_.empty() || state_.step >= checkpoints_.back().state.step + checkpoint_interval_) {
    Checkpoint c{state_, {}, sizeof(PipelineState) + heap_bytes(state_.events) + heap_bytes(state_.stages)};
    for (const StageStateBox& b : state_.stage_states) c.box_bytes.push_back(b.bytes());
    checkpoints_.push_back(std::move(c));
  } else if (!finished()) {
    return;  // at the end, the checkpoints are held to the budget once more (the live state changed)
  }
  peak_state_bytes_ = std::max(peak_state_bytes_, estimated_bytes(state_));
  const std::size_t budget = checkpoint_budget();
  // Too many, or too much memory: drop, one at a time, the checkpoint whose neighbours are
  // closest (the one whose loss lengthens the longest replay least), never step 0's; the newest
  // only when it is the one other left.
  bool thinned = false;
  while (checkpoints_.size() > 1 && (checkpoints_.size() > kMaxCheckpoints || checkpoint_bytes() > budget)) {
    std::size_t drop = checkpoints_.size() - 1;
    std::uint64_t closest = ~std::uint64_t{0};
    for (std::size_t k = 1; k + 1 < checkpoints_.size(); ++k) {
      const std::uint64_t gap = checkpoints_[k + 1].state.step - checkpoints_[k - 1].state.step;
      if (gap < closest) closest = gap, drop = k;
    }
    checkpoints_.erase(checkpoints_.begin() + std::ptrdiff_t(drop));
    thinned = true;
  }
  // The next checkpoints as far apart as the kept ones are on average, so that checkpoints are
  // not taken (and their states copied) only to be dropped at once.
  if (thinned && checkpoints_.size() > 1)
    checkpoint_interval_ = std::max(checkpoint_interval_, (checkpoints_.back().state.step - checkpoints_.front().state.step) /
                                                              std::uint64_t(checkpoints_.size() - 1));
}

void Pipeline::seek(std::uint64_t n) {
  leave_sub_step();
  // The latest checkpoint at or before n; restored when going back, or when it lies ahead of the
  // current step (a forward jump need not replay what a checkpoint already holds).
  const PipelineState* best = nullptr;
  for (const Checkpoint& c : checkpoints_)
    if (c.state.step <= n) best = &c.state;
  if (best && (n < state_.step || best->step > state_.step)) {
    state_ = *best;
    narration_.reset();
  }
  std::uint64_t from = state_.step;
  while (state_.step < n && step()) {}
  last_seek_replayed_ = state_.step - from;
}

void Pipeline::back(std::uint64_t k) {
  if (k == 0) return;
  if (sub_) {
    leave_sub_step();
    if (--k == 0) return;
  }
  seek(state_.step >= k ? state_.step - k : 0);
}

// The next step taken on a copy of the state (as set_up_preview does): the stage decides exactly
// as the real step will, so the sub-steps shown are those of the step that will be taken.
std::size_t Pipeline::look_ahead() {
  ahead_.reset();
  if (finished()) return 0;
  auto copy = std::make_shared<PipelineState>(state_);
  copy->events.clear();
  const Stage& stage = *stages_[size_t(state_.stage)];
  stage.step(*copy);
  ++copy->step;
  copy->last_step_stage = state_.stage;
  const std::size_t count = copy->error.empty() ? std::max<std::size_t>(1, stage.sub_step_count(*copy)) : 1;
  ahead_ = std::move(copy);
  return count;
}

bool Pipeline::sub_step_forward() {
  if (!sub_) {
    if (finished()) return false;
    const std::size_t count = look_ahead();
    if (count <= 1) return step();
    sub_ = 1, sub_count_ = count;
    return true;
  }
  if (++sub_ >= sub_count_) step();  // the last sub-step is the step itself
  return true;
}

bool Pipeline::sub_step_back() {
  if (sub_ > 1) {
    --sub_;
    return true;
  }
  if (sub_ == 1) {
    leave_sub_step();
    return true;
  }
  if (state_.step == 0) return false;
  seek(state_.step - 1);
  const std::size_t count = look_ahead();
  if (count > 1) sub_ = count - 1, sub_count_ = count;
  else leave_sub_step();
  return true;
}

std::size_t Pipeline::seek_sub_step(std::uint64_t n, std::size_t k) {
  if (k == 0 || n == 0) {
    seek(n);
    return 0;
  }
  seek(n - 1);
  if (state_.step != n - 1) return 0;  // n is past the end
  const std::size_t count = look_ahead();
  if (k < count) sub_ = k, sub_count_ = count;
  else step();
  return count;
}

std::string Pipeline::sub_step_narration() const {
  if (!sub_) return narration();
  return stages_[size_t(ahead_->last_step_stage)]->sub_step_narration(*ahead_, sub_);
}

// A stage that has not taken a step yet has nothing of its own to show: the last stage that did
// is drawn instead (the title then says which state this is), unless the drawing is asked for at
// the stage's start (DrawOptions::stage_start).
int Pipeline::drawn_stage_index() const {
  const int last = std::min(state_.stage, int(stages_.size()) - 1);
  for (int k = last; k >= 0; --k)
    if (state_.stages[size_t(k)].steps > 0) return k;
  return std::max(last, 0);
}

const Stage* Pipeline::drawn_stage() const {
  return stages_.empty() ? nullptr : stages_[size_t(drawn_stage_index())].get();
}

bool Pipeline::at_stage_start() const {
  return !finished() && state_.stages[size_t(state_.stage)].steps == 0;
}

// The current stage's set-up step run on a copy of the state: what that stage shows at its start.
// Nothing when the set-up fails (the real step will say why) or throws.
std::optional<PipelineState> Pipeline::set_up_preview(const DrawOptions& options) const {
  if (!options.stage_start || !at_stage_start()) return std::nullopt;
  try {
    PipelineState copy = state_;
    copy.events.clear();
    stages_[size_t(state_.stage)]->step(copy);
    if (!copy.error.empty()) return std::nullopt;
    return copy;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string Pipeline::caption(const DrawOptions& options) const {
  if (failed()) {
    const int k = std::min(state_.stage, int(stages_.size()) - 1);
    return narrate("{}: stopped at step {}", stages_[size_t(k)]->title(), state_.step);
  }
  if (sub_)
    return narrate("{}: step {}, sub-step {} of {}", stages_[size_t(ahead_->last_step_stage)]->title(), shown_step(), sub_,
                   sub_count_);
  const Stage* s = options.stage_start && at_stage_start() ? current_stage() : drawn_stage();
  if (!s) return narrate("step {}", state_.step);
  if (state_.stage >= int(stages_.size())) return narrate("{}: step {}, the final mesh", s->title(), state_.step);
  return narrate("{}: step {}", s->title(), state_.step);
}

Scene Pipeline::draw(const DrawOptions& options) const {
  SceneBuilder b;
  // Asked at a stage's start, the stage itself draws the state as its set-up leaves it (the set-up
  // only prepares: it orders the points, makes the empty triangulation, gathers the mesh, ...).
  const std::optional<PipelineState> preview = sub_ ? std::nullopt : set_up_preview(options);
  const PipelineState& shown = preview ? *preview : state_;
  const Stage* s = sub_ ? stages_[size_t(ahead_->last_step_stage)].get() : preview ? current_stage() : drawn_stage();
  if (s) {
    if (sub_) s->draw_sub_step(state_, *ahead_, sub_, b);
    else s->draw(shown, b);
    if (options.labels)
      if (const auto* sample = shown.find<SampleState>())
        for (const LoopSamples& loop : sample->loops)
          for (size_t i = 0; i < loop.points.size(); ++i) b.label(loop.points[i], std::to_string(i));
    if (sub_) b.title(caption(options));
    else b.title(narrate("{}: step {}", s->title(), state_.step));  // caption() without its suffixes
  }
  Scene scene = std::move(b).build();
  if (options.quality) {
    for (SceneTriangle& t : scene.triangles) {
      if (t.role != Role::Triangle) continue;
      double a = triangle_quality(t.v[0], t.v[1], t.v[2]).min_angle_deg;
      t.role = a >= kGoodMinAngleDeg ? Role::QualityGood : a >= kFairMinAngleDeg ? Role::QualityFair : Role::QualityPoor;
    }
    for (SceneQuad& q : scene.quads) {
      if (q.role != Role::Quad) continue;
      double j = quad_quality(q.v[0], q.v[1], q.v[2], q.v[3], 1).scaled_jacobian;
      q.role = j >= kGoodScaledJacobian ? Role::QualityGood : j >= kFairScaledJacobian ? Role::QualityFair : Role::QualityPoor;
    }
    scene.title += narrate(" (quality: green >= {} deg / {}, yellow >= {} deg / {}, red below)", kGoodMinAngleDeg,
                           kGoodScaledJacobian, kFairMinAngleDeg, kFairScaledJacobian);
  }
  return scene;
}

std::string fingerprint(const PipelineState& s) {
  StateHasher h;
  h.put(s.step), h.put(s.stage), h.put(s.last_step_stage);
  for (const StageInfo& i : s.stages) h.put(i.first_step), h.put(i.steps), h.put(int(i.started) + 2 * int(i.finished));
  for (const StageStateBox& b : s.stage_states) {
    h.tag('|');
    b.fingerprint(h);
  }
  h.put(s.warnings);
  h.put(s.error);
  h.put(int(s.internal_error));
  return h.take();
}

std::size_t estimated_bytes(const PipelineState& s) {
  std::size_t bytes = sizeof(PipelineState) + heap_bytes(s.events) + heap_bytes(s.stages);
  for (const StageStateBox& b : s.stage_states) bytes += b.bytes();
  return bytes;
}

}  // namespace hymesh
