// The viewer's mesh view (see view_target.hpp): the Scene filter and highlights, the multisampled
// and resolved framebuffers, the camera, and the PNG / SVG exports, all written atomically.
// No paper equation: presentation only.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include "viewer/view_target.hpp"
#include "sizing/density_field.hpp"

#include "io/atomic_file.hpp"
#include "io/svg.hpp"

#include <stb/stb_image_write.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace hymesh::viewer {

namespace {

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

// Pixels of the framebuffer bound for reading, as glReadPixels gives them.
std::vector<std::uint8_t> read_pixels(int w, int h, GLenum format, int comp) {
  std::vector<std::uint8_t> rows(size_t(w) * size_t(h) * size_t(comp));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, format, GL_UNSIGNED_BYTE, rows.data());
  return rows;
}

}  // namespace

ViewTarget::ViewTarget(Session& session) : session_(session), palette_(dark_palette()) {
  renderer_ = std::make_unique<render::Renderer>();
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::clamp(int(max_samples), 0, 4);
  glGenFramebuffers(1, &msaa_fbo_);
  glGenRenderbuffers(1, &msaa_rb_);
  glGenFramebuffers(1, &resolve_fbo_);
  glGenRenderbuffers(1, &resolve_rb_);
}

ViewTarget::~ViewTarget() {
  renderer_.reset();
  glDeleteFramebuffers(1, &msaa_fbo_);
  glDeleteRenderbuffers(1, &msaa_rb_);
  glDeleteFramebuffers(1, &resolve_fbo_);
  glDeleteRenderbuffers(1, &resolve_rb_);
}

// ---------------------------------------------------------------- camera, layers, palette

void ViewTarget::set_viewport(int width, int height) {
  if (width == camera_.width && height == camera_.height) return;
  camera_.width = width;
  camera_.height = height;
  // A beat's chart is laid out for the canvas it is shown in, and refitted when that changes.
  session_.set_figure_size(width, height);
  if (session_.at_chart_beat()) {
    fitted_box_ = session_.beat_view();
    fitted_ = true;
    scene_dirty_ = true;
  }
  // A fitted view stays fitted when the window (or the layout) changes size: a camera moved by
  // hand keeps its scale.
  if (fitted_) {
    if (fitted_box_) camera_ = Camera::fit(*fitted_box_, width, height, 0.05);
    else need_fit_ = true;
  }
  view_dirty_ = true;
}

void ViewTarget::zoom(double factor) { zoom_about({0.5 * camera_.width, 0.5 * camera_.height}, factor); }

void ViewTarget::zoom_about(Vec2 pixel, double factor) {
  camera_.zoom_about(pixel, factor);
  fitted_ = false;
  view_dirty_ = true;
}

void ViewTarget::pan(double dx, double dy) {
  camera_.pan_pixels({dx, dy});
  fitted_ = false;
  view_dirty_ = true;
}

void ViewTarget::fit() {
  if (stale()) rebuild_scene();
  if (session_.comparing()) {  // the compare figure is always fitted (rebuild_scene)
    need_fit_ = false;
    scene_dirty_ = true;
    return;
  }
  camera_ = Camera::fit(scene_.bounds(), camera_.width, camera_.height, 0.05);
  need_fit_ = false;
  fitted_ = true;
  fitted_box_.reset();
  view_dirty_ = true;
}

void ViewTarget::set_layer(int group, bool on) {
  layers_.set(group, on);
  for (Role r : layer_groups()[size_t(group)].roles) beat_hidden_.erase(r);
  scene_dirty_ = true;
}

void ViewTarget::set_palette(bool dark) {
  dark_ = dark;
  palette_ = scaled_palette(dark ? dark_palette() : light_palette(), canvas_scale_);
  view_dirty_ = true;
}

void ViewTarget::set_canvas_scale(float scale) {
  if (scale == canvas_scale_) return;
  canvas_scale_ = scale;
  set_palette(dark_);
}

Palette scaled_palette(Palette p, float scale) {
  for (RoleStyle& s : p.styles) {
    s.line_px *= scale;
    s.point_px *= scale;
  }
  return p;
}

void ViewTarget::set_follow(bool on) {
  follow_ = on;
  scene_dirty_ = true;  // frames the current operation now
}

void ViewTarget::apply_beat(const LessonBeat& beat, const std::optional<BBox>& view) {
  beat_hidden_ = beat.hidden;
  const auto& groups = layer_groups();
  for (size_t g = 0; g < groups.size(); ++g) {
    const bool all_hidden = std::all_of(groups[g].roles.begin(), groups[g].roles.end(),
                                        [&](Role r) { return beat.hidden.count(r) > 0; });
    layers_.set(int(g), !all_hidden);
  }
  layers_.set(find_layer("labels"), beat.labels && !beat.hidden.count(Role::Label));
  layers_.set(find_layer("density"), beat.density && !beat.hidden.count(Role::Density));
  if (view) {
    camera_ = Camera::fit(*view, camera_.width, camera_.height, 0.05);  // as the lesson pages frame it
    need_fit_ = false;
    fitted_ = true;
    fitted_box_ = *view;  // the box framed (the beat's own view, or its follow box)
  } else {
    need_fit_ = true;
  }
  scene_dirty_ = true;
  view_dirty_ = true;
}

