// The geometry of a figure in pixels, shared by the GL renderer (render/renderer.cpp and, through
// #defines it injects, shaders/sdf.*), the SVG writer (io/svg.cpp) and the histogram figure, so
// that a Scene looks the same on screen, in a PNG and in an SVG: how far outside the viewport an
// item is still drawn, the label text height and anchors, the arrow heads and the marker shapes.
// No paper equation: presentation only.
#pragma once
#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace hymesh::figure {

// Items entirely further than this outside the viewport are culled (covers line widths and
// markers); labels, whose text reaches further from their anchor, get kLabelCullPadPx.
constexpr double kCullPadPx = 64.0;
constexpr double kLabelCullPadPx = kCullPadPx + 200.0;

// Text height of a role whose style gives no point size, and the title's inset from the top left.
constexpr float kDefaultTextPx = 14.0f;
constexpr float kTitleInsetPx = 10.0f;
inline float text_height(const RoleStyle& s) { return s.point_px > 0 ? s.point_px : kDefaultTextPx; }

// Text, the title's inset and the histogram's margins grow and shrink with the image: by its
// smaller side over kReferenceImagePx, clamped so small images keep readable text (12 px for the
// 14 px labels) and huge ones do not get posters. Rounded to 1/16 so sizes stay few.
constexpr float kReferenceImagePx = 800.0f;
constexpr float kMinImageScale = 0.85f, kMaxImageScale = 3.0f;
inline float image_scale(int width, int height) {
  const float s = static_cast<float>(std::min(width, height)) / kReferenceImagePx;
  return std::round(std::clamp(s, kMinImageScale, kMaxImageScale) * 16.0f) / 16.0f;
}
inline float text_height(const RoleStyle& s, float image_scale) { return text_height(s) * image_scale; }
inline float title_inset(float image_scale) { return std::round(kTitleInsetPx * image_scale); }
// The title as drawn: wrapped to the image's width inside the inset on both sides.
inline std::string wrapped_title(const std::string& title, const Palette& palette, int width, int height) {
  const float s = image_scale(width, height);
  return hymesh::wrap_text(title, text_height(palette.style(Role::Label), s), width - 2.0 * title_inset(s));
}

// An arrow: a shaft of the role's line width ending kArrowShaftEnd head lengths before the tip,
// under a solid triangular head of length kArrowHeadPerLine * line + kArrowHeadBasePx (at most the
// arrow's length) and half width kArrowHalfWidth head lengths.
constexpr double kArrowHeadPerLine = 4.0;
constexpr double kArrowHeadBasePx = 6.0;
constexpr double kArrowHalfWidth = 0.4;
constexpr double kArrowShaftEnd = 0.8;
inline double arrow_head_length(double line_px) { return kArrowHeadPerLine * line_px + kArrowHeadBasePx; }

// Markers of point size d (radius r = d / 2): a disc of radius r; a square of the same area
// (half side r sqrt(pi) / 2); a cross whose arms end kCrossArm (1 / sqrt 2) of the way to the
// circle, inside it by half the line width.
constexpr double kSquareHalfSide = 0.8862;
constexpr double kCrossArm = 0.7071;

// The crowd's markers (boundary samples, curve ends, accepted front points) shrink when the
// points are close on screen, so that at a fit view they do not bury the lines between them: in
// a Scene with point_spacing > 0 they are at most kCrowdMarkerFraction of that spacing in pixels,
// and never below kMinCrowdMarkerPx. The other markers (the candidate, the new point) keep their
// size: they are what the figure is about.
constexpr double kCrowdMarkerFraction = 0.3;
constexpr float kMinCrowdMarkerPx = 2.5f;
inline bool crowd_marker(Role r) { return r == Role::Sample || r == Role::Corner || r == Role::Accepted; }
inline Palette spaced_markers(const Palette& palette, double point_spacing, double pixels_per_unit) {
  Palette p = palette;
  if (point_spacing <= 0) return p;
  const double cap = std::max(double(kMinCrowdMarkerPx), kCrowdMarkerFraction * point_spacing * pixels_per_unit);
  for (int r = 0; r < static_cast<int>(Role::Count); ++r)
    if (crowd_marker(Role(r))) {
      RoleStyle& s = p.styles[static_cast<std::size_t>(r)];
      s.point_px = std::min(s.point_px, static_cast<float>(cap));
      s.line_px = std::min(s.line_px, 0.25f * s.point_px);  // the outline of a small disc stays thin
    }
  return p;
}

// Segments of these roles are drawn after the points, not before them: the advancing front's
// edges over the accepted points on them, so the front stays readable among its points; a
// flip's diagonals over the segment at work (in this order within the roles' segments).
inline bool drawn_over_points(Role r) {
  return r == Role::FrontEdge || r == Role::ActiveEdge || r == Role::FlipRemoved || r == Role::FlipAdded;
}

}  // namespace hymesh::figure
