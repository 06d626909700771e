// Pipeline: stage order, global step counter, checkpoints for seek/back (see pipeline.hpp).
// Checkpoints are taken every checkpoint_interval_ steps; when more than kMaxCheckpoints exist,
// every other one is dropped and the interval doubles, so memory stays bounded on long runs
// while seeking anywhere costs at most one interval of replayed steps. The same thinning runs
// while the checkpoints' estimated memory exceeds kCheckpointBudgetBytes (step 0 always stays).
// In batch mode (options.narrate == false, nobody steps back) only the step-0 checkpoint is
// kept: later copies of the state would only cost memory and time.
#include "stages/pipeline.hpp"
#include "mesh/hybrid_mesh.hpp"
#include "stages/sample_boundary.hpp"
#include "stages/structured_zones.hpp"
#include "stages/unstructured.hpp"
#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <cstring>

namespace hymesh {

namespace {

struct StageKind {
  const char* name;
  const char* title;
  std::unique_ptr<Stage> (*make)(const PipelineState&);
};

const std::vector<StageKind>& stage_kinds() {
  static const std::vector<StageKind> kinds = {
      {"sample", "Sample boundary",
       [](const PipelineState& s) -> std::unique_ptr<Stage> { return std::make_unique<SampleBoundaryStage>(s); }},
      {"structured", "Structured zones H(u,v)",
       [](const PipelineState& s) -> std::unique_ptr<Stage> { return std::make_unique<StructuredZonesStage>(s); }},
      {"front", "Advancing-front points",
       [](const PipelineState& s) -> std::unique_ptr<Stage> { return std::make_unique<FrontStage>(s); }},
      {"delaunay", "Delaunay insertion",
       [](const PipelineState& s) -> std::unique_ptr<Stage> { return std::make_unique<DelaunayStage>(s); }},
      {"recover", "Boundary recovery and hole removal",
       [](const PipelineState& s) -> std::unique_ptr<Stage> { return std::make_unique<RecoveryStage>(s); }},
      {"smooth", "Laplacian smoothing",
       [](const PipelineState& s) -> std::unique_ptr<Stage> { return std::make_unique<SmoothStage>(s); }},
  };
  return kinds;
}

constexpr std::size_t kMaxCheckpoints = 64;
constexpr std::size_t kCheckpointBudgetBytes = std::size_t{1} << 30;

template <class T>
std::size_t bytes_of(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

// The heap memory of a copy of the state, estimated from its vectors' sizes (the copy holds the
// same elements; the front's grid and heap are counted per point).
std::size_t estimated_bytes(const PipelineState& s) {
  std::size_t bytes = sizeof(PipelineState);
  for (const LoopSamples& l : s.samples)
    bytes += bytes_of(l.points) + bytes_of(l.point_curve) + bytes_of(l.point_t) + l.is_corner.size() / 8 +
             bytes_of(l.edge_curve);
  for (const RingZone& r : s.rings) {
    bytes += bytes_of(r.grid.nodes);
    for (const auto& column : r.v) bytes += bytes_of(column);
  }
  const UnstructuredZone& u = s.unstructured;
  for (const auto& loop : u.zone.loops) bytes += bytes_of(loop);
  bytes += bytes_of(u.loop_tag) + bytes_of(u.ring_node) + bytes_of(u.insert_order) + bytes_of(u.segments) +
           bytes_of(u.triangles) + bytes_of(u.points);
  // Front: point (16), grid link (4), out edge target and id (8), two heap entries (2 x 24).
  if (u.front) bytes += u.front->points().size() * (16 + 4 + 8 + 48);
  bytes += u.triangulation.points().size() * sizeof(Vec2) + u.triangulation.raw_triangles().size() * sizeof(Tri);
  return bytes;
}

}  // namespace

const std::vector<std::string>& Pipeline::stage_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const StageKind& k : stage_kinds()) n.push_back(k.name);
    return n;
  }();
  return names;
}