// ---------------------------------------------------------------- drawing

void ViewTarget::rebuild_scene() {
  scene_ = session_.draw(layers_.labels_on());
  if (layers_.on(find_layer("density")) && session_.pipeline()) {
    const std::shared_ptr<const Domain>& domain = session_.pipeline()->state().domain;
    if (domain != field_domain_) density_field_ = density_field(*domain), field_domain_ = domain;
    scene_.fields.push_back(density_field_);
  }
  std::set<Role> hidden = layers_.hidden_roles();
  hidden.insert(beat_hidden_.begin(), beat_hidden_.end());
  shown_ = filter_scene(scene_, hidden);
  // Highlights: the elements of the selected histogram bar, then the pinned element and point.
  const std::optional<Vec2> pinned = session_.pinned();
  if (session_.loaded() && (session_.selected_histogram() >= 0 || pinned)) {
    const MeshInspector& mi = session_.inspector();  // current for this step
    auto highlight = [&](ElementRef e) {
      const std::vector<Vec2> c = mi.corners(e);
      if (c.size() == 4) shown_.quads.push_back({{c[0], c[1], c[2], c[3]}, Role::Highlight});
      else shown_.triangles.push_back({{c[0], c[1], c[2]}, Role::Highlight});
    };
    for (const ElementRef& e : session_.selected_elements()) highlight(e);
    if (pinned)
      if (auto e = mi.element_at(*pinned)) highlight(*e);
  }
  if (pinned) shown_.points.push_back({*pinned, Role::Highlight});
  // A chart or the compare figure fills the canvas: it is framed whatever the camera was.
  if (session_.comparing() && camera_.width > 1)
    if (const std::optional<BBox> box = session_.beat_view()) {
      camera_ = Camera::fit(*box, camera_.width, camera_.height, 0.05);
      need_fit_ = false;
      fitted_ = true;
      fitted_box_ = box;
    }
  if (follow_ && camera_.width > 1 && !session_.comparing())
    if (const std::optional<BBox> box = follow_view(scene_.focus, scene_.bounds())) {
      camera_ = Camera::fit(*box, camera_.width, camera_.height, 0.0);
      need_fit_ = false;
      fitted_ = true;
      fitted_box_ = box;
    }
  seen_revision_ = session_.revision();
  scene_dirty_ = false;
  view_dirty_ = true;
}

const Scene& ViewTarget::shown() {
  if (stale()) rebuild_scene();
  return shown_;
}

void ViewTarget::resize_targets(int w, int h) {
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

bool ViewTarget::render() {
  if (stale()) rebuild_scene();
  if (need_fit_ && camera_.width > 1) fit();
  resize_targets(camera_.width, camera_.height);
  if (!view_dirty_) return false;
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  renderer_->draw(shown_, camera_, palette_);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
  glBlitFramebuffer(0, 0, target_w_, target_h_, 0, 0, target_w_, target_h_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  view_dirty_ = false;
  ++draws_;
  return true;
}

void ViewTarget::blit_to_window(int x, int y) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, target_w_, target_h_, x, y, x + target_w_, y + target_h_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

// ---------------------------------------------------------------- exports

bool ViewTarget::export_file(const std::string& path) {
  try {
    const std::string ext = std::filesystem::path(path).extension().string();
    if (!session_.loaded()) throw std::runtime_error("no domain loaded, nothing to export");
    if (ext == ".msh" || ext == ".vtu") return session_.export_mesh(path);
    if (ext == ".png") {
      render();
      glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
      const std::vector<std::uint8_t> rows = read_pixels(target_w_, target_h_, GL_RGBA, 4);
      glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
      write_png_rows(path, rows, target_w_, target_h_, 4);
    } else if (ext == ".svg") {
      write_file_atomically(path, scene_to_svg(shown(), camera_, palette_));
    } else {
      throw std::runtime_error(path + ": the file name must end in .png, .svg, .msh or .vtu");
    }
    session_.set_status("wrote " + path + " (" + std::to_string(camera_.width) + "x" + std::to_string(camera_.height) + ")");
    return true;
  } catch (const std::exception& e) {
    session_.set_status(std::string("export failed: ") + e.what());
    return false;
  }
}

void ViewTarget::save_window_png(const std::string& path, int w, int h) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
#ifdef __EMSCRIPTEN__
  // WebGL2 reads the canvas as RGBA only.
  const std::vector<std::uint8_t> rgba = read_pixels(w, h, GL_RGBA, 4);
  std::vector<std::uint8_t> rgb(size_t(w) * size_t(h) * 3);
  for (size_t i = 0, n = size_t(w) * size_t(h); i < n; ++i)
    for (size_t k = 0; k < 3; ++k) rgb[i * 3 + k] = rgba[i * 4 + k];
  write_png_rows(path, rgb, w, h, 3);
#else
  write_png_rows(path, read_pixels(w, h, GL_RGB, 3), w, h, 3);
#endif
}

}  // namespace hymesh::viewer
