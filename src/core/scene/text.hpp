// The glyphs of the embedded DejaVu Sans (the font canvas and figure text is set in; see
// layout_text in scene.hpp): a glyph's coverage bitmap for the GL renderer's atlas and its outline
// for the SVG writer, both at the pixel size and origin a TextLayout gives, so the two agree. The
// font's bytes come from cmake/embed_font.cmake; stb_truetype reads them. GL-free. No paper
// equation: presentation only.
#pragma once
#include <cstdint>
#include <vector>

namespace hymesh::text {

// The coverage (0 no ink, 255 full) of a glyph of em size size_px whose origin is at a pixel
// corner; pixel (i, j) of the w x h bitmap is at (x0 + i, y0 + j) from the origin, y down.
struct GlyphBitmap {
  int x0 = 0, y0 = 0, w = 0, h = 0;
  std::vector<std::uint8_t> coverage;  // w * h, row by row
};
GlyphBitmap rasterize_glyph(int glyph, float size_px);

// A glyph's outline in pixels from its origin, y down: contours of moves, lines and quadratic
// Béziers (control point cx, cy), as the rasterizer fills them (non-zero winding).
struct OutlineCommand {
  char op;  // 'M', 'L' or 'Q'; each 'M' starts a closed contour
  float x, y, cx, cy;
};
std::vector<OutlineCommand> glyph_outline(int glyph, float size_px);

// The glyph index of a Unicode code point (0 if the font has none).
int glyph_index(char32_t codepoint);

}  // namespace hymesh::text
