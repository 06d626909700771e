// Canvas text: the UTF-8 decoder, the TeX-subset layout (layout_text, wrap_text; the rule is in
// scene.hpp) and the glyph access of scene/text.hpp, all on the DejaVu Sans bytes that
// cmake/embed_font.cmake compiles in. stb_truetype is compiled here with STBTT_STATIC, so its
// functions stay private to this file (libstb, which Dear ImGui links, has its own copy) and the
// core needs no library for it. No paper equation: presentation only.
#include "scene/scene.hpp"
#include "scene/text.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wpedantic"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#if defined(__clang__)
#pragma GCC diagnostic ignored "-Wunused-parameter"
#endif
#endif
#define STBTT_STATIC
#define STB_TRUETYPE_IMPLEMENTATION
#include <stb/stb_truetype.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace hymesh::text {
extern const unsigned char kEmbeddedFont[];
extern const std::size_t kEmbeddedFontSize;
}  // namespace hymesh::text

namespace hymesh {
namespace {

struct Font {
  stbtt_fontinfo info{};
  int ascent = 0, descent = 0, line_gap = 0;  // font units; descent < 0
  int fallback = 0;                            // U+FFFD, or '?'
};

const Font& font() {
  static const Font f = [] {
    Font out;
    const int offset = stbtt_GetFontOffsetForIndex(text::kEmbeddedFont, 0);
    if (offset < 0 || !stbtt_InitFont(&out.info, text::kEmbeddedFont, offset))
      throw std::runtime_error("the embedded font cannot be read");
    stbtt_GetFontVMetrics(&out.info, &out.ascent, &out.descent, &out.line_gap);
    out.fallback = stbtt_FindGlyphIndex(&out.info, 0xFFFD);
    if (out.fallback == 0) out.fallback = stbtt_FindGlyphIndex(&out.info, '?');
    return out;
  }();
  return f;
}

float em_scale(float size_px) { return stbtt_ScaleForMappingEmToPixels(&font().info, size_px); }

// UTF-8 to code points; a malformed or overlong sequence, a surrogate or a value past U+10FFFF
// becomes U+FFFD (one per bad byte).
std::u32string decode_utf8(const std::string& s) {
  std::u32string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    int n = b < 0x80 ? 0 : (b & 0xE0) == 0xC0 ? 1 : (b & 0xF0) == 0xE0 ? 2 : (b & 0xF8) == 0xF0 ? 3 : -1;
    if (n < 0 || i + static_cast<size_t>(n) >= s.size()) {
      out += U'\uFFFD';
      ++i;
      continue;
    }
    char32_t c = n == 0 ? b : n == 1 ? (b & 0x1Fu) : n == 2 ? (b & 0x0Fu) : (b & 0x07u);
    bool ok = true;
    for (int k = 1; k <= n; ++k) {
      const auto t = static_cast<unsigned char>(s[i + static_cast<size_t>(k)]);
      if ((t & 0xC0) != 0x80) { ok = false; break; }
      c = (c << 6) | (t & 0x3Fu);
    }
    static constexpr char32_t kMin[4] = {0, 0x80, 0x800, 0x10000};
    if (!ok || c < kMin[n] || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) {
      out += U'\uFFFD';
      ++i;
      continue;
    }
    out += c;
    i += static_cast<size_t>(n) + 1;
  }
  return out;
}

bool is_letter(char32_t c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= 0x391 && c <= 0x3C9 && c != 0x3A2);
}
bool is_alnum(char32_t c) { return is_letter(c) || (c >= '0' && c <= '9'); }

constexpr float kScriptSize = 0.7f;   // of the enclosing size
constexpr float kSubShift = 0.22f;    // baseline down, in ems of the enclosing size
constexpr float kSupShift = 0.36f;    // baseline up
constexpr int kMaxScriptDepth = 2;    // deeper scripts keep the size of depth 2

class Setter {
 public:
  explicit Setter(float size_px) : f_(font()), size_(std::round(size_px * 4) / 4) {
    const float s = em_scale(size_);
    line_h_ = std::round(static_cast<float>(f_.ascent - f_.descent + f_.line_gap) * s);
    baseline_ = std::round(static_cast<float>(f_.ascent) * s);
  }

  void run(const std::u32string& t, size_t begin, size_t end, int depth, float shift) {
    const float size = size_ * std::pow(kScriptSize, static_cast<float>(std::min(depth, kMaxScriptDepth)));
    for (size_t i = begin; i < end; ++i) {
      const char32_t c = t[i];
      if (c == '\n') {
        new_line();
        continue;
      }
      if (c == '_' || c == '^') {
        const float script_shift = shift + std::round((c == '_' ? kSubShift : -kSupShift) * size);
        if (i + 1 < end && t[i + 1] == '{') {
          const size_t close = matching_brace(t, i + 1, end);
          if (close != std::u32string::npos) {
            run(t, i + 2, close, depth + 1, script_shift);
            i = close;
            continue;
          }
        } else if (i > begin && is_letter(t[i - 1]) && i + 1 < end && is_alnum(t[i + 1]) &&
                   (i + 2 >= end || !is_alnum(t[i + 2]))) {
          run(t, i + 1, i + 2, depth + 1, script_shift);
          ++i;
          continue;
        }
      }
      put(c == '\t' ? U' ' : c, size, shift);
    }
  }

