// The renderer keeps its GPU buffers across frames (render/renderer.hpp): a second draw of an
// unchanged Scene uploads nothing, a changed layer uploads only itself, a changed triangle only
// its chunk of the fill layer, and a pan or zoom (fills held in world coordinates) no fill at
// all; what is drawn is the same as a fresh renderer draws, whatever was drawn before. Counted by DrawStats::uploads and
// uploaded_bytes.
#include "snapshot_check.hpp"

#include "headless/headless.hpp"
#include "headless/image_compare.hpp"

#include <catch2/catch.hpp>

using namespace hymesh;

namespace {

// A grid of 2 x 160 x 128 = 40 960 triangles (three chunks of the fill layer), its nodes as
// points, one segment and a label.
Scene grid_scene(int moved_triangle = -1, bool moved_point = false) {
  SceneBuilder b;
  b.title("uploads");
  const int nx = 160, ny = 128;
  int k = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2 p00{double(i), double(j)}, p10{i + 1.0, double(j)}, p11{i + 1.0, j + 1.0}, p01{double(i), j + 1.0};
      // The moved triangle keeps inside its cell, so the scene's box (and the layer's origin) stays.
      const Vec2 shift = k == moved_triangle ? Vec2{0.3, 0.1} : Vec2{0, 0};
      b.triangle(p00 + shift, p10, p11, Role::Triangle);
      b.triangle(p00, p11, p01, Role::Triangle);
      k += 2;
    }
  for (int j = 0; j <= ny; j += 16)
    for (int i = 0; i <= nx; i += 16) b.point({double(i) + (moved_point && i == 16 && j == 16 ? 0.5 : 0.0), double(j)}, Role::Sample);
  b.segment({0, 0}, {double(nx), double(ny)}, Role::FrontEdge);
  b.label({80, 64}, "centre");
  return std::move(b).build();
}

std::size_t point_count(const Scene& s) { return s.points.size(); }

}  // namespace

TEST_CASE("an unchanged Scene uploads nothing; a changed layer or chunk uploads only itself", "[snapshot][uploads]") {
  headless::HeadlessContext& ctx = snapshot::test_context();
  const Palette palette = light_palette();
  const Scene first = grid_scene();
  const Camera camera = headless::figure_camera(first, 640, 480, std::nullopt);

  const auto image0 = ctx.render_rgba(first, camera, palette);
  const render::DrawStats s0 = ctx.renderer().last_stats();
  CHECK(s0.uploads > 0);
  CHECK(s0.triangles == 40960);

  // The same Scene built again (new vectors, same content): nothing uploaded, the same pixels.
  const auto image1 = ctx.render_rgba(grid_scene(), camera, palette);
  const render::DrawStats s1 = ctx.renderer().last_stats();
  CHECK(s1.uploads == 0);
  CHECK(s1.uploaded_bytes == 0);
  CHECK(image1 == image0);

  // One point moved: the points layer alone, whole.
  const Scene point_moved = grid_scene(-1, true);
  const auto image2 = ctx.render_rgba(point_moved, camera, palette);
  const render::DrawStats s2 = ctx.renderer().last_stats();
  CHECK(s2.uploads == 1);
  CHECK(s2.uploaded_bytes == point_count(point_moved) * sizeof(render::Renderer::ShapeInstance));
  CHECK(image2 != image0);

  // One triangle of the second chunk moved: that chunk of 16384 triangles alone.
  const Scene triangle_moved = grid_scene(20000, true);
  const auto image3 = ctx.render_rgba(triangle_moved, camera, palette);
  const render::DrawStats s3 = ctx.renderer().last_stats();
  CHECK(s3.uploads == 1);
  CHECK(s3.uploaded_bytes == 16384 * 3 * sizeof(render::Renderer::FillVertex));
  // Drawn as a renderer that never saw the earlier scenes draws it.
  {
    headless::HeadlessContext fresh(ctx.samples());
    CHECK(fresh.render_rgba(triangle_moved, camera, palette) == image3);
  }

  // Panned and zoomed (still within float's reach of the fills' origin): the fills stay, only the
  // pixel-space layers (points, segment, label text) are uploaded again.
  Camera moved = camera;
  moved.pan_pixels({37, -12});
  moved.zoom_about({320, 240}, 1.7);
  const auto image4 = ctx.render_rgba(triangle_moved, moved, palette);
  const render::DrawStats s4 = ctx.renderer().last_stats();
  CHECK(s4.uploads >= 1);
  CHECK(s4.uploaded_bytes < 16384 * sizeof(render::Renderer::FillVertex));
  {
    headless::HeadlessContext fresh(ctx.samples());
    const auto expected = fresh.render_rgba(triangle_moved, moved, palette);
    const headless::ImageDiff diff = headless::compare_rgba(expected, 640, 480, image4, 640, 480);
    INFO(diff.differing << " pixels differ, max delta " << diff.max_delta);
    CHECK(diff.differing == 0);
  }
  // And drawn again there: nothing.
  ctx.render_rgba(triangle_moved, moved, palette);
  CHECK(ctx.renderer().last_stats().uploads == 0);

  // What is drawn does not depend on what was drawn before: after a scene of another extent the
  // first scene draws the same pixels as at first.
  SceneBuilder other;
  other.triangle({-3.7, 0.2}, {500.1, 1.9}, {7.3, 299.5}, Role::Quad);
  ctx.render_rgba(std::move(other).build(), camera, palette);
  CHECK(ctx.render_rgba(first, camera, palette) == image0);
}

TEST_CASE("deep zooms draw the fills in pixels, and coming back re-uploads them once", "[snapshot][uploads]") {
  headless::HeadlessContext& ctx = snapshot::test_context();
  const Palette palette = light_palette();
  const Scene scene = grid_scene();
  const Camera whole = headless::figure_camera(scene, 320, 240, std::nullopt);
  Camera deep = whole;
  deep.zoom_about({160, 120}, 4000.0);  // 160 cells x 4000 is far beyond float's 16384 px
  ctx.render_rgba(scene, whole, palette);
  ctx.render_rgba(scene, deep, palette);
  const render::DrawStats zoomed = ctx.renderer().last_stats();
  CHECK(zoomed.triangles < 100);  // culled on the CPU, in pixels
  CHECK(zoomed.uploads > 0);
  ctx.render_rgba(scene, whole, palette);
  const render::DrawStats back = ctx.renderer().last_stats();
  CHECK(back.triangles == 40960);
  CHECK(back.uploaded_bytes >= 40960 * 3 * sizeof(render::Renderer::FillVertex));
  ctx.render_rgba(scene, whole, palette);
  CHECK(ctx.renderer().last_stats().uploads == 0);
}
