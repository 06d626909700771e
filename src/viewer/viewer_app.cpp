// The viewer's window logic (see viewer_app.hpp): the layout of the three fixed windows around
// the view and which panels each holds, keys, the mouse over the view (zoom, pan, pin, hover),
// the script's injected mouse, and one frame. No paper equation: presentation only.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#ifdef __EMSCRIPTEN__
#include <emscripten/html5.h>
#endif

#include "viewer/viewer_app.hpp"

#include "viewer/panels/panels.hpp"
#include "viewer/ui_fonts.hpp"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <imgui_internal.h>  // the windows' content extents, for the layout check

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace hymesh::viewer {

ViewerApp::ViewerApp(GLFWwindow* window, bool scripted, float screen_scale, float user_scale)
    : window_(window), scripted_(scripted), session_(scripted, glfwGetTime), view_(std::make_unique<ViewTarget>(session_)) {
  ui_.screen_scale = screen_scale;
  ui_.user_scale = ui_.scale_field = user_scale;
  ui_.scale = std::clamp(screen_scale * user_scale, kMinUiScale, kMaxUiScale);
  built_scale_ = ui_fonts().scale;
  session_.on_load = [this](const std::string& path, bool ok, bool new_file) {
    std::snprintf(ui_.open_field, sizeof ui_.open_field, "%s", path.c_str());
    if (!session_.in_lesson()) view_->end_lesson();
    if (new_file) view_->request_fit();
    if (ok) ui_.editing.clear();
  };
  session_.on_beat = [this] {
    view_->apply_beat(session_.lesson()->beats[size_t(session_.beat())], session_.beat_view());
  };
}

void ViewerApp::save_window_png(const std::string& path) const { ViewTarget::save_window_png(path, fb_w_, fb_h_); }

// ---------------------------------------------------------------- input

void ViewerApp::clear_selection() {
  session_.pin(std::nullopt);
  session_.select_histogram_bin(-1, -1);
  session_.dismiss_error();
}

void ViewerApp::press_key(const KeyChord& key) {
  const KeyBinding* b = binding_of(key);
  if (!b) return;
  const std::uint64_t n = key.ctrl ? 100 : key.shift ? 10 : 1;
  switch (b->command) {
    case KeyCommand::StepForward: session_.step_forward(n); break;
    case KeyCommand::StepBack: session_.step_back(n); break;
    case KeyCommand::PlayPause: session_.set_playing(!session_.playing()); break;
    case KeyCommand::Reset: session_.seek(0); break;
    case KeyCommand::RunAll: session_.run_all(); break;
    case KeyCommand::NextBeatOrStageEnd:
      if (session_.in_lesson()) session_.next_beat();
      else session_.run_to_stage_end();
      break;
    case KeyCommand::PreviousBeat:
      if (session_.in_lesson()) session_.previous_beat();
      break;
    case KeyCommand::Fit: view_->fit(); break;
    case KeyCommand::Reload: session_.reload(); break;
    case KeyCommand::Palette: view_->set_palette(!view_->dark()); break;
    case KeyCommand::ZoomIn: view_->zoom(1.25); break;
    case KeyCommand::ZoomOut: view_->zoom(0.8); break;
    case KeyCommand::Dismiss:
      if (ui_.show_help) ui_.show_help = false;
      else clear_selection();
      break;
    case KeyCommand::Help: ui_.show_help = !ui_.show_help; break;
    case KeyCommand::Presentation: ui_.presentation = !ui_.presentation; break;
    case KeyCommand::Fullscreen: toggle_fullscreen(); break;
    case KeyCommand::Follow: view_->set_follow(!view_->follow()); break;
    case KeyCommand::NextRejection: session_.run_until({UntilKind::Rejection, {}}); break;
    case KeyCommand::NextFlip: session_.run_until({UntilKind::Flip, {}}); break;
    case KeyCommand::NextFold: session_.run_until({UntilKind::Fold, {}}); break;
    case KeyCommand::NextRefusal: session_.run_until({UntilKind::Refusal, {}}); break;
    case KeyCommand::NextStageStep: session_.run_until({UntilKind::Stage, Pipeline::stage_names()[size_t(ui_.until_stage)]}); break;
  }
}

void ViewerApp::toggle_fullscreen() {
#ifdef __EMSCRIPTEN__
  // The page's canvas: the browser's own full screen (emscripten's GLFW has no monitors to switch to).
  EmscriptenFullscreenChangeEvent state{};
  if (emscripten_get_fullscreen_status(&state) == EMSCRIPTEN_RESULT_SUCCESS && state.isFullscreen) emscripten_exit_fullscreen();
  else emscripten_request_fullscreen("#canvas", true);
  return;
#endif
  if (glfwGetWindowMonitor(window_)) {
    glfwSetWindowMonitor(window_, nullptr, windowed_[0], windowed_[1], windowed_[2], windowed_[3], GLFW_DONT_CARE);
    return;
  }
  GLFWmonitor* monitor = glfwGetPrimaryMonitor();
  const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
  if (!mode) return;
  glfwGetWindowPos(window_, &windowed_[0], &windowed_[1]);
  glfwGetWindowSize(window_, &windowed_[2], &windowed_[3]);
  glfwSetWindowMonitor(window_, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
}

void ViewerApp::inject_click(double x, double y) {
  const auto fx = float(x), fy = float(y);
  injected_.push_back({fx, fy, false});  // hover first, as a real pointer would
  injected_.push_back({fx, fy, true});
  injected_.push_back({fx, fy, false});
}

bool ViewerApp::click_histogram_bar(int which, int bin) {
  const std::vector<Rect>& bars = ui_.bar_rects[size_t(which)];
  if (bin < 0 || bin >= int(bars.size())) return false;
  const Rect& r = bars[size_t(bin)];
  inject_click(double(r.x + 0.5f * r.w), double(r.y + 0.5f * r.h));
  return true;
}

void ViewerApp::handle_keys() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard || io.WantTextInput) return;
  for (const KeyBinding& b : key_bindings())
    for (int k : b.keys)
      if (ImGui::IsKeyPressed(k, b.repeats) && (!b.shift_required || io.KeyShift)) {
        press_key({k, io.KeyShift, io.KeyCtrl});
        break;
      }
}

