// The GIF writer (headless/gif_writer.hpp) on real frames: a Delaunay run of naca0012 rendered
// headless, written as changed rectangles, read back with giflib's DGifSlurp and composed as a
// decoder does (each rectangle over the previous frame, transparent pixels left as they were).
// Every composed frame must equal the rendered frame exactly, pixel for pixel, unless the writer
// says a rectangle had too many colours (then within the quantisation's error), and the file must
// cost far fewer stored pixels than whole frames. Also: STAGE:0 is drawn by that stage.
#include "headless/gif_writer.hpp"
#include "io/domain_json.hpp"
#include "snapshot_check.hpp"
#include "stages/pipeline.hpp"

#include <gif_lib.h>
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

using namespace hymesh;

namespace {

namespace fs = std::filesystem;

struct Decoded {
  int width = 0, height = 0;
  std::vector<std::vector<std::uint8_t>> frames;  // composed RGB, rows from the top
  std::vector<int> delays;
  std::size_t stored_pixels = 0;
};

Decoded decode_and_compose(const std::string& path) {
  int error = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &error);
  REQUIRE(gif != nullptr);
  REQUIRE(DGifSlurp(gif) == GIF_OK);
  Decoded out;
  out.width = gif->SWidth, out.height = gif->SHeight;
  std::vector<std::uint8_t> canvas(std::size_t(out.width) * std::size_t(out.height) * 3, 0);
  for (int k = 0; k < gif->ImageCount; ++k) {
    const SavedImage& image = gif->SavedImages[k];
    GraphicsControlBlock gcb{};
    REQUIRE(DGifSavedExtensionToGCB(gif, k, &gcb) == GIF_OK);
    CHECK(gcb.DisposalMode == DISPOSE_DO_NOT);
    const ColorMapObject* map = image.ImageDesc.ColorMap ? image.ImageDesc.ColorMap : gif->SColorMap;
    REQUIRE(map != nullptr);
    const GifImageDesc& d = image.ImageDesc;
    REQUIRE(d.Left >= 0);
    REQUIRE(d.Top >= 0);
    REQUIRE(d.Left + d.Width <= out.width);
    REQUIRE(d.Top + d.Height <= out.height);
    CHECK(!d.Interlace);
    if (k == 0) CHECK((d.Width == out.width && d.Height == out.height));
    for (int j = 0; j < d.Height; ++j)
      for (int i = 0; i < d.Width; ++i) {
        const int index = image.RasterBits[std::size_t(j) * std::size_t(d.Width) + std::size_t(i)];
        if (index == gcb.TransparentColor) continue;
        REQUIRE(index < map->ColorCount);
        std::uint8_t* px = &canvas[3 * (std::size_t(d.Top + j) * std::size_t(out.width) + std::size_t(d.Left + i))];
        px[0] = map->Colors[index].Red, px[1] = map->Colors[index].Green, px[2] = map->Colors[index].Blue;
      }
    out.stored_pixels += std::size_t(d.Width) * std::size_t(d.Height);
    out.frames.push_back(canvas);
    out.delays.push_back(gcb.DelayTime);
  }
  DGifCloseFile(gif, &error);
  return out;
}

// How a composed RGB frame differs from a rendered RGBA frame: the pixels that differ, and the
// largest channel difference.
struct Difference {
  std::size_t pixels = 0;
  int worst = 0;
  std::uint64_t total = 0;  // the sum over pixels of the largest channel difference
};
Difference difference(const std::vector<std::uint8_t>& rgb, const std::vector<std::uint8_t>& rgba) {
  Difference d;
  for (std::size_t k = 0; 4 * k < rgba.size(); ++k) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(rgb[3 * k + c]) - int(rgba[4 * k + c])));
    d.pixels += worst > 0;
    d.total += std::uint64_t(worst);
    d.worst = std::max(d.worst, worst);
  }
  return d;
}

