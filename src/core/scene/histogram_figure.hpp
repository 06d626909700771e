// The quality histogram as a figure of its own (`hymesh render --histogram NAME`, `hymesh
// figures`): a bar chart of one element quality measure of the mesh at some pipeline step, drawn
// with the Scene's ordinary items, so the PNG and the SVG show the same chart. Bars are quads
// (coloured by the --quality classes where the measure has thresholds, which are also marked by
// dashed lines and a legend; else of role Bar), with the count above each bar; axes and ticks are
// segments of role Axis; tick labels, the axis titles and a caption with the counts (total, min,
// mean, max, and how many fall in each quality class) are labels; the title is the Scene's.
//
// The chart fills the image: it is laid out in pixel units of a width x height image (world y up,
// origin at the bottom-left corner) because its text has a fixed pixel size, and `view` is the
// world box that Camera::fit (with its 5 % margin, as headless::figure_camera uses it) maps onto
// exactly that image, one world unit a pixel. No paper equation: presentation only.
#pragma once
#include "mesh/hybrid_mesh.hpp"
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace hymesh {

struct HistogramFigure {
  Scene scene;
  BBox view;  // pass to the camera fit (headless::render_scene_to_file's view)
};

// title: at the top-left, wrapped to the image ("Triangle minimum angle: NACA0012 with ...");
// where: the pipeline position, for the caption ("final mesh, step 8066").
HistogramFigure histogram_figure(const QualityMeasureInfo& measure, const Histogram& histogram,
                                 const std::string& title, const std::string& where, int width, int height);

// Two histograms of the same measure in one chart (the compare figure, scene/compare_figure.hpp):
// `bars` drawn as the bars, `outline` as a step line of role Highlight over them, one caption line
// each ("LABEL: 4294 triangles (WHERE): min ..."), a legend naming which is which and, for a
// measure with thresholds, each class's counts as "bars / outline"; no counts above the bars.
// text_scale: the text's scale (figure::image_scale of the image the chart is drawn in, which may
// be larger than the chart's own width x height when it is a panel of a larger figure).
HistogramFigure histogram_overlay_figure(const QualityMeasureInfo& measure, const Histogram& bars,
                                         const std::string& bars_label, const std::string& bars_where,
                                         const Histogram& outline, const std::string& outline_label,
                                         const std::string& outline_where, const std::string& title, int width,
                                         int height, float text_scale);

// "4294 triangles (final mesh, step 8066): min 13.1°, mean 53.7°, max 59.9°" (UTF-8 degrees), or
// "no triangles yet (step 120, Sample boundary)"; values outside the bars' range are said to be
// counted in the end bars.
std::string histogram_caption(const QualityMeasureInfo& measure, const Histogram& histogram,
                              const std::string& where = "");

// The elements in each --quality class (good, fair, poor), counted from the bars; empty for a
// measure without thresholds. range: "30° or more", "20° to 30°", "under 20°".
struct QualityClassCount {
  Role role;
  std::string range;
  std::size_t count;
};
std::vector<QualityClassCount> quality_class_counts(const QualityMeasureInfo& measure, const Histogram& histogram);

}  // namespace hymesh
