// The viewer's window logic (see viewer_app.hpp): panels, input, playing, file watching, the
// multisampled view framebuffer and the exports. No paper equation: presentation only.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "viewer/viewer_app.hpp"

#include "io/atomic_file.hpp"
#include "io/domain_json.hpp"
#include "io/input_error.hpp"
#include "io/mesh_writers.hpp"
#include "io/svg.hpp"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace hymesh::viewer {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kNarrationLines = 50;
constexpr std::uint64_t kRecordedSeekDistance = 1000;  // forward seeks up to this step one by one
constexpr double kScriptFrameSeconds = 1.0 / 60.0;
constexpr int kScriptMaxStepsPerFrame = 2000;          // "as fast as possible" in a script
constexpr double kPlayBudgetSeconds = 0.012;           // per frame, interactive
constexpr double kPollSeconds = 1.0;

std::optional<fs::file_time_type> modification_time(const std::string& path) {
  std::error_code ec;
  auto t = fs::last_write_time(path, ec);
  if (ec) return std::nullopt;
  return t;
}

void png_to_string(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
}

// rows: bottom-up as glReadPixels returns them; written top-down.
void write_png_rows(const std::string& path, const std::vector<std::uint8_t>& rows, int w, int h, int comp) {
  const int stride = w * comp;
  std::string bytes;
  if (!stbi_write_png_to_func(png_to_string, &bytes, w, h, comp, rows.data() + size_t(h - 1) * size_t(stride), -stride))
    throw std::runtime_error(path + ": cannot encode the PNG");
  write_file_atomically(path, bytes);
}

std::string short_number(std::uint64_t n) {
  char buf[32];
  if (n >= 10'000'000) std::snprintf(buf, sizeof buf, "%.1fM", double(n) / 1e6);
  else if (n >= 100'000) std::snprintf(buf, sizeof buf, "%.0fk", double(n) / 1e3);
  else std::snprintf(buf, sizeof buf, "%llu", static_cast<unsigned long long>(n));
  return buf;
}

}  // namespace

ViewerApp::ViewerApp(GLFWwindow* window, bool scripted, float ui_scale)
    : window_(window), scripted_(scripted), ui_scale_(ui_scale), palette_(dark_palette()) {
  renderer_ = std::make_unique<render::Renderer>();
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::clamp(int(max_samples), 0, 4);
  glGenFramebuffers(1, &msaa_fbo_);
  glGenRenderbuffers(1, &msaa_rb_);
  glGenFramebuffers(1, &resolve_fbo_);
  glGenRenderbuffers(1, &resolve_rb_);
  last_time_ = glfwGetTime();
  refresh_domain_list();
}

ViewerApp::~ViewerApp() {
  renderer_.reset();
  glDeleteFramebuffers(1, &msaa_fbo_);
  glDeleteRenderbuffers(1, &msaa_rb_);
  glDeleteFramebuffers(1, &resolve_fbo_);
  glDeleteRenderbuffers(1, &resolve_rb_);
}

// ---------------------------------------------------------------- files

std::unique_ptr<Pipeline> ViewerApp::make_pipeline(const std::map<std::string, std::string>& overrides,
                                                   const PipelineOptions& options, std::uint64_t step) const {
  nlohmann::json doc = doc_;
  for (const std::string& o : base_overrides_) apply_override(doc, o, path_);
  for (const auto& [name, value] : overrides) apply_override(doc, name + "=" + value, path_);
  auto domain = std::make_shared<const Domain>(parse_domain(doc, path_, base_dir_));
  auto p = std::make_unique<Pipeline>(domain, options);
  if (step > 0) p->seek(step);
  return p;
}

void ViewerApp::open(const std::string& path, bool keep_step) {
  const bool lesson_domain = lesson_ && keep_step && path == path_;
  if (!lesson_domain && lesson_) {
    lesson_.reset();  // another file: the lesson ends
    beat_hidden_.clear();
  }
  load(path, keep_step, lesson_domain ? base_overrides_ : std::vector<std::string>{});
}

void ViewerApp::load(const std::string& path, bool keep_step, std::vector<std::string> base_overrides) {
  const std::uint64_t old_step = pipeline_ ? pipeline_->step_count() : 0;
  auto time = modification_time(path);
  const bool same_file = path == path_;
  // Built on copies: nothing of the current state changes unless the new one is good.
  const std::string old_path = path_, old_base = base_dir_;
  nlohmann::json old_doc = doc_;
  std::vector<std::string> old_base_overrides = std::move(base_overrides_);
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
    editing_.clear();
    domain_name_ = pipeline_->state().domain->name;
    error_.clear();
    status_ = (keep_step ? "reloaded " : "opened ") + path;
    narration_.clear();
    if (pipeline_->step_count() > 0) record_step();
    if (!same_file) need_fit_ = true, select_histogram_bin(-1, -1);
    playing_ = false;
    scene_dirty_ = true;
    std::snprintf(open_field_, sizeof open_field_, "%s", path.c_str());
    std::string title = "hymesh-view - " + fs::path(path).filename().string();
    glfwSetWindowTitle(window_, title.c_str());
  } catch (const std::exception& e) {
    error_ = e.what();
    error_is_parameter_ = false;
    if (pipeline_) {  // keep the last good state and the file it came from
      path_ = old_path;
      base_dir_ = old_base;
      doc_ = std::move(old_doc);
      base_overrides_ = std::move(old_base_overrides);
    }
    std::snprintf(open_field_, sizeof open_field_, "%s", path.c_str());
  }
  if (path == path_) mtime_ = time;
  refresh_domain_list();
}

void ViewerApp::reload() {
  if (!path_.empty()) open(path_, true);
}

// ---------------------------------------------------------------- parameters

bool ViewerApp::set_parameter(const std::string& name, const std::string& value) {
  if (!pipeline_) {
    status_ = "set failed: no domain loaded";
    return false;
  }
  std::map<std::string, std::string> overrides = overrides_;
  PipelineOptions options = options_;
  const std::uint64_t step = pipeline_->step_count();
  try {
    if (is_pipeline_option(name)) set_pipeline_option(options, name, value);
    else overrides[name] = value;
    auto p = make_pipeline(overrides, options, step);
    if (p->failed() && !pipeline_->failed()) {
      const size_t index = size_t(p->current_stage_index());
      const std::string stage = index < p->stages().size() ? p->stages()[index].name : std::string("last");
      throw InputError(name + "=" + value + ": the " + stage + " stage stops at step " + std::to_string(p->step_count()) +
                       ": " + p->state().error);
    }
    const std::uint64_t from = pipeline_->step_count();
    pipeline_ = std::move(p);
    ++pipeline_serial_;
    overrides_ = std::move(overrides);
    options_ = options;
    parameters_ = domain_parameters(*pipeline_->state().domain);
    error_.clear();
    status_ = "set " + name + " = " + value + ", re-ran to step " + std::to_string(pipeline_->step_count());
    narration_.clear();
    after_move(from);
    if (lesson_) resolve_beats();
    return true;
  } catch (const std::exception& e) {
    error_ = e.what();
    error_is_parameter_ = true;
    return false;
  }
}

