// Pixel layout of a figure's insets and of wrapped text (see figure_layout.hpp). Widths and
// heights are layout_text's, so whatever font scene.cpp lays out, the boxes here fit it.
#include "scene/figure_layout.hpp"

#include "scene/field.hpp"
#include "scene/figure_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace hymesh::figure {

namespace {

double text_width(const std::string& s, float height_px) { return layout_text(s, height_px).width; }

// Length of the first code point of s at i (a UTF-8 continuation byte never starts one).
std::size_t code_point_length(const std::string& s, std::size_t i) {
  std::size_t n = 1;
  while (i + n < s.size() && (static_cast<unsigned char>(s[i + n]) & 0xC0) == 0x80) ++n;
  return n;
}

// Appends the lines of one paragraph (no '\n' in it).
void wrap_paragraph(const std::string& text, float height_px, double max_width, std::vector<std::string>& lines) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && text[i] == ' ') ++i;
    std::size_t j = i;
    while (j < text.size() && text[j] != ' ') ++j;
    if (j > i) words.push_back(text.substr(i, j - i));
    i = j;
  }
  std::string line;
  for (std::string word : words) {
    const std::string joined = line.empty() ? word : line + " " + word;
    if (text_width(joined, height_px) <= max_width) {
      line = joined;
      continue;
    }
    if (!line.empty()) lines.push_back(line);
    line.clear();
    // A word wider than a line: the longest prefix that fits (at least one code point) per line.
    while (text_width(word, height_px) > max_width) {
      std::size_t cut = code_point_length(word, 0);
      while (cut < word.size()) {
        const std::size_t next = cut + code_point_length(word, cut);
        if (text_width(word.substr(0, next), height_px) > max_width) break;
        cut = next;
      }
      if (cut >= word.size()) break;
      lines.push_back(word.substr(0, cut));
      word.erase(0, cut);
    }
    line = word;
  }
  if (!line.empty()) lines.push_back(line);
}

PixelBox box_at(double x, double y, double w, double h) { return {x, y, x + w, y + h}; }

}  // namespace

std::vector<std::string> wrap_text(const std::string& text, float height_px, double max_width) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    wrap_paragraph(text.substr(start, end - start), height_px, max_width, lines);
    start = end + 1;
  }
  return lines;
}

double line_advance(float height_px) {
  return std::ceil(std::max<double>(layout_text("Ag", height_px).height, height_px) + 0.3 * height_px);
}

Camera fit_into(const BBox& box, const PixelBox& area, int width, int height, double margin_frac) {
  const Camera fitted = Camera::fit(box, int(std::lround(area.width())), int(std::lround(area.height())), margin_frac);
  Camera cam = fitted;
  cam.width = width;
  cam.height = height;
  const double ppu = fitted.pixels_per_unit;
  cam.center.x = fitted.center.x - (0.5 * (area.x0 + area.x1) - 0.5 * width) / ppu;
  cam.center.y = fitted.center.y + (0.5 * (area.y0 + area.y1) - 0.5 * height) / ppu;
  return cam;
}

namespace {

// The caption's lines, as many as fit in half the figure's height.
std::vector<std::string> caption_lines(const Scene& scene, int width, int height) {
  if (scene.caption.empty()) return {};
  std::vector<std::string> lines = wrap_text(scene.caption, kCaptionTextPx, width - 2 * kCaptionPadPx);
  const double advance = line_advance(kCaptionTextPx);
  const auto fit = std::size_t(std::max(1.0, std::floor((0.5 * height - 2 * kCaptionPadPx) / advance)));
  if (lines.size() > fit) {
    lines.resize(fit);
    std::string& last = lines.back();
    while (!last.empty() && text_width(last + "...", kCaptionTextPx) > width - 2 * kCaptionPadPx)
      while (!last.empty()) {  // one code point off the end
        const auto c = static_cast<unsigned char>(last.back());
        last.pop_back();
        if ((c & 0xC0) != 0x80) break;
      }
    last += "...";
  }
  return lines;
}

double band_height(std::size_t lines) {
  return lines == 0 ? 0 : std::ceil(2 * kCaptionPadPx + double(lines) * line_advance(kCaptionTextPx));
}

}  // namespace

PixelBox picture_area(const Scene& scene, int width, int height) {
  const double band = band_height(caption_lines(scene, width, height).size());
  return {0, 0, double(width), double(height) - band};
}