Pipeline::Pipeline(std::shared_ptr<const Domain> domain, PipelineOptions options) {
  state_.domain = std::move(domain);
  state_.options = options;
  for (const StageKind& k : stage_kinds()) info_.push_back({k.name, k.title});
  enter_stage(0);
  maybe_checkpoint();
}

void Pipeline::enter_stage(int index) {
  const auto& kinds = stage_kinds();
  for (stage_index_ = index; stage_index_ < int(kinds.size()); ++stage_index_) {
    current_ = kinds[size_t(stage_index_)].make(state_);
    StageInfo& inf = info_[size_t(stage_index_)];
    inf.title = std::string(current_->title());  // e.g. "Delaunay front (Lo)" with that triangulator
    inf.started = true;
    inf.first_step = step_;
    if (!current_->done()) return;
    inf.finished = true;  // nothing to do (e.g. no structured zone): the last drawing stays
    if (!last_finished_) last_finished_ = std::move(current_);
  }
  current_.reset();
}

bool Pipeline::step() {
  if (!current_) return false;
  current_->step(state_);
  ++step_;
  StageInfo& inf = info_[size_t(stage_index_)];
  ++inf.steps;
  if (state_.options.narrate || !state_.error.empty()) narration_ = current_->narration();
  if (!state_.error.empty()) {  // the stage cannot go on: stop here, keep its drawing
    last_finished_ = std::move(current_);
    maybe_checkpoint();
    return true;
  }
  if (current_->done()) {
    inf.finished = true;
    last_finished_ = std::move(current_);
    enter_stage(stage_index_ + 1);
  }
  maybe_checkpoint();
  return true;
}

std::uint64_t Pipeline::run_to_end() {
  std::uint64_t start = step_;
  while (step()) {}
  return step_ - start;
}

static int stage_position(const std::string& name) {
  const auto& names = Pipeline::stage_names();
  auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw std::invalid_argument("unknown stage '" + name + "'");
  return int(it - names.begin());
}

// Stages with nothing to do are skipped, so "until that stage" means "until the current stage
// is that one or a later one".
void Pipeline::run_to_stage(const std::string& name) {
  int target = stage_position(name);
  while (current_ && stage_index_ < target) step();
}

void Pipeline::run_to_stage_end(const std::string& name) {
  int target = stage_position(name);
  while (current_ && stage_index_ <= target) step();
}

void Pipeline::maybe_checkpoint() {
  if (step_ % checkpoint_interval_ != 0) return;
  if (!checkpoints_.empty() && checkpoints_.back().step >= step_) return;
  if (!state_.options.narrate && !checkpoints_.empty()) return;  // batch mode: step 0 only
  checkpoints_.push_back({step_, stage_index_, state_, current_ ? current_->clone() : nullptr,
                          last_finished_ ? last_finished_->clone() : nullptr, info_, narration_});
  auto total_bytes = [&] {
    std::size_t bytes = 0;
    for (const Checkpoint& c : checkpoints_) bytes += estimated_bytes(c.state);
    return bytes;
  };
  while (checkpoints_.size() > 1 && (checkpoints_.size() > kMaxCheckpoints || total_bytes() > kCheckpointBudgetBytes)) {
    checkpoint_interval_ *= 2;
    std::vector<Checkpoint> kept;
    for (auto& c : checkpoints_)
      if (c.step % checkpoint_interval_ == 0) kept.push_back(std::move(c));
    checkpoints_ = std::move(kept);
  }
}

void Pipeline::restore(const Checkpoint& c) {
  step_ = c.step;
  stage_index_ = c.stage_index;
  state_ = c.state;
  current_ = c.stage ? c.stage->clone() : nullptr;
  last_finished_ = c.last_finished ? c.last_finished->clone() : nullptr;
  info_ = c.info;
  narration_ = c.narration;
}

