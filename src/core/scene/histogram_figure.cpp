// The quality histogram figure (see histogram_figure.hpp). Layout, in pixels from the top-left
// corner (converted to the world, y up, by px()):
//   title (the Scene's, drawn at the title inset and wrapped to the image) / caption with the
//   counts / legend of the --quality classes (measures with thresholds only) / the y axis title /
//   the plot: bars on a baseline, y ticks on the left, x ticks (every bar edge; labelled where
//   the labels fit) / the x axis title.
// Text is the palette's label size (14 px in both palettes) times figure::image_scale, and the
// margins scale with it; labels are centred on their point, so a left-aligned text is placed by
// its measured width. No paper equation.
#include "scene/histogram_figure.hpp"
#include "scene/figure_geometry.hpp"
#include "scene/label_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hymesh {

namespace {

constexpr float kTextPx = 14;  // Role::Label's text height in both palettes, at image scale 1

struct Extent {
  double w, h;
};

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// A value as the caption and the legend write it: degrees with one decimal and the sign, other
// measures with three decimals.
std::string value_text(const QualityMeasureInfo& m, double v) {
  return m.degrees ? format("%.1f", v) + "\u00b0" : format("%.3f", v);
}
// A threshold or a tick: as short as it can be ("20°", "0.4", "0.05").
std::string edge_text(const QualityMeasureInfo& m, double v, int decimals) {
  char fmt[16];
  std::snprintf(fmt, sizeof fmt, "%%.%df", decimals);
  return format(fmt, v) + (m.degrees ? "\u00b0" : "");
}

// Decimals that show every bar edge exactly: 0 for 5- or 10-degree bars, 1 for 0.1, 2 for 0.05.
int edge_decimals(const Histogram& h) {
  const double w = (h.hi - h.lo) / std::max(1, h.bins());
  int d = 0;
  while (d < 6 && std::abs(w * std::pow(10.0, d) - std::round(w * std::pow(10.0, d))) > 1e-9) ++d;
  return d;
}

// The --quality class of the values of bar k (the thresholds are bar edges, so a bar is wholly
// in one class; its midpoint decides, safe from rounding at the edges).
Role bar_role(const QualityMeasureInfo& m, const Histogram& h, int k) {
  if (std::isnan(m.poor)) return Role::Bar;
  const double mid = 0.5 * (h.edge(k) + h.edge(k + 1));
  return mid >= m.good ? Role::QualityGood : mid >= m.poor ? Role::QualityFair : Role::QualityPoor;
}

// 1, 2 or 5 times a power of ten, at least raw and at least 1 (counts are whole).
double nice_step(double raw) {
  if (!(raw > 1)) return 1;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double f : {1.0, 2.0, 5.0, 10.0})
    if (f * mag >= raw * (1 - 1e-12)) return f * mag;
  return 10 * mag;
}

}  // namespace

std::string histogram_caption(const QualityMeasureInfo& m, const Histogram& h, const std::string& where) {
  const std::string at = where.empty() ? "" : " (" + where + ")";
  if (h.total == 0) return std::string("no ") + m.elements + " yet" + at;
  std::string out = std::to_string(h.total) + " " + m.elements + at + ": min " + value_text(m, h.min) + ", mean " +
                    value_text(m, h.mean) + ", max " + value_text(m, h.max);
  if (h.min < h.lo) out += "; those under " + edge_text(m, h.lo, edge_decimals(h)) + " are in the first bar";
  if (h.max > h.hi) out += "; those over " + edge_text(m, h.hi, edge_decimals(h)) + " are in the last bar";
  return out;
}

std::vector<QualityClassCount> quality_class_counts(const QualityMeasureInfo& m, const Histogram& h) {
  if (std::isnan(m.poor)) return {};
  const int d = edge_decimals(h);
  const std::string good = edge_text(m, m.good, d), poor = edge_text(m, m.poor, d);
  std::vector<QualityClassCount> out = {{Role::QualityGood, good + " or more", 0},
                                        {Role::QualityFair, poor + " to " + good, 0},
                                        {Role::QualityPoor, "under " + poor, 0}};
  for (int k = 0; k < h.bins(); ++k)
    for (QualityClassCount& c : out)
      if (c.role == bar_role(m, h, k)) c.count += h.counts[size_t(k)];
  return out;
}

