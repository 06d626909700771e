// OSMesa context, MSAA off-screen target, PNG I/O and the figure writer (see headless.hpp).
// The OSMesa buffer is the default framebuffer; the scene is drawn into a multisampled
// renderbuffer, blitted (resolved) into it, and read back bottom-up, so rows are flipped.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include "headless/headless.hpp"
#include "io/atomic_file.hpp"
#include "io/svg.hpp"
#include "scene/figure_layout.hpp"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace hymesh::headless {

struct HeadlessContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer;  // the OSMesa colour buffer, bottom-up rows
  int width = 0, height = 0;
  GLuint fbo = 0, color_rb = 0;
  int fbo_width = 0, fbo_height = 0;
};

HeadlessContext::HeadlessContext(int samples) : impl_(std::make_unique<Impl>()) {
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                         OSMESA_DEPTH_BITS, 0,
                         OSMESA_STENCIL_BITS, 0,
                         OSMESA_ACCUM_BITS, 0,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3,
                         0};
  impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->context)
    throw std::runtime_error("cannot create an OSMesa OpenGL 3.3 core context (is libOSMesa's "
                             "llvmpipe driver installed?)");
  resize_targets(1, 1);
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::clamp(samples, 0, static_cast<int>(max_samples));
  if (samples_ == 1) samples_ = 0;
  try {
    renderer_ = std::make_unique<render::Renderer>();
  } catch (...) {
    OSMesaDestroyContext(impl_->context);
    throw;
  }
}

HeadlessContext::~HeadlessContext() {
  if (!impl_ || !impl_->context) return;
  OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, impl_->width,
                    impl_->height);
  renderer_.reset();
  if (impl_->fbo) glDeleteFramebuffers(1, &impl_->fbo);
  if (impl_->color_rb) glDeleteRenderbuffers(1, &impl_->color_rb);
  OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(impl_->context);
}

void HeadlessContext::resize_targets(int width, int height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw std::runtime_error("image size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is out of range (1..16384)");
  Impl& m = *impl_;
  if (width != m.width || height != m.height)
    m.buffer.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  if (!OSMesaMakeCurrent(m.context, m.buffer.data(), GL_UNSIGNED_BYTE, width, height))
    throw std::runtime_error("OSMesaMakeCurrent failed for a " + std::to_string(width) + "x" +
                             std::to_string(height) + " buffer");
  m.width = width;
  m.height = height;
  if (samples_ == 0 || (m.fbo && m.fbo_width == width && m.fbo_height == height)) return;
  if (!m.fbo) glGenFramebuffers(1, &m.fbo);
  if (!m.color_rb) glGenRenderbuffers(1, &m.color_rb);
  glBindRenderbuffer(GL_RENDERBUFFER, m.color_rb);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, m.fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m.color_rb);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("the multisampled off-screen framebuffer is incomplete");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  m.fbo_width = width;
  m.fbo_height = height;
}

std::vector<std::uint8_t> HeadlessContext::render_rgba(const Scene& scene, const Camera& camera,
                                                       const Palette& palette) {
  return render_rgba_with(camera.width, camera.height, [&] { renderer_->draw(scene, camera, palette); });
}

std::vector<std::uint8_t> HeadlessContext::render_rgba_with(int width, int height, const std::function<void()>& draw) {
  resize_targets(width, height);
  Impl& m = *impl_;
  glBindFramebuffer(GL_FRAMEBUFFER, samples_ ? m.fbo : 0);
  draw();
  if (samples_) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, m.width, m.height, 0, 0, m.width, m.height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  glFinish();
  if (glGetError() != GL_NO_ERROR)
    throw std::runtime_error("OpenGL error while resolving the off-screen framebuffer");
  const std::size_t row = static_cast<std::size_t>(m.width) * 4;
  std::vector<std::uint8_t> rgba(m.buffer.size());
  for (int y = 0; y < m.height; ++y)
    std::memcpy(rgba.data() + static_cast<std::size_t>(y) * row,
                m.buffer.data() + static_cast<std::size_t>(m.height - 1 - y) * row, row);
  return rgba;
}

std::string HeadlessContext::gl_version() const {
  const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return v ? v : "";
}

void write_png(const std::string& path, const std::vector<std::uint8_t>& rgba, int width,
               int height) {
  if (rgba.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4)
    throw std::runtime_error("write_png: " + path + ": pixel buffer does not match " +
                             std::to_string(width) + "x" + std::to_string(height));
  std::string bytes;
  auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
  };
  if (!stbi_write_png_to_func(append, &bytes, width, height, 4, rgba.data(), width * 4))
    throw std::runtime_error("cannot encode PNG " + path);
  write_file_atomically(path, bytes);
}

std::vector<std::uint8_t> read_png(const std::string& path, int& width, int& height) {
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &width, &height, &channels, 4);
  if (!data) throw std::runtime_error("cannot read PNG " + path + ": " + stbi_failure_reason());
  std::vector<std::uint8_t> out(data, data + static_cast<std::size_t>(width) *
                                                 static_cast<std::size_t>(height) * 4);
  stbi_image_free(data);
  return out;
}

Camera figure_camera(const Scene& scene, int width, int height, std::optional<BBox> view) {
  // Fitted into the picture area: the whole image, or what the caption band leaves above it.
  return figure::fit_into(view ? *view : scene.bounds(), figure::picture_area(scene, width, height), width, height,
                          0.05);
}

namespace {

std::string lower_extension(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

HeadlessContext& shared_context() {
  static HeadlessContext context;
  return context;
}

}  // namespace

void render_scene_to_file(const Scene& scene, const std::string& path, int width, int height,
                          const Palette& palette, std::optional<BBox> view) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const std::string ext = lower_extension(target);
  if (ext != ".png" && ext != ".svg")
    throw std::invalid_argument("cannot render to '" + path + "': use a .png or .svg file name");
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("image size must be positive, got " + std::to_string(width) +
                                "x" + std::to_string(height));
  const Camera camera = figure_camera(scene, width, height, view);
  if (ext == ".png") write_png(path, shared_context().render_rgba(scene, camera, palette), width, height);
  else write_file_atomically(path, scene_to_svg(scene, camera, palette));
}

}  // namespace hymesh::headless
