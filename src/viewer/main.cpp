// hymesh-view: the interactive viewer's entry point. Parses the command line, opens a GLFW
// window with an OpenGL 3.3 core context, sets up Dear ImGui (scaled for high-DPI screens), and
// either runs interactively or plays a script (one command a frame or more, then a screenshot of
// the window, then exit 0; a script error exits 2 with FILE:LINE). No paper equation.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "viewer/script.hpp"
#include "viewer/ui_fonts.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace {

using hymesh::viewer::ScriptCommand;
using hymesh::viewer::ScriptOp;
using hymesh::viewer::ViewerApp;

constexpr const char* kUsage =
    "usage: hymesh-view [DOMAIN.json | --lesson LESSON.json] [--size WxH] [--ui-scale F]\n"
    "                   [--script SCRIPT] [--screenshot OUT.png] [--check-layout]\n"
    "Steps through the mesh generation of a domain in a window. With --script, runs the script's\n"
    "commands (step N, back N, seek N, play FRAMES, speed S|max, stage NAME, layer NAME on|off,\n"
    "zoom F, pan DX DY, click X Y, key NAME, frames N, open PATH, reload, palette dark|light,\n"
    "export OUT.png|.svg|.msh|.vtu, set NAME VALUE, reset-parameters, histogram min-angle|jacobian\n"
    "BIN|off, click-bar min-angle|jacobian BIN, beat N, next, prev, ui-scale F, compare PATH=VALUE...|off,\n"
    "report), saves the window\n"
    "to --screenshot and exits.\n"
    "--size: the window in screen pixels (times the screen's content scale, never beyond its work area).\n"
    "--ui-scale F (0.5 to 4, default 1): panels, fonts and the canvas' lines, markers and labels F times\n"
    "larger, on top of the screen's content scale (the View panel's UI scale slider).\n"
    "--check-layout (implies the script mode): prints 'hymesh-view: clipped: WINDOW: WHAT' for every\n"
    "panel whose content does not fit, after each script command, and exits 3 if there was one.";

struct Options {
  std::string file;
  std::optional<std::string> lesson;
  int width = 1400, height = 900;
  float ui_scale = 1;
  std::optional<std::string> script, screenshot;
  bool check_layout = false;
};

struct UsageError {
  std::string message;
};

Options parse_args(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError{a + " needs a value"};
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::puts(kUsage);
      std::puts("Keys and mouse (F1 or ? in the window):");
      for (const auto& [keys, what] : hymesh::viewer::binding_help()) std::printf("  %-24s %s\n", keys.c_str(), what.c_str());
      std::exit(0);
    } else if (a == "--size") {
      const std::string s = value();
      int w = 0, h = 0;
      char x = 0, extra = 0;
      if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w < 320 || h < 240 ||
          w > 16384 || h > 16384)
        throw UsageError{"--size expects WxH with W >= 320, H >= 240, got '" + s + "'"};
      o.width = w;
      o.height = h;
    } else if (a == "--ui-scale") {
      const std::string v = value();
      char* end = nullptr;
      const double f = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != 0 || !(f >= hymesh::viewer::kMinUiScale && f <= hymesh::viewer::kMaxUiScale))
        throw UsageError{"--ui-scale expects a number from 0.5 to 4, got '" + v + "'"};
      o.ui_scale = float(f);
    } else if (a == "--check-layout") {
      o.check_layout = true;
    } else if (a == "--lesson") {
      o.lesson = value();
    } else if (a == "--script") {
      o.script = value();
    } else if (a == "--screenshot") {
      o.screenshot = value();
      if (!o.screenshot->ends_with(".png")) throw UsageError{"--screenshot must end in .png"};
    } else if (a.starts_with("-")) {
      throw UsageError{"unknown option '" + a + "'"};
    } else if (o.file.empty()) {
      o.file = a;
    } else {
      throw UsageError{"unexpected argument '" + a + "'"};
    }
  }
  if (o.lesson && !o.file.empty()) throw UsageError{"give a domain file or --lesson, not both"};
  return o;
}

// The monitor's content scale that the window's fonts and sizes need: on X11 a high-DPI screen
// reports scale 2 with equal window and framebuffer sizes, while macOS/Wayland double the
// framebuffer instead (ImGui then scales by DisplayFramebufferScale itself), so only the part the
// framebuffer does not already cover is applied.
float content_scale(GLFWwindow* window) {
  float cx = 1, cy = 1;
  glfwGetWindowContentScale(window, &cx, &cy);
  int ww = 1, wh = 1, fw = 1, fh = 1;
  glfwGetWindowSize(window, &ww, &wh);
  glfwGetFramebufferSize(window, &fw, &fh);
  const float fb_scale = ww > 0 ? float(fw) / float(ww) : 1.0f;
  return std::clamp(cx / std::max(fb_scale, 1.0f), 1.0f, 4.0f);
}

void setup_imgui(GLFWwindow* window, float scale) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini litter; the layout is fixed
  hymesh::viewer::build_ui_fonts(scale, "", false);
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