FigureFrame figure_frame(const Scene& scene, int width, int height, float title_px, bool draw_title) {
  FigureFrame f;
  const std::vector<std::string> lines = caption_lines(scene, width, height);
  const double band = band_height(lines.size());
  f.picture = {0, 0, double(width), double(height) - band};
  f.band = {0, double(height) - band, double(width), double(height)};
  if (draw_title && !scene.title.empty()) {
    // Inset and wrapped as the image's size asks (figure_geometry.hpp image_scale).
    const double inset = title_inset(image_scale(width, height));
    const std::string title = hymesh::wrap_text(scene.title, title_px, width - 2 * inset);
    const TextLayout l = layout_text(title, title_px);
    f.title.push_back({title, inset, inset, l.width, l.height});
  }
  const double advance = line_advance(kCaptionTextPx);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const TextLayout l = layout_text(lines[k], kCaptionTextPx);
    f.caption.push_back({lines[k], std::round(0.5 * (width - l.width)), f.band.y0 + kCaptionPadPx + double(k) * advance,
                         l.width, l.height});
  }
  return f;
}

std::vector<PixelBox> FigureFrame::obstacles() const {
  std::vector<PixelBox> out;
  for (const PlacedText& t : title) out.push_back(t.box());
  if (band.height() > 0) out.push_back(band);
  return out;
}

namespace {

// A panel at a box of its own (SceneInset::area): the caption above the plot, the axis names
// below and left of it, the plot filling the rest; the content fitted to the inset's view.
InsetFrame placed_inset_frame(const SceneInset& inset, const PixelBox& area, int figure_width, int figure_height,
                              float text_px) {
  InsetFrame f;
  const std::array<double, 4>& a = *inset.area;
  const double half = 0.5 * kInsetMarginPx;
  f.panel = {std::round(area.x0 + a[0] * area.width() + half), std::round(area.y0 + a[1] * area.height() + half),
             std::round(area.x0 + a[2] * area.width() - half), std::round(area.y0 + a[3] * area.height() - half)};
  const TextLayout x_name = layout_text(inset.x_axis, text_px), y_name = layout_text(inset.y_axis, text_px);
  const double left = inset.y_axis.empty() ? 0 : std::ceil(y_name.width + kInsetGapPx);
  const double below = inset.x_axis.empty() ? 0 : std::ceil(x_name.height + kInsetGapPx);
  const std::vector<std::string> caption = wrap_text(inset.caption, text_px, f.panel.width() - 2 * kInsetPadPx);
  const double advance = line_advance(text_px);
  const double above = caption.empty() ? 0 : double(caption.size()) * advance;
  f.plot = {f.panel.x0 + kInsetPadPx + left, f.panel.y0 + kInsetPadPx + above, f.panel.x1 - kInsetPadPx,
            std::max(f.panel.y0 + kInsetPadPx + above + 1, f.panel.y1 - kInsetPadPx - below)};
  for (std::size_t k = 0; k < caption.size(); ++k) {
    const TextLayout l = layout_text(caption[k], text_px);
    f.texts.push_back({caption[k], std::round(f.panel.x0 + 0.5 * (f.panel.width() - l.width)),
                       f.panel.y0 + kInsetPadPx + double(k) * advance, l.width, l.height});
  }
  if (!inset.x_axis.empty())
    f.texts.push_back({inset.x_axis, std::round(f.plot.x0 + 0.5 * (f.plot.width() - x_name.width)),
                       f.plot.y1 + kInsetGapPx, x_name.width, x_name.height});
  if (!inset.y_axis.empty())
    f.texts.push_back({inset.y_axis, f.panel.x0 + kInsetPadPx,
                       std::round(f.plot.y0 + 0.5 * (f.plot.height() - y_name.height)), y_name.width, y_name.height});
  if (inset.view.empty())
    f.camera = fit_into(inset.content.bounds(), f.plot, figure_width, figure_height, kInsetContentMargin);
  else
    f.camera = fit_into(inset.view, f.plot, figure_width, figure_height, 0.05);
  return f;
}

}  // namespace

