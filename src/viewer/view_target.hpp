// The viewer's mesh view: the project's render::Renderer drawing the session's Scene (filtered by
// the layer toggles and a lesson beat's hidden roles, through the core's filter_scene, plus the
// highlighted and pinned elements) into a 4x multisampled framebuffer of the view's size, which
// is resolved into a second framebuffer and blitted into the window. It owns the camera, the
// palette and the layers, and writes the exports: PNG from the resolved framebuffer (the same
// pixels as `hymesh render` for the same state, camera, palette and size), SVG from the same
// Scene and camera, and the assembled mesh through the session. Needs a current GL 3.3 core
// context. Presentation only; no paper equation.
#pragma once
#include "io/lesson.hpp"
#include "render/renderer.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"
#include "viewer/session/layers.hpp"
#include "viewer/session/session.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>

namespace hymesh::viewer {

// The palette with every role's line width and point size (for labels the text height) times
// scale.
Palette scaled_palette(Palette p, float scale);

class ViewTarget {
 public:
  explicit ViewTarget(Session& session);
  ~ViewTarget();
  ViewTarget(const ViewTarget&) = delete;
  ViewTarget& operator=(const ViewTarget&) = delete;

  // The view's size in framebuffer pixels (the camera's viewport).
  void set_viewport(int width, int height);
  const Camera& camera() const { return camera_; }
  void zoom(double factor);                 // about the view centre
  void zoom_about(Vec2 pixel, double factor);
  void pan(double dx, double dy);           // pixels
  void fit();
  void request_fit() { need_fit_ = true; }

  const LayerSet& layers() const { return layers_; }
  void set_layer(int group, bool on);
  void set_palette(bool dark);
  bool dark() const { return dark_; }
  const Palette& palette() const { return palette_; }  // as drawn: scaled by canvas_scale()
  // Line widths, point markers and label text of the canvas times `scale` (the UI scale in
  // framebuffer pixels per window unit, so the canvas grows with the panels).
  void set_canvas_scale(float scale);
  float canvas_scale() const { return canvas_scale_; }
  // A lesson beat's layers and camera; end_lesson() drops the roles it hid.
  // The beat's layers and labels, and its camera box (Session::beat_view; nullopt: fit the scene).
  void apply_beat(const LessonBeat& beat, const std::optional<BBox>& view);
  void end_lesson() { beat_hidden_.clear(); }
  // Follow the current operation: at every step the camera frames the Scene's focus with its
  // neighbourhood (scene/camera.hpp follow_view, as lessons and `animate --follow` do); a step
  // without a focus keeps the camera. Off by default; zooming or panning by hand keeps it on.
  void set_follow(bool on);
  bool follow() const { return follow_; }
  // The scene needs rebuilding for a change the session does not see (e.g. a pin cleared).
  void mark_dirty() { scene_dirty_ = true; }

  // The Scene as drawn (filtered, with highlights), rebuilt when stale.
  const Scene& shown();
  // Draws into the view framebuffers when anything changed since the last call; true if it drew.
  bool render();
  std::uint64_t draws() const { return draws_; }  // how many times render() drew
  // Copies the rendered view into the window's framebuffer at (x, y) from its bottom-left.
  void blit_to_window(int x, int y) const;
  int width() const { return target_w_; }
  int height() const { return target_h_; }

  // The current view as .png or .svg, or the assembled mesh as .msh or .vtu; false with the
  // reason in the session's status line.
  bool export_file(const std::string& path);
  // RGB pixels of the window's back buffer (w x h) to a PNG.
  static void save_window_png(const std::string& path, int w, int h);

 private:
  bool stale() const { return scene_dirty_ || seen_revision_ != session_.revision(); }
  void rebuild_scene();
  void resize_targets(int w, int h);

  Session& session_;
  LayerSet layers_;
  std::set<Role> beat_hidden_;  // roles the beat hides beyond the layer groups
  bool dark_ = true;
  float canvas_scale_ = 1;
  Palette palette_;
  Camera camera_;
  bool need_fit_ = true;
  bool follow_ = false;
  bool fitted_ = false;               // the camera is as fit() or a beat's view left it
  std::optional<BBox> fitted_box_;    // the beat's view it was fitted to (else the scene)
  Scene scene_;  // the session's drawing of the current step
  Scene shown_;  // filtered by the layers, plus the highlights
  // The density layer's field, built once per domain (sizing/density_field.hpp).
  std::shared_ptr<const Domain> field_domain_;
  SceneField density_field_;
  bool scene_dirty_ = true, view_dirty_ = true;
  std::uint64_t seen_revision_ = ~0ull;

  std::unique_ptr<render::Renderer> renderer_;
  unsigned msaa_fbo_ = 0, msaa_rb_ = 0, resolve_fbo_ = 0, resolve_rb_ = 0;
  int samples_ = 4;
  int target_w_ = 0, target_h_ = 0;
  std::uint64_t draws_ = 0;
};

}  // namespace hymesh::viewer
