// The viewer's session (see session.hpp): loading files on copies so that a failure keeps the
// last good state, the parameter overrides, stepping with the narration ring, the play clock, and
// the inspector cache. The lesson part (beats, their variants and views) is session_lesson.cpp.
// No paper equation: presentation only.
#include "viewer/session/session.hpp"
#include "sizing/element_estimate.hpp"
#include "sizing/memory_estimate.hpp"

#include "io/domain_json.hpp"
#include "io/input_error.hpp"
#include "io/mesh_writers.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <new>
#include <stdexcept>

namespace hymesh::viewer {

namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t kRecordedSeekDistance = 1000;  // forward seeks up to this step one by one
constexpr double kScriptFrameSeconds = 1.0 / 60.0;
constexpr int kScriptMaxStepsPerFrame = 2000;          // "as fast as possible" in a script
constexpr double kPollSeconds = 1.0;
constexpr double kInspectorPlayInterval = 0.25;        // seconds between rebuilds while playing

std::optional<fs::file_time_type> modification_time(const std::string& path) {
  std::error_code ec;
  auto t = fs::last_write_time(path, ec);
  if (ec) return std::nullopt;
  return t;
}

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

// What the viewer shows for a failure: the exception's own line, or "out of memory" for
// std::bad_alloc (whose what() names only the type).
std::string Session::error_text(const std::exception& e) {
  if (dynamic_cast<const std::bad_alloc*>(&e)) return "out of memory (use a larger h)";
  return e.what();
}

Session::Session(bool scripted, std::function<double()> clock)
    : scripted_(scripted), clock_(clock ? std::move(clock) : std::function<double()>(steady_seconds)) {
  last_time_ = clock_();
  refresh_domain_list();
}

// ---------------------------------------------------------------- files

std::unique_ptr<Pipeline> Session::make_pipeline(const std::map<std::string, std::string>& overrides,
                                                 const PipelineOptions& options, std::uint64_t step) const {
  return make_pipeline(beat_overrides_, overrides, options, step);
}

// The document as read, then the lesson's overrides, the beat's, and the Parameters panel's: the
// order `hymesh lesson` applies the first two in, so a beat shows what its page shows.
std::unique_ptr<Pipeline> Session::make_pipeline(const std::vector<std::string>& beat_overrides,
                                                 const std::map<std::string, std::string>& overrides,
                                                 const PipelineOptions& options, std::uint64_t step) const {
  nlohmann::json doc = doc_;
  for (const std::string& o : base_overrides_) apply_override(doc, o, path_);
  for (const std::string& o : beat_overrides) apply_override(doc, o, path_);
  for (const auto& [name, value] : overrides) apply_override(doc, name + "=" + value, path_);
  auto domain = std::make_shared<const Domain>(parse_domain(doc, path_, base_dir_));
  // A file or a parameter change alike: the element budget and the memory of a stepping run.
  enforce_run_budget(*domain, kDefaultMaxElements, kSteppingBytesPerElement);
  auto p = std::make_unique<Pipeline>(domain, options);
  if (step > 0) p->seek(step);
  return p;
}

void Session::open(const std::string& path, bool keep_step) {
  const bool lesson_domain = lesson_ && keep_step && path == path_;
  if (!lesson_domain) {  // another file: the lesson ends
    lesson_.reset();
    beat_overrides_.clear();
  }
  load(path, keep_step, lesson_domain ? base_overrides_ : std::vector<std::string>{});
}

void Session::load(const std::string& path, bool keep_step, std::vector<std::string> base_overrides) {
  const std::uint64_t old_step = step();
  auto time = modification_time(path);
  const bool same_file = path == path_;
  // Built on copies: nothing of the current state changes unless the new one is good.
  const std::string old_path = path_, old_base = base_dir_;
  nlohmann::json old_doc = doc_;
  std::vector<std::string> old_base_overrides = std::move(base_overrides_);
  bool ok = false;
  try {
    doc_ = read_json_file(path);
    path_ = path;
    const std::string base = fs::path(path).parent_path().string();
    base_dir_ = base.empty() ? "." : base;
    base_overrides_ = std::move(base_overrides);
    const std::map<std::string, std::string> overrides = same_file && keep_step ? overrides_ : std::map<std::string, std::string>{};
    auto p = make_pipeline(overrides, options_, keep_step ? old_step : 0);
    overrides_ = overrides;
    pipeline_ = std::move(p);
    ++pipeline_serial_;
    parameters_ = domain_parameters(*pipeline_->state().domain);
    domain_name_ = pipeline_->state().domain->name;
    error_.clear();
    status_ = (keep_step ? "reloaded " : "opened ") + path;
    narration_.clear();
    if (pipeline_->step_count() > 0) record_step();
    if (!same_file) select_histogram_bin(-1, -1);
    playing_ = false;
    changed();
    ok = true;
  } catch (const std::exception& e) {
    error_ = error_text(e);
    error_is_parameter_ = false;
    if (pipeline_) {  // keep the last good state and the file it came from
      path_ = old_path;
      base_dir_ = old_base;
      doc_ = std::move(old_doc);
      base_overrides_ = std::move(old_base_overrides);
    }
  }
  if (path == path_) mtime_ = time;
  refresh_domain_list();
  if (on_load) on_load(path, ok, ok && !same_file);
}

void Session::reload() {
  if (!path_.empty()) open(path_, true);
}

void Session::poll_file() {
  if (scripted_ || !watch_file || path_.empty()) return;
  const double now = clock_();
  if (now < next_poll_) return;
  next_poll_ = now + kPollSeconds;
  auto t = modification_time(path_);
  if (t && t != mtime_) open(path_, true);  // open() stores the new time even if the file is bad
}

void Session::refresh_domain_list() {
  std::vector<fs::path> dirs{"lessons/domains"};
#ifdef HYMESH_SOURCE_DIR
  dirs.push_back(fs::path(HYMESH_SOURCE_DIR) / "lessons/domains");
#endif
  if (!path_.empty()) dirs.push_back(fs::path(path_).parent_path());  // the open file's neighbours
  std::vector<std::string> found;
  std::vector<fs::path> seen;
  for (const fs::path& d : dirs) {
    std::error_code ec;
    fs::path canon = fs::weakly_canonical(d.empty() ? fs::path(".") : d, ec);
    if (ec || std::find(seen.begin(), seen.end(), canon) != seen.end()) continue;
    seen.push_back(canon);
    std::vector<std::string> here;
    for (fs::directory_iterator it(d.empty() ? fs::path(".") : d, ec), end; !ec && it != end; it.increment(ec))
      if (it->path().extension() == ".json") here.push_back(it->path().string());
    std::sort(here.begin(), here.end());
    found.insert(found.end(), here.begin(), here.end());
  }
  domain_list_ = std::move(found);
}

// ---------------------------------------------------------------- parameters

void Session::replace_pipeline(std::unique_ptr<Pipeline> p, std::map<std::string, std::string> overrides,
                               const PipelineOptions& options, std::string status) {
  const std::uint64_t from = pipeline_->step_count();
  pipeline_ = std::move(p);
  ++pipeline_serial_;
  overrides_ = std::move(overrides);
  options_ = options;
  parameters_ = domain_parameters(*pipeline_->state().domain);
  error_.clear();
  status_ = std::move(status);
  narration_.clear();
  after_move(from);
  if (lesson_) resolve_beats();
}

bool Session::set_parameter(const std::string& name, const std::string& value) {
  if (!pipeline_) {
    status_ = "set failed: no domain loaded";
    return false;
  }
  std::map<std::string, std::string> overrides = overrides_;
  PipelineOptions options = options_;
  try {
    if (is_pipeline_option(name)) set_pipeline_option(options, name, value);
    else overrides[name] = value;
    auto p = make_pipeline(overrides, options, pipeline_->step_count());
    if (p->failed() && !pipeline_->failed()) {
      const size_t index = size_t(p->current_stage_index());
      const std::string stage = index < p->stages().size() ? p->stages()[index].name : std::string("last");
      throw InputError(name + "=" + value + ": the " + stage + " stage stops at step " + std::to_string(p->step_count()) +
                       ": " + p->state().error);
    }
    std::string status = "set " + name + " = " + value + ", re-ran to step " + std::to_string(p->step_count());
    replace_pipeline(std::move(p), std::move(overrides), options, std::move(status));
    return true;
  } catch (const std::exception& e) {
    error_ = error_text(e);
    error_is_parameter_ = true;
    return false;
  }
}

void Session::reset_parameters() {
  auto option_values = [](const PipelineOptions& o) {
    std::vector<std::string> v;
    for (const Parameter& p : option_parameters(o)) v.push_back(p.value_text());
    return v;
  };
  if (!pipeline_ || (overrides_.empty() && option_values(options_) == option_values(PipelineOptions{}))) return;
  try {
    auto p = make_pipeline({}, PipelineOptions{}, pipeline_->step_count());
    replace_pipeline(std::move(p), {}, PipelineOptions{}, "parameters reset to the file's values");
  } catch (const std::exception& e) {
    error_ = error_text(e);
    error_is_parameter_ = true;
  }
}

std::vector<Parameter> Session::parameters() const {
  std::vector<Parameter> all = parameters_;
  for (Parameter& p : option_parameters(options_)) all.push_back(std::move(p));
  return all;
}

// ---------------------------------------------------------------- stepping

void Session::record_step() {
  const std::uint64_t s = pipeline_->step_count();
  if (!narration_.empty() && narration_.front().step == s) return;
  narration_.push_front({s, pipeline_->narration()});
  if (narration_.size() > kNarrationLines) narration_.pop_back();
}

template <class Pred>
void Session::step_while(Pred keep_going) {
  if (!pipeline_) return;
  while (!pipeline_->finished() && keep_going()) {
    pipeline_->step();
    record_step();
  }
  changed();
}

void Session::after_move(std::uint64_t from) {
  const std::uint64_t now = pipeline_->step_count();
  if (now < from) {
    while (!narration_.empty() && narration_.front().step > now) narration_.pop_front();
  } else if (now > from) {
    narration_.clear();
  }
  if (now > 0) record_step();
  changed();
}

void Session::step_forward(std::uint64_t n) {
  if (sub_steps_ && pipeline_) {
    for (std::uint64_t k = 0; k < n && pipeline_->sub_step_forward();)
      if (++k, pipeline_->sub_step() == 0) record_step();  // a whole step reached
    changed();
    return;
  }
  std::uint64_t k = 0;
  step_while([&] { return k++ < n; });
}

void Session::step_back(std::uint64_t n) {
  if (!pipeline_) return;
  const std::uint64_t from = pipeline_->step_count();
  if (sub_steps_) {
    for (std::uint64_t k = 0; k < n && pipeline_->sub_step_back(); ++k) {}
  } else {
    pipeline_->back(n);
  }
  after_move(from);
}

void Session::set_sub_steps(bool on) {
  sub_steps_ = on;
  if (!on && pipeline_ && pipeline_->sub_step()) {  // back to the whole step under the sub-step
    pipeline_->back(1);
    changed();
  }
}

std::string Session::sub_step_text() const {
  if (!pipeline_ || !pipeline_->sub_step()) return {};
  return "step " + std::to_string(pipeline_->shown_step()) + ", sub-step " + std::to_string(pipeline_->sub_step()) +
         " of " + std::to_string(pipeline_->sub_step_count()) + ": " + pipeline_->sub_step_narration();
}

void Session::seek(std::uint64_t n) {
  if (!pipeline_) return;
  const std::uint64_t from = pipeline_->step_count();
  if (n > from && n - from <= kRecordedSeekDistance) {
    step_forward(n - from);
    return;
  }
  pipeline_->seek(n);
  after_move(from);
}

void Session::run_to_stage(const std::string& name) {
  if (!pipeline_) return;
  const auto& info = pipeline_->stages();
  int target = -1;
  for (int i = 0; i < int(info.size()); ++i)
    if (info[size_t(i)].name == name) target = i;
  if (target < 0) return;
  const int current = pipeline_->finished() ? int(info.size()) : pipeline_->current_stage_index();
  if (target < current && info[size_t(target)].started) {  // behind us: back to its first step
    seek(info[size_t(target)].first_step);
    return;
  }
  // Ahead: step until it is current, or past it when it has no steps of its own.
  step_while([&] { return pipeline_->current_stage_index() < target; });
}

void Session::run_to_stage_end() {
  if (!pipeline_ || pipeline_->finished()) return;
  const int index = pipeline_->current_stage_index();
  step_while([&] { return pipeline_->current_stage_index() == index; });
}

void Session::run_all() {
  if (!pipeline_) return;
  const std::uint64_t from = pipeline_->step_count();
  pipeline_->run_to_end();  // narration of the last step only: a long run would churn the ring
  after_move(from);
}

void Session::set_playing(bool on) {
  playing_ = on && pipeline_ && !pipeline_->finished();
  play_accum_ = 0;
}

void Session::set_speed(double steps_per_second, bool max_speed) {
  speed_ = float(steps_per_second);
  max_speed_ = max_speed;
}

void Session::advance_play() {
  const double now = clock_();
  const double dt = scripted_ ? kScriptFrameSeconds : std::min(0.1, now - last_time_);
  last_time_ = now;
  if (!playing_ || !pipeline_) return;
  if (pipeline_->finished()) {
    playing_ = false;
    return;
  }
  if (max_speed_) {
    if (scripted_) {
      step_forward(kScriptMaxStepsPerFrame);
    } else {
      const double stop = clock_() + kPlayBudgetSeconds;
      int k = 0;
      step_while([&] { return (++k & 15) != 0 || clock_() < stop; });
    }
  } else {
    play_accum_ += dt * double(speed_);
    const auto n = static_cast<std::uint64_t>(play_accum_);
    play_accum_ -= double(n);
    if (scripted_) {
      step_forward(n);
    } else {
      const double stop = clock_() + kPlayBudgetSeconds;
      std::uint64_t k = 0;
      step_while([&] { return k++ < n && clock_() < stop; });
    }
  }
  if (pipeline_->finished()) playing_ = false;
}

// ---------------------------------------------------------------- state

PipelinePosition Session::position() const {
  PipelinePosition p;
  if (!pipeline_) return p;
  p.step = pipeline_->step_count();
  p.stage_index = pipeline_->current_stage_index();
  p.stage_count = pipeline_->stages().size();
  p.finished = pipeline_->finished();
  p.failed = pipeline_->failed();
  // The one reader of the current stage object: its name, title and progress.
  if (const Stage* s = pipeline_->current_stage()) {
    p.stage_name = std::string(s->name());
    p.stage_title = std::string(s->title());
    p.progress = stage_progress(p.stage_index);
  }
  return p;
}

#ifdef __EMSCRIPTEN__
Session::StageCount::StageCount(std::shared_ptr<const Domain> domain, const PipelineOptions& options)
    : pending_(std::make_unique<Pipeline>(std::move(domain), options)) {}

const std::vector<std::uint64_t>* Session::StageCount::totals(bool wait) const {
  if (!done_.load()) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(4);
    bool more = true;
    while ((more = pending_->step()))
      if (!wait && std::chrono::steady_clock::now() >= until) break;
    if (more) return nullptr;
    for (const StageInfo& st : pending_->stages()) totals_.push_back(st.finished ? st.steps : kUnknown);
    pending_.reset();
    done_.store(true);
  }
  return &totals_;
}
#else
Session::StageCount::StageCount(std::shared_ptr<const Domain> domain, const PipelineOptions& options)
    : thread_([this, domain = std::move(domain), options](std::stop_token stop) {
        Pipeline p(domain, options);
        while (!stop.stop_requested() && p.step()) {
        }
        if (stop.stop_requested()) return;
        for (const StageInfo& st : p.stages()) totals_.push_back(st.finished ? st.steps : kUnknown);
        done_.store(true, std::memory_order_release);
        done_.notify_all();
      }) {}