// The window size to ask GLFW for: with GLFW_SCALE_TO_MONITOR it multiplies the size by the
// monitor's content scale (X11: Xft.dpi / 96), so --size 3840x2160 at Xft.dpi 192 would open a
// 7680x4320 window on a 3840x2160 screen. Each side is capped so that the scaled window fits the
// primary monitor's work area; a capped size is reported on stderr.
void fit_to_work_area(int& width, int& height) {
  GLFWmonitor* monitor = glfwGetPrimaryMonitor();
  if (!monitor) return;
  int x = 0, y = 0, w = 0, h = 0;
  glfwGetMonitorWorkarea(monitor, &x, &y, &w, &h);
  if (w <= 0 || h <= 0) return;
  float sx = 1, sy = 1;
  glfwGetMonitorContentScale(monitor, &sx, &sy);
  sx = std::max(sx, 1.0f), sy = std::max(sy, 1.0f);
  const int max_w = int(float(w) / sx), max_h = int(float(h) / sy);
  if (width <= max_w && height <= max_h) return;
  const int asked_w = width, asked_h = height;
  width = std::min(width, max_w);
  height = std::min(height, max_h);
  std::fprintf(stderr,
               "hymesh-view: --size %dx%d at content scale %.3g would open a %dx%d window, larger than the screen's work "
               "area %dx%d; opening %dx%d\n",
               asked_w, asked_h, double(sx), int(float(asked_w) * sx), int(float(asked_h) * sy), w, h, int(float(width) * sx),
               int(float(height) * sy));
}

ViewerApp* g_app = nullptr;

void on_drop(GLFWwindow*, int count, const char** paths) {
  if (g_app && count > 0) g_app->session().open(paths[0]);
}