  TextLayout finish() && {
    if (!any_) return {};
    layout_.width = std::ceil(max_x_);
    layout_.height = std::max(static_cast<float>(line_ + 1) * line_h_, std::ceil(max_bottom_));
    return std::move(layout_);
  }

 private:
  static size_t matching_brace(const std::u32string& t, size_t open, size_t end) {
    int level = 0;
    for (size_t k = open; k < end; ++k) {
      if (t[k] == '{') ++level;
      if (t[k] == '}' && --level == 0) return k;
    }
    return std::u32string::npos;
  }

  void new_line() {
    any_ = true;
    ++line_;
    pen_ = 0;
    prev_ = -1;
  }

  void put(char32_t c, float size, float shift) {
    if (c < 0x20) return;  // other control characters draw nothing
    any_ = true;
    int g = stbtt_FindGlyphIndex(&f_.info, static_cast<int>(c));
    if (g == 0) g = f_.fallback;
    const float s = em_scale(size);
    if (prev_ >= 0 && prev_size_ == size) pen_ += static_cast<float>(stbtt_GetGlyphKernAdvance(&f_.info, prev_, g)) * s;
    const float baseline = baseline_ + static_cast<float>(line_) * line_h_ + shift;
    if (!stbtt_IsGlyphEmpty(&f_.info, g)) layout_.glyphs.push_back({g, std::round(pen_), baseline, size});
    int advance = 0, bearing = 0;
    stbtt_GetGlyphHMetrics(&f_.info, g, &advance, &bearing);
    pen_ += static_cast<float>(advance) * s;
    max_x_ = std::max(max_x_, pen_);
    // A subscript may reach below the line; the text's height then covers it.
    if (shift > 0) max_bottom_ = std::max(max_bottom_, baseline - static_cast<float>(f_.descent) * s);
    prev_ = g;
    prev_size_ = size;
  }

  const Font& f_;
  float size_, line_h_ = 0, baseline_ = 0;
  TextLayout layout_;
  bool any_ = false;
  int line_ = 0, prev_ = -1;
  float pen_ = 0, prev_size_ = 0, max_x_ = 0, max_bottom_ = 0;
};

}  // namespace

TextLayout layout_text(const std::string& text, float height_px) {
  const std::u32string t = decode_utf8(text);
  Setter setter(height_px);
  setter.run(t, 0, t.size(), 0, 0);
  return std::move(setter).finish();
}

std::string wrap_text(const std::string& text, float height_px, double max_width) {
  std::string out;
  size_t line_start = 0;
  while (line_start <= text.size()) {
    size_t line_end = text.find('\n', line_start);
    if (line_end == std::string::npos) line_end = text.size();
    std::string line;
    for (size_t start = line_start; start <= line_end;) {
      size_t end = text.find(' ', start);
      if (end == std::string::npos || end > line_end) end = line_end;
      const std::string word = text.substr(start, end - start);
      if (!line.empty() && layout_text(line + " " + word, height_px).width > max_width) {
        out += line + "\n";
        line = word;
      } else {
        line += (line.empty() ? "" : " ") + word;
      }
      start = end + 1;
    }
    out += line;
    if (line_end < text.size()) out += '\n';
    line_start = line_end + 1;
  }
  return out;
}

namespace text {

int glyph_index(char32_t codepoint) { return stbtt_FindGlyphIndex(&font().info, static_cast<int>(codepoint)); }

GlyphBitmap rasterize_glyph(int glyph, float size_px) {
  const Font& f = font();
  const float s = em_scale(size_px);
  GlyphBitmap out;
  int x1 = 0, y1 = 0;
  stbtt_GetGlyphBitmapBox(&f.info, glyph, s, s, &out.x0, &out.y0, &x1, &y1);
  out.w = std::max(0, x1 - out.x0);
  out.h = std::max(0, y1 - out.y0);
  out.coverage.assign(static_cast<size_t>(out.w) * static_cast<size_t>(out.h), 0);
  if (out.w > 0 && out.h > 0) stbtt_MakeGlyphBitmap(&f.info, out.coverage.data(), out.w, out.h, out.w, s, s, glyph);
  return out;
}

std::vector<OutlineCommand> glyph_outline(int glyph, float size_px) {
  const Font& f = font();
  const float s = em_scale(size_px);
  stbtt_vertex* v = nullptr;
  const int n = stbtt_GetGlyphShape(&f.info, glyph, &v);
  std::vector<OutlineCommand> out;
  out.reserve(static_cast<size_t>(std::max(n, 0)));
  for (int k = 0; k < n; ++k) {
    const float x = v[k].x * s, y = -v[k].y * s, cx = v[k].cx * s, cy = -v[k].cy * s;
    switch (v[k].type) {
      case STBTT_vmove: out.push_back({'M', x, y, 0, 0}); break;
      case STBTT_vcurve: out.push_back({'Q', x, y, cx, cy}); break;
      default: out.push_back({'L', x, y, 0, 0}); break;  // lines (a TrueType font has no cubics)
    }
  }
  stbtt_FreeShape(&f.info, v);
  return out;
}

}  // namespace text
}  // namespace hymesh
