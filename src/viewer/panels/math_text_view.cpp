// Math text in the panels: lesson text and narration with real subscripts and superscripts
// (the TeX subset of io/math_text.hpp, the same runs the lesson pages' HTML shows as <sub> and
// <sup>), drawn in a smaller font (the script font when the text is in the body font, else the
// text's own font at 0.7 of its size), lowered or raised, and wrapped at a width word by word
// (a word may mix runs: "B_{i,p}(t)" is one). No paper equation.
#include "viewer/panels/panels.hpp"
#include "viewer/ui_fonts.hpp"

#include <imgui.h>

#include <algorithm>
#include <cfloat>

namespace hymesh::viewer {

namespace {

constexpr float kScriptSize = 0.7f;    // of the text's size
constexpr float kSubDrop = 0.42f;      // of the text's size, the subscript's top below the line's
constexpr float kSupRise = 0.08f;      // of the text's size, the superscript's top above the line's
constexpr float kLineWithScripts = 1.18f;  // line height, in text sizes, when the text has scripts

struct Segment {
  MathRunKind kind;
  std::string text;
};

}  // namespace

MathTextLayout layout_math_text(const std::string& text, float wrap_width, bool code_spans, ImFont* font, float size) {
  if (!font) font = ImGui::GetFont();
  if (size <= 0) size = ImGui::GetFontSize();
  const UiFonts& f = ui_fonts();
  ImFont* small = font == f.body && f.script ? f.script : font;
  const float small_size = small == font ? size * kScriptSize : small->FontSize * (size / font->FontSize);
  const std::vector<MathRun> runs = split_math_runs(text, code_spans);
  const bool scripts = std::any_of(runs.begin(), runs.end(), [](const MathRun& r) { return r.kind != MathRunKind::Normal; });
  MathTextLayout out;
  out.line_height = scripts ? size * kLineWithScripts : size;
  auto width_of = [&](const Segment& s) {
    ImFont* fo = s.kind == MathRunKind::Normal ? font : small;
    const float sz = s.kind == MathRunKind::Normal ? size : small_size;
    return fo->CalcTextSizeA(sz, FLT_MAX, 0, s.text.data(), s.text.data() + s.text.size()).x;
  };
  const float space = font->CalcTextSizeA(size, FLT_MAX, 0, " ").x;
  float x = 0, y = 0;
  bool line_empty = true;
  std::vector<Segment> word;
  auto place_word = [&] {
    if (word.empty()) return;
    float w = 0;
    for (const Segment& s : word) w += width_of(s);
    if (!line_empty && x + space + w > wrap_width) {
      x = 0;
      y += out.line_height;
      line_empty = true;
    }
    if (!line_empty) x += space;
    for (const Segment& s : word) {
      const bool normal = s.kind == MathRunKind::Normal;
      const float dy = normal ? 0 : s.kind == MathRunKind::Sub ? size * kSubDrop : -size * kSupRise;
      out.pieces.push_back({x, y + dy, normal ? font : small, normal ? size : small_size, s.text});
      x += width_of(s);
    }
    out.width = std::max(out.width, x);
    line_empty = false;
    word.clear();
  };
  for (const MathRun& r : runs) {
    std::size_t start = 0;
    for (std::size_t i = 0; i <= r.text.size(); ++i) {
      const bool end = i == r.text.size();
      const char c = end ? 0 : r.text[i];
      if (!end && c != ' ' && c != '\n') continue;
      if (i > start) {
        const std::string part = r.text.substr(start, i - start);
        if (!word.empty() && word.back().kind == r.kind) word.back().text += part;
        else word.push_back({r.kind, part});
      }
      start = i + 1;
      if (end) break;
      place_word();
      if (c == '\n') {
        x = 0;
        y += out.line_height;
        line_empty = true;
      }
    }
  }
  place_word();
  out.height = y + out.line_height;
  return out;
}

void draw_math_layout(ImDrawList* dl, ImVec2 origin, const MathTextLayout& layout, ImU32 color) {
  for (const MathTextLayout::Piece& p : layout.pieces)
    dl->AddText(p.font, p.size, ImVec2(origin.x + p.x, origin.y + p.y), color, p.text.data(), p.text.data() + p.text.size());
}

void math_text(const std::string& text, bool code_spans, const ImVec4* color) {
  const float wrap = std::max(ImGui::GetFontSize() * 4, ImGui::GetContentRegionAvail().x);
  const MathTextLayout layout = layout_math_text(text, wrap, code_spans);
  const ImVec2 at = ImGui::GetCursorScreenPos();
  draw_math_layout(ImGui::GetWindowDrawList(), at, layout, color ? ImGui::GetColorU32(*color) : ImGui::GetColorU32(ImGuiCol_Text));
  ImGui::Dummy(ImVec2(std::min(layout.width, wrap), layout.height));
}

}  // namespace hymesh::viewer