void ViewerApp::reset_parameters() {
  auto option_values = [](const PipelineOptions& o) {
    std::vector<std::string> v;
    for (const Parameter& p : option_parameters(o)) v.push_back(p.value_text());
    return v;
  };
  if (!pipeline_ || (overrides_.empty() && option_values(options_) == option_values(PipelineOptions{}))) return;
  const std::uint64_t from = pipeline_->step_count();
  try {
    auto p = make_pipeline({}, PipelineOptions{}, from);
    pipeline_ = std::move(p);
    ++pipeline_serial_;
    overrides_.clear();
    options_ = PipelineOptions{};
    parameters_ = domain_parameters(*pipeline_->state().domain);
    error_.clear();
    status_ = "parameters reset to the file's values";
    narration_.clear();
    after_move(from);
    if (lesson_) resolve_beats();
  } catch (const std::exception& e) {
    error_ = e.what();
    error_is_parameter_ = true;
  }
}

// ---------------------------------------------------------------- lessons

void ViewerApp::open_lesson(const std::string& path) {
  try {
    Lesson lesson = read_lesson_file(path);
    std::vector<std::uint64_t> steps = resolve_beat_steps(lesson);
    lesson_.reset();
    overrides_.clear();
    options_ = PipelineOptions{};
    load(lesson.domain_file, false, lesson.overrides);
    if (!pipeline_ || path_ != lesson.domain_file) return;  // load() shows why
    lesson_ = std::move(lesson);
    beat_steps_ = std::move(steps);
    status_ = "lesson " + path;
    go_to_beat(0);
  } catch (const std::exception& e) {
    error_ = e.what();
  }
}

void ViewerApp::resolve_beats() {
  // The beats name stage-relative positions: find their global steps for the current parameters.
  PipelineOptions batch = options_;
  batch.narrate = false;
  Pipeline full(pipeline_->state().domain, batch);
  full.run_to_end();
  try {
    for (size_t i = 0; i < lesson_->beats.size(); ++i)
      beat_steps_[i] = resolve_position(lesson_->beats[i].at, full.stages(), full.step_count(), full.failed(),
                                        lesson_->file + ": beats[" + std::to_string(i) + "].at");
  } catch (const std::exception& e) {
    error_ = e.what();
  }
}

void ViewerApp::go_to_beat(int index) {
  if (!lesson_ || !pipeline_) return;
  beat_ = std::clamp(index, 0, int(lesson_->beats.size()) - 1);
  const LessonBeat& beat = lesson_->beats[size_t(beat_)];
  seek(beat_steps_[size_t(beat_)]);
  beat_hidden_ = beat.hidden;
  const auto& groups = layer_groups();
  for (size_t g = 0; g < groups.size(); ++g) {
    const bool all_hidden = std::all_of(groups[g].roles.begin(), groups[g].roles.end(),
                                        [&](Role r) { return beat.hidden.count(r) > 0; });
    layers_.set(int(g), !all_hidden);
  }
  layers_.set(find_layer("labels"), beat.labels && !beat.hidden.count(Role::Label));
  playing_ = false;
  if (beat.view) {
    camera_ = Camera::fit(*beat.view, camera_.width, camera_.height, 0.0);
    need_fit_ = false;
  } else {
    need_fit_ = true;
  }
  scene_dirty_ = true;
  view_dirty_ = true;
}

// ---------------------------------------------------------------- quality

const MeshInspector& ViewerApp::inspector() {
  if (!pipeline_) {
    if (inspected_serial_ != 0) inspector_.clear(), inspected_serial_ = 0;
    return inspector_;
  }
  const std::uint64_t step = pipeline_->step_count();
  if (inspected_serial_ == pipeline_serial_ && inspected_step_ == step) return inspector_;
  // While playing interactively, rebuild a few times a second at most: assembly is O(mesh).
  const double now = glfwGetTime();
  if (!scripted_ && playing_ && inspected_serial_ == pipeline_serial_ && now - inspected_time_ < 0.25) return inspector_;
  inspector_.build(pipeline_->state());
  inspected_serial_ = pipeline_serial_;
  inspected_step_ = step;
  inspected_time_ = now;
  if (selected_histogram_ >= 0) selected_elements_ = inspector_.elements_in_bin(selected_histogram_, selected_bin_);
  scene_dirty_ = true;
  return inspector_;
}

void ViewerApp::select_histogram_bin(int which, int bin) {
  if (which < 0 || bin < 0) {
    selected_histogram_ = selected_bin_ = -1;
    selected_elements_.clear();
  } else {
    selected_histogram_ = which;
    selected_bin_ = std::clamp(bin, 0, int(inspector().histogram(which).counts.size()) - 1);
    selected_elements_ = inspector().elements_in_bin(which, selected_bin_);
  }
  scene_dirty_ = true;
}

bool ViewerApp::click_histogram_bar(int which, int bin) {
  const std::vector<Rect>& bars = bar_rects_[size_t(which)];
  if (bin < 0 || bin >= int(bars.size())) return false;
  const Rect& r = bars[size_t(bin)];
  inject_click(double(r.x + 0.5f * r.w), double(r.y + 0.5f * r.h));
  return true;
}

std::optional<ElementRef> ViewerApp::pinned_element() {
  if (!pinned_) return std::nullopt;
  return inspector().element_at(*pinned_);
}

void ViewerApp::poll_file() {
  if (scripted_ || !watch_file_ || path_.empty()) return;
  const double now = glfwGetTime();
  if (now < next_poll_) return;
  next_poll_ = now + kPollSeconds;
  auto t = modification_time(path_);
  if (t && t != mtime_) open(path_, true);  // open() stores the new time even if the file is bad
}