void ViewerApp::handle_view_mouse() {
  const ImGuiIO& io = ImGui::GetIO();
  const ImVec2 m = io.MousePos;
  const Rect& v = ui_.view;
  const bool inside = m.x >= v.x && m.y >= v.y && m.x < v.x + v.w && m.y < v.y + v.h;
  const Vec2 px{(double(m.x) - v.x) * fb_sx_, (double(m.y) - v.y) * fb_sy_};
  if (dragging_) {
    if (ImGui::IsMouseDown(0)) {
      if (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) view_->pan(double(io.MouseDelta.x) * fb_sx_, double(io.MouseDelta.y) * fb_sy_);
    } else {
      dragging_ = false;
    }
  }
  ui_.hover_world.reset();
  ui_.hover_item.clear();
  ui_.hover_element.clear();
  if (!inside || io.WantCaptureMouse) return;
  const Camera& camera = view_->camera();
  if (io.MouseWheel != 0) view_->zoom_about(px, std::pow(1.2, double(io.MouseWheel)));
  if (ImGui::IsMouseDoubleClicked(0)) {
    view_->fit();
  } else if (ImGui::IsMouseClicked(0)) {
    dragging_ = true;
  }
  // A click without a drag pins the point under the cursor (shown as a highlight), or, while an
  // exercise asks, is the guess (an edge is picked within 8 pixels).
  if (session_.loaded() && ImGui::IsMouseReleased(0) && io.MouseDragMaxDistanceSqr[0] < 9.0f) {
    if (session_.exercise_asking())
      session_.exercise_click(camera.to_world(px), dist(camera.to_world(px), camera.to_world(px + Vec2{8.0 * fb_sx_, 0})));
    else
      session_.pin(camera.to_world(px), kPinTolerancePixels / camera.pixels_per_unit);
  }
  ui_.hover_world = camera.to_world(px);
  if (session_.loaded()) {
    const MeshInspector& mi = session_.inspector();
    if (auto e = mi.element_at(*ui_.hover_world)) ui_.hover_element = mi.describe(*e);
  }
  // The nearest drawn point within 8 pixels, for the hover readout.
  double best = 64.0;
  for (const ScenePoint& p : view_->shown().points) {
    if (p.role == Role::Highlight) continue;  // the pin itself
    const Vec2 d = camera.to_pixel(p.p) - px;
    const double d2 = d.x * d.x + d.y * d.y;
    if (d2 < best) {
      best = d2;
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s at (%.6g, %.6g)", role_name(p.role), p.p.x, p.p.y);
      ui_.hover_item = buf;
    }
  }
}

