// Pixel layout of a figure's insets and of wrapped text (see figure_layout.hpp). Widths and
// heights are layout_text's, so whatever font scene.cpp lays out, the boxes here fit it.
#include "scene/figure_layout.hpp"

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

InsetFrame inset_frame(const SceneInset& inset, const PixelBox& area, int figure_width, int figure_height,
                       float text_px) {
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

  // The content fitted into the plot box, then moved so that the box's centre in a viewport of
  // the whole figure lands where the plot box is.
  const Camera fitted = Camera::fit(inset.content.bounds(), int(side), int(side), kInsetContentMargin);
  f.camera = fitted;
  f.camera.width = figure_width;
  f.camera.height = figure_height;
  const double ppu = fitted.pixels_per_unit;
  const double plot_cx = 0.5 * (f.plot.x0 + f.plot.x1), plot_cy = 0.5 * (f.plot.y0 + f.plot.y1);
  f.camera.center.x = fitted.center.x - (plot_cx - 0.5 * figure_width) / ppu;
  f.camera.center.y = fitted.center.y + (plot_cy - 0.5 * figure_height) / ppu;
  return f;
}

}  // namespace hymesh::figure