void ViewerApp::refresh_domain_list() {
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

// ---------------------------------------------------------------- stepping

void ViewerApp::record_step() {
  const std::uint64_t s = pipeline_->step_count();
  if (!narration_.empty() && narration_.front().step == s) return;
  narration_.push_front({s, pipeline_->narration()});
  if (narration_.size() > kNarrationLines) narration_.pop_back();
}

template <class Pred>
void ViewerApp::step_while(Pred keep_going) {
  if (!pipeline_) return;
  while (!pipeline_->finished() && keep_going()) {
    pipeline_->step();
    record_step();
  }
  scene_dirty_ = true;
}

void ViewerApp::after_move(std::uint64_t from) {
  const std::uint64_t now = pipeline_->step_count();
  if (now < from) {
    while (!narration_.empty() && narration_.front().step > now) narration_.pop_front();
  } else if (now > from) {
    narration_.clear();
  }
  if (now > 0) record_step();
  scene_dirty_ = true;
}

void ViewerApp::step_forward(std::uint64_t n) {
  std::uint64_t k = 0;
  step_while([&] { return k++ < n; });
}

void ViewerApp::step_back(std::uint64_t n) {
  if (!pipeline_) return;
  const std::uint64_t from = pipeline_->step_count();
  pipeline_->back(n);
  after_move(from);
}

void ViewerApp::seek(std::uint64_t n) {
  if (!pipeline_) return;
  const std::uint64_t from = pipeline_->step_count();
  if (n > from && n - from <= kRecordedSeekDistance) {
    step_forward(n - from);
    return;
  }
  pipeline_->seek(n);
  after_move(from);
}

void ViewerApp::run_to_stage(const std::string& name) {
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

void ViewerApp::run_to_stage_end() {
  if (!pipeline_ || pipeline_->finished()) return;
  const int index = pipeline_->current_stage_index();
  step_while([&] { return pipeline_->current_stage_index() == index; });
}

void ViewerApp::run_all() {
  if (!pipeline_) return;
  const std::uint64_t from = pipeline_->step_count();
  pipeline_->run_to_end();  // narration of the last step only: a long run would churn the ring
  after_move(from);
}

void ViewerApp::advance_play() {
  const double now = glfwGetTime();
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
      const double stop = glfwGetTime() + kPlayBudgetSeconds;
      int k = 0;
      step_while([&] { return (++k & 15) != 0 || glfwGetTime() < stop; });
    }
  } else {
    play_accum_ += dt * double(speed_);
    const auto n = static_cast<std::uint64_t>(play_accum_);
    play_accum_ -= double(n);
    if (scripted_) {
      step_forward(n);
    } else {
      const double stop = glfwGetTime() + kPlayBudgetSeconds;
      std::uint64_t k = 0;
      step_while([&] { return k++ < n && glfwGetTime() < stop; });
    }
  }
  if (pipeline_->finished()) playing_ = false;
}

// ---------------------------------------------------------------- view

void ViewerApp::set_layer(int group, bool on) {
  layers_.set(group, on);
  for (Role r : layer_groups()[size_t(group)].roles) beat_hidden_.erase(r);
  scene_dirty_ = true;
}

void ViewerApp::set_palette(bool dark) {
  dark_ = dark;
  palette_ = dark ? dark_palette() : light_palette();
  view_dirty_ = true;
}

void ViewerApp::zoom(double factor) {
  camera_.zoom_about({0.5 * camera_.width, 0.5 * camera_.height}, factor);
  view_dirty_ = true;
}

void ViewerApp::pan(double dx, double dy) {
  camera_.pan_pixels({dx, dy});
  view_dirty_ = true;
}

void ViewerApp::fit_view() {
  if (scene_dirty_) rebuild_scene();
  camera_ = Camera::fit(scene_.bounds(), camera_.width, camera_.height, 0.05);
  need_fit_ = false;
  view_dirty_ = true;
}

void ViewerApp::rebuild_scene() {
  if (pipeline_) {
    Pipeline::DrawOptions opt;
    opt.labels = layers_.labels_on();
    scene_ = pipeline_->draw(opt);
  } else {
    scene_ = Scene{};
  }
  shown_ = filter_scene(scene_, layers_);
  if (!beat_hidden_.empty()) shown_ = hymesh::filter_scene(shown_, beat_hidden_);
  // Highlights: the elements of the selected histogram bar, then the pinned element and point.
  auto highlight = [&](ElementRef e) {
    const std::vector<Vec2> c = inspector_.corners(e);
    if (c.size() == 4) shown_.quads.push_back({{c[0], c[1], c[2], c[3]}, Role::Highlight});
    else shown_.triangles.push_back({{c[0], c[1], c[2]}, Role::Highlight});
  };
  if (pipeline_ && (selected_histogram_ >= 0 || pinned_)) inspector();  // current for this step
  for (const ElementRef& e : selected_elements_) highlight(e);
  if (pinned_) {
    if (auto e = inspector_.element_at(*pinned_)) highlight(*e);
    shown_.points.push_back({*pinned_, Role::Highlight});
  }
  scene_dirty_ = false;
  view_dirty_ = true;
}

void ViewerApp::resize_view_targets(int w, int h) {
  if (w == target_w_ && h == target_h_) return;
  target_w_ = w;
  target_h_ = h;
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_rb_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_rb_);
  glBindRenderbuffer(GL_RENDERBUFFER, resolve_rb_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_rb_);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  view_dirty_ = true;
}

