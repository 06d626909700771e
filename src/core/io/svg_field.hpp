// A Scene field (scene.hpp SceneField) for the SVG writer: rasterized at the figure's own pixels
// (pixel centres inside a triangle, the value interpolated and colour-mapped exactly as the GL
// renderer's field shader does), transparent elsewhere, as a PNG in a data URI. A vector drawing
// would be one polygon per triangle (megabytes for a fine field, and seams between them); the
// image is as sharp as the PNG of the same figure and costs a few hundred kilobytes at most.
#pragma once
#include "scene/camera.hpp"
#include "scene/scene.hpp"

#include <string>

namespace hymesh {

// An <image> element covering the pixels of the field in the camera's viewport ("" when none).
std::string svg_field_image(const SceneField& field, const Camera& cam);

}  // namespace hymesh
