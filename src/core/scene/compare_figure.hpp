// The side-by-side figure of two pipelines (`hymesh render --compare`, the viewer's compare mode,
// a lesson beat's "compare"): the Scenes of two pipelines at the same position drawn in two panels
// of one figure, left A (the file as it is) and right B (the file with the compare overrides),
// each captioned with what differs and fitted to the same world box (the union of both Scenes'
// bounds, or the --view), so one world unit is as many pixels in both. The difference view: the
// elements (triangles and quads) that one Scene has and the other has not, compared by their
// corner coordinates, are highlighted (Role::Highlight) in the panel they are in. At the end of
// the pipelines a third panel below both overlays their quality histograms
// (histogram_overlay_figure: A as bars, B as an outline). The panels are SceneInsets with an area
// (scene.hpp), so the renderer and the SVG writer draw them as they draw any inset. No paper
// equation: presentation only.
#pragma once
#include "mesh/hybrid_mesh.hpp"
#include "scene/scene.hpp"

#include <optional>
#include <string>
#include <vector>

namespace hymesh {

// The elements of one Scene that the other has not: indices into its triangles and quads. An
// element is its corners' coordinates as a set (the same triangle drawn in another role, a
// cavity triangle say, is the same element); Role::Highlight items are not elements.
struct ElementDifference {
  std::vector<std::size_t> triangles_only_a, quads_only_a, triangles_only_b, quads_only_b;
  std::size_t only_a() const { return triangles_only_a.size() + quads_only_a.size(); }
  std::size_t only_b() const { return triangles_only_b.size() + quads_only_b.size(); }
};
ElementDifference element_difference(const Scene& a, const Scene& b);
// Appends a Role::Highlight copy of each listed element of s (drawn over it).
void mark_elements(Scene& s, const std::vector<std::size_t>& triangles, const std::vector<std::size_t>& quads);

struct CompareSide {
  Scene scene;        // the pipeline's drawing at the position
  std::string label;  // what differs: "zones[0].distribution=uniform"
  std::string where;  // the position in this pipeline: "Structured zones H(u,v): step 120"
  std::optional<Histogram> histogram;  // of the final mesh, given at the end only
};

struct CompareFigureInput {
  CompareSide a, b;
  std::string title;               // at the top-left ("NACA0012 ...: A vs B at the end")
  std::optional<BBox> view;        // both panels' world box; default the union of the bounds
  const QualityMeasureInfo* measure = nullptr;  // with both histograms: the third panel
  bool difference = true;          // highlight the elements in one Scene only
};

struct CompareFigure {
  Scene scene;
  BBox view;  // the main camera's box (the figure has no items of its own outside its panels)
  ElementDifference difference;
};

// The figure for a width x height image, its text sized as the renderer sizes it there.
CompareFigure compare_figure(CompareFigureInput input, int width, int height);

// "A: LABEL — WHERE; N triangles, M quads; K elements in A only (highlighted)"
std::string compare_panel_caption(const char* name, const CompareSide& side, std::size_t only, bool difference);

}  // namespace hymesh