const std::vector<std::uint64_t>* Session::StageCount::totals(bool wait) const {
  if (!done_.load(std::memory_order_acquire)) {
    if (!wait) return nullptr;
    done_.wait(false, std::memory_order_acquire);
  }
  return &totals_;
}
#endif

const std::vector<std::uint64_t>* Session::stage_totals() const {
  if (!pipeline_) return nullptr;
  if (stage_count_serial_ != pipeline_serial_) {
    stage_count_.reset();  // stops the count of the pipeline before
    stage_count_ = std::make_unique<StageCount>(pipeline_->state().domain, pipeline_->state().options);
    stage_count_serial_ = pipeline_serial_;
  }
  return stage_count_->totals(scripted_);
}

double Session::stage_progress(int index) const {
  if (!pipeline_ || index < 0 || index >= int(pipeline_->stages().size())) return 0;
  const StageInfo& st = pipeline_->stages()[size_t(index)];
  if (st.finished) return 1;
  if (!st.started) return 0;
  if (const auto* totals = stage_totals(); totals && size_t(index) < totals->size()) {
    const std::uint64_t total = (*totals)[size_t(index)];
    if (total != StageCount::kUnknown && total > 0) return std::min(1.0, double(st.steps) / double(total));
  }
  return index == pipeline_->current_stage_index() ? pipeline_->current_progress() : 0;
}

