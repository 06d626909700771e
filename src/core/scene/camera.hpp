// A 2-D camera shared by the GL renderer, the SVG writer and the viewer: world (double) to pixel
// coordinates. Kept in double and applied relative to the camera centre, so zooming deep (1e-4
// chord) into a leading edge shows no float jitter.
#pragma once
#include "geometry/vec.hpp"
#include <optional>

namespace hymesh {

struct Camera {
  Vec2 center{0, 0};        // world point at the middle of the viewport
  double pixels_per_unit = 1;
  int width = 800, height = 600;  // viewport in pixels

  // A camera showing box (made square-aspect) with margin_frac of the viewport around it.
  static Camera fit(const BBox& box, int width, int height, double margin_frac = 0.05);
  // Pixel coordinates with origin at the top-left, y down (as in PNG and SVG).
  Vec2 to_pixel(Vec2 world) const;
  Vec2 to_world(Vec2 pixel) const;
  // Zoom by factor about a pixel position (that world point stays under it).
  void zoom_about(Vec2 pixel, double factor);
  void pan_pixels(Vec2 delta_px);
  BBox visible_world() const;
};

// "Follow the current operation": a world box around the focus (the items of the current
// operation, Scene::focus) with room for its neighbourhood: kFollowContext times its larger side,
// and never less than kFollowMinimumFraction of the whole scene's diagonal (a single point
// placed gets its surroundings). Clipped to nothing: the box may reach beyond the scene. nullopt
// when focus is empty.
inline constexpr double kFollowContext = 3.0;
inline constexpr double kFollowMinimumFraction = 0.015;
std::optional<BBox> follow_view(const BBox& focus, const BBox& scene_bounds);

}  // namespace hymesh
