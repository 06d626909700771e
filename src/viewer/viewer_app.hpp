// The interactive viewer (hymesh-view): one GLFW window with Dear ImGui panels around a mesh view.
// ViewerApp ties together the GUI-free Session (session/session.hpp: pipeline, document,
// parameters, lesson, stepping, narration, errors), the ViewTarget (view_target.hpp: renderer,
// framebuffers, camera, exports) and the panels (panels/panels.hpp, one file each): it lays out
// the window, turns keys and the mouse into commands, feeds a script's injected clicks to ImGui,
// and draws one frame. Works generically over Pipeline::stages(). No paper equation:
// presentation only.
#pragma once
#include "viewer/script.hpp"
#include "viewer/session/inspector.hpp"
#include "viewer/session/session.hpp"
#include "viewer/view_target.hpp"

#include <array>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct GLFWwindow;

namespace hymesh::viewer {

// The range of the UI scale (--ui-scale, the View panel's slider, times the screen's content
// scale).
inline constexpr float kMinUiScale = float(kMinScriptUiScale), kMaxUiScale = float(kMaxScriptUiScale);

struct Rect {
  float x = 0, y = 0, w = 0, h = 0;
};

// Where the layout check found content that does not fit (see ViewerApp::layout_problems).
struct LayoutProblem {
  std::string window;  // "Timeline", "Inspector", "hymesh-view" (the left window), a child "Timeline/narration"
  std::string what;    // "content 905 px wide in 693 px", "content 40 px taller than the window", "stage bar: 'Sample boundary' cut"
};

// What the panels share besides the session and the view: the layout, the hover readout and the
// text fields being edited.
struct UiState {
  float scale = 1;         // of the panels in window units: screen_scale times user_scale, clamped
  float screen_scale = 1;  // the monitor's content scale (HiDPI)
  float user_scale = 1;    // --ui-scale and the View panel's slider
  float scale_field = 1;   // the slider while it is dragged
  // Layout, window coordinates (ImGui).
  float win_w = 0, win_h = 0;
  Rect view;
  float right_w = 0;
  std::optional<Vec2> hover_world;
  std::string hover_item, hover_element;
  char open_field[1024] = {};
  char export_field[1024] = {};
  std::uint64_t seek_field = 0;  // the current step, unless seek_editing
  bool seek_editing = false;
  bool show_help = false;        // the key and mouse help over everything (F1, ?)
  bool presentation = false;     // panels hidden, the view the whole window, a large caption (Tab)
  float bottom_needed = 0;       // the bottom window's height for its timeline and 4 narration lines
  std::map<std::string, double> editing;  // numeric parameter fields being typed into
  std::array<std::vector<Rect>, MeshInspector::kHistogramCount> bar_rects;  // where the bars were drawn
  // Text a panel had to cut this frame (drawn by hand with a clip rectangle, so ImGui cannot
  // tell); the layout check reports it.
  std::vector<LayoutProblem> cut;
  // The Timeline's choices: the stage key 5 and "Next step of" run to (a Pipeline::stage_names()
  // index), and the kind of event marked on the step bar (an until_target_names() index).
  int until_stage = 4, marks_kind = 0;
};

// How near a click must be to an item of the current step (a point, an edge) to pin it.
inline constexpr double kPinTolerancePixels = 8.0;

class ViewerApp {
 public:
  // Needs the window's GL 3.3 core context current and ImGui initialised for it. scripted: the
  // play clock advances a fixed 1/60 s per frame, the mouse comes only from the script, and the
  // file is not polled (so a script's screenshot is reproducible).
  ViewerApp(GLFWwindow* window, bool scripted, float screen_scale, float user_scale);
  ViewerApp(const ViewerApp&) = delete;
  ViewerApp& operator=(const ViewerApp&) = delete;

  Session& session() { return session_; }
  ViewTarget& view() { return *view_; }
  UiState& ui() { return ui_; }

  // One frame: input, playing, panels, and drawing into the back buffer, unless nothing differs
  // from the last frame drawn (the panels' ImGui draw data by its hash, the mesh view not redrawn)
  // and no redraw was requested: then no GL drawing at all. True if it drew (the caller swaps).
  bool frame();
  // The next frame draws whatever changed (the window was exposed or resized, a screenshot).
  void request_redraw() { force_redraw_ = true; }
  std::uint64_t redraws() const { return redraws_; }
  // RGB pixels of the back buffer (the whole window) to a PNG.
  void save_window_png(const std::string& path) const;

  // Commands of the keys and the script that are not the session's or the view's alone.
  void press_key(const KeyChord& key);
  void inject_click(double x, double y);  // window coordinates; takes 3 frames
  // A real click (as inject_click) on that bar where the Quality panel last drew it; false when
  // it is not on screen (no elements of that kind, or the panel closed).
  bool click_histogram_bar(int which, int bin);
  void clear_selection();  // unpin, clear the highlighted bar, dismiss the error (Esc)
  bool animating() const { return session_.playing() || dragging_; }
  // One line of the window's state for scripts: "window 1920x1080, framebuffer 1920x1080,
  // monitor 3840x2160, fullscreen off, ui-scale 2, canvas-scale 2, follow on, view [x0 y0 x1 y1],
  // go-to-step 300, step 300, ..., frames 120, redrawn 14, mesh drawn 3" (the view: the world box
  // shown; go-to-step: the timeline's field; frames run, frames that drew, draws of the mesh view).
  std::string report() const;

  // What the last frame drew that does not fit, read from ImGui's windows after the panels: any
  // window's content wider than the window (cut at the right edge), content taller than a window
  // that does not scroll (the bottom window; the left and right windows and the lists scroll),
  // and text the panels cut themselves (UiState::cut). Tooltips, popups and the floating
  // auto-sized windows are left out. Empty when everything fits.
  const std::vector<LayoutProblem>& layout_problems() const { return layout_problems_; }

 private:
  void layout();
  void handle_keys();
  void handle_view_mouse();
  void check_layout();
  void toggle_fullscreen();
  void apply_scale();  // fonts and style rebuilt when the scale or the lesson changed

  GLFWwindow* window_;
  bool scripted_;
  Session session_;
  std::unique_ptr<ViewTarget> view_;
  UiState ui_;

  float fb_sx_ = 1, fb_sy_ = 1;  // framebuffer pixels per window unit
  int fb_w_ = 0, fb_h_ = 0;
  bool dragging_ = false;
  std::vector<LayoutProblem> layout_problems_;
  std::string window_title_;
  float built_scale_ = 0;        // of the fonts
  std::string built_lesson_;     // whose characters the fonts hold
  std::uint64_t frames_ = 0;
  std::uint64_t redraws_ = 0;       // frames that drew
  std::uint64_t drawn_hash_ = 0;    // of the ImGui draw data last drawn
  std::uint64_t drawn_view_ = 0;    // the view's draws() then
  bool force_redraw_ = true;
  int windowed_[4] = {0, 0, 1400, 900};  // position and size before full screen

  struct MouseEvent { float x, y; bool down; };
  std::deque<MouseEvent> injected_;
  float script_mouse_x_ = -1e30f, script_mouse_y_ = -1e30f;
  bool script_mouse_down_ = false;
};

}  // namespace hymesh::viewer