std::string Session::status_line() const {
  if (!pipeline_) return "no domain loaded";
  std::string out = pipeline_->caption();
  if (pipeline_->finished()) return out;
  const int drawn = pipeline_->drawn_stage_index(), current = pipeline_->current_stage_index();
  const std::size_t n = pipeline_->stages().size();
  char buf[160];
  if (drawn == current) {
    std::snprintf(buf, sizeof buf, "   stage %d/%zu, %.0f%%", current + 1, n, 100.0 * stage_progress(current));
  } else {
    std::snprintf(buf, sizeof buf, "   stage %d/%zu done, next: %s", drawn + 1, n,
                  pipeline_->stages()[size_t(current)].title.c_str());
  }
  return out + buf;
}

std::string Session::window_title() const {
  std::string out = "hymesh-view";
  if (lesson_) {
    out += " - " + lesson_->title + " - beat " + std::to_string(beat_ + 1) + "/" + std::to_string(lesson_->beats.size()) +
           " " + lesson_->beats[size_t(beat_)].title;
  } else if (!path_.empty()) {
    out += " - " + std::filesystem::path(path_).filename().string();
  }
  if (pipeline_) out += " - step " + std::to_string(pipeline_->step_count());
  return out;
}

std::vector<std::string> Session::step_events(std::size_t limit) const {
  std::vector<std::string> lines;
  if (!pipeline_) return lines;
  for (const StepEvent& e : pipeline_->shown_state().events) {
    if (lines.size() >= limit) break;
    lines.push_back(describe_event(e));
  }
  return lines;
}

