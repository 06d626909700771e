// The viewer's fonts hold every character it is asked to draw (session/glyph_ranges.hpp): every
// code point of the shipped lessons (all their strings) and of the string literals of the
// stages, scene and viewer sources (narration, captions, stage titles, panel text) is in the
// glyph ranges the viewer loads, and DejaVu Sans, when installed, has a glyph for each. ImGui's
// default range (Latin-1 only), loaded before, drew '?' for Σ, τ, –, →, −.
#include "viewer/session/glyph_ranges.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <stb/stb_truetype.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

using namespace hymesh::viewer;
namespace fs = std::filesystem;

namespace {

const fs::path kSrc = HYMESH_SOURCE_DIR;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void strings_of(const nlohmann::json& j, std::string& out) {
  if (j.is_string()) out.append(j.get<std::string>()).push_back('\n');
  else if (j.is_object())
    for (const auto& [k, v] : j.items()) out.append(k).push_back('\n'), strings_of(v, out);
  else if (j.is_array())
    for (const auto& v : j) strings_of(v, out);
}

// The contents of the string and character literals of C++ source (comments skipped; raw strings
// read to their delimiter).
std::string literals_of(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.compare(i, 2, "//") == 0) {
      i = s.find('\n', i);
      if (i == std::string::npos) break;
    } else if (s.compare(i, 2, "/*") == 0) {
      i = s.find("*/", i + 2);
      if (i == std::string::npos) break;
      ++i;
    } else if (s.compare(i, 2, "R\"") == 0) {
      const std::size_t open = s.find('(', i + 2);
      if (open == std::string::npos) break;
      std::string close(1, ')');
      close.append(s, i + 2, open - i - 2);
      close.push_back('"');
      const std::size_t end = s.find(close, open);
      if (end == std::string::npos) break;
      out.append(s, open + 1, end - open - 1);
      out.push_back('\n');
      i = end + close.size() - 1;
    } else if (s[i] == '"' || (s[i] == '\'' && !(i > 0 && std::isalnum(static_cast<unsigned char>(s[i - 1]))))) {
      const char q = s[i];  // a ' after a digit is a digit separator
      std::size_t k = i + 1;
      for (; k < s.size() && s[k] != q && s[k] != '\n'; ++k)
        if (s[k] == '\\') ++k;
      out.append(s, i + 1, k - i - 1);
      out.push_back('\n');
      i = k;
    }
  }
  return out;
}

// Every code point the viewer may draw from those sources, with one place it comes from.
std::map<std::uint32_t, std::string> shown_codepoints() {
  std::map<std::uint32_t, std::string> where;
  auto add = [&](const std::string& text, const std::string& from) {
    for (std::uint32_t cp : distinct_codepoints(text))
      if (cp >= 0x20) where.emplace(cp, from);
  };
  for (const auto& e : fs::directory_iterator(kSrc / "lessons"))
    if (e.path().extension() == ".json") {
      std::string text;
      strings_of(nlohmann::json::parse(read(e.path())), text);
      add(text, e.path().filename().string());
    }
  for (const char* dir : {"src/core/stages", "src/core/scene", "src/core/io", "src/core/mesh", "src/viewer"})
    for (const auto& e : fs::recursive_directory_iterator(kSrc / dir))
      if (e.path().extension() == ".cpp" || e.path().extension() == ".hpp")
        add(literals_of(read(e.path())), e.path().lexically_relative(kSrc).string());
  return where;
}

}  // namespace

TEST_CASE("the viewer's glyph ranges hold every character of the lessons and the stages' text", "[viewer][font]") {
  const auto shown = shown_codepoints();
  const std::vector<std::uint16_t>& ranges = ui_glyph_ranges();
  REQUIRE(ranges.back() == 0);
  REQUIRE(ranges.size() % 2 == 1);
  for (std::size_t i = 0; i + 1 < ranges.size(); i += 2) CHECK(ranges[i] <= ranges[i + 1]);
  std::size_t beyond_latin1 = 0;
  for (const auto& [cp, from] : shown) {
    INFO("U+" << std::hex << cp << " from " << from);
    CHECK(in_glyph_ranges(ranges, cp));
    beyond_latin1 += cp > 0xFF;
  }
  // The lessons do use characters ImGui's default range (0x20-0xFF) lacks: Σ τ – → −.
  CHECK(beyond_latin1 >= 5);
  for (std::uint32_t cp : {0x3A3u, 0x3C4u, 0x2013u, 0x2192u, 0x2212u, 0x2081u, 0x2264u, 0x25A0u})
    CHECK(in_glyph_ranges(ranges, cp));
  CHECK_FALSE(in_glyph_ranges(ranges, 0x4E00));  // CJK is not loaded
}

TEST_CASE("DejaVu Sans has a glyph for every character the viewer draws", "[viewer][font]") {
  const std::string path = find_ui_font();
  if (path.empty()) {
    WARN("DejaVuSans.ttf not installed (fonts-dejavu-core); the glyph check is skipped");
    return;
  }
  const std::string ttf = read(path);
  stbtt_fontinfo font;
  REQUIRE(stbtt_InitFont(&font, reinterpret_cast<const unsigned char*>(ttf.data()), 0) != 0);
  for (const auto& [cp, from] : shown_codepoints()) {
    INFO("U+" << std::hex << cp << " from " << from);
    CHECK(stbtt_FindGlyphIndex(&font, int(cp)) != 0);
  }
}

TEST_CASE("distinct_codepoints decodes UTF-8, invalid bytes as U+FFFD", "[viewer][font]") {
  CHECK(distinct_codepoints("aτa→") == std::vector<std::uint32_t>{'a', 0x3C4, 0x2192});
  CHECK(distinct_codepoints("x\xff") == std::vector<std::uint32_t>{'x', 0xFFFD});
  CHECK(distinct_codepoints("\xe2\x86") == std::vector<std::uint32_t>{0xFFFD});
}