void Pipeline::seek(std::uint64_t n) {
  // The latest checkpoint at or before n; restored when going back, or when it lies ahead of the
  // current step (a forward jump need not replay what a checkpoint already holds).
  const Checkpoint* best = nullptr;
  for (const Checkpoint& c : checkpoints_)
    if (c.step <= n) best = &c;
  if (best && (n < step_ || best->step > step_)) restore(*best);
  std::uint64_t from = step_;
  while (step_ < n && step()) {}
  last_seek_replayed_ = step_ - from;
}

Scene Pipeline::draw(const DrawOptions& options) const {
  SceneBuilder b;
  // A stage that has not taken a step yet has nothing of its own to show: the last stage that
  // did is drawn instead (its title then says which state this is).
  const bool current_acted = current_ && info_[size_t(stage_index_)].steps > 0;
  const Stage* s = current_acted || !last_finished_ ? current_.get() : last_finished_.get();
  if (s) {
    s->draw(state_, b);
    if (options.labels)
      for (const LoopSamples& loop : state_.samples)
        for (size_t i = 0; i < loop.points.size(); ++i) b.label(loop.points[i], std::to_string(i));
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s: step %llu", std::string(s->title()).c_str(),
                  static_cast<unsigned long long>(step_));
    b.title(buf);
  }
  Scene scene = std::move(b).build();
  if (options.quality) {
    for (SceneTriangle& t : scene.triangles) {
      if (t.role != Role::Triangle) continue;
      double a = triangle_quality(t.v[0], t.v[1], t.v[2]).min_angle_deg;
      t.role = a >= 30 ? Role::QualityGood : a >= 20 ? Role::QualityFair : Role::QualityPoor;
    }
    for (SceneQuad& q : scene.quads) {
      if (q.role != Role::Quad) continue;
      double j = quad_quality(q.v[0], q.v[1], q.v[2], q.v[3], 1).scaled_jacobian;
      q.role = j >= 0.7 ? Role::QualityGood : j >= 0.4 ? Role::QualityFair : Role::QualityPoor;
    }
    scene.title += " (quality: green >= 30 deg / 0.7, yellow >= 20 deg / 0.4, red below)";
  }
  return scene;
}

// Hex of each double's bits: exact, locale-free, and stable across runs.
static void put(std::string& out, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(bits));
  out += buf;
}

std::string fingerprint(const PipelineState& s) {
  std::string out;
  for (size_t l = 0; l < s.samples.size(); ++l) {
    out += 'L';
    out += std::to_string(l);
    out += ':';
    const LoopSamples& ls = s.samples[l];
    for (size_t i = 0; i < ls.points.size(); ++i) {
      put(out, ls.points[i].x), put(out, ls.points[i].y), put(out, ls.point_t[i]);
      out += std::to_string(ls.point_curve[i]);
      out += ls.is_corner[i] ? 'c' : 'i';
    }
    for (int e : ls.edge_curve) {
      out += std::to_string(e);
      out += ',';
    }
    out += "\n";
  }
  for (const RingZone& r : s.rings) {
    out += 'R';
    out += std::to_string(r.zone);
    out += ':';
    out += std::to_string(r.mapped);
    out += ':';
    for (Vec2 p : r.grid.nodes) put(out, p.x), put(out, p.y);
    out += "\n";
  }
  const UnstructuredZone& u = s.unstructured;
  if (u.front) {
    out += 'F';
    for (Vec2 p : u.front->points()) put(out, p.x), put(out, p.y);
    out += '\n';
  }
  out += 'T';
  out += std::to_string(u.inserted);
  out += ':';
  for (const Tri& t : u.triangulation.raw_triangles())
    for (int v : t.v) {
      out += std::to_string(v);
      out += ',';
    }
  out += "\nS";
  for (Vec2 p : u.points) put(out, p.x), put(out, p.y);
  for (const auto& t : u.triangles)
    for (int v : t) {
      out += std::to_string(v);
      out += ',';
    }
  out += '\n';
  out += s.error;
  return out;
}

}  // namespace hymesh
