// hymesh-view: the interactive viewer's entry point. Parses the command line, opens a GLFW
// window with an OpenGL 3.3 core context, sets up Dear ImGui (scaled for high-DPI screens), and
// either runs interactively or plays a script (one command a frame or more, then a screenshot of
// the window, then exit 0; a script error exits 2 with FILE:LINE). No paper equation.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "viewer/script.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace {

using hymesh::viewer::ScriptCommand;
using hymesh::viewer::ScriptOp;
using hymesh::viewer::ViewerApp;

constexpr const char* kUsage =
    "usage: hymesh-view [DOMAIN.json | --lesson LESSON.json] [--size WxH] [--script SCRIPT]\n"
    "                   [--screenshot OUT.png] [--check-layout]\n"
    "Steps through the mesh generation of a domain in a window. With --script, runs the script's\n"
    "commands (step N, back N, seek N, play FRAMES, speed S|max, stage NAME, layer NAME on|off,\n"
    "zoom F, pan DX DY, click X Y, key NAME, frames N, open PATH, reload, palette dark|light,\n"
    "export OUT.png|.svg|.msh|.vtu, set NAME VALUE, reset-parameters, histogram min-angle|jacobian\n"
    "BIN|off, click-bar min-angle|jacobian BIN, beat N, next, prev), saves the window to --screenshot\n"
    "and exits.\n"
    "--check-layout (implies the script mode): prints 'hymesh-view: clipped: WINDOW: WHAT' for every\n"
    "panel whose content does not fit, after each script command, and exits 3 if there was one.";

struct Options {
  std::string file;
  std::optional<std::string> lesson;
  int width = 1400, height = 900;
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

// Fonts and sizes for the monitor's content scale: on X11 a high-DPI screen reports scale 2 with
// equal window and framebuffer sizes, while macOS/Wayland double the framebuffer instead (ImGui
// then scales by DisplayFramebufferScale itself), so only the part the framebuffer does not
// already cover is applied.
float setup_imgui(GLFWwindow* window) {
  float cx = 1, cy = 1;
  glfwGetWindowContentScale(window, &cx, &cy);
  int ww = 1, wh = 1, fw = 1, fh = 1;
  glfwGetWindowSize(window, &ww, &wh);
  glfwGetFramebufferSize(window, &fw, &fh);
  const float fb_scale = ww > 0 ? float(fw) / float(ww) : 1.0f;
  const float ui_scale = std::clamp(cx / std::max(fb_scale, 1.0f), 1.0f, 4.0f);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini litter; the layout is fixed
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0;
  style.FrameRounding = 4;
  style.GrabRounding = 4;
  style.WindowBorderSize = 0;
  style.FramePadding = ImVec2(7, 4);
  style.ItemSpacing = ImVec2(7, 6);
  style.Colors[ImGuiCol_WindowBg] = ImVec4(0.105f, 0.11f, 0.125f, 1);
  style.Colors[ImGuiCol_ChildBg] = ImVec4(0.085f, 0.09f, 0.1f, 1);
  style.Colors[ImGuiCol_Header] = ImVec4(0.2f, 0.3f, 0.42f, 0.8f);
  style.ScaleAllSizes(ui_scale);
  const char* font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  if (std::filesystem::exists(font)) {
    io.Fonts->AddFontFromFileTTF(font, 15.0f * ui_scale);
    io.Fonts->AddFontFromFileTTF(font, 30.0f * ui_scale);  // presentation mode's caption (Fonts[1])
  } else {
    io.FontGlobalScale = ui_scale;
  }
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  return ui_scale;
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
    const float ui_scale = setup_imgui(window);
    try {
      ViewerApp app(window, scripted, ui_scale);
      g_app = &app;
      glfwSetDropCallback(window, on_drop);
      if (opt.lesson) app.session().open_lesson(*opt.lesson);
      else if (!opt.file.empty()) app.session().open(opt.file);
      if (scripted) {
        for (int i = 0; i < 2; ++i) app.frame(), glfwSwapBuffers(window), glfwPollEvents();  // settle the layout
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
            app.frame();
            glfwSwapBuffers(window);
          }
          collect();
          if (c.op == ScriptOp::Play) app.session().set_playing(false);
          if ((c.op == ScriptOp::Export && app.session().status().rfind("export failed", 0) == 0) ||
              (c.op == ScriptOp::Set && app.session().status().rfind("set failed", 0) == 0))
            throw std::runtime_error(*opt.script + ":" + std::to_string(c.line) + ": " + app.session().status());
        }
        app.frame();  // the final frame is read back before it is swapped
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
          app.frame();
          glfwSwapBuffers(window);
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
