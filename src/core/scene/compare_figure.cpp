// The side-by-side compare figure (see compare_figure.hpp): the element difference by corner
// coordinates, and the panels laid out as placed insets below the title. No paper equation.
#include "scene/compare_figure.hpp"

#include "scene/figure_geometry.hpp"
#include "scene/figure_layout.hpp"
#include "scene/histogram_figure.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace hymesh {

namespace {

// An element as the sorted list of its corners' coordinates (exact: both pipelines compute a
// node they share the same way, bit for bit).
template <std::size_t N>
std::vector<double> element_key(const std::array<Vec2, N>& v) {
  std::array<Vec2, N> s = v;
  std::sort(s.begin(), s.end(), [](Vec2 p, Vec2 q) { return p.x < q.x || (p.x == q.x && p.y < q.y); });
  std::vector<double> key;
  key.reserve(2 * N + 1);
  key.push_back(double(N));
  for (const Vec2& p : s) key.push_back(p.x), key.push_back(p.y);
  return key;
}

// Counts of each element key of s (Highlight items left out).
std::map<std::vector<double>, std::size_t> element_keys(const Scene& s) {
  std::map<std::vector<double>, std::size_t> keys;
  for (const SceneTriangle& t : s.triangles)
    if (t.role != Role::Highlight) ++keys[element_key(t.v)];
  for (const SceneQuad& q : s.quads)
    if (q.role != Role::Highlight) ++keys[element_key(q.v)];
  return keys;
}

void only_in(const Scene& s, const std::map<std::vector<double>, std::size_t>& other, std::vector<std::size_t>& triangles,
             std::vector<std::size_t>& quads) {
  for (std::size_t k = 0; k < s.triangles.size(); ++k)
    if (s.triangles[k].role != Role::Highlight && !other.count(element_key(s.triangles[k].v))) triangles.push_back(k);
  for (std::size_t k = 0; k < s.quads.size(); ++k)
    if (s.quads[k].role != Role::Highlight && !other.count(element_key(s.quads[k].v))) quads.push_back(k);
}

std::size_t element_count(const Scene& s, bool quads) {
  std::size_t n = 0;
  if (quads) {
    for (const SceneQuad& q : s.quads) n += q.role != Role::Highlight;
  } else {
    for (const SceneTriangle& t : s.triangles) n += t.role != Role::Highlight;
  }
  return n;
}

}  // namespace

ElementDifference element_difference(const Scene& a, const Scene& b) {
  ElementDifference d;
  only_in(a, element_keys(b), d.triangles_only_a, d.quads_only_a);
  only_in(b, element_keys(a), d.triangles_only_b, d.quads_only_b);
  return d;
}

void mark_elements(Scene& s, const std::vector<std::size_t>& triangles, const std::vector<std::size_t>& quads) {
  for (std::size_t k : triangles) s.triangles.push_back({s.triangles[k].v, Role::Highlight});
  for (std::size_t k : quads) s.quads.push_back({s.quads[k].v, Role::Highlight});
}

std::string compare_panel_caption(const char* name, const CompareSide& side, std::size_t only, bool difference) {
  std::string out = std::string(name) + ": " + side.label;
  if (!side.where.empty()) out += " \u2014 " + side.where;
  out += "; " + std::to_string(element_count(side.scene, false)) + " triangles, " +
         std::to_string(element_count(side.scene, true)) + " quads";
  if (difference) out += "; " + std::to_string(only) + " in " + name + " only (highlighted)";
  return out;
}

CompareFigure compare_figure(CompareFigureInput in, int width, int height) {
  CompareFigure f;
  f.difference = element_difference(in.a.scene, in.b.scene);
  const std::string caption_a = compare_panel_caption("A", in.a, f.difference.only_a(), in.difference);
  const std::string caption_b = compare_panel_caption("B", in.b, f.difference.only_b(), in.difference);
  if (in.difference) {
    mark_elements(in.a.scene, f.difference.triangles_only_a, f.difference.quads_only_a);
    mark_elements(in.b.scene, f.difference.triangles_only_b, f.difference.quads_only_b);
  }
  BBox view;
  if (in.view) {
    view = *in.view;
  } else {
    view.add(in.a.scene.bounds());
    view.add(in.b.scene.bounds());
  }
  if (view.empty()) view.add({0, 0}), view.add({1, 1});

  Scene& s = f.scene;
  s.title = in.title;
  // The panels start below the title's lines.
  const float scale = figure::image_scale(width, height);
  const float text_px = figure::text_height(light_palette().style(Role::Label), scale);
  double top = 0;
  if (!s.title.empty()) {
    const double inset = figure::title_inset(scale);
    const std::string lines = wrap_text(s.title, text_px, width - 2 * inset);
    top = (inset + layout_text(lines, text_px).height + figure::kInsetGapPx) / double(height);
  }
  const bool histograms = in.measure && in.a.histogram && in.b.histogram;
  const double split = histograms ? top + 0.56 * (1 - top) : 1.0;
  for (int k = 0; k < 2; ++k) {
    SceneInset panel;
    panel.caption = k == 0 ? caption_a : caption_b;
    panel.content = std::move(k == 0 ? in.a.scene : in.b.scene);
    panel.area = std::array<double, 4>{0.5 * k, top, 0.5 * (k + 1), split};
    panel.view = view;
    s.insets.push_back(std::move(panel));
  }
  if (histograms) {
    SceneInset panel;
    panel.caption = std::string(in.measure->title) + " of both meshes (A: bars, B: outline)";
    panel.area = std::array<double, 4>{0, split, 1, 1};
    // The chart is laid out in the pixels of the plot box it is fitted into, one unit a pixel.
    const figure::InsetFrame frame =
        figure::inset_frame(panel, {0, 0, double(width), double(height)}, width, height, text_px);
    const HistogramFigure chart = histogram_overlay_figure(
        *in.measure, *in.a.histogram, "A (" + in.a.label + ")", in.a.where, *in.b.histogram, "B (" + in.b.label + ")",
        in.b.where, "", int(std::lround(frame.plot.width())), int(std::lround(frame.plot.height())), scale);
    panel.content = chart.scene;
    panel.view = chart.view;
    s.insets.push_back(std::move(panel));
  }
  f.view.add({0, 0});
  f.view.add({double(width), double(height)});
  return f;
}

}  // namespace hymesh