// The old encoding of a frame: the whole frame with its own 256-colour median-cut table
// (giflib's GifQuantizeBuffer), decoded back to RGB.
std::vector<std::uint8_t> whole_frame_median_cut(const std::vector<std::uint8_t>& rgba, int w, int h) {
  const std::size_t n = std::size_t(w) * std::size_t(h);
  std::vector<GifByteType> r(n), g(n), b(n), indices(n);
  for (std::size_t k = 0; k < n; ++k) r[k] = rgba[4 * k], g[k] = rgba[4 * k + 1], b[k] = rgba[4 * k + 2];
  int size = 256;
  GifColorType table[256] = {};
  REQUIRE(GifQuantizeBuffer(unsigned(w), unsigned(h), &size, r.data(), g.data(), b.data(), indices.data(), table) == GIF_OK);
  std::vector<std::uint8_t> rgb(3 * n);
  for (std::size_t k = 0; k < n; ++k)
    rgb[3 * k] = table[indices[k]].Red, rgb[3 * k + 1] = table[indices[k]].Green, rgb[3 * k + 2] = table[indices[k]].Blue;
  return rgb;
}

std::shared_ptr<const Domain> shipped(const std::string& name) {
  return std::make_shared<Domain>(read_domain_file(std::string(HYMESH_SOURCE_DIR) + "/lessons/domains/" + name + ".json"));
}

}  // namespace

TEST_CASE("GIF frames stored as changed rectangles compose back to the rendered frames", "[gif]") {
  const int w = 400, h = 300;
  Pipeline p(shipped("naca0012"));
  p.run_to_stage("delaunay");
  const std::uint64_t start = p.step_count();
  // The frames: the stage's start as animate draws it, 24 steps of insertion 8 apart, one frame
  // that repeats the previous one (nothing changed), and a zoom that changes every pixel.
  std::vector<Scene> scenes;
  Pipeline::DrawOptions first;
  first.stage_start = true;
  scenes.push_back(p.draw(first));
  for (int k = 1; k <= 24; ++k) {
    p.seek(start + 8 * std::uint64_t(k));
    scenes.push_back(p.draw());
  }
  scenes.push_back(scenes.back());
  const Camera camera = Camera::fit(scenes.front().bounds(), w, h, 0.05);
  std::vector<std::vector<std::uint8_t>> rendered;
  for (const Scene& s : scenes) rendered.push_back(snapshot::test_context().render_rgba(s, camera, light_palette()));
  BBox zoom;
  zoom.add({-0.05, -0.05});
  zoom.add({0.15, 0.05});
  rendered.push_back(snapshot::test_context().render_rgba(scenes.back(), Camera::fit(zoom, w, h, 0.05), light_palette()));

  const fs::path dir = fs::path(HYMESH_BINARY_DIR) / "gif_writer_test";
  fs::create_directories(dir);
  const std::string path = (dir / "delaunay.gif").string();
  headless::GifWriter::Stats stats;
  {
    AtomicOutput file(path);
    headless::GifWriter gif(file, w, h);
    for (std::size_t k = 0; k < rendered.size(); ++k) gif.frame(rendered[k], k + 1 == rendered.size() ? 200 : 10);
    gif.close();
    stats = gif.stats();
    file.commit();
  }
  REQUIRE(stats.frames == rendered.size());

  const Decoded decoded = decode_and_compose(path);
  REQUIRE(decoded.width == w);
  REQUIRE(decoded.height == h);
  REQUIRE(decoded.frames.size() == rendered.size());
  CHECK(decoded.stored_pixels == stats.stored_pixels);
  for (std::size_t k = 0; k < rendered.size(); ++k) {
    INFO("frame " << k);
    CHECK(decoded.delays[k] == (k + 1 == rendered.size() ? 200 : 10));
    const Difference d = difference(decoded.frames[k], rendered[k]);
    const Difference old = difference(whole_frame_median_cut(rendered[k], w, h), rendered[k]);
    INFO(d.pixels << " pixels differ, by at most " << d.worst << ", in all " << d.total << "; whole frame median cut: "
                  << old.pixels << ", " << old.worst << ", " << old.total);
    // Exact unless some rectangle so far had more colours than a table holds (these frames do:
    // the 4x multisampled dots and edges have thousands of shades); then the rare shades show as
    // their nearest table colour. Measured against the old whole-frame median cut, which changes
    // nearly every pixel (5 bits a channel): 5-9% of the pixels differ, not 99.9%, and the summed
    // error is 14-18 times smaller; the largest error is 55-64 levels (old: 7-49) on a few pixels.
    if (stats.approximate_frames == 0) CHECK(d.pixels == 0);
    CHECK(d.pixels * 5 <= old.pixels);
    CHECK(d.total * 8 <= old.total);
    CHECK(d.worst <= 80);
  }
  // The insertion frames change a part of the picture (a cavity's circumcircles can be large):
  // measured 36% of whole frames' pixels for these 27 frames, the zoom one whole frame of them.
  const double whole = double(rendered.size()) * w * h;
  INFO("stored " << stats.stored_pixels << " of " << whole << " pixels, approximate frames " << stats.approximate_frames);
  CHECK(double(stats.stored_pixels) < 0.5 * whole);
  // The repeated frame stores one transparent pixel.
  CHECK(decoded.frames[rendered.size() - 2] == decoded.frames[rendered.size() - 3]);
  fs::remove_all(dir);
}