std::size_t Session::step_event_count() const { return pipeline_ ? pipeline_->shown_state().events.size() : 0; }

const std::vector<StageInfo>& Session::stages() const {
  static const std::vector<StageInfo> none;
  return pipeline_ ? pipeline_->stages() : none;
}

Scene Session::draw(bool labels) const {
  if (!pipeline_) return Scene{};
  if (compare_) return compare_scene(labels);
  // A lesson beat whose figure is not the mesh (a quality histogram) shows it while at its step.
  if (at_chart_beat()) return beat_scene();
  Pipeline::DrawOptions opt;
  opt.labels = labels;
  return with_exercise(pipeline_->draw(opt));
}

std::string Session::stage_error() const {
  return pipeline_ && pipeline_->failed() ? pipeline_->state().error : std::string();
}

std::vector<std::string> Session::warnings() const {
  std::vector<std::string> out;
  if (!pipeline_) return out;
  auto add = [&](const std::vector<std::string>& from) {
    for (const std::string& w : from)
      if (std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
  };
  add(pipeline_->state().domain->warnings);
  add(pipeline_->state().warnings);
  return out;
}

// ---------------------------------------------------------------- inspection

const MeshInspector& Session::inspector() {
  if (!pipeline_) {
    if (inspected_serial_ != 0) inspector_.clear(), inspected_serial_ = 0;
    return inspector_;
  }
  const std::uint64_t s = pipeline_->step_count();
  if (inspected_serial_ == pipeline_serial_ && inspected_step_ == s) return inspector_;
  // While playing interactively, rebuild a few times a second at most: assembly is O(mesh).
  const double now = clock_();
  if (!scripted_ && playing_ && inspected_serial_ == pipeline_serial_ && now - inspected_time_ < kInspectorPlayInterval)
    return inspector_;
  inspector_.build(pipeline_->state());
  inspected_serial_ = pipeline_serial_;
  inspected_step_ = s;
  inspected_time_ = now;
  if (selected_histogram_ >= 0) selected_elements_ = inspector_.elements_in_bin(selected_histogram_, selected_bin_);
  changed();
  return inspector_;
}

void Session::select_histogram_bin(int which, int bin) {
  if (which < 0 || bin < 0) {
    selected_histogram_ = selected_bin_ = -1;
    selected_elements_.clear();
  } else {
    selected_histogram_ = which;
    selected_bin_ = std::clamp(bin, 0, int(inspector().histogram(which).counts.size()) - 1);
    selected_elements_ = inspector().elements_in_bin(which, selected_bin_);
  }
  changed();
}

void Session::pin(std::optional<Vec2> world) { pin(world, 0); }

void Session::pin(std::optional<Vec2> world, double tolerance) {
  pinned_ = world;
  pin_tolerance_ = tolerance;
  changed();
}

std::optional<ElementRef> Session::pinned_element() {
  if (!pinned_) return std::nullopt;
  return inspector().element_at(*pinned_);
}

bool Session::export_mesh(const std::string& path) {
  try {
    if (!pipeline_) throw std::runtime_error("no domain loaded, nothing to export");
    const HybridMesh& m = inspector().mesh();
    if (m.element_count() == 0)
      throw std::runtime_error("no elements at step " + std::to_string(pipeline_->step_count()) + " yet, nothing to export");
    const std::string problem = check_mesh(m);
    if (!problem.empty()) throw std::runtime_error("the mesh at this step is not valid: " + problem);
    write_mesh_file(m, path);  // written atomically (io/atomic_file.hpp)
    status_ = "wrote " + path + " (" + std::to_string(m.nodes.size()) + " nodes, " + std::to_string(m.quads.size()) +
              " quads, " + std::to_string(m.triangles.size()) + " triangles)";
    return true;
  } catch (const std::exception& e) {
    status_ = std::string("export failed: ") + e.what();
    return false;
  }
}

std::string Session::summary() const {
  std::string out;
  if (!pipeline_) {
    out = "no domain loaded";
  } else {
    const PipelinePosition p = position();
    out = "step " + std::to_string(p.step) + ", ";
    out += p.finished ? std::string(p.failed ? "stopped" : "finished") : p.stage_name;
  }
  if (pinned_) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "; pinned (%.6g, %.6g)", pinned_->x, pinned_->y);
    out += buf;
    if (pipeline_ && inspected_serial_ == pipeline_serial_ && inspected_step_ == pipeline_->step_count())
      if (auto e = inspector_.element_at(*pinned_)) out += " in " + inspector_.describe(*e);
    if (auto item = pinned_step_item()) out += " on " + item->label;
  }
  if (lesson_) out += "; beat " + std::to_string(beat_ + 1) + "/" + std::to_string(lesson_->beats.size());
  if (const Exercise* e = exercise())
    out += "; exercise " + std::string(exercise_kind_name(e->truth.kind)) +
           (e->revealed ? narrate(" revealed, score {:.3f}", e->result.score) : std::string(" asking"));
  if (const Pipeline* b = compare_pipeline())
    out += "; compare " + compare_label_b(compare_overrides_) + " at step " + std::to_string(b->step_count()) + ", " +
           (b->finished() ? std::string(b->failed() ? "stopped" : "finished") : b->stages()[size_t(b->current_stage_index())].name);
  if (selected_histogram_ >= 0)
    out += "; highlighted " + std::to_string(selected_elements_.size()) + " elements of " +
           inspector_.histogram(selected_histogram_).name + " bar " + std::to_string(selected_bin_);
  if (const std::size_t n = warnings().size()) out += "; " + std::to_string(n) + (n == 1 ? " warning" : " warnings");
  if (!error_.empty()) out += "; error: " + error_;
  else if (pipeline_ && pipeline_->failed()) out += "; stage error: " + pipeline_->state().error;
  return out;
}

}  // namespace hymesh::viewer
