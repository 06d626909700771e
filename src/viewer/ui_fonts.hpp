// The viewer's fonts and style at a UI scale: DejaVu Sans (found at run time, session/
// glyph_ranges.hpp) with the glyph ranges of the lessons' Greek, arrows, math operators, dashes
// and sub/superscripts plus every character of the open lesson, at 15 px (body), 10.5 px (the
// subscripts and superscripts of math text, panels/math_text_view.cpp) and 30 px (presentation
// mode's caption), each times the scale; the style's sizes scaled alike. Without the TTF, ImGui's
// built-in font (Latin only) scaled, with one warning on stderr. Rebuilt when the scale or the
// lesson changes, between frames. No paper equation.
#pragma once
#include <string>

struct ImFont;

namespace hymesh::viewer {

struct UiFonts {
  ImFont* body = nullptr;
  ImFont* script = nullptr;  // subscripts and superscripts of body text
  ImFont* large = nullptr;   // the presentation caption
  bool ttf = false;          // false: ImGui's built-in font
  float scale = 1;
};

// The fonts built last (all null before the first build).
const UiFonts& ui_fonts();
// Clears and rebuilds the atlas at `scale` with the glyphs of extra_text added; re-creates the
// OpenGL texture when the backend is running (backend_ready). Sets the style at the same scale.
void build_ui_fonts(float scale, const std::string& extra_text, bool backend_ready);

}  // namespace hymesh::viewer