// Runs one script command; returns how many frames show its effect.
int run_command(ViewerApp& app, const ScriptCommand& c) {
  hymesh::viewer::Session& s = app.session();
  hymesh::viewer::ViewTarget& v = app.view();
  const auto n = static_cast<std::uint64_t>(c.a);
  switch (c.op) {
    case ScriptOp::Step: s.step_forward(n); return 1;
    case ScriptOp::Back: s.step_back(n); return 1;
    case ScriptOp::Seek: s.seek(n); return 1;
    case ScriptOp::Play: s.set_playing(true); return std::max(1, int(c.a));
    case ScriptOp::Speed: s.set_speed(c.text == "max" ? 30 : c.a, c.text == "max"); return 1;
    case ScriptOp::Stage: s.run_to_stage(c.text); return 1;
    case ScriptOp::Layer: v.set_layer(hymesh::viewer::find_layer(c.text), c.on); return 1;
    case ScriptOp::Zoom: v.zoom(c.a); return 1;
    case ScriptOp::Pan: v.pan(c.a, c.b); return 1;
    case ScriptOp::Click: app.inject_click(c.a, c.b); return 3;
    case ScriptOp::Key: app.press_key(hymesh::viewer::parse_key_chord(c.text)); return 1;
    case ScriptOp::Frames: return std::max(1, int(c.a));
    case ScriptOp::Open: s.open(c.text); return 1;
    case ScriptOp::Reload: s.reload(); return 1;
    case ScriptOp::Palette: v.set_palette(c.text == "dark"); return 1;
    case ScriptOp::Export: v.export_file(c.text); return 1;
    case ScriptOp::Set: s.set_parameter(c.text, c.value); return 1;
    case ScriptOp::ResetParameters: s.reset_parameters(); return 1;
    case ScriptOp::Histogram: s.select_histogram_bin(hymesh::viewer::MeshInspector::find_histogram(c.text), int(c.a)); return 1;
    case ScriptOp::ClickBar:
      if (!app.click_histogram_bar(hymesh::viewer::MeshInspector::find_histogram(c.text), int(c.a)))
        throw std::runtime_error("line " + std::to_string(c.line) + ": click-bar: that bar is not on screen");
      return 3;
    case ScriptOp::Beat: s.go_to_beat(int(c.a) - 1); return 1;
    case ScriptOp::NextBeat: s.next_beat(); return 1;
    case ScriptOp::PreviousBeat: s.previous_beat(); return 1;
    case ScriptOp::UiScale: app.ui().user_scale = app.ui().scale_field = float(c.a); return 2;
    case ScriptOp::Until:
      s.run_until(*hymesh::parse_until_target(c.text));
      std::printf("hymesh-view: until %s: %s\n", c.text.c_str(), s.status().c_str());
      return 1;
    case ScriptOp::Marks: {
      const auto& names = hymesh::until_target_names();
      app.ui().marks_kind = int(std::find(names.begin(), names.end(), c.text) - names.begin());
      return 1;
    }
    case ScriptOp::Granularity: s.set_sub_steps(c.on); return 1;
    case ScriptOp::Report: std::printf("hymesh-view: report: %s\n", app.report().c_str()); return 0;
    case ScriptOp::Exercise:
      if (!s.start_exercise(*hymesh::exercise_kind_from_name(c.text)))
        throw std::runtime_error("line " + std::to_string(c.line) + ": " + s.status());
      return 1;
    case ScriptOp::Guess:
      if (!s.exercise_click({c.a, c.b}, std::numeric_limits<double>::infinity()))
        throw std::runtime_error("line " + std::to_string(c.line) + ": guess: no exercise asking, or nothing there to pick");
      return 1;
    case ScriptOp::Reveal:
      if (!s.reveal_exercise()) throw std::runtime_error("line " + std::to_string(c.line) + ": reveal: no exercise asking");
      return 1;
    case ScriptOp::ExportScores:
      if (!s.export_scores(c.text)) throw std::runtime_error("line " + std::to_string(c.line) + ": " + s.status());
      return 1;
    case ScriptOp::Compare: s.set_compare(c.text); return 2;
  }
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  std::vector<ScriptCommand> script;
  try {
    opt = parse_args(argc, argv);
    if (opt.script) script = hymesh::viewer::read_script_file(*opt.script);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "hymesh-view: %s\n%s\n", e.message.c_str(), kUsage);
    return 2;
  } catch (const hymesh::viewer::ScriptError& e) {
    std::fprintf(stderr, "hymesh-view: %s\n", e.what());
    return 2;
  }
  const bool scripted = opt.script.has_value() || opt.screenshot.has_value() || opt.check_layout;

  glfwSetErrorCallback([](int code, const char* what) { std::fprintf(stderr, "hymesh-view: GLFW error %d: %s\n", code, what); });
  if (!glfwInit()) {
    std::fprintf(stderr, "hymesh-view: cannot initialise GLFW (is there a display? try xvfb-run)\n");
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  fit_to_work_area(opt.width, opt.height);
  GLFWwindow* window = glfwCreateWindow(opt.width, opt.height, "hymesh-view", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "hymesh-view: cannot create an OpenGL 3.3 core window\n");
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(scripted ? 0 : 1);
  int status = 0;
  {
    const float screen_scale = content_scale(window);
    setup_imgui(window, std::clamp(screen_scale * opt.ui_scale, hymesh::viewer::kMinUiScale, hymesh::viewer::kMaxUiScale));
    try {
      ViewerApp app(window, scripted, screen_scale, opt.ui_scale);
      g_app = &app;
      glfwSetDropCallback(window, on_drop);
      // Exposed or resized: the next frame draws even if nothing in it changed.
      glfwSetWindowRefreshCallback(window, [](GLFWwindow*) {
        if (g_app) g_app->request_redraw();
      });
      if (opt.lesson) app.session().open_lesson(*opt.lesson);
      else if (!opt.file.empty()) app.session().open(opt.file);
      if (scripted) {
        for (int i = 0; i < 2; ++i) {  // settle the layout
          if (app.frame()) glfwSwapBuffers(window);
          glfwPollEvents();
        }
        // --check-layout: what does not fit after each command (its last frame, when the layout
        // has settled), once per window and kind of problem.
        std::vector<hymesh::viewer::LayoutProblem> clipped;
        auto collect = [&] {
          for (const hymesh::viewer::LayoutProblem& p : app.layout_problems()) {
            const std::string kind = p.what.substr(0, p.what.find_first_of("0123456789"));
            const bool seen = std::any_of(clipped.begin(), clipped.end(), [&](const hymesh::viewer::LayoutProblem& q) {
              return q.window == p.window && q.what.substr(0, q.what.find_first_of("0123456789")) == kind;
            });
            if (!seen) clipped.push_back(p);
          }
        };
        for (const ScriptCommand& c : script) {
          const int frames = run_command(app, c);
          for (int f = 0; f < frames; ++f) {
            glfwPollEvents();
            if (app.frame()) glfwSwapBuffers(window);
          }
          collect();
          if (c.op == ScriptOp::Play) app.session().set_playing(false);
          if ((c.op == ScriptOp::Export && app.session().status().rfind("export failed", 0) == 0) ||
              (c.op == ScriptOp::Set && app.session().status().rfind("set failed", 0) == 0))
            throw std::runtime_error(*opt.script + ":" + std::to_string(c.line) + ": " + app.session().status());
        }
        app.request_redraw();  // the final frame is drawn, and read back before it is swapped
        app.frame();
        if (opt.screenshot) app.save_window_png(*opt.screenshot);
        glfwSwapBuffers(window);
        collect();
        std::printf("hymesh-view: %s\n", app.session().summary().c_str());
        if (opt.check_layout) {
          for (const hymesh::viewer::LayoutProblem& p : clipped)
            std::printf("hymesh-view: clipped: %s: %s\n", p.window.c_str(), p.what.c_str());
          if (!clipped.empty()) status = 3;
        }
      } else {
        while (!glfwWindowShouldClose(window)) {
          if (app.animating()) glfwPollEvents();
          else glfwWaitEventsTimeout(0.1);  // idle: wake for input, the 1 s file poll, or 10 fps
          // A frame that would draw what the window shows draws nothing and is not swapped.
          if (app.frame()) glfwSwapBuffers(window);
        }
      }
      g_app = nullptr;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "hymesh-view: %s\n", e.what());
      status = 1;
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  return status;
}
