// Layer filtering of a Scene by role, shared by the lessons, the CLI and the viewer: the scene
// without the items of the hidden roles, and the role named by a layer name.
#pragma once
#include "scene/scene.hpp"
#include <optional>
#include <set>
#include <string>

namespace hymesh {

// The scene without the items whose role is hidden (title, focus and insets kept whole).
Scene filter_scene(const Scene& scene, const std::set<Role>& hidden);

// Role from its role_name ("front_edge", ...); nullopt for an unknown name.
std::optional<Role> role_from_name(const std::string& name);

}  // namespace hymesh
