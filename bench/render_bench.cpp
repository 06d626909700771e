// Renderer benchmark: a synthetic mesh of 1,000,000 triangles (a jittered 500 x 1000 grid of
// cell pairs) drawn headless at 1920x1080 with fills and edges in one pass, without MSAA and with
// 4x MSAA, side by side with llvmpipe's own fill floor for the same triangles: a bare VBO of their
// pixel coordinates drawn filled in one colour by a one-line shader (no edges, no blending). Each
// time is one frame ended by glFinish and read back (the median of several). Printed per MSAA
// setting: the floor; the renderer's first frame (every buffer uploaded); a redraw of the
// unchanged Scene (nothing uploaded); a "step" (the Scene rebuilt with one triangle moved and a
// new point, as a pipeline step and the viewer's Scene rebuild make it) built and redrawn; a
// pan (fills kept on the GPU); and a zoom of x40 (fills culled and drawn in pixels).
// Usage: render_bench [FRAMES]
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include "headless/headless.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <stdexcept>
#include <vector>

using namespace hymesh;

namespace {

constexpr int kW = 1920, kH = 1080;

std::vector<Vec2> grid_nodes(int nx, int ny) {
  std::vector<Vec2> nodes;
  nodes.reserve(static_cast<size_t>((nx + 1) * (ny + 1)));
  std::uint32_t state = 12345;  // deterministic jitter (LCG)
  auto jitter = [&state]() {
    state = state * 1664525u + 1013904223u;
    return (static_cast<double>(state >> 8) / 16777216.0 - 0.5) * 0.3;
  };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const bool interior = i > 0 && j > 0 && i < nx && j < ny;
      nodes.push_back({i + (interior ? jitter() : 0), j + (interior ? jitter() : 0)});
    }
  return nodes;
}

// step > 0: as after a step: triangle `step` moved a little inside its cell, a new point there.
Scene million_triangles(const std::vector<Vec2>& nodes, int step = 0) {
  const int nx = 1000, ny = 500;  // 2 * nx * ny = 1,000,000 triangles
  SceneBuilder b;
  b.title("1,000,000 triangles");
  auto at = [&](int i, int j) { return nodes[static_cast<size_t>(j * (nx + 1) + i)]; };
  int k = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2 shift = k == step ? Vec2{0.05, 0.02} : Vec2{0, 0};
      b.triangle(at(i, j) + shift, at(i + 1, j), at(i + 1, j + 1), Role::Triangle);
      b.triangle(at(i, j), at(i + 1, j + 1), at(i, j + 1), Role::Triangle);
      if (k == step && step > 0) b.point(at(i, j) + shift, Role::NewPoint);
      k += 2;
    }
  return std::move(b).build();
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

double median_of(int frames, const std::function<void()>& frame) {
  std::vector<double> times;
  for (int f = 0; f < frames; ++f) {
    const auto t0 = std::chrono::steady_clock::now();
    frame();
    times.push_back(seconds_since(t0));
  }
  return median(times);
}

