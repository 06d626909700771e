// The browser build's entry point (cmake/web.cmake; it replaces main.cpp there, which the native
// viewer keeps): opens a GLFW window on the page's canvas with a WebGL2 (OpenGL ES 3.0) context,
// sets up Dear ImGui, runs the same ViewerApp one frame per animation frame
// (emscripten_set_main_loop), and follows the canvas' size on the page. The page's URL
// parameters arrive as arguments (web/hymesh-page.js): --lesson NN|FILE, --beat N (1-based),
// --domain NAME|FILE, --step N. The C functions below are the page's JavaScript API
// (window.hymesh in hymesh-page.js): step, back, seek, state, open, export, canvas_png. No paper
// equation.
#ifdef __EMSCRIPTEN__
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <emscripten/emscripten.h>
#include <emscripten/html5.h>

#include "io/stage_position.hpp"
#include "viewer/ui_fonts.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

namespace {

namespace fs = std::filesystem;
using hymesh::viewer::ViewerApp;

constexpr const char* kLessonDir = "/hymesh/lessons";
constexpr const char* kDomainDir = "/hymesh/lessons/domains";

GLFWwindow* g_window = nullptr;
std::unique_ptr<ViewerApp> g_app;
std::string g_state;  // the last state() text, alive until the next call
double g_start_ms = 0, g_first_frame_ms = -1;
std::uint64_t g_frames = 0;

// "04" -> /hymesh/lessons/04-the-h-mapping.json; a path as it is.
std::string lesson_path(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  std::error_code ec;
  std::vector<std::string> found;
  for (fs::directory_iterator it(kLessonDir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string f = it->path().filename().string();
    if (it->path().extension() == ".json" && (f == name || f == name + ".json" || f.starts_with(name + "-")))
      found.push_back(it->path().string());
  }
  std::sort(found.begin(), found.end());
  return found.empty() ? std::string(kLessonDir) + "/" + name + ".json" : found.front();
}

std::string domain_path(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  return std::string(kDomainDir) + "/" + (name.ends_with(".json") ? name : name + ".json");
}

void on_drop(GLFWwindow*, int count, const char** paths) {
  if (g_app && count > 0) g_app->session().open(paths[0]);
}

// The canvas' CSS size: the window follows it (the page lays the canvas out).
void follow_canvas_size() {
  double cw = 0, ch = 0;
  if (emscripten_get_element_css_size("#canvas", &cw, &ch) != EMSCRIPTEN_RESULT_SUCCESS) return;
  const int w = std::max(320, int(std::lround(cw))), h = std::max(240, int(std::lround(ch)));
  int ww = 0, wh = 0;
  glfwGetWindowSize(g_window, &ww, &wh);
  if (w != ww || h != wh) glfwSetWindowSize(g_window, w, h);
}

void frame() {
  follow_canvas_size();
  g_app->frame();
  glfwSwapBuffers(g_window);
  if (g_frames++ == 0) {
    g_first_frame_ms = emscripten_get_now() - g_start_ms;
    EM_ASM({ if (Module.onFirstFrame) Module.onFirstFrame(); });
  }
}

// The beat's caption as `hymesh lesson` writes it under the figure.
std::string beat_caption(const hymesh::viewer::Session& s) {
  if (!s.in_lesson() || !s.pipeline()) return {};
  const hymesh::LessonBeat& beat = s.lesson()->beats[std::size_t(s.beat())];
  hymesh::Pipeline::DrawOptions options;
  options.stage_start = hymesh::is_stage_start(beat.at);
  std::string caption = s.pipeline()->caption(options);
  for (const std::string& o : beat.overrides) caption += " · " + o;
  return caption;
}

}  // namespace

extern "C" {

EMSCRIPTEN_KEEPALIVE void hymesh_step(double n) {
  if (!g_app) return;
  if (n >= 0) g_app->session().step_forward(std::uint64_t(n));
  else g_app->session().step_back(std::uint64_t(-n));
}

EMSCRIPTEN_KEEPALIVE void hymesh_seek(double n) {
  if (g_app) g_app->session().seek(std::uint64_t(std::max(0.0, n)));
}

EMSCRIPTEN_KEEPALIVE void hymesh_beat(int n) {
  if (g_app) g_app->session().go_to_beat(n - 1);
}

EMSCRIPTEN_KEEPALIVE void hymesh_open(const char* path) {
  if (g_app) g_app->session().open(path);
}

EMSCRIPTEN_KEEPALIVE void hymesh_open_lesson(const char* name) {
  if (g_app) g_app->session().open_lesson(lesson_path(name));
}

EMSCRIPTEN_KEEPALIVE void hymesh_presentation(int on) {
  if (g_app) g_app->ui().presentation = on != 0;
}

// The view as PATH (.png, .svg, .msh, .vtu) in the page's memory file system; 1 when written.
EMSCRIPTEN_KEEPALIVE int hymesh_export(const char* path) {
  return g_app && g_app->view().export_file(path) ? 1 : 0;
}

// Draws a frame and writes the canvas' pixels as drawn (read back before the browser shows them)
// to PATH as a PNG, as the native viewer's --screenshot does.
EMSCRIPTEN_KEEPALIVE void hymesh_canvas_png(const char* path) {
  if (!g_app) return;
  g_app->request_redraw();  // drawn even if nothing changed: the canvas is read back now
  g_app->frame();
  g_app->save_window_png(path);
}

// Touch (the page's touch handlers; emscripten's GLFW has no touch): a pinch zooms by FACTOR about
// the canvas point (x, y) and a one-finger drag pans by (dx, dy), in CSS pixels from the canvas'
// top left, on the same view the mouse wheel and drag move. Points outside the view are ignored.
EMSCRIPTEN_KEEPALIVE void hymesh_touch_zoom(double x, double y, double factor) {
  if (!g_app || !(factor > 0) || !std::isfinite(factor)) return;
  const hymesh::viewer::Rect& v = g_app->ui().view;
  if (x < v.x || y < v.y || x >= v.x + v.w || y >= v.y + v.h) return;
  int fw = 0, fh = 0, ww = 0, wh = 0;
  glfwGetFramebufferSize(g_window, &fw, &fh);
  glfwGetWindowSize(g_window, &ww, &wh);
  const double sx = ww > 0 ? double(fw) / ww : 1.0, sy = wh > 0 ? double(fh) / wh : 1.0;
  g_app->view().zoom_about({(x - v.x) * sx, (y - v.y) * sy}, factor);
}

EMSCRIPTEN_KEEPALIVE void hymesh_touch_pan(double dx, double dy) {
  if (!g_app || !std::isfinite(dx) || !std::isfinite(dy)) return;
  int fw = 0, fh = 0, ww = 0, wh = 0;
  glfwGetFramebufferSize(g_window, &fw, &fh);
  glfwGetWindowSize(g_window, &ww, &wh);
  const double sx = ww > 0 ? double(fw) / ww : 1.0, sy = wh > 0 ? double(fh) / wh : 1.0;
  g_app->view().pan(dx * sx, dy * sy);
}

// One JSON object: where the session stands, what the page shows and where the view lies on the
// canvas (framebuffer pixels, from the top left).
EMSCRIPTEN_KEEPALIVE const char* hymesh_state() {
  nlohmann::json j;
  if (!g_app) return "{}";
  hymesh::viewer::Session& s = g_app->session();
  const hymesh::viewer::PipelinePosition p = s.position();
  j["loaded"] = s.loaded();
  j["path"] = s.path();
  j["domain"] = s.domain_name();
  j["step"] = s.step();
  j["stage"] = p.stage_name;
  j["stage_title"] = p.stage_title;
  j["stage_index"] = p.stage_index;
  j["finished"] = p.finished;
  j["failed"] = p.failed;
  j["error"] = s.error();
  j["status"] = s.status();
  j["summary"] = s.summary();
  j["caption"] = s.pipeline() ? s.pipeline()->caption() : std::string();
  if (s.in_lesson()) {
    j["lesson"] = s.lesson()->file;
    j["lesson_title"] = s.lesson()->title;
    j["beat"] = s.beat() + 1;
    j["beats"] = s.lesson()->beats.size();
    j["beat_title"] = s.lesson()->beats[std::size_t(s.beat())].title;
    j["beat_caption"] = beat_caption(s);
  }
  const hymesh::viewer::UiState& ui = g_app->ui();
  int fw = 0, fh = 0, ww = 0, wh = 0;
  glfwGetFramebufferSize(g_window, &fw, &fh);
  glfwGetWindowSize(g_window, &ww, &wh);
  const double sx = ww > 0 ? double(fw) / ww : 1.0;
  j["canvas"] = {fw, fh};
  j["view"] = {std::lround(ui.view.x * sx), 0, g_app->view().width(), g_app->view().height()};
  const hymesh::Camera& camera = g_app->view().camera();
  j["camera"] = {{"center", {camera.center.x, camera.center.y}}, {"pixels_per_unit", camera.pixels_per_unit}};
  j["presentation"] = ui.presentation;
  j["frames"] = g_frames;
  j["first_frame_ms"] = g_first_frame_ms;
  g_state = j.dump();
  return g_state.c_str();
}

}  // extern "C"

int main(int argc, char** argv) {
  g_start_ms = emscripten_get_now();
  std::string lesson, domain;
  int beat = 0;
  long long step = -1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--lesson") lesson = v;
    else if (a == "--domain") domain = v;
    else if (a == "--beat") beat = std::atoi(v.c_str());
    else if (a == "--step") step = std::atoll(v.c_str());
    else std::fprintf(stderr, "hymesh-view: unknown page parameter '%s'\n", a.c_str());
  }
  glfwSetErrorCallback([](int code, const char* what) { std::fprintf(stderr, "hymesh-view: GLFW error %d: %s\n", code, what); });
  if (!glfwInit()) {
    std::fprintf(stderr, "hymesh-view: cannot initialise GLFW\n");
    return 1;
  }
  double cw = 1400, ch = 900;
  emscripten_get_element_css_size("#canvas", &cw, &ch);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  g_window = glfwCreateWindow(std::max(320, int(cw)), std::max(240, int(ch)), "hymesh", nullptr, nullptr);
  if (!g_window) {
    std::fprintf(stderr, "hymesh-view: cannot create a WebGL2 context\n");
    return 1;
  }
  glfwMakeContextCurrent(g_window);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  hymesh::viewer::build_ui_fonts(1.0f, "", false);
  ImGui_ImplGlfw_InitForOpenGL(g_window, true);
  ImGui_ImplOpenGL3_Init("#version 300 es");
  try {
    g_app = std::make_unique<ViewerApp>(g_window, false, 1.0f, 1.0f);
    g_app->session().watch_file = false;  // the page's files do not change behind its back
    glfwSetDropCallback(g_window, on_drop);
    if (!lesson.empty()) {
      g_app->session().open_lesson(lesson_path(lesson));
      if (beat > 0) g_app->session().go_to_beat(beat - 1);
    } else if (!domain.empty()) {
      g_app->session().open(domain_path(domain));
    }
    if (step >= 0) g_app->session().seek(std::uint64_t(step));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hymesh-view: %s\n", e.what());
    return 1;
  }
  emscripten_set_main_loop(frame, 0, false);
  return 0;
}
#endif
