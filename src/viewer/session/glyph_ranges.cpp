// The viewer's glyph ranges and font path (see glyph_ranges.hpp).
#include "viewer/session/glyph_ranges.hpp"

#include <cstdlib>
#include <filesystem>
#include <set>

namespace hymesh::viewer {

const std::vector<std::uint16_t>& ui_glyph_ranges() {
  static const std::vector<std::uint16_t> ranges{
      0x0020, 0x00FF,  // Basic Latin, Latin-1 (§ ° ² · ×)
      0x0100, 0x017F,  // Latin Extended-A
      0x0370, 0x03FF,  // Greek (Σ τ σ)
      0x2000, 0x206F,  // General Punctuation (– — … ‖ ′)
      0x2070, 0x209F,  // superscripts and subscripts
      0x2100, 0x214F,  // letterlike symbols (ℓ ℝ)
      0x2190, 0x21FF,  // arrows (← →)
      0x2200, 0x22FF,  // mathematical operators (− ∫ ≈ ≤)
      0x2300, 0x23FF,  // miscellaneous technical (⌈ ⌉)
      0x2500, 0x257F,  // box drawing
      0x25A0, 0x25FF,  // geometric shapes (■ ▲ ○)
      0xFFFD, 0xFFFD,  // the replacement character of invalid UTF-8
      0};
  return ranges;
}

bool in_glyph_ranges(const std::vector<std::uint16_t>& ranges, std::uint32_t cp) {
  for (std::size_t i = 0; i + 1 < ranges.size() && ranges[i] != 0; i += 2)
    if (cp >= ranges[i] && cp <= ranges[i + 1]) return true;
  return false;
}

std::vector<std::uint32_t> distinct_codepoints(std::string_view s) {
  std::set<std::uint32_t> out;
  const auto u = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char lead = u(i);
    const std::size_t len = lead < 0x80 ? 1 : (lead & 0xE0) == 0xC0 ? 2 : (lead & 0xF0) == 0xE0 ? 3 : (lead & 0xF8) == 0xF0 ? 4 : 0;
    bool ok = len > 0 && i + len <= s.size();
    std::uint32_t cp = len == 1 ? lead : len == 2 ? (lead & 0x1Fu) : len == 3 ? (lead & 0x0Fu) : (lead & 0x07u);
    for (std::size_t k = 1; ok && k < len; ++k) {
      ok = (u(i + k) & 0xC0) == 0x80;
      cp = (cp << 6) | (u(i + k) & 0x3Fu);
    }
    out.insert(ok ? cp : 0xFFFD);
    i += ok ? len : 1;
  }
  return {out.begin(), out.end()};
}

std::string find_ui_font() {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("HYMESH_UI_FONT"); env && *env) candidates.emplace_back(env);
  candidates.insert(candidates.end(), {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                                       "/usr/local/share/fonts/DejaVuSans.ttf", "/usr/share/fonts/TTF/DejaVuSans.ttf"});
  for (const std::string& c : candidates) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(c, ec)) return c;
  }
  return {};
}

}  // namespace hymesh::viewer