void ViewerApp::ensure_view_rendered() {
  if (scene_dirty_) rebuild_scene();
  if (need_fit_ && camera_.width > 1) fit_view();
  resize_view_targets(camera_.width, camera_.height);
  if (!view_dirty_) return;
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  renderer_->draw(shown_, camera_, palette_);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
  glBlitFramebuffer(0, 0, target_w_, target_h_, 0, 0, target_w_, target_h_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  view_dirty_ = false;
}

bool ViewerApp::export_view(const std::string& path) {
  try {
    const std::string ext = fs::path(path).extension().string();
    if (!pipeline_) throw std::runtime_error("no domain loaded, nothing to export");
    if (ext == ".png") {
      ensure_view_rendered();
      std::vector<std::uint8_t> rows(size_t(target_w_) * size_t(target_h_) * 4);
      glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
      glPixelStorei(GL_PACK_ALIGNMENT, 1);
      glReadPixels(0, 0, target_w_, target_h_, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
      glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
      write_png_rows(path, rows, target_w_, target_h_, 4);
    } else if (ext == ".svg") {
      if (scene_dirty_) rebuild_scene();
      write_file_atomically(path, scene_to_svg(shown_, camera_, palette_));
    } else if (ext == ".msh" || ext == ".vtu") {
      const HybridMesh& m = inspector().mesh();
      if (m.element_count() == 0)
        throw std::runtime_error("no elements at step " + std::to_string(pipeline_->step_count()) + " yet, nothing to export");
      const std::string problem = check_mesh(m);
      if (!problem.empty()) throw std::runtime_error("the mesh at this step is not valid: " + problem);
      write_mesh_file(m, path);
      status_ = "wrote " + path + " (" + std::to_string(m.nodes.size()) + " nodes, " + std::to_string(m.quads.size()) +
                " quads, " + std::to_string(m.triangles.size()) + " triangles)";
      return true;
    } else {
      throw std::runtime_error(path + ": the file name must end in .png, .svg, .msh or .vtu");
    }
    status_ = "wrote " + path + " (" + std::to_string(camera_.width) + "x" + std::to_string(camera_.height) + ")";
    return true;
  } catch (const std::exception& e) {
    status_ = std::string("export failed: ") + e.what();
    return false;
  }
}

void ViewerApp::save_window_png(const std::string& path) const {
  std::vector<std::uint8_t> rows(size_t(fb_w_) * size_t(fb_h_) * 3);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, fb_w_, fb_h_, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
  write_png_rows(path, rows, fb_w_, fb_h_, 3);
}

std::string ViewerApp::summary() const {
  std::string out;
  if (!pipeline_) {
    out = "no domain loaded";
  } else {
    out = "step " + std::to_string(pipeline_->step_count()) + ", ";
    out += pipeline_->finished() ? std::string(pipeline_->failed() ? "stopped" : "finished")
                                 : std::string(pipeline_->current_stage()->name());
  }
  if (pinned_) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "; pinned (%.6g, %.6g)", pinned_->x, pinned_->y);
    out += buf;
    if (pipeline_ && inspected_serial_ == pipeline_serial_ && inspected_step_ == pipeline_->step_count())
      if (auto e = inspector_.element_at(*pinned_)) out += " in " + inspector_.describe(*e);
  }
  if (lesson_) out += "; beat " + std::to_string(beat_ + 1) + "/" + std::to_string(lesson_->beats.size());
  if (selected_histogram_ >= 0)
    out += "; highlighted " + std::to_string(selected_elements_.size()) + " elements of " +
           inspector_.histogram(selected_histogram_).name + " bar " + std::to_string(selected_bin_);
  if (!error_.empty()) out += "; error: " + error_;
  else if (pipeline_ && pipeline_->failed()) out += "; stage error: " + pipeline_->state().error;
  return out;
}

// ---------------------------------------------------------------- input

void ViewerApp::press_key(const KeyChord& key) {
  const std::uint64_t n = key.ctrl ? 100 : key.shift ? 10 : 1;
  switch (key.key) {
    case GLFW_KEY_RIGHT: step_forward(n); break;
    case GLFW_KEY_LEFT: step_back(n); break;
    case GLFW_KEY_SPACE: set_playing(!playing_); break;
    case GLFW_KEY_HOME: seek(0); break;
    case GLFW_KEY_END: run_all(); break;
    case GLFW_KEY_PAGE_DOWN:
      if (lesson_) next_beat();
      else run_to_stage_end();
      break;
    case GLFW_KEY_PAGE_UP:
      if (lesson_) previous_beat();
      break;
    case GLFW_KEY_F: fit_view(); break;
    case GLFW_KEY_R: reload(); break;
    case GLFW_KEY_P: set_palette(!dark_); break;
    case GLFW_KEY_EQUAL: case GLFW_KEY_KP_ADD: zoom(1.25); break;
    case GLFW_KEY_MINUS: case GLFW_KEY_KP_SUBTRACT: zoom(0.8); break;
    case GLFW_KEY_ESCAPE:
      pinned_.reset();
      select_histogram_bin(-1, -1);
      error_.clear();
      scene_dirty_ = true;
      break;
    default: break;
  }
}

void ViewerApp::inject_click(double x, double y) {
  const auto fx = float(x), fy = float(y);
  injected_.push_back({fx, fy, false});  // hover first, as a real pointer would
  injected_.push_back({fx, fy, true});
  injected_.push_back({fx, fy, false});
}

void ViewerApp::handle_keys() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard || io.WantTextInput) return;
  static const int keys[] = {GLFW_KEY_RIGHT, GLFW_KEY_LEFT, GLFW_KEY_SPACE, GLFW_KEY_HOME, GLFW_KEY_END,
                             GLFW_KEY_PAGE_DOWN, GLFW_KEY_PAGE_UP, GLFW_KEY_F, GLFW_KEY_R, GLFW_KEY_P, GLFW_KEY_EQUAL,
                             GLFW_KEY_MINUS, GLFW_KEY_KP_ADD, GLFW_KEY_KP_SUBTRACT, GLFW_KEY_ESCAPE};
  for (int k : keys) {
    const bool repeat = k == GLFW_KEY_RIGHT || k == GLFW_KEY_LEFT;
    if (ImGui::IsKeyPressed(k, repeat)) press_key({k, io.KeyShift, io.KeyCtrl});
  }
}

void ViewerApp::handle_view_mouse() {
  const ImGuiIO& io = ImGui::GetIO();
  const ImVec2 m = io.MousePos;
  const bool inside = m.x >= view_.x && m.y >= view_.y && m.x < view_.x + view_.w && m.y < view_.y + view_.h;
  const Vec2 px{(double(m.x) - view_.x) * fb_sx_, (double(m.y) - view_.y) * fb_sy_};
  if (dragging_) {
    if (ImGui::IsMouseDown(0)) {
      if (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) pan(double(io.MouseDelta.x) * fb_sx_, double(io.MouseDelta.y) * fb_sy_);
    } else {
      dragging_ = false;
    }
  }
  hover_world_.reset();
  hover_item_.clear();
  hover_element_.clear();
  if (!inside || io.WantCaptureMouse) return;
  if (io.MouseWheel != 0) {
    camera_.zoom_about(px, std::pow(1.2, double(io.MouseWheel)));
    view_dirty_ = true;
  }
  if (ImGui::IsMouseDoubleClicked(0)) {
    fit_view();
  } else if (ImGui::IsMouseClicked(0)) {
    dragging_ = true;
  }
  // A click without a drag pins the point under the cursor (shown as a highlight).
  if (pipeline_ && ImGui::IsMouseReleased(0) && io.MouseDragMaxDistanceSqr[0] < 9.0f) {
    pinned_ = camera_.to_world(px);
    scene_dirty_ = true;
  }
  hover_world_ = camera_.to_world(px);
  if (pipeline_) {
    const MeshInspector& mi = inspector();
    if (auto e = mi.element_at(*hover_world_)) hover_element_ = mi.describe(*e);
  }
  // The nearest drawn point within 8 pixels, for the hover readout.
  double best = 64.0;
  for (const ScenePoint& p : shown_.points) {
    if (p.role == Role::Highlight) continue;  // the pin itself
    const Vec2 d = camera_.to_pixel(p.p) - px;
    const double d2 = d.x * d.x + d.y * d.y;
    if (d2 < best) {
      best = d2;
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s at (%.6g, %.6g)", role_name(p.role), p.p.x, p.p.y);
      hover_item_ = buf;
    }
  }
}

