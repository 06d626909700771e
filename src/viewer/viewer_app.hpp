// The interactive viewer (hymesh-view): one GLFW window with Dear ImGui panels around a mesh view.
// The view is the project's render::Renderer drawing Pipeline::draw() (filtered by the layer
// toggles) into a 4x multisampled framebuffer of the view's size, which is resolved and blitted
// into the window; PNG export reads that resolved framebuffer, so it holds the same pixels as
// `hymesh render` for the same state, camera, palette and size. Panels: Domain (shipped list,
// path field, reload on change), Layers, View, Export on the left; the timeline (stages as a bar,
// step buttons, play with speed, seek) and the narration ring (newest first, click to seek) at
// the bottom; on the right the Lesson panel (with --lesson: the beat's title and text, Next and
// Previous), Parameters (density terms, zones, pipeline options; a change re-runs the pipeline to
// the same step), Quality (histograms of triangle minimum angle and quad scaled Jacobian of the
// assembled mesh; a click on a bar highlights its elements) and Element (hovered / pinned element
// of the assembled mesh); an error panel over the view for a bad file, a bad parameter or a
// failing stage (the last good state stays). Works generically over Pipeline::stages(). No paper
// equation: presentation only.
#pragma once
#include "render/renderer.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"
#include "io/lesson.hpp"
#include "stages/pipeline.hpp"
#include "viewer/inspector.hpp"
#include "viewer/layers.hpp"
#include "viewer/parameters.hpp"
#include "viewer/script.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

struct GLFWwindow;

namespace hymesh::viewer {

struct NarrationLine {
  std::uint64_t step;
  std::string text;
};

class ViewerApp {
 public:
  // Needs the window's GL 3.3 core context current and ImGui initialised for it. scripted: the
  // play clock advances a fixed 1/60 s per frame, the mouse comes only from the script, and the
  // file is not polled (so a script's screenshot is reproducible).
  ViewerApp(GLFWwindow* window, bool scripted, float ui_scale);
  ~ViewerApp();
  ViewerApp(const ViewerApp&) = delete;
  ViewerApp& operator=(const ViewerApp&) = delete;

  // Loads a domain file; on failure the error is shown and the current state kept. keep_step
  // re-runs the new pipeline to the current step (reload of an edited file).
  void open(const std::string& path, bool keep_step = false);
  void reload();
  // Lesson mode: loads the lesson and its domain (with its overrides) and shows the first beat. On
  // failure the error is shown and the current state kept.
  void open_lesson(const std::string& path);
  bool in_lesson() const { return lesson_.has_value(); }
  // Beat index from 0: the pipeline position, layers and camera of that beat (clamped).
  void go_to_beat(int index);
  void next_beat() { go_to_beat(beat_ + 1); }
  void previous_beat() { go_to_beat(beat_ - 1); }

  // A parameter of the Parameters panel by its name (a JSON path of the domain such as
  // "density.terms[0].h0", or a pipeline option such as "smoothing_sweeps"): re-runs the pipeline
  // to the same step (clamped to its end). A bad value or a stage that stops before that step
  // leaves the last good state and shows the error. False when it was not applied.
  bool set_parameter(const std::string& name, const std::string& value);
  void reset_parameters();
  // Highlights the elements of one bar of a Quality histogram (which: MeshInspector index; bin
  // < 0 clears).
  void select_histogram_bin(int which, int bin);
  // A real click (as inject_click) on that bar where the Quality panel last drew it; false when
  // it is not on screen (no elements of that kind, or the panel closed).
  bool click_histogram_bar(int which, int bin);

  // One frame: input, playing, panels, drawing into the back buffer (the caller swaps).
  void frame();
  // RGB pixels of the back buffer (the whole window) to a PNG.
  void save_window_png(const std::string& path) const;

  // Actions shared by the panels, the keys and the script.
  void step_forward(std::uint64_t n);
  void step_back(std::uint64_t n);
  void seek(std::uint64_t n);
  void run_to_stage(const std::string& name);
  void run_to_stage_end();
  void run_all();
  void set_playing(bool on) { playing_ = on && pipeline_ && !pipeline_->finished(); play_accum_ = 0; }
  void set_speed(double steps_per_second, bool max_speed) { speed_ = float(steps_per_second); max_speed_ = max_speed; }
  void set_layer(int group, bool on);
  void set_palette(bool dark);
  void zoom(double factor);  // about the view centre
  void pan(double dx, double dy);
  void fit_view();
  void press_key(const KeyChord& key);
  void inject_click(double x, double y);  // window coordinates; takes 3 frames
  // Writes the current view (same camera, palette, layers) as PNG or SVG, or the assembled mesh as
  // .msh / .vtu (io/mesh_writers.hpp, as `hymesh mesh`); false with the reason in the status line.
  bool export_view(const std::string& path);

