// The 2-D camera: an affine map world -> pixel with uniform scale, y flipped (pixel origin at the
// top-left). Everything stays in double and is taken relative to the camera centre, so the map
// is exact to the last bits even when zoomed 1e4 times into a 1-unit chord. No paper equation.
#include "scene/camera.hpp"

#include <algorithm>
#include <cmath>

namespace hymesh {

Camera Camera::fit(const BBox& box, int width, int height, double margin_frac) {
  Camera cam;
  cam.width = std::max(1, width);
  cam.height = std::max(1, height);
  BBox b = box;
  if (b.empty() || !is_finite(b.lo) || !is_finite(b.hi)) {
    b = BBox{};
    b.add(Vec2{-0.5, -0.5});
    b.add(Vec2{0.5, 0.5});
  }
  const Vec2 size = b.size();
  const double usable_w = cam.width * std::max(0.0, 1.0 - 2.0 * margin_frac);
  const double usable_h = cam.height * std::max(0.0, 1.0 - 2.0 * margin_frac);
  double ppu = 0;
  if (size.x > 0 && size.y > 0) ppu = std::min(usable_w / size.x, usable_h / size.y);
  else if (size.x > 0) ppu = usable_w / size.x;
  else if (size.y > 0) ppu = usable_h / size.y;
  else ppu = std::min(usable_w, usable_h);  // a single point: show a unit box around it
  cam.center = b.center();
  cam.pixels_per_unit = ppu > 0 ? ppu : 1.0;
  return cam;
}

Vec2 Camera::to_pixel(Vec2 world) const {
  const Vec2 rel = world - center;
  return {rel.x * pixels_per_unit + 0.5 * width, 0.5 * height - rel.y * pixels_per_unit};
}

Vec2 Camera::to_world(Vec2 pixel) const {
  return {center.x + (pixel.x - 0.5 * width) / pixels_per_unit,
          center.y - (pixel.y - 0.5 * height) / pixels_per_unit};
}

void Camera::zoom_about(Vec2 pixel, double factor) {
  if (!(factor > 0)) return;
  const Vec2 anchor = to_world(pixel);
  pixels_per_unit *= factor;
  center = {anchor.x - (pixel.x - 0.5 * width) / pixels_per_unit,
            anchor.y + (pixel.y - 0.5 * height) / pixels_per_unit};
}

void Camera::pan_pixels(Vec2 delta_px) {
  // The picture follows the pointer: dragging right moves the world right.
  center.x -= delta_px.x / pixels_per_unit;
  center.y += delta_px.y / pixels_per_unit;
}

BBox Camera::visible_world() const {
  BBox b;
  b.add(to_world({0, static_cast<double>(height)}));
  b.add(to_world({static_cast<double>(width), 0}));
  return b;
}

std::optional<BBox> follow_view(const BBox& focus, const BBox& scene_bounds) {
  if (focus.empty()) return std::nullopt;
  const Vec2 size = focus.size();
  const double side = std::max({kFollowContext * std::max(size.x, size.y), kFollowMinimumFraction * scene_bounds.diagonal(),
                                1e-12 * std::max(std::abs(focus.center().x), std::abs(focus.center().y))});
  if (!(side > 0)) return std::nullopt;
  BBox view;
  view.add(focus.center() - 0.5 * Vec2{side, side});
  view.add(focus.center() + 0.5 * Vec2{side, side});
  return view;
}

}  // namespace hymesh