// ---------------------------------------------------------------- frame

void ViewerApp::layout() {
  int ww = 0, wh = 0;
  glfwGetWindowSize(window_, &ww, &wh);
  glfwGetFramebufferSize(window_, &fb_w_, &fb_h_);
  win_w_ = float(std::max(ww, 1));
  win_h_ = float(std::max(wh, 1));
  fb_sx_ = float(fb_w_) / win_w_;
  fb_sy_ = float(fb_h_) / win_h_;
  const float left = std::min(330.0f * ui_scale_, win_w_ * 0.3f);
  right_w_ = std::min(340.0f * ui_scale_, win_w_ * 0.3f);
  const float bottom = std::min(250.0f * ui_scale_, win_h_ * 0.45f);
  view_ = {left, 0, std::max(1.0f, win_w_ - left - right_w_), std::max(1.0f, win_h_ - bottom)};
  const int vw = std::max(1, fb_w_ - int(std::lround(left * fb_sx_)) - int(std::lround(right_w_ * fb_sx_)));
  const int vh = std::max(1, fb_h_ - int(std::lround(bottom * fb_sy_)));
  if (vw != camera_.width || vh != camera_.height) {
    camera_.width = vw;
    camera_.height = vh;
    view_dirty_ = true;
  }
}

void ViewerApp::frame() {
  layout();
  poll_file();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGuiIO& io = ImGui::GetIO();
  if (scripted_) {
    if (!injected_.empty()) {
      script_mouse_x_ = injected_.front().x;
      script_mouse_y_ = injected_.front().y;
      script_mouse_down_ = injected_.front().down;
      injected_.pop_front();
    }
    io.MousePos = ImVec2(script_mouse_x_, script_mouse_y_);
    for (bool& d : io.MouseDown) d = false;
    io.MouseDown[0] = script_mouse_down_;
  }
  ImGui::NewFrame();
  handle_keys();
  advance_play();
  draw_left_panel();
  draw_bottom_panel();
  draw_right_panel();
  draw_error_panel();
  handle_view_mouse();
  draw_view_overlay();
  ImGui::Render();

  ensure_view_rendered();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fb_w_, fb_h_);
  glDisable(GL_SCISSOR_TEST);
  const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  glClearColor(bg.x, bg.y, bg.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  const int x0 = int(std::lround(view_.x * fb_sx_)), y0 = fb_h_ - target_h_;  // the view's block, at the top
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, target_w_, target_h_, x0, y0, x0 + target_w_, y0 + target_h_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

// ---------------------------------------------------------------- panels

void ViewerApp::draw_left_panel() {
  constexpr ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                     ImGuiWindowFlags_NoBringToFrontOnFocus;
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(view_.x, win_h_));
  ImGui::Begin("hymesh-view", nullptr, fixed | ImGuiWindowFlags_NoTitleBar);
  ImGui::TextColored(ImVec4(0.35f, 0.71f, 0.91f, 1), "hymesh-view");
  ImGui::SameLine();
  ImGui::TextDisabled("hybrid meshes step by step");

  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (ImGui::CollapsingHeader("Domain")) {
    if (!domain_name_.empty()) ImGui::TextWrapped("%s", domain_name_.c_str());
    ImGui::TextDisabled("%s", path_.empty() ? "no file" : path_.c_str());
    ImGui::BeginChild("domains", ImVec2(0, 7.2f * ImGui::GetTextLineHeightWithSpacing()), true);
    for (const std::string& d : domain_list_) {
      const std::string name = fs::path(d).filename().string();
      bool current = false;
      std::error_code ec;
      if (!path_.empty()) current = fs::equivalent(d, path_, ec);
      if (ImGui::Selectable((name + "##" + d).c_str(), current)) open(d);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", d.c_str());
    }
    if (domain_list_.empty()) ImGui::TextDisabled("no lessons/domains/*.json found");
    ImGui::EndChild();
    ImGui::SetNextItemWidth(-60.0f * ui_scale_);
    const bool enter = ImGui::InputText("##path", open_field_, sizeof open_field_, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if (ImGui::Button("Open") || enter) open(open_field_);
    if (ImGui::Button("Reload (R)")) reload();
    ImGui::SameLine();
    ImGui::Checkbox("reload on change", &watch_file_);
  }

  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (ImGui::CollapsingHeader("Layers")) {
    const auto& groups = layer_groups();
    for (int i = 0; i < int(groups.size()); ++i) {
      bool on = layers_.on(i);
      const RoleStyle& st = palette_.style(groups[size_t(i)].roles.front());
      const Rgba swatch = st.stroke.a > 0 ? st.stroke : st.fill;
      ImGui::ColorButton(("##c" + std::to_string(i)).c_str(), ImVec4(swatch.r, swatch.g, swatch.b, 1),
                         ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoPicker,
                         ImVec2(ImGui::GetFrameHeight() * 0.6f, ImGui::GetFrameHeight()));
      ImGui::SameLine();
      if (ImGui::Checkbox(groups[size_t(i)].label, &on)) set_layer(i, on);
    }
  }

  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (ImGui::CollapsingHeader("View")) {
    int pal = dark_ ? 0 : 1;
    ImGui::TextUnformatted("Palette");
    ImGui::SameLine();
    if (ImGui::RadioButton("dark", &pal, 0)) set_palette(true);
    ImGui::SameLine();
    if (ImGui::RadioButton("light (P)", &pal, 1)) set_palette(false);
    if (ImGui::Button("Fit (F)")) fit_view();
    ImGui::SameLine();
    ImGui::Text("%d x %d px, %.4g px/unit", camera_.width, camera_.height, camera_.pixels_per_unit);
    if (hover_world_) ImGui::Text("cursor  (%.6g, %.6g)", hover_world_->x, hover_world_->y);
    else ImGui::TextDisabled("cursor  outside the view");
    if (pinned_) {
      ImGui::Text("pinned  (%.6g, %.6g)", pinned_->x, pinned_->y);
      ImGui::SameLine();
      if (ImGui::SmallButton("unpin")) pinned_.reset(), scene_dirty_ = true;
    }
  }

  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (ImGui::CollapsingHeader("Export")) {
    if (export_field_[0] == 0) std::snprintf(export_field_, sizeof export_field_, "hymesh-view");
    ImGui::SetNextItemWidth(-1);
    ImGui::InputText("##export", export_field_, sizeof export_field_);
    const std::string stem = fs::path(export_field_).replace_extension().string();
    const std::string suffix = pipeline_ ? "-step" + std::to_string(pipeline_->step_count()) : "";
    if (ImGui::Button("PNG of the view")) export_view(stem + suffix + ".png");
    ImGui::SameLine();
    if (ImGui::Button("SVG")) export_view(stem + suffix + ".svg");
    ImGui::SameLine();
    ImGui::TextDisabled("mesh");
    ImGui::SameLine();
    if (ImGui::Button(".msh")) export_view(stem + suffix + ".msh");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the assembled mesh of this step, Gmsh MSH 4.1 (as hymesh mesh)");
    ImGui::SameLine();
    if (ImGui::Button(".vtu")) export_view(stem + suffix + ".vtu");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the assembled mesh of this step, VTK XML with zone and quality");
  }
  if (!status_.empty()) {
    ImGui::Separator();
    ImGui::TextWrapped("%s", status_.c_str());
  }
  ImGui::End();
}

void ViewerApp::draw_timeline_bar() {
  const auto& info = pipeline_->stages();
  const float full_w = ImGui::GetContentRegionAvail().x;
  const float h = 2.3f * ImGui::GetTextLineHeight();
  const float gap = 4.0f * ui_scale_;
  const float seg_w = (full_w - gap * float(info.size() - 1)) / float(std::max<size_t>(info.size(), 1));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const int current = pipeline_->finished() ? -1 : pipeline_->current_stage_index();
  const ImU32 accent = IM_COL32(86, 180, 233, 255), current_fill = IM_COL32(38, 88, 140, 255),
              done_fill = IM_COL32(40, 92, 74, 255);
  for (int i = 0; i < int(info.size()); ++i) {
    const StageInfo& s = info[size_t(i)];
    const ImVec2 a(origin.x + float(i) * (seg_w + gap), origin.y), b(a.x + seg_w, a.y + h);
    double frac = s.finished ? 1.0 : 0.0;
    if (i == current && pipeline_->current_stage()) frac = std::clamp(pipeline_->current_progress(), 0.0, 1.0);
    dl->AddRectFilled(a, b, IM_COL32(45, 48, 56, 255), 4.0f);
    if (frac > 0) dl->AddRectFilled(a, ImVec2(a.x + float(frac) * seg_w, b.y), i == current ? current_fill : done_fill, 4.0f);
    if (i == current) dl->AddRect(a, b, accent, 4.0f, 0, 2.0f);
    if (pipeline_->failed() && i == pipeline_->current_stage_index()) dl->AddRect(a, b, IM_COL32(230, 80, 70, 255), 4.0f, 0, 2.0f);
    char line1[160], line2[96];
    std::snprintf(line1, sizeof line1, "%d  %s", i + 1, s.title.c_str());
    if (s.started) std::snprintf(line2, sizeof line2, "%s steps%s", short_number(s.steps).c_str(), s.finished ? "  done" : i == current ? "  ..." : "");
    else std::snprintf(line2, sizeof line2, "not started");
    const ImVec4 clip(a.x + 4, a.y, b.x - 4, b.y);
    const float pad = 0.15f * ImGui::GetTextLineHeight();
    dl->AddText(nullptr, 0, ImVec2(a.x + 8, a.y + pad), IM_COL32(235, 235, 235, 255), line1, nullptr, 0, &clip);
    dl->AddText(nullptr, 0, ImVec2(a.x + 8, a.y + pad + ImGui::GetTextLineHeight()), IM_COL32(170, 175, 185, 255), line2, nullptr, 0, &clip);
    ImGui::SetCursorScreenPos(a);
    if (ImGui::InvisibleButton(("stage" + std::to_string(i)).c_str(), ImVec2(seg_w, h))) run_to_stage(s.name);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s (%s)\n%s\nclick: go to its first step", s.title.c_str(), s.name.c_str(),
                        s.started ? ("first step " + std::to_string(s.first_step) + ", " + std::to_string(s.steps) + " steps so far").c_str() : "not reached yet");
  }
  ImGui::SetCursorScreenPos(ImVec2(origin.x, origin.y + h + ImGui::GetStyle().ItemSpacing.y));
}

