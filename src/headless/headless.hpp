// Headless drawing: an OSMesa GL 3.3 core context (software, llvmpipe; works with DISPLAY unset)
// that renders a Scene with render::Renderer into a 4x multisampled framebuffer, resolves it and
// returns top-down RGBA rows; PNG writing via stb_image_write; and the one-call figure writer
// used by the CLI, which picks PNG or SVG by the file extension. No paper equation.
#pragma once
#include "render/renderer.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hymesh::headless {

class HeadlessContext {
 public:
  // samples: MSAA samples of the off-screen framebuffer (clamped to GL_MAX_SAMPLES; 0 or 1 draws
  // straight into the OSMesa buffer). Throws std::runtime_error if no context can be made.
  explicit HeadlessContext(int samples = 4);
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  // camera.width * camera.height * 4 bytes, rows from the top.
  std::vector<std::uint8_t> render_rgba(const Scene& scene, const Camera& camera,
                                        const Palette& palette);
  // The same for any drawing: draw() runs with the (multisampled) target bound and a width x height
  // viewport's worth of buffer, then the image is resolved and read back (benchmarks draw bare
  // GL with it).
  std::vector<std::uint8_t> render_rgba_with(int width, int height, const std::function<void()>& draw);
  render::Renderer& renderer() { return *renderer_; }
  std::string gl_version() const;  // e.g. "4.5 (Core Profile) Mesa 22.3.6"
  int samples() const { return samples_; }

 private:
  void resize_targets(int width, int height);
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::unique_ptr<render::Renderer> renderer_;
  int samples_ = 0;
};

// Writes rgba (top-down rows) as PNG through io/atomic_file.hpp; throws std::runtime_error
// naming the path on failure (OutputError when the file cannot be written).
void write_png(const std::string& path, const std::vector<std::uint8_t>& rgba, int width,
               int height);
// Reads a PNG as RGBA; throws std::runtime_error if it cannot.
std::vector<std::uint8_t> read_png(const std::string& path, int& width, int& height);

// Renders scene to path: ".png" through OSMesa (one shared context per process), ".svg" through
// io/svg.hpp. The view box defaults to the scene bounds. The file is written through
// io/atomic_file.hpp (a temporary renamed into place), so a failure leaves no partial file. Throws
// std::invalid_argument for an unknown extension, std::runtime_error for I/O or GL failures.
void render_scene_to_file(const Scene& scene, const std::string& path, int width, int height,
                          const Palette& palette, std::optional<BBox> view = std::nullopt);
// The camera render_scene_to_file uses: view (or the scene bounds) fitted with a 5% margin into
// the picture area (above the caption band when the Scene has a caption).
Camera figure_camera(const Scene& scene, int width, int height, std::optional<BBox> view);

}  // namespace hymesh::headless