std::string ViewerApp::report() const {
  int ww = 0, wh = 0, fw = 0, fh = 0, mw = 0, mh = 0;
  glfwGetWindowSize(window_, &ww, &wh);
  glfwGetFramebufferSize(window_, &fw, &fh);
  if (GLFWmonitor* m = glfwGetPrimaryMonitor())
    if (const GLFWvidmode* mode = glfwGetVideoMode(m)) mw = mode->width, mh = mode->height;
  const BBox v = view_->camera().visible_world();
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "window %dx%d, framebuffer %dx%d, monitor %dx%d, fullscreen %s, ui-scale %.3g, canvas-scale %.3g, follow %s, "
                "view [%.6g %.6g %.6g %.6g], go-to-step %llu, step %llu, granularity %s, sub-step %zu, "
                "frames %llu, redrawn %llu, mesh drawn %llu",
                ww, wh, fw, fh, mw, mh, glfwGetWindowMonitor(window_) ? "on" : "off", double(ui_.scale),
                double(view_->canvas_scale()), view_->follow() ? "on" : "off", v.lo.x, v.lo.y, v.hi.x, v.hi.y,
                static_cast<unsigned long long>(ui_.seek_field), static_cast<unsigned long long>(session_.step()),
                session_.sub_steps() ? "sub-step" : "operation",
                session_.pipeline() ? session_.pipeline()->sub_step() : std::size_t{0},
                static_cast<unsigned long long>(frames_), static_cast<unsigned long long>(redraws_),
                static_cast<unsigned long long>(view_->draws()));
  return buf;
}

// ---------------------------------------------------------------- frame