// The fill floor: the scene's triangles in pixels in one VBO, one colour, one draw call.
class BareFill {
 public:
  BareFill(const Scene& scene, const Camera& cam) {
    std::vector<float> xy;
    xy.reserve(6 * scene.triangles.size());
    for (const SceneTriangle& t : scene.triangles)
      for (const Vec2& p : t.v) {
        const Vec2 px = cam.to_pixel(p);
        xy.push_back(static_cast<float>(2.0 * px.x / cam.width - 1.0));
        xy.push_back(static_cast<float>(1.0 - 2.0 * px.y / cam.height));
      }
    count_ = static_cast<GLsizei>(xy.size() / 2);
    const char* vs = "#version 330 core\nlayout(location = 0) in vec2 a;\nvoid main() { gl_Position = vec4(a, 0.0, 1.0); }\n";
    const char* fs = "#version 330 core\nout vec4 o;\nvoid main() { o = vec4(0.2, 0.4, 0.8, 1.0); }\n";
    program_ = glCreateProgram();
    for (auto [type, src] : {std::pair{GL_VERTEX_SHADER, vs}, std::pair{GL_FRAGMENT_SHADER, fs}}) {
      const GLuint s = glCreateShader(type);
      glShaderSource(s, 1, &src, nullptr);
      glCompileShader(s);
      glAttachShader(program_, s);
      glDeleteShader(s);
    }
    glLinkProgram(program_);
    GLint ok = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error("the fill floor's shader did not link");
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(xy.size() * sizeof(float)), xy.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindVertexArray(0);
  }
  ~BareFill() {
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
    glDeleteProgram(program_);
  }
  void draw() const {
    glViewport(0, 0, kW, kH);
    glDisable(GL_BLEND);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glUseProgram(program_);
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, count_);
    glBindVertexArray(0);
    glUseProgram(0);
  }

 private:
  GLuint program_ = 0, vao_ = 0, vbo_ = 0;
  GLsizei count_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const std::vector<Vec2> nodes = grid_nodes(1000, 500);
  const Scene scene = million_triangles(nodes);
  const Palette palette = light_palette();
  const Camera whole = Camera::fit(scene.bounds(), kW, kH, 0.02);
  Camera panned = whole;
  Camera zoomed = whole;
  zoomed.zoom_about({960, 540}, 40.0);  // a few thousand triangles visible, the rest culled

  for (int samples : {0, 4}) {
    headless::HeadlessContext ctx(samples);
    double floor_s = 0;
    {
      const BareFill bare(scene, whole);
      ctx.render_rgba_with(kW, kH, [&] { bare.draw(); });  // warm-up
      floor_s = median_of(frames, [&] { ctx.render_rgba_with(kW, kH, [&] { bare.draw(); }); });
    }
    const auto t0 = std::chrono::steady_clock::now();
    ctx.render_rgba(scene, whole, palette);
    const double first = seconds_since(t0);
    const render::DrawStats stats = ctx.renderer().last_stats();
    const double redraw = median_of(frames, [&] { ctx.render_rgba(scene, whole, palette); });
    const render::DrawStats redraw_stats = ctx.renderer().last_stats();
    // Steps: each frame the Scene is rebuilt with another triangle moved (in another chunk), then drawn.
    std::vector<double> build_t, draw_t;
    for (int f = 0; f < frames; ++f) {
      const auto s0 = std::chrono::steady_clock::now();
      const Scene stepped = million_triangles(nodes, 2 * (100000 * f + 4321));
      build_t.push_back(seconds_since(s0));
      const auto s1 = std::chrono::steady_clock::now();
      ctx.render_rgba(stepped, whole, palette);
      draw_t.push_back(seconds_since(s1));
    }
    const render::DrawStats step_stats = ctx.renderer().last_stats();
    ctx.render_rgba(scene, whole, palette);
    const double pan = median_of(frames, [&] {
      panned.pan_pixels({7, 3});
      ctx.render_rgba(scene, panned, palette);
    });
    const render::DrawStats pan_stats = ctx.renderer().last_stats();
    const double zoom = median_of(frames, [&] { ctx.render_rgba(scene, zoomed, palette); });
    const render::DrawStats zoom_stats = ctx.renderer().last_stats();

    std::printf("%s, MSAA %dx, %dx%d, %zu triangles:\n", ctx.gl_version().c_str(), ctx.samples(), kW, kH,
                stats.triangles);
    std::printf("  fill floor (bare VBO, one colour)   %.3f s/frame\n", floor_s);
    std::printf("  first frame (all uploaded)          %.3f s  (%.1f MB uploaded)\n", first, stats.uploaded_bytes / 1e6);
    std::printf("  unchanged redraw                    %.3f s/frame = %.2f x floor  (%zu bytes uploaded)\n", redraw,
                redraw / floor_s, redraw_stats.uploaded_bytes);
    std::printf("  step: Scene rebuilt + redraw        %.3f s + %.3f s = %.3f s  (%.2f MB uploaded)\n", median(build_t),
                median(draw_t), median(build_t) + median(draw_t), step_stats.uploaded_bytes / 1e6);
    std::printf("  pan (fills kept on the GPU)         %.3f s/frame  (%zu bytes uploaded)\n", pan, pan_stats.uploaded_bytes);
    std::printf("  zoom x40 (%zu drawn, in pixels)    %.3f s/frame\n", zoom_stats.triangles, zoom);
  }
  return 0;
}
