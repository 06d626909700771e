// Glyph atlas packing and the halo of each glyph (see glyph_atlas.hpp).
#include "render/glyph_atlas.hpp"
#include "scene/text.hpp"

#include <algorithm>

namespace hymesh::render {

namespace {
constexpr int kGap = 1;  // empty texels between entries
}

void GlyphAtlas::clear() {
  entries_.clear();
  pixels_.clear();
  height_ = shelf_x_ = shelf_y_ = shelf_h_ = 0;
  changed_ = true;
}

std::optional<GlyphAtlas::Entry> GlyphAtlas::find_or_add(int glyph, float size_px) {
  const auto key = std::make_pair(glyph, size_px);
  if (auto it = entries_.find(key); it != entries_.end()) return it->second;
  const text::GlyphBitmap g = text::rasterize_glyph(glyph, size_px);
  Entry e;
  e.w = g.w + 2;  // one texel of halo on each side
  e.h = g.h + 2;
  e.x0 = g.x0 - 1;
  e.y0 = g.y0 - 1;
  if (e.w + kGap > kWidth) return std::nullopt;
  if (shelf_x_ + e.w + kGap > kWidth) {
    shelf_y_ += shelf_h_;
    shelf_x_ = shelf_h_ = 0;
  }
  const int needed = shelf_y_ + e.h + kGap;
  if (needed > kMaxHeight) return std::nullopt;
  if (needed > height_) {
    height_ = std::min(kMaxHeight, std::max(needed, std::max(256, 2 * height_)));
    pixels_.resize(static_cast<size_t>(kWidth) * static_cast<size_t>(height_) * 2, 0);
  }
  e.u = shelf_x_;
  e.v = shelf_y_;
  shelf_x_ += e.w + kGap;
  shelf_h_ = std::max(shelf_h_, e.h + kGap);

  auto coverage = [&](int i, int j) -> int {  // i, j in the glyph bitmap; 0 outside
    if (i < 0 || j < 0 || i >= g.w || j >= g.h) return 0;
    return g.coverage[static_cast<size_t>(j) * static_cast<size_t>(g.w) + static_cast<size_t>(i)];
  };
  for (int j = 0; j < e.h; ++j)
    for (int i = 0; i < e.w; ++i) {
      const int gi = i - 1, gj = j - 1;
      int halo = std::max({coverage(gi, gj), coverage(gi - 1, gj), coverage(gi + 1, gj), coverage(gi, gj - 1),
                           coverage(gi, gj + 1)});
      for (int dj : {-1, 1})
        for (int di : {-1, 1}) halo = std::max(halo, coverage(gi + di, gj + dj) * 7 / 10);
      std::uint8_t* texel = &pixels_[2 * (static_cast<size_t>(e.v + j) * kWidth + static_cast<size_t>(e.u + i))];
      texel[0] = static_cast<std::uint8_t>(coverage(gi, gj));
      texel[1] = static_cast<std::uint8_t>(halo);
    }
  entries_.emplace(key, e);
  changed_ = true;
  return e;
}

}  // namespace hymesh::render
