// The CPU side of the renderer's glyph atlas: each (glyph, em size) a TextLayout uses gets a
// place in a two-channel 8-bit image, red the glyph's coverage from stb_truetype
// (scene/text.hpp), green its one-pixel halo (the coverage dilated by a pixel) drawn in the
// background colour under the glyph so labels stay readable over a mesh. Glyphs are packed in
// shelves and kept between frames; the renderer uploads the image when it changed. Where a glyph
// lands in the atlas never changes what is drawn (texels are sampled exactly), so output stays
// deterministic. GL-free.
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace hymesh::render {

class GlyphAtlas {
 public:
  static constexpr int kWidth = 1024;
  static constexpr int kMaxHeight = 4096;

  // Where a glyph is: the w x h texels at (u, v) cover the pixels (x0 + i, y0 + j) from the
  // glyph's origin (y down), its halo included.
  struct Entry {
    int u = 0, v = 0, w = 0, h = 0, x0 = 0, y0 = 0;
  };
  // The glyph's entry, rasterized on first use; nullopt when the atlas is full (clear() and
  // try again).
  std::optional<Entry> find_or_add(int glyph, float size_px);
  void clear();

  int height() const { return height_; }
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }  // kWidth x height(), RG
  bool changed() const { return changed_; }
  void mark_uploaded() { changed_ = false; }

 private:
  std::map<std::pair<int, float>, Entry> entries_;
  std::vector<std::uint8_t> pixels_;
  int height_ = 0;
  int shelf_x_ = 0, shelf_y_ = 0, shelf_h_ = 0;
  bool changed_ = false;
};

}  // namespace hymesh::render
