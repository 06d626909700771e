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

void ViewerApp::open(const std::string& path, bool keep_step) {
  const std::uint64_t old_step = pipeline_ ? pipeline_->step_count() : 0;
  auto time = modification_time(path);
  try {
    auto domain = std::make_shared<const Domain>(read_domain_file(path));
    auto p = std::make_unique<Pipeline>(domain);
    const bool same_file = path == path_;
    if (keep_step) p->seek(old_step);
    pipeline_ = std::move(p);
    domain_name_ = domain->name;
    path_ = path;
    error_.clear();
    status_ = (keep_step ? "reloaded " : "opened ") + path;
    narration_.clear();
    if (pipeline_->step_count() > 0) record_step();
    if (!same_file) need_fit_ = true;
    playing_ = false;
    scene_dirty_ = true;
    std::snprintf(open_field_, sizeof open_field_, "%s", path.c_str());
    std::string title = "hymesh-view - " + fs::path(path).filename().string();
    glfwSetWindowTitle(window_, title.c_str());
  } catch (const std::exception& e) {
    error_ = e.what();
    if (!pipeline_) path_ = path;  // nothing good yet: watch this file for a fix
    std::snprintf(open_field_, sizeof open_field_, "%s", path.c_str());
  }
  if (path == path_) mtime_ = time;
  refresh_domain_list();
}

void ViewerApp::reload() {
  if (!path_.empty()) open(path_, true);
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
  if (pinned_) shown_.points.push_back({*pinned_, Role::Highlight});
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
    } else {
      throw std::runtime_error(path + ": the file name must end in .png or .svg");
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
  }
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
    case GLFW_KEY_PAGE_DOWN: run_to_stage_end(); break;
    case GLFW_KEY_F: fit_view(); break;
    case GLFW_KEY_R: reload(); break;
    case GLFW_KEY_P: set_palette(!dark_); break;
    case GLFW_KEY_EQUAL: case GLFW_KEY_KP_ADD: zoom(1.25); break;
    case GLFW_KEY_MINUS: case GLFW_KEY_KP_SUBTRACT: zoom(0.8); break;
    case GLFW_KEY_ESCAPE:
      pinned_.reset();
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
                             GLFW_KEY_PAGE_DOWN, GLFW_KEY_F, GLFW_KEY_R, GLFW_KEY_P, GLFW_KEY_EQUAL,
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
  const float left = std::min(330.0f * ui_scale_, win_w_ * 0.4f);
  const float bottom = std::min(250.0f * ui_scale_, win_h_ * 0.45f);
  view_ = {left, 0, std::max(1.0f, win_w_ - left), std::max(1.0f, win_h_ - bottom)};
  const int vw = std::max(1, fb_w_ - int(std::lround(left * fb_sx_)));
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
  const int x0 = fb_w_ - target_w_, y0 = fb_h_ - target_h_;  // the view is the top-right block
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
    if (i == current && pipeline_->current_stage()) frac = std::clamp(pipeline_->current_stage()->progress(), 0.0, 1.0);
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
  ImGui::SetNextWindowSize(ImVec2(view_.w, win_h_ - view_.h));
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
                100.0 * s->progress(), playing_ ? "   playing" : "");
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
    ImGui::TextDisabled(pipeline_ ? "The last good state is still shown; fix the file (it is reloaded on save) or open another."
                                  : "Nothing loaded yet; fix the file (it is reloaded on save) or open another.");
    if (ImGui::Button("Dismiss (Esc)")) error_.clear();
  }
  ImGui::End();
  ImGui::PopStyleColor(2);
}

void ViewerApp::draw_view_overlay() {
  if (!hover_world_ && hover_item_.empty()) return;
  const float pad = 8.0f * ui_scale_;
  ImGui::SetNextWindowPos(ImVec2(view_.x + view_.w - pad, view_.y + view_.h - pad), 0, ImVec2(1, 1));
  ImGui::SetNextWindowBgAlpha(0.7f);
  ImGui::Begin("##hover", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings |
                                       ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  if (hover_world_) ImGui::Text("(%.6g, %.6g)", hover_world_->x, hover_world_->y);
  if (!hover_item_.empty()) ImGui::TextUnformatted(hover_item_.c_str());
  ImGui::End();
}

}  // namespace hymesh::viewer
