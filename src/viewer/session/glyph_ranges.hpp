// Which characters the viewer's fonts hold, kept apart from ImGui so that a unit test can check
// that every character of the shipped lessons and of the stages' text (narration, captions,
// stage titles) is among them: ImGui draws '?' for a character outside the loaded ranges. The
// ranges are Latin-1 and Latin Extended-A, Greek, General Punctuation (dashes, quotes, ...),
// superscripts and subscripts, letterlike symbols, arrows, mathematical operators, technical
// symbols, box drawing and geometric shapes, and U+FFFD; the TTF is DejaVu Sans (Debian
// fonts-dejavu-core), found at run time. No GL, no ImGui.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hymesh::viewer {

// [first, last] pairs then a 0, the layout of an ImGui glyph range array (ImWchar is 16 bits).
const std::vector<std::uint16_t>& ui_glyph_ranges();
bool in_glyph_ranges(const std::vector<std::uint16_t>& ranges, std::uint32_t codepoint);

// The code points of UTF-8 text, each once, in increasing order (invalid bytes as U+FFFD).
std::vector<std::uint32_t> distinct_codepoints(std::string_view utf8);

// The first of the places DejaVuSans.ttf is looked for that exists ($HYMESH_UI_FONT, then
// the Debian path, then /usr/local and /usr/share/fonts/TTF), or empty.
std::string find_ui_font();

}  // namespace hymesh::viewer