InsetFrame inset_frame(const SceneInset& inset, const PixelBox& area, int figure_width, int figure_height,
                       float text_px) {
  if (inset.area) return placed_inset_frame(inset, area, figure_width, figure_height, text_px);
  InsetFrame f;
  const double side = std::round(kInsetFraction * std::min(area.width(), area.height()));
  const TextLayout x_name = layout_text(inset.x_axis, text_px), y_name = layout_text(inset.y_axis, text_px);
  const double left = inset.y_axis.empty() ? 0 : y_name.width + kInsetGapPx;
  const double below = inset.x_axis.empty() ? 0 : x_name.height + kInsetGapPx;
  const double panel_w = std::ceil(2 * kInsetPadPx + left + side);
  const std::vector<std::string> caption = wrap_text(inset.caption, text_px, panel_w - 2 * kInsetPadPx);
  const double advance = line_advance(text_px);
  const double above = caption.empty() ? 0 : double(caption.size()) * advance;
  const double panel_h = std::ceil(2 * kInsetPadPx + above + side + below);

  const bool right = inset.corner == InsetCorner::BottomRight || inset.corner == InsetCorner::TopRight;
  const bool bottom = inset.corner == InsetCorner::BottomRight || inset.corner == InsetCorner::BottomLeft;
  const double x0 = right ? area.x1 - kInsetMarginPx - panel_w : area.x0 + kInsetMarginPx;
  const double y0 = bottom ? area.y1 - kInsetMarginPx - panel_h : area.y0 + kInsetMarginPx;
  f.panel = box_at(std::round(x0), std::round(y0), panel_w, panel_h);
  f.plot = box_at(f.panel.x0 + kInsetPadPx + left, f.panel.y0 + kInsetPadPx + above, side, side);

  for (std::size_t k = 0; k < caption.size(); ++k) {
    const TextLayout l = layout_text(caption[k], text_px);
    f.texts.push_back({caption[k], std::round(f.panel.x0 + 0.5 * (panel_w - l.width)),
                       f.panel.y0 + kInsetPadPx + double(k) * advance, l.width, l.height});
  }
  if (!inset.x_axis.empty())
    f.texts.push_back({inset.x_axis, std::round(f.plot.x0 + 0.5 * (side - x_name.width)), f.plot.y1 + kInsetGapPx,
                       x_name.width, x_name.height});
  if (!inset.y_axis.empty())
    f.texts.push_back({inset.y_axis, f.panel.x0 + kInsetPadPx, std::round(f.plot.y0 + 0.5 * (side - y_name.height)),
                       y_name.width, y_name.height});

  f.camera = fit_into(inset.view.empty() ? inset.content.bounds() : inset.view, f.plot, figure_width, figure_height,
                      inset.view.empty() ? kInsetContentMargin : 0.05);
  return f;
}

std::vector<LegendFrame> legend_frames(const Scene& scene, const PixelBox& area, float text_px) {
  std::vector<LegendFrame> out;
  double top = area.y0 + kInsetMarginPx;
  for (const SceneField& field : scene.fields) {
    LegendFrame f;
    const TextLayout title = layout_text(field.title, text_px);
    const double bar_h = std::round(std::max(kLegendBarMinPx, kLegendBarFraction * area.height()));
    const std::vector<double> ticks = field_ticks(field);
    double label_w = 0, label_h = 0;
    std::vector<TextLayout> labels;
    for (double v : ticks) {
      labels.push_back(layout_text(tick_text(v), text_px));
      label_w = std::max<double>(label_w, labels.back().width);
      label_h = std::max<double>(label_h, labels.back().height);
    }
    const double body_w = kLegendBarWidthPx + kLegendTickPx + kInsetGapPx + label_w;
    const double panel_w = std::ceil(2 * kInsetPadPx + std::max<double>(title.width, body_w));
    const double above = title.height > 0 ? line_advance(text_px) : 0;
    // Half a label's height of room above and below the bar for the end ticks' text.
    const double panel_h = std::ceil(2 * kInsetPadPx + above + label_h + bar_h);
    const double x0 = std::round(area.x1 - kInsetMarginPx - panel_w);
    f.panel = box_at(x0, top, panel_w, panel_h);
    f.title = {field.title, x0 + kInsetPadPx, top + kInsetPadPx, title.width, title.height};
    const double bar_y0 = std::round(top + kInsetPadPx + above + 0.5 * label_h);
    f.bar = box_at(x0 + kInsetPadPx, bar_y0, kLegendBarWidthPx, bar_h);
    for (std::size_t k = 0; k < ticks.size(); ++k) {
      const double y = f.bar.y1 - field_parameter(field, ticks[k]) * bar_h;
      f.ticks.push_back({y,
                         {tick_text(ticks[k]), f.bar.x1 + kLegendTickPx + kInsetGapPx,
                          std::round(y - 0.5 * labels[k].height), labels[k].width, labels[k].height}});
    }
    out.push_back(f);
    top = f.panel.y1 + kInsetMarginPx;
  }
  return out;
}

}  // namespace hymesh::figure
