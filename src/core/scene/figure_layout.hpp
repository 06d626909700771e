// Where the parts of a figure that are not in world coordinates go, in pixels: the title overlay,
// the caption band below the picture, the corner panels of a Scene's insets (their frame, their
// own fit camera, their caption and axis names) and text wrapped to a width. Computed here, GL-free, so the GL renderer (render/renderer.cpp) and the
// SVG writer (io/svg.cpp) place them identically. Text sizes come from layout_text's width and
// height only. No paper equation: presentation only.
#pragma once
#include "scene/camera.hpp"
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace hymesh::figure {

// An axis-aligned box in pixels, y down.
struct PixelBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  // Interiors intersect (boxes that only touch do not overlap).
  bool overlaps(const PixelBox& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  bool contains(const PixelBox& o) const { return o.x0 >= x0 && o.x1 <= x1 && o.y0 >= y0 && o.y1 <= y1; }
};

// A line of text whose top-left corner is at (x, y), laid out at height_px; width and height are
// layout_text's.
struct PlacedText {
  std::string text;
  double x = 0, y = 0;
  double width = 0, height = 0;
  PixelBox box() const { return {x, y, x + width, y + height}; }
};

// The lines of text, each at most max_width pixels wide at height_px: words go to the next line
// when they do not fit, and a word wider than a whole line is cut between characters (never
// inside a UTF-8 sequence). A '\n' in the text always breaks. An empty text gives no line.
std::vector<std::string> wrap_text(const std::string& text, float height_px, double max_width);

// The vertical distance between the tops of two lines of text of height_px.
double line_advance(float height_px);

// A camera showing box in the area (pixels) of a figure of width x height: Camera::fit into the
// area's size, moved so that the area's centre is the box's. Its viewport is the whole figure.
Camera fit_into(const BBox& box, const PixelBox& area, int width, int height, double margin_frac);

// The caption band: the Scene's caption in kCaptionTextPx text, wrapped to the figure's width less
// kCaptionPadPx a side, each line centred, the band kCaptionPadPx above and below the lines; at
// most half the figure's height (lines that do not fit are left out, the last kept one ending in
// "...").
inline constexpr float kCaptionTextPx = 16;
inline constexpr double kCaptionPadPx = 8;

// The figure's own parts: the picture area (the whole figure, or what the caption band leaves
// above it), the band, the title's line(s) at the top-left (kTitleInsetPx in) and the caption's
// lines in the band.
struct FigureFrame {
  PixelBox picture;
  PixelBox band;                    // zero height without a caption
  std::vector<PlacedText> title;    // empty when the title is not drawn
  std::vector<PlacedText> caption;  // the band's lines
  // What labels must not cover: the title and the band.
  std::vector<PixelBox> obstacles() const;
};
// The picture area alone (what the figure camera fits the view into).
PixelBox picture_area(const Scene& scene, int width, int height);
FigureFrame figure_frame(const Scene& scene, int width, int height, float title_px, bool draw_title);

// An inset's panel: plot_side = kInsetFraction of the smaller side of the picture area, the
// y-axis name left of it, the x-axis name below it, the caption above it (wrapped to the panel's
// width), all inside a panel kInsetMarginPx from the area's corner.
inline constexpr double kInsetFraction = 0.3;
inline constexpr double kInsetPadPx = 6;
inline constexpr double kInsetGapPx = 4;
inline constexpr double kInsetMarginPx = 8;
inline constexpr double kInsetContentMargin = 0.04;  // of the plot box, around the fitted content

struct InsetFrame {
  PixelBox panel;  // background and frame (Role::Axis); content is clipped to it
  PixelBox plot;   // the content is fitted into this box
  Camera camera;   // content world -> figure pixels (its viewport is the whole figure)
  std::vector<PlacedText> texts;  // caption lines, then the x-axis name, then the y-axis name
};
// area: the part of the figure the picture occupies (the whole figure, or what a caption band
// leaves); figure_width x figure_height: the whole figure (the camera's viewport).
InsetFrame inset_frame(const SceneInset& inset, const PixelBox& area, int figure_width, int figure_height,
                       float text_px);

// A field's legend (scene.hpp SceneField): a panel in the top-right corner of the area
// (kInsetMarginPx in; a second field's below the first's), its title above a vertical colour bar
// (kLegendBarWidthPx wide, kLegendBarFraction of the area's height, at least kLegendBarMinPx),
// the bar's lowest value at its bottom, and a tick mark with its value right of the bar at each
// of field_ticks (scene/field.hpp).
inline constexpr double kLegendBarWidthPx = 14;
inline constexpr double kLegendBarFraction = 0.3;
inline constexpr double kLegendBarMinPx = 60;
inline constexpr double kLegendTickPx = 5;

struct LegendTick {
  double y = 0;      // pixel row of the tick
  PlacedText text;   // its value, left-aligned right of the tick mark, centred on y
};
struct LegendFrame {
  PixelBox panel;  // background and frame (the field's role); labels keep out of it
  PixelBox bar;    // the colour bar: t = 0 at y1, t = 1 at y0
  PlacedText title;
  std::vector<LegendTick> ticks;
};
// The legends of a scene's fields in order, each below the one before it.
std::vector<LegendFrame> legend_frames(const Scene& scene, const PixelBox& area, float text_px);

}  // namespace hymesh::figure
