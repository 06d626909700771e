// Layer filtering of a Scene by role (see scene_filter.hpp).
#include "io/scene_filter.hpp"

namespace hymesh {

Scene filter_scene(const Scene& scene, const std::set<Role>& hidden) {
  Scene out;
  out.title = scene.title;
  out.caption = scene.caption;
  out.focus = scene.focus;
  out.point_spacing = scene.point_spacing;  // hiding a highlight does not move the operation
  out.insets = scene.insets;  // a panel of its own, its caption always shown (scene.hpp)
  auto keep = [&](const auto& from, auto& to) {
    for (const auto& item : from)
      if (!hidden.count(item.role)) to.push_back(item);
  };
  keep(scene.fields, out.fields);
  keep(scene.triangles, out.triangles);
  keep(scene.quads, out.quads);
  keep(scene.circles, out.circles);
  keep(scene.curves, out.curves);
  keep(scene.segments, out.segments);
  keep(scene.arrows, out.arrows);
  keep(scene.points, out.points);
  keep(scene.labels, out.labels);
  return out;
}

std::optional<Role> role_from_name(const std::string& name) {
  for (int k = 0; k < int(Role::Count); ++k)
    if (name == role_name(Role(k))) return Role(k);
  return std::nullopt;
}

}  // namespace hymesh
