// Greedy label placement (see label_layout.hpp). The kept boxes are bucketed in a grid of
// kCellPx cells, so a dense scene of thousands of labels costs a few box tests per candidate.
#include "scene/label_layout.hpp"

#include "scene/figure_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace hymesh::figure {

namespace {

constexpr double kCellPx = 32;

// The kept boxes, found by the grid cells they touch.
class BoxGrid {
 public:
  bool overlaps(const PixelBox& b) const {
    bool hit = false;
    cells(b, [&](std::int64_t key) {
      if (hit) return;
      const auto it = cells_.find(key);
      if (it == cells_.end()) return;
      for (std::size_t k : it->second)
        if (boxes_[k].overlaps(b)) {
          hit = true;
          return;
        }
    });
    return hit;
  }
  void add(const PixelBox& b) {
    const std::size_t k = boxes_.size();
    boxes_.push_back(b);
    cells(b, [&](std::int64_t key) { cells_[key].push_back(k); });
  }

 private:
  template <class F>
  static void cells(const PixelBox& b, F f) {
    const auto lo_x = std::int64_t(std::floor(b.x0 / kCellPx)), hi_x = std::int64_t(std::floor(b.x1 / kCellPx));
    const auto lo_y = std::int64_t(std::floor(b.y0 / kCellPx)), hi_y = std::int64_t(std::floor(b.y1 / kCellPx));
    for (std::int64_t y = lo_y; y <= hi_y; ++y)
      for (std::int64_t x = lo_x; x <= hi_x; ++x) f((y << 32) ^ (x & 0xffffffff));
  }
  std::vector<PixelBox> boxes_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells_;
};

// i with its lowest `bits` bits reversed.
std::uint64_t reversed(std::uint64_t i, int bits) {
  std::uint64_t r = 0;
  for (int b = 0; b < bits; ++b) r |= ((i >> b) & 1u) << (bits - 1 - b);
  return r;
}

}  // namespace

LabelLayout layout_labels(const std::vector<SceneLabel>& labels, const Camera& cam, const Palette& palette,
                          const std::vector<PixelBox>& obstacles) {
  LabelLayout out;
  const PixelBox view{0, 0, double(cam.width), double(cam.height)};
  // Every label at its anchor, centred and snapped to whole pixels as before placement existed.
  std::vector<PlacedLabel> at_anchor;
  at_anchor.reserve(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const SceneLabel& l = labels[i];
    const Vec2 a = cam.to_pixel(l.p);
    if (!std::isfinite(a.x) || !std::isfinite(a.y)) {
      ++out.culled;
      continue;
    }
    const TextLayout t = layout_text(l.text, text_height(palette.style(l.role), image_scale(cam.width, cam.height)));
    PlacedLabel p;
    p.index = i;
    p.width = t.width;
    p.height = t.height;
    p.x = std::round(a.x - 0.5 * t.width);
    p.y = std::round(a.y - 0.5 * t.height);
    p.anchor = a;
    if (!p.box().overlaps(view)) {
      ++out.culled;
      continue;
    }
    at_anchor.push_back(p);
  }
  int bits = 0;
  while ((std::uint64_t(1) << bits) < at_anchor.size()) ++bits;
  std::vector<std::size_t> order(at_anchor.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return reversed(a, bits) < reversed(b, bits); });

  BoxGrid kept;
  auto free = [&](const PixelBox& b) {
    for (const PixelBox& o : obstacles)
      if (o.overlaps(b)) return false;
    return !kept.overlaps(b);
  };
  std::vector<char> placed(at_anchor.size(), 0);
  for (std::size_t k : order) {
    PlacedLabel& p = at_anchor[k];
    if (free(p.spaced_box())) {
      kept.add(p.spaced_box());
      placed[k] = 1;
      continue;
    }
    // Around the anchor: right, left, above, below, then the four diagonals, near then farther.
    const Vec2 a = p.anchor;
    const double w = p.width, h = p.height;
    bool found = false;
    for (double g : kLeaderGapsPx) {
      const double d = std::round(0.7071 * g);
      const Vec2 corners[] = {{a.x + g, a.y - 0.5 * h},     {a.x - g - w, a.y - 0.5 * h}, {a.x - 0.5 * w, a.y - g - h},
                              {a.x - 0.5 * w, a.y + g},     {a.x + d, a.y - d - h},       {a.x - d - w, a.y - d - h},
                              {a.x + d, a.y + d},           {a.x - d - w, a.y + d}};
      for (const Vec2& c : corners) {
        PlacedLabel q = p;
        q.x = std::round(c.x);
        q.y = std::round(c.y);
        if (!view.contains(q.box()) || !free(q.spaced_box())) continue;
        q.moved = true;
        q.leader_end = {std::clamp(a.x, q.x, q.x + w), std::clamp(a.y, q.y, q.y + h)};
        p = q;
        found = true;
        break;
      }
      if (found) break;
    }
    if (!found) {
      ++out.dropped;
      continue;
    }
    kept.add(p.spaced_box());
    placed[k] = 1;
    ++out.moved;
  }
  for (std::size_t k = 0; k < at_anchor.size(); ++k)
    if (placed[k]) out.placed.push_back(at_anchor[k]);
  return out;
}

}  // namespace hymesh::figure