  const std::string& error() const { return error_; }
  const std::string& status() const { return status_; }
  // One line for scripts and logs: "step N, STAGE" or "step N, finished", plus any error.
  std::string summary() const;
  const Pipeline* pipeline() const { return pipeline_.get(); }
  bool animating() const { return playing_ || dragging_; }

 private:
  struct Rect { float x = 0, y = 0, w = 0, h = 0; };
  void layout();
  void handle_keys();
  void handle_view_mouse();
  void advance_play();
  void poll_file();
  void after_move(std::uint64_t from);
  void record_step();
  template <class Pred> void step_while(Pred keep_going);
  void rebuild_scene();
  void ensure_view_rendered();
  void resize_view_targets(int w, int h);
  void draw_left_panel();
  void draw_bottom_panel();
  void draw_timeline_bar();
  void draw_error_panel();
  void draw_view_overlay();
  void draw_right_panel();
  void draw_lesson_section();
  void draw_parameters_section();
  void draw_quality_section();
  void draw_histogram(int which);
  void refresh_domain_list();
  // The pipeline of doc_ with base_overrides_, the given overrides and options, seeked to step.
  std::unique_ptr<Pipeline> make_pipeline(const std::map<std::string, std::string>& overrides,
                                          const PipelineOptions& options, std::uint64_t step) const;
  void load(const std::string& path, bool keep_step, std::vector<std::string> base_overrides);
  void resolve_beats();
  const MeshInspector& inspector();  // built for the current step on demand
  std::optional<ElementRef> pinned_element();

  GLFWwindow* window_;
  bool scripted_;
  float ui_scale_;

  std::string path_;
  std::string domain_name_;
  std::unique_ptr<Pipeline> pipeline_;
  std::optional<std::filesystem::file_time_type> mtime_;
  double next_poll_ = 0;
  bool watch_file_ = true;
  std::string error_;
  bool error_is_parameter_ = false;  // error_ came from the Parameters panel, not the file
  std::string status_;
  std::vector<std::string> domain_list_;
  std::deque<NarrationLine> narration_;

  // The domain document as read, the lesson's overrides of it, the Parameters panel's own
  // overrides (by name, so each name holds its latest value) and the pipeline options.
  nlohmann::json doc_;
  std::string base_dir_;
  std::vector<std::string> base_overrides_;
  std::map<std::string, std::string> overrides_;
  PipelineOptions options_;
  std::vector<Parameter> parameters_;           // of the current pipeline
  std::map<std::string, double> editing_;       // numeric fields being typed into
  std::uint64_t pipeline_serial_ = 0;           // bumped whenever pipeline_ is replaced

  std::optional<Lesson> lesson_;
  std::vector<std::uint64_t> beat_steps_;
  int beat_ = 0;
  std::set<Role> beat_hidden_;                  // roles the beat hides beyond the layer groups

  MeshInspector inspector_;
  std::uint64_t inspected_serial_ = ~0ull, inspected_step_ = ~0ull;
  double inspected_time_ = -1e9;
  int selected_histogram_ = -1, selected_bin_ = -1;
  std::vector<ElementRef> selected_elements_;
  std::array<std::vector<Rect>, MeshInspector::kHistogramCount> bar_rects_;  // window coordinates

  LayerSet layers_;
  bool dark_ = true;
  Palette palette_;
  Camera camera_;
  bool need_fit_ = true;
  Scene scene_;   // Pipeline::draw() of the current step
  Scene shown_;   // filtered by the layers, plus the pinned point
  bool scene_dirty_ = true, view_dirty_ = true;

  std::unique_ptr<render::Renderer> renderer_;
  unsigned msaa_fbo_ = 0, msaa_rb_ = 0, resolve_fbo_ = 0, resolve_rb_ = 0;
  int samples_ = 4;
  int target_w_ = 0, target_h_ = 0;

  // Layout, window coordinates (ImGui) and framebuffer scale.
  float win_w_ = 0, win_h_ = 0, fb_sx_ = 1, fb_sy_ = 1;
  int fb_w_ = 0, fb_h_ = 0;
  Rect view_;
  float right_w_ = 0;

  bool playing_ = false, max_speed_ = false;
  float speed_ = 30;
  double play_accum_ = 0, last_time_ = 0;

  bool dragging_ = false;
  std::optional<Vec2> hover_world_;
  std::optional<Vec2> pinned_;
  std::string hover_item_;
  std::string hover_element_;

  struct MouseEvent { float x, y; bool down; };
  std::deque<MouseEvent> injected_;
  float script_mouse_x_ = -1e30f, script_mouse_y_ = -1e30f;
  bool script_mouse_down_ = false;

  char open_field_[1024] = {};
  char export_field_[1024] = {};
  std::uint64_t seek_field_ = 0;
};

}  // namespace hymesh::viewer