// What ImGui would draw: its vertices, indices and commands (clip boxes, textures, ranges). Equal
// hashes: the same picture.
static std::uint64_t draw_data_hash(const ImDrawData& d) {
  std::uint64_t h = 1469598103934665603ull;
  auto add = [&h](const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  add(&d.DisplayPos, sizeof d.DisplayPos);
  add(&d.DisplaySize, sizeof d.DisplaySize);
  add(&d.FramebufferScale, sizeof d.FramebufferScale);
  for (int k = 0; k < d.CmdListsCount; ++k) {
    const ImDrawList& l = *d.CmdLists[k];
    add(l.VtxBuffer.Data, size_t(l.VtxBuffer.Size) * sizeof(ImDrawVert));
    add(l.IdxBuffer.Data, size_t(l.IdxBuffer.Size) * sizeof(ImDrawIdx));
    for (const ImDrawCmd& c : l.CmdBuffer) {
      add(&c.ClipRect, sizeof c.ClipRect);
      add(&c.TextureId, sizeof c.TextureId);
      add(&c.VtxOffset, sizeof c.VtxOffset);
      add(&c.IdxOffset, sizeof c.IdxOffset);
      add(&c.ElemCount, sizeof c.ElemCount);
      const bool callback = c.UserCallback != nullptr;
      add(&callback, sizeof callback);
    }
  }
  return h;
}

void ViewerApp::layout() {
  int ww = 0, wh = 0;
  glfwGetWindowSize(window_, &ww, &wh);
  glfwGetFramebufferSize(window_, &fb_w_, &fb_h_);
  ui_.win_w = float(std::max(ww, 1));
  ui_.win_h = float(std::max(wh, 1));
  fb_sx_ = float(fb_w_) / ui_.win_w;
  fb_sy_ = float(fb_h_) / ui_.win_h;
  view_->set_canvas_scale(ui_.scale * fb_sx_);
  // The side windows give up width first on a narrow window (a 1024-pixel projector), down to
  // what their rows need.
  const float left = std::min({330.0f * ui_.scale, std::max(250.0f * ui_.scale, ui_.win_w * 0.22f), ui_.win_w * 0.3f});
  ui_.right_w = std::min({340.0f * ui_.scale, std::max(260.0f * ui_.scale, ui_.win_w * 0.24f), ui_.win_w * 0.3f});
  // The bottom window is as tall as its timeline (one to three rows of stages, one or two of
  // buttons) and four narration lines need, at least 250 at scale 1, at most half the window.
  const float bottom = std::min(std::max(250.0f * ui_.scale, ui_.bottom_needed), ui_.win_h * 0.5f);
  if (ui_.presentation) {  // the view is the whole window
    ui_.view = {0, 0, ui_.win_w, ui_.win_h};
    view_->set_viewport(std::max(1, fb_w_), std::max(1, fb_h_));
    return;
  }
  ui_.view = {left, 0, std::max(1.0f, ui_.win_w - left - ui_.right_w), std::max(1.0f, ui_.win_h - bottom)};
  const int vw = std::max(1, fb_w_ - int(std::lround(left * fb_sx_)) - int(std::lround(ui_.right_w * fb_sx_)));
  const int vh = std::max(1, fb_h_ - int(std::lround(bottom * fb_sy_)));
  view_->set_viewport(vw, vh);
}

// ImGui names a child window "Parent/child_0123ABCD"; the hash is dropped.
static std::string window_label(const char* name) {
  std::string s = name;
  for (size_t slash = s.find('/'); slash != std::string::npos; slash = s.find('/', slash + 1)) {
    const size_t under = s.rfind('_');
    if (under != std::string::npos && under > slash && s.size() - under == 9) s.erase(under);
  }
  return s;
}

void ViewerApp::check_layout() {
  layout_problems_.clear();
  const ImGuiContext& g = *GImGui;
  for (const ImGuiWindow* w : g.Windows) {
    if (!w->Active || w->Hidden) continue;
    if (w->Flags & (ImGuiWindowFlags_Tooltip | ImGuiWindowFlags_Popup | ImGuiWindowFlags_AlwaysAutoResize)) continue;
    const std::string name = window_label(w->Name);
    char buf[160];
    const float over_x = w->DC.CursorMaxPos.x - w->WorkRect.Max.x;
    if (over_x > 1.0f) {
      std::snprintf(buf, sizeof buf, "content %.0f px wide in %.0f px", double(w->DC.CursorMaxPos.x - w->WorkRect.Min.x),
                    double(w->WorkRect.GetWidth()));
      layout_problems_.push_back({name, buf});
    }
    const bool scrolls = (w->Flags & ImGuiWindowFlags_ChildWindow) || name == "hymesh-view" || name == "Inspector";  // not Timeline, Help, Caption
    const float over_y = w->DC.CursorMaxPos.y - (w->InnerRect.Max.y - w->WindowPadding.y);
    if (!scrolls && over_y > 1.0f) {
      std::snprintf(buf, sizeof buf, "content %.0f px taller than the window", double(over_y));
      layout_problems_.push_back({name, buf});
    }
  }
  layout_problems_.insert(layout_problems_.end(), ui_.cut.begin(), ui_.cut.end());
}

// The fonts hold the open lesson's characters too, beyond the fixed ranges (ui_fonts.hpp).
void ViewerApp::apply_scale() {
  ui_.scale = std::clamp(ui_.screen_scale * ui_.user_scale, kMinUiScale, kMaxUiScale);
  const std::string lesson = session_.in_lesson() ? session_.lesson()->file : std::string();
  if (ui_.scale == built_scale_ && lesson == built_lesson_) return;
  std::string text;
  if (const Lesson* l = session_.lesson()) {
    text = l->title;
    for (const LessonBeat& b : l->beats) text += b.title + b.text;
  }
  build_ui_fonts(ui_.scale, text, frames_ > 0);
  built_scale_ = ui_.scale;
  built_lesson_ = lesson;
}

bool ViewerApp::frame() {
  apply_scale();
  ++frames_;
  layout();
  session_.poll_file();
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
  ui_.cut.clear();
  handle_keys();
  session_.advance_play();
  if (ui_.presentation) {
    draw_presentation_caption(*this);
  } else {
    draw_left_window(*this);
    draw_bottom_window(*this);
    draw_right_window(*this);
  }
  draw_error_panel(*this);
  handle_view_mouse();
  draw_hover_overlay(*this);
  if (ui_.show_help) draw_help_overlay(*this);
  check_layout();
  ImGui::Render();
  if (std::string title = session_.window_title(); title != window_title_) {
    window_title_ = std::move(title);
    glfwSetWindowTitle(window_, window_title_.c_str());
  }

  view_->render();
  // (an export may have drawn the view between frames: its draw count tells)
  const std::uint64_t hash = draw_data_hash(*ImGui::GetDrawData());
  if (view_->draws() == drawn_view_ && !force_redraw_ && hash == drawn_hash_) return false;  // on screen already
  force_redraw_ = false;
  drawn_hash_ = hash;
  drawn_view_ = view_->draws();
  ++redraws_;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fb_w_, fb_h_);
  glDisable(GL_SCISSOR_TEST);
  const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  glClearColor(bg.x, bg.y, bg.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  view_->blit_to_window(int(std::lround(ui_.view.x * fb_sx_)), fb_h_ - view_->height());  // the view's block, at the top
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  return true;
}

}  // namespace hymesh::viewer
