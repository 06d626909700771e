// SVG output of a Scene: the same camera (pixel coordinates, y down) and palette as the GL
// renderer, so an SVG figure matches the PNG: element fills with their edges, round-capped lines,
// circle outlines, arrows with the same head geometry, point markers, and labels drawn with the
// same stroke-font rectangles (each label carries its text as an SVG <title>), and the Scene's
// insets in their corner panels (a clipPath each) as scene/figure_layout.hpp places them. No paper
// equation.
#pragma once
#include "scene/camera.hpp"
#include "scene/scene.hpp"

#include <string>

namespace hymesh {

// A complete standalone SVG document of camera.width x camera.height pixels; deterministic bytes.
std::string scene_to_svg(const Scene& scene, const Camera& camera, const Palette& palette);

}  // namespace hymesh
