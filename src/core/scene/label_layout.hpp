// Label placement, GL-free, shared by the GL renderer (render/renderer.cpp) and the SVG writer
// (io/svg.cpp) so that a PNG and an SVG keep, move and drop the same labels. In pixel space, each
// label's text box (layout_text's width and height, centred on its anchor and snapped to whole
// pixels, grown by the 1-pixel halo, and by a 3-pixel gap left and right) is placed greedily in a deterministic priority order: at
// its anchor if the box overlaps no box already kept (nor an obstacle: the title, an inset's
// panel, the caption band); else at the first free one of a few positions around the anchor,
// joined to it by a thin leader line; else it is dropped. The priority order visits the labels
// as a van der Corput sequence over their index (0, n/2, n/4, 3n/4, ...): labels are numbered
// along their loops, so when only some fit, the kept ones are spread evenly instead of being the
// first few. No paper equation: presentation only.
#pragma once
#include "scene/camera.hpp"
#include "scene/figure_layout.hpp"
#include "scene/scene.hpp"

#include <cstddef>
#include <vector>

namespace hymesh::figure {

// The halo around a label's glyphs (the renderer's and the SVG writer's), counted in its box, and
// the room kept clear left and right of each box besides, so that two numbers side by side never
// read as one (8 px between their glyphs; lines of text above each other may be 2 px apart).
inline constexpr double kLabelHaloPx = 1.0;
inline constexpr double kLabelGapPx = 3.0;
// Offsets are tried at these gaps (pixels) between the anchor and the nearest side of the box.
inline constexpr double kLeaderGapsPx[] = {6.0, 18.0};

struct PlacedLabel {
  std::size_t index = 0;   // in the scene's labels
  double x = 0, y = 0;     // top-left corner of the text (not of its halo)
  double width = 0, height = 0;
  bool moved = false;      // placed off its anchor: draw the leader
  Vec2 anchor{0, 0};       // pixels
  Vec2 leader_end{0, 0};   // the point of the box nearest the anchor (pixels), when moved
  // The box with the halo: what is drawn.
  PixelBox box() const {
    return {x - kLabelHaloPx, y - kLabelHaloPx, x + width + kLabelHaloPx, y + height + kLabelHaloPx};
  }
  // The box with the gap left and right: what must not overlap another label's (nor an obstacle).
  PixelBox spaced_box() const {
    const double g = kLabelHaloPx + kLabelGapPx;
    return {x - g, y - kLabelHaloPx, x + width + g, y + height + kLabelHaloPx};
  }
};

struct LabelLayout {
  std::vector<PlacedLabel> placed;  // in the scene's order
  std::size_t moved = 0;            // placed off their anchors, with a leader
  std::size_t dropped = 0;          // inside the view but with no free place
  std::size_t culled = 0;           // anchors too far outside the view to be drawn at all
};

// The labels of a scene seen through cam, with text heights from the palette. Labels whose
// anchor is beyond kLabelCullPadPx outside the viewport are culled (not counted as dropped).
LabelLayout layout_labels(const std::vector<SceneLabel>& labels, const Camera& cam, const Palette& palette,
                          const std::vector<PixelBox>& obstacles);

}  // namespace hymesh::figure