TEST_CASE("GIF frames with few colours compose back exactly", "[gif]") {
  // Synthetic frames of 6 colours: a square moving over stripes, a repeated frame, a change in
  // one corner pixel only, then one of the far corner.
  const int w = 97, h = 61;
  const std::uint32_t palette[6] = {0xffffff, 0x202020, 0xff0000, 0x00a000, 0x0000ff, 0x808000};
  auto frame = [&](int square_x, int square_y, std::uint32_t corner) {
    std::vector<std::uint8_t> rgba(std::size_t(w) * h * 4);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        std::uint32_t c = palette[(x / 7) % 2];
        if (x >= square_x && x < square_x + 15 && y >= square_y && y < square_y + 10) c = palette[2 + (x + y) % 3];
        if (x == 0 && y == 0) c = corner;
        std::uint8_t* px = &rgba[4 * (std::size_t(y) * w + std::size_t(x))];
        px[0] = std::uint8_t(c >> 16), px[1] = std::uint8_t(c >> 8), px[2] = std::uint8_t(c), px[3] = 255;
      }
    return rgba;
  };
  std::vector<std::vector<std::uint8_t>> frames;
  for (int k = 0; k < 6; ++k) frames.push_back(frame(5 + 9 * k, 3 + 6 * k, palette[0]));
  frames.push_back(frames.back());
  frames.push_back(frame(50, 33, palette[5]));
  frames.push_back(frame(w - 15, h - 10, palette[5]));
  const fs::path dir = fs::path(HYMESH_BINARY_DIR) / "gif_writer_test_exact";
  fs::create_directories(dir);
  const std::string path = (dir / "exact.gif").string();
  headless::GifWriter::Stats stats;
  {
    AtomicOutput file(path);
    headless::GifWriter gif(file, w, h);
    for (const auto& f : frames) gif.frame(f, 7);
    gif.close();
    stats = gif.stats();
    file.commit();
  }
  CHECK(stats.approximate_frames == 0);
  const Decoded decoded = decode_and_compose(path);
  REQUIRE(decoded.frames.size() == frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    INFO("frame " << k);
    CHECK(difference(decoded.frames[k], frames[k]).pixels == 0);
  }
  // Whole first frame, then rectangles: the repeated frame one pixel, the corner change alone
  // would be one pixel but comes with the square's move; far less than whole frames in all.
  CHECK(stats.stored_pixels < frames.size() * std::size_t(w * h) / 2);
  fs::remove_all(dir);
}

TEST_CASE("STAGE:0 is drawn by that stage, as its set-up leaves the state", "[gif][position]") {
  Pipeline p(shipped("square-hole"));
  p.run_to_stage("delaunay");
  const std::uint64_t start = p.step_count();
  Pipeline::DrawOptions at_start;
  at_start.stage_start = true;
  const Scene front_end = p.draw();         // `front` (its end): the same global step
  const Scene delaunay_start = p.draw(at_start);  // `delaunay:0`
  CHECK(p.caption(at_start).rfind("Delaunay", 0) == 0);
  CHECK(p.caption().rfind("Delaunay", 0) != 0);
  CHECK(p.step_count() == start);  // drawing ran the set-up on a copy only
  p.step();                        // the set-up
  const Scene after_set_up = p.draw();
  CHECK(to_text(front_end) != to_text(delaunay_start));
  // The same picture as after the set-up step, but for the step number in the title.
  Scene a = delaunay_start, b = after_set_up;
  a.title.clear(), b.title.clear();
  CHECK(to_text(a) == to_text(b));
  const auto candidates = [](const Scene& s) {
    return std::count_if(s.points.begin(), s.points.end(), [](const ScenePoint& q) { return q.role == Role::Candidate; });
  };
  CHECK(candidates(delaunay_start) > 0);
  CHECK(candidates(front_end) == 0);
}