namespace {

// One histogram of the chart: the first is drawn as bars, a second one as an outline over them.
struct Series {
  const Histogram* h;
  std::string label, where;
};

HistogramFigure chart(const QualityMeasureInfo& m, const std::vector<Series>& series, const std::string& title,
                      int width, int height, float scale) {
  const Histogram& h = *series.front().h;
  const bool overlay = series.size() > 1;
  const double W = std::max(16, width), H = std::max(16, height);
  const float text_px = kTextPx * scale;
  auto u = [scale](double v) { return std::round(v * scale); };
  auto measure = [text_px](const std::string& text) {
    const TextLayout l = layout_text(text, text_px);
    return Extent{l.width, l.height};
  };
  auto wrap = [text_px](const std::string& text, double max_w) { return wrap_text(text, text_px, max_w); };
  auto px = [H](double x, double y_from_top) { return Vec2{x, H - y_from_top}; };
  SceneBuilder b;
  // The renderer and the SVG writer draw the title at the inset, wrapped to the image as here.
  const double inset = figure::title_inset(scale), margin = u(10);
  const std::string wrapped_title = wrap(title, W - 2 * inset);
  b.title(title);
  // Text whose top-left corner is at (x, y) from the top-left of the image; returns its extent.
  auto text_left = [&](double x, double y, const std::string& text, Role role = Role::Label) {
    const Extent e = measure(text);
    b.label(px(x + 0.5 * e.w, y + 0.5 * e.h), text, role);
    return e;
  };
  auto text_centred = [&](double x, double y, const std::string& text) {
    const Extent e = measure(text);
    b.label(px(x, y + 0.5 * e.h), text);
    return e;
  };

  // Header: the caption under the title, then the legend of the quality classes.
  const bool classes = !std::isnan(m.poor);
  const int decimals = edge_decimals(h);
  double y = inset + measure(wrapped_title).h + margin;
  std::string caption;
  for (const Series& c : series) {
    if (!caption.empty()) caption += '\n';
    if (overlay) caption.append(c.label).append(": ");
    caption += histogram_caption(m, *c.h, c.where);
  }
  y += text_left(margin, y, wrap(caption, W - 2 * margin)).h + margin;
  if (classes || overlay) {
    // One entry a class: its swatch, its range and its count; then the dashed threshold. An entry
    // that would run off the image goes to the next line.
    const double swatch = u(14), row = std::max(swatch, measure("0").h) + u(6);
    double x = margin;
    auto room = [&](double w) {
      if (x > margin && x + w > W - margin) x = margin, y += row;
    };
    if (overlay) {
      // Which histogram is which: the bars (coloured as the classes below say) and the outline.
      const std::string bars = "bars: " + series[0].label, outline = "outline: " + series[1].label;
      room(measure(bars).w);
      x += text_left(x, y, bars).w + u(24);
      room(u(40) + measure(outline).w);
      b.segment(px(x, y + 0.5 * swatch), px(x + u(28), y + 0.5 * swatch), Role::Highlight);
      x += u(40);
      x += text_left(x, y, outline).w + u(24);
      if (classes) x = margin, y += row;
    }
    if (classes) {
      std::vector<std::vector<QualityClassCount>> counts;
      for (const Series& c : series) counts.push_back(quality_class_counts(m, *c.h));
      for (std::size_t k = 0; k < counts[0].size(); ++k) {
        const QualityClassCount& c = counts[0][k];
        std::string text = c.range + ": " + std::to_string(c.count);
        if (overlay) text += " / " + std::to_string(counts[1][k].count);
        else if (h.total) text += " (" + format("%.1f", 100.0 * double(c.count) / double(h.total)) + "%)";
        room(swatch + u(6) + measure(text).w);
        b.quad(px(x, y + swatch), px(x + swatch, y + swatch), px(x + swatch, y), px(x, y), c.role);
        x += swatch + u(6);
        x += text_left(x, y, text).w + u(24);
      }
      room(u(40) + measure("the --quality thresholds").w);
      for (double d = 0; d < u(28); d += u(13))
        b.segment(px(x + d, y + 0.5 * swatch), px(x + d + u(8), y + 0.5 * swatch), Role::Threshold);
      text_left(x + u(40), y, "the --quality thresholds");
    }
    y += row;
  }

  // Vertical scale: a whole 1-2-5 step, with room above the tallest bar for its count, and the
  // ticks at least two text lines apart.
  std::size_t tallest = 0;
  for (const Series& c : series)
    for (std::size_t n : c.h->counts) tallest = std::max(tallest, n);
  const double line = measure("0").h;
  const double y_title = y + u(8);       // the y axis title ("triangles")
  const double top = std::round(y_title + line + u(16));  // the top of the plot
  const double bottom = std::round(H - (2 * line + u(34)));  // the baseline
  const double plot_h = std::max(10.0, bottom - top);
  const double headroom = plot_h / std::max(1.0, plot_h - (line + u(12)));
  const double ticks = std::clamp(std::floor(plot_h / (2 * line)), 1.0, 5.0);
  const double step = nice_step(double(std::max<std::size_t>(tallest, 1)) * headroom / ticks);
  const double y_max = std::max(step, std::ceil(double(tallest) * headroom / step) * step);
  double tick_w = 0;
  for (double v = 0; v <= y_max + 0.5 * step; v += step) tick_w = std::max(tick_w, measure(format("%.0f", v)).w);
  const double left = std::round(u(16) + tick_w + u(14));
  const std::string last_tick = edge_text(m, h.hi, decimals);
  const double right = W - u(16) - 0.5 * measure(last_tick).w;
  // Bars a whole number of pixels wide, so their edges are crisp.
  const double bar_w = std::max(1.0, std::floor((right - left) / std::max(1, h.bins())));
  const double plot_w = bar_w * std::max(1, h.bins());
  auto X = [&](double v) { return left + (v - h.lo) / (h.hi - h.lo) * plot_w; };
  auto Y = [&](double count) { return std::round(bottom - count / y_max * plot_h); };

  // Bars, with their counts above them where the count fits the bar's width.
  for (int k = 0; k < h.bins(); ++k) {
    const std::size_t c = h.counts[size_t(k)];
    if (c == 0) continue;
    const double x0 = left + k * bar_w, x1 = left + (k + 1) * bar_w;
    // A bar of a few elements among thousands stays visible: at least 3 px (its colour shows
    // between the baseline and its outline); its count says how many.
    const double y1 = std::min(Y(double(c)), bottom - 3);
    b.quad(px(x0, bottom), px(x1, bottom), px(x1, y1), px(x0, y1), bar_role(m, h, k));
    const std::string count = std::to_string(c);
    const Extent e = measure(count);
    // Narrower than the bar by the room the label placement keeps between two labels side by
    // side (scene/label_layout.hpp), so that no count is moved or dropped.
    if (!overlay && e.w <= bar_w - 2 * (figure::kLabelHaloPx + figure::kLabelGapPx))
      b.label(px(0.5 * (x0 + x1), y1 - u(4) - 0.5 * e.h), count);
  }
  // The second histogram: the outline of its bars, a step line from baseline to baseline.
  if (overlay) {
    const Histogram& o = *series[1].h;
    double previous = bottom;
    for (int k = 0; k < o.bins(); ++k) {
      const std::size_t c = o.counts[size_t(k)];
      const double x0 = left + k * bar_w, x1 = left + (k + 1) * bar_w;
      const double level = c == 0 ? bottom : std::min(Y(double(c)), bottom - 3);
      if (level != previous) b.segment(px(x0, previous), px(x0, level), Role::Highlight);
      if (c != 0) b.segment(px(x0, level), px(x1, level), Role::Highlight);
      previous = level;
    }
    if (previous != bottom) b.segment(px(left + plot_w, previous), px(left + plot_w, bottom), Role::Highlight);
  }

  // Thresholds: dashed lines over the whole plot height.
  if (classes)
    for (double t : {m.poor, m.good}) {
      const double x = X(t);
      for (double d = bottom; d > top; d -= u(13)) b.segment(px(x, d), px(x, std::max(top, d - u(8))), Role::Threshold);
    }

  // Axes and ticks.
  const double tick = u(6);
  b.segment(px(left, bottom), px(left + plot_w, bottom), Role::Axis);
  b.segment(px(left, bottom), px(left, top), Role::Axis);
  for (double v = 0; v <= y_max + 0.5 * step; v += step) {
    const double yy = Y(v);
    b.segment(px(left - tick, yy), px(left, yy), Role::Axis);
    const std::string t = format("%.0f", v);
    const Extent e = measure(t);
    b.label(px(left - tick - u(4) - 0.5 * e.w, yy), t);
  }
  double label_w = 0;
  for (int k = 0; k <= h.bins(); ++k) label_w = std::max(label_w, measure(edge_text(m, h.edge(k), decimals)).w);
  const double gap = u(12);
  int every = 1;
  while (every < h.bins() && every * bar_w < label_w + gap) ++every;
  for (int k = 0; k <= h.bins(); ++k) {
    const double x = left + k * bar_w;
    // The last edge is labelled too unless it is too near the last label on the grid.
    const bool labelled = k % every == 0 || (k == h.bins() && (k % every) * bar_w >= label_w + gap);
    b.segment(px(x, bottom), px(x, bottom + (labelled ? tick : std::round(0.5 * tick))), Role::Axis);
    if (labelled) text_centred(x, bottom + tick + u(4), edge_text(m, h.edge(k), decimals));
  }
  text_left(u(16), y_title, m.elements);
  text_centred(left + 0.5 * plot_w, bottom + tick + line + u(12), m.axis);

  // The box Camera::fit maps onto the image at one pixel a unit: fit keeps 5 % of each side as a
  // margin, so the box is 90 % of the image, centred.
  HistogramFigure f;
  f.scene = std::move(b).build();
  f.view.add({0.05 * W, 0.05 * H});
  f.view.add({0.95 * W, 0.95 * H});
  return f;
}

}  // namespace

HistogramFigure histogram_figure(const QualityMeasureInfo& m, const Histogram& h, const std::string& title,
                                 const std::string& where, int width, int height) {
  // Text, margins, swatches and ticks grow with the image as the renderer's text does.
  return chart(m, {{&h, "", where}}, title, width, height,
               figure::image_scale(std::max(16, width), std::max(16, height)));
}

HistogramFigure histogram_overlay_figure(const QualityMeasureInfo& m, const Histogram& bars, const std::string& bars_label,
                                         const std::string& bars_where, const Histogram& outline,
                                         const std::string& outline_label, const std::string& outline_where,
                                         const std::string& title, int width, int height, float text_scale) {
  return chart(m, {{&bars, bars_label, bars_where}, {&outline, outline_label, outline_where}}, title, width, height,
               text_scale);
}

}  // namespace hymesh