void ViewerApp::draw_bottom_panel() {
  constexpr ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                     ImGuiWindowFlags_NoTitleBar;
  ImGui::SetNextWindowPos(ImVec2(view_.x, view_.h));
  ImGui::SetNextWindowSize(ImVec2(win_w_ - view_.x, win_h_ - view_.h));
  ImGui::Begin("Timeline", nullptr, fixed);
  if (!pipeline_) {
    ImGui::TextDisabled("No domain loaded: pick one on the left or type a path.");
    ImGui::End();
    return;
  }
  draw_timeline_bar();

  // Transport: reset, back x100/x10/x1, play, step x1/x10/x100, end of stage, run all.
  if (ImGui::Button("|< Reset")) seek(0);
  ImGui::SameLine();
  if (ImGui::Button("-100")) step_back(100);
  ImGui::SameLine();
  if (ImGui::Button("-10")) step_back(10);
  ImGui::SameLine();
  if (ImGui::Button("< Back")) step_back(1);
  ImGui::SameLine();
  if (ImGui::Button(playing_ ? "  Pause  " : "  Play  ")) set_playing(!playing_);
  ImGui::SameLine();
  if (ImGui::Button("Step >")) step_forward(1);
  ImGui::SameLine();
  if (ImGui::Button("+10")) step_forward(10);
  ImGui::SameLine();
  if (ImGui::Button("+100")) step_forward(100);
  ImGui::SameLine();
  if (ImGui::Button("End of stage >|")) run_to_stage_end();
  ImGui::SameLine();
  if (ImGui::Button("Run all >>|")) run_all();
  ImGui::SameLine();
  ImGui::SetNextItemWidth(150.0f * ui_scale_);
  ImGui::BeginDisabled(max_speed_);
  ImGui::SliderFloat("##speed", &speed_, 1.0f, 5000.0f, "%.0f steps/s", ImGuiSliderFlags_Logarithmic);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::Checkbox("max", &max_speed_);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("as fast as possible: step for %.0f ms each frame", kPlayBudgetSeconds * 1e3);

  // Seek field, then where we are.
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Go to step");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(110.0f * ui_scale_);
  const bool go = ImGui::InputScalar("##seek", ImGuiDataType_U64, &seek_field_, nullptr, nullptr, "%llu", ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if (ImGui::Button("Go") || go) seek(seek_field_);
  ImGui::SameLine(0, 24.0f * ui_scale_);
  const std::uint64_t step = pipeline_->step_count();
  if (pipeline_->failed()) {
    ImGui::TextColored(ImVec4(0.95f, 0.45f, 0.4f, 1), "Step %llu: stopped with an error", static_cast<unsigned long long>(step));
  } else if (pipeline_->finished()) {
    ImGui::Text("Step %llu: all stages finished", static_cast<unsigned long long>(step));
  } else {
    const Stage* s = pipeline_->current_stage();
    ImGui::Text("Step %llu   stage %d/%zu  %s  %.0f%%%s", static_cast<unsigned long long>(step),
                pipeline_->current_stage_index() + 1, pipeline_->stages().size(), std::string(s->title()).c_str(),
                100.0 * pipeline_->current_progress(), playing_ ? "   playing" : "");
  }

  // Narration, newest first; a click seeks there.
  ImGui::BeginChild("narration", ImVec2(0, 0), true);
  if (narration_.empty()) ImGui::TextDisabled("Narration of each step appears here (step with Right, play with Space).");
  std::optional<std::uint64_t> target;
  for (const NarrationLine& n : narration_) {
    char head[32];
    std::snprintf(head, sizeof head, "%8llu  ", static_cast<unsigned long long>(n.step));
    const std::string label = head + (n.text.empty() ? std::string("(no narration)") : n.text) + "##n" + std::to_string(n.step);
    if (ImGui::Selectable(label.c_str(), n.step == step)) target = n.step;
    if (ImGui::IsItemHovered() && n.text.size() > 80) ImGui::SetTooltip("%s", n.text.c_str());
  }
  ImGui::EndChild();
  ImGui::End();
  if (target) seek(*target);
}

void ViewerApp::draw_right_panel() {
  constexpr ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                     ImGuiWindowFlags_NoTitleBar;
  ImGui::SetNextWindowPos(ImVec2(win_w_ - right_w_, 0));
  ImGui::SetNextWindowSize(ImVec2(right_w_, view_.h));
  ImGui::Begin("Inspector", nullptr, fixed);
  if (lesson_) draw_lesson_section();
  if (pipeline_) {
    draw_quality_section();
    ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    if (ImGui::CollapsingHeader("Element")) {
      ImGui::PushTextWrapPos(0);
      if (!hover_element_.empty()) ImGui::Text("hover: %s", hover_element_.c_str());
      else ImGui::TextDisabled("hover an element of the assembled mesh");
      if (auto e = pinned_element()) ImGui::Text("pinned: %s", inspector().describe(*e).c_str());
      else if (pinned_) ImGui::TextDisabled("the pinned point is in no element yet");
      else ImGui::TextDisabled("click to pin the element under the cursor");
      ImGui::PopTextWrapPos();
    }
    draw_parameters_section();
  }
  ImGui::End();
}

void ViewerApp::draw_lesson_section() {
  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (!ImGui::CollapsingHeader("Lesson")) return;
  const LessonBeat& beat = lesson_->beats[size_t(beat_)];
  ImGui::PushTextWrapPos(0);
  ImGui::TextDisabled("%s", lesson_->title.c_str());
  ImGui::TextColored(ImVec4(0.35f, 0.71f, 0.91f, 1), "%d/%zu  %s", beat_ + 1, lesson_->beats.size(), beat.title.c_str());
  // Markdown-lite paragraphs; the emphasis and code marks are dropped (one font).
  for (const std::string& para : markdown_lite_paragraphs(beat.text)) {
    std::string plain;
    for (char c : para)
      if (c != '*' && c != '`') plain += c;
    ImGui::TextUnformatted(plain.c_str());
  }
  ImGui::PopTextWrapPos();
  ImGui::BeginDisabled(beat_ == 0);
  if (ImGui::Button("< Previous (PgUp)")) previous_beat();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(beat_ + 1 >= int(lesson_->beats.size()));
  if (ImGui::Button("Next (PgDn) >")) next_beat();
  ImGui::EndDisabled();
  const std::uint64_t at = beat_steps_[size_t(beat_)];
  if (pipeline_ && pipeline_->step_count() != at) {
    if (ImGui::Button(("Back to the beat (step " + std::to_string(at) + ")").c_str())) go_to_beat(beat_);
  } else {
    ImGui::TextDisabled("at the beat's step %llu", static_cast<unsigned long long>(at));
  }
}

void ViewerApp::draw_parameters_section() {
  ImGui::SetNextItemOpen(!lesson_, ImGuiCond_Once);
  if (!ImGui::CollapsingHeader("Parameters")) return;
  std::vector<Parameter> all = parameters_;
  for (Parameter& p : option_parameters(options_)) all.push_back(std::move(p));
  std::optional<std::pair<std::string, std::string>> change;
  std::string group;
  const float field_w = 0.5f * ImGui::GetContentRegionAvail().x;
  for (const Parameter& p : all) {
    if (p.group != group) {
      group = p.group;
      ImGui::TextDisabled("%s", group.c_str());
    }
    ImGui::PushID(p.name.c_str());
    ImGui::SetNextItemWidth(field_w);
    if (p.kind == Parameter::Kind::Choice) {
      int c = p.choice;
      if (ImGui::BeginCombo("##v", p.value_text().c_str())) {
        for (int i = 0; i < int(p.choices.size()); ++i)
          if (ImGui::Selectable(p.choices[size_t(i)].c_str(), i == c) && i != c) change = {{p.name, p.choices[size_t(i)]}};
        ImGui::EndCombo();
      }
    } else {
      // Applied when the field is left or Enter pressed (not on every keystroke: each is a re-run).
      auto it = editing_.find(p.name);
      double v = it != editing_.end() ? it->second : p.value;
      const bool integer = p.kind == Parameter::Kind::Integer;
      const bool changed = ImGui::InputDouble("##v", &v, integer ? 1.0 : 0.0, 0.0, integer ? "%.0f" : "%.6g");
      if (changed) editing_[p.name] = v;
      const bool stepped = integer && changed && !ImGui::IsItemActive();  // a -/+ button, not typing
      if ((ImGui::IsItemDeactivatedAfterEdit() || stepped) && editing_.count(p.name)) {
        char buf[64];
        std::snprintf(buf, sizeof buf, integer ? "%.0f" : "%.10g", editing_[p.name]);
        editing_.erase(p.name);
        change = {{p.name, buf}};
      }
    }
    ImGui::SameLine();
    ImGui::TextUnformatted(p.label.c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\n%s", p.name.c_str(), p.help.c_str());
    ImGui::PopID();
  }
  if (parameters_.empty()) ImGui::TextDisabled("the domain has no density terms or zones");
  if (ImGui::Button("Reset to the file's values")) reset_parameters();
  if (!overrides_.empty()) {
    ImGui::SameLine();
    ImGui::TextDisabled("(%zu changed)", overrides_.size());
  }
  if (change) set_parameter(change->first, change->second);
}

void ViewerApp::draw_histogram(int which) {
  const QualityHistogram& h = inspector().histogram(which);
  bar_rects_[size_t(which)].clear();
  ImGui::TextUnformatted(h.title.c_str());
  if (h.total == 0) {
    ImGui::TextDisabled(which == 0 ? "no triangles in the mesh yet" : "no quadrilaterals in the mesh yet");
    return;
  }
  ImGui::TextDisabled("%zu elements, min %.3g, max %.3g", h.total, h.min, h.max);
  const int bins = int(h.counts.size());
  const float w = ImGui::GetContentRegionAvail().x, bar_h = 70.0f * ui_scale_;
  const float bar_w = w / float(bins);
  const std::size_t peak = std::max<std::size_t>(1, *std::max_element(h.counts.begin(), h.counts.end()));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  std::optional<int> clicked;
  for (int b = 0; b < bins; ++b) {
    const ImVec2 a(origin.x + float(b) * bar_w, origin.y);
    const bool selected = selected_histogram_ == which && selected_bin_ == b;
    const float fill = h.counts[size_t(b)] > 0 ? std::max(2.0f, bar_h * float(h.counts[size_t(b)]) / float(peak)) : 0.0f;
    dl->AddRectFilled(a, ImVec2(a.x + bar_w - 1, a.y + bar_h), IM_COL32(40, 43, 50, 255));
    dl->AddRectFilled(ImVec2(a.x, a.y + bar_h - fill), ImVec2(a.x + bar_w - 1, a.y + bar_h),
                      selected ? IM_COL32(204, 121, 167, 255) : IM_COL32(86, 180, 233, 255));
    ImGui::SetCursorScreenPos(a);
    if (ImGui::InvisibleButton(("bin" + std::to_string(b)).c_str(), ImVec2(std::max(1.0f, bar_w - 1), bar_h))) clicked = b;
    bar_rects_[size_t(which)].push_back({a.x, a.y, bar_w - 1, bar_h});
    if (ImGui::IsItemHovered()) {
      const double lo = h.edge(b), hi = h.edge(b + 1);
      ImGui::SetTooltip("%s%.3g to %.3g: %zu elements\nclick: highlight them", b == 0 ? "below " : "", b == 0 ? hi : lo, hi,
                        h.counts[size_t(b)]);
    }
  }
  ImGui::SetCursorScreenPos(ImVec2(origin.x, origin.y + bar_h + 2));
  ImGui::TextDisabled("%.3g", h.lo);
  ImGui::SameLine(w - ImGui::CalcTextSize("0000").x);
  ImGui::TextDisabled("%.3g", h.hi);
  if (clicked) {
    if (selected_histogram_ == which && selected_bin_ == *clicked) select_histogram_bin(-1, -1);
    else select_histogram_bin(which, *clicked);
  }
}

void ViewerApp::draw_quality_section() {
  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (!ImGui::CollapsingHeader("Quality")) return;
  const MeshInspector& mi = inspector();
  ImGui::TextDisabled("assembled mesh: %zu nodes, %zu quads, %zu triangles", mi.mesh().nodes.size(), mi.mesh().quads.size(),
                      mi.mesh().triangles.size());
  for (int k = 0; k < MeshInspector::kHistogramCount; ++k) draw_histogram(k);
  if (selected_histogram_ >= 0) {
    ImGui::Text("%zu highlighted", selected_elements_.size());
    ImGui::SameLine();
    if (ImGui::SmallButton("clear")) select_histogram_bin(-1, -1);
  }
}

void ViewerApp::draw_error_panel() {
  std::string message = error_;
  if (message.empty() && pipeline_ && pipeline_->failed()) message = "stage stopped: " + pipeline_->state().error;
  if (message.empty()) return;
  const float margin = 12.0f * ui_scale_;
  ImGui::SetNextWindowPos(ImVec2(view_.x + margin, view_.y + margin + 2.0f * ImGui::GetTextLineHeight()));
  ImGui::SetNextWindowSize(ImVec2(view_.w - 2 * margin, 0));
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.35f, 0.08f, 0.08f, 0.95f));
  ImGui::PushStyleColor(ImGuiCol_Border, ImVec4(0.9f, 0.3f, 0.3f, 1));
  ImGui::Begin("Error", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::PushTextWrapPos(0);
  ImGui::TextUnformatted(message.c_str());
  ImGui::PopTextWrapPos();
  if (!error_.empty()) {
    ImGui::TextDisabled(error_is_parameter_ ? "The last good state is still shown; change the value or reset the parameters."
                        : pipeline_         ? "The last good state is still shown; fix the file (it is reloaded on save) or open another."
                                            : "Nothing loaded yet; fix the file (it is reloaded on save) or open another.");
    if (ImGui::Button("Dismiss (Esc)")) error_.clear();
  }
  ImGui::End();
  ImGui::PopStyleColor(2);
}

void ViewerApp::draw_view_overlay() {
  if (!hover_world_ && hover_item_.empty() && hover_element_.empty()) return;
  const float pad = 8.0f * ui_scale_;
  ImGui::SetNextWindowPos(ImVec2(view_.x + view_.w - pad, view_.y + view_.h - pad), 0, ImVec2(1, 1));
  ImGui::SetNextWindowBgAlpha(0.7f);
  ImGui::Begin("##hover", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings |
                                       ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  if (hover_world_) ImGui::Text("(%.6g, %.6g)", hover_world_->x, hover_world_->y);
  if (!hover_element_.empty()) ImGui::TextUnformatted(hover_element_.c_str());
  if (!hover_item_.empty()) ImGui::TextUnformatted(hover_item_.c_str());
  ImGui::End();
}

}  // namespace hymesh::viewer
