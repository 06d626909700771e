// Renderer benchmark: a synthetic mesh of 1,000,000 triangles (a jittered 500 x 1000 grid of
// cell pairs) drawn headless at 1920x1080 with fills and edges in one pass, 4x MSAA and without.
// Reports seconds per frame (median of several frames, each ended by glFinish inside
// render_rgba, read-back included) and the CPU time to build the layers is part of each frame.
#include "headless/headless.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace hymesh;

namespace {

Scene million_triangles() {
  const int nx = 1000, ny = 500;  // 2 * nx * ny = 1,000,000 triangles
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
  SceneBuilder b;
  b.title("1,000,000 triangles");
  auto at = [&](int i, int j) { return nodes[static_cast<size_t>(j * (nx + 1) + i)]; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      b.triangle(at(i, j), at(i + 1, j), at(i + 1, j + 1), Role::Triangle);
      b.triangle(at(i, j), at(i + 1, j + 1), at(i, j + 1), Role::Triangle);
    }
  return std::move(b).build();
}

double median_seconds(headless::HeadlessContext& ctx, const Scene& scene, const Camera& cam,
                      const Palette& palette, int frames) {
  ctx.render_rgba(scene, cam, palette);  // warm-up: buffers and shader variants
  std::vector<double> times;
  for (int f = 0; f < frames; ++f) {
    const auto t0 = std::chrono::steady_clock::now();
    ctx.render_rgba(scene, cam, palette);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const Scene scene = million_triangles();
  const Palette palette = light_palette();
  const Camera whole = Camera::fit(scene.bounds(), 1920, 1080, 0.02);
  Camera zoomed = whole;
  zoomed.zoom_about({960, 540}, 40.0);  // a few thousand triangles visible, the rest culled

  for (int samples : {4, 0}) {
    headless::HeadlessContext ctx(samples);
    const double full = median_seconds(ctx, scene, whole, palette, frames);
    const auto stats = ctx.renderer().last_stats();
    const double zoom = median_seconds(ctx, scene, zoomed, palette, frames);
    const auto zstats = ctx.renderer().last_stats();
    std::printf("%s, MSAA %dx: 1920x1080, %zu triangles in %d draw call(s): %.3f s/frame "
                "(median of %d); zoomed x40 (%zu drawn): %.3f s/frame\n",
                ctx.gl_version().c_str(), ctx.samples(), stats.triangles, stats.draw_calls, full,
                frames, zstats.triangles, zoom);
  }
  return 0;
}
