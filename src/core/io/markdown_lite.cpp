// The Markdown-lite reader of the lessons' text (see markdown_lite.hpp). Literal text is escaped
// by the one XML/HTML escaper of io/names.hpp, its subscripts and superscripts (io/math_text.hpp)
// become <sub> and <sup>; code spans are written as they are.
#include "io/markdown_lite.hpp"
#include "io/math_text.hpp"
#include "io/names.hpp"
#include <algorithm>
#include <string_view>

namespace hymesh {

namespace {

bool is_blank(const std::string& line) {
  return std::all_of(line.begin(), line.end(), [](char c) { return c == ' ' || c == '\t' || c == '\r'; });
}

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

bool is_list_paragraph(const std::string& paragraph) {
  size_t start = 0;
  while (start <= paragraph.size()) {
    size_t end = paragraph.find('\n', start);
    std::string line = paragraph.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (line.rfind("- ", 0) != 0) return false;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return true;
}

// Emphasis nests at most this deep; deeper stars are literal (so no text recurses without bound).
constexpr int kMaxEmphasisDepth = 4;
// How far a closing run is looked for: emphasis spans at most this many bytes (so a paragraph
// of unclosed stars costs linear time, not quadratic).
constexpr size_t kMaxEmphasisSpan = 2000;

// A run of n stars opens emphasis when followed by a non-space and closed later by the same run
// preceded by a non-space; otherwise the stars are literal (so "a * b" stays as written).
size_t closing_stars(const std::string& s, size_t open, size_t n) {
  if (open + n >= s.size() || s[open + n] == ' ') return std::string::npos;
  const size_t last = std::min(s.size(), open + n + kMaxEmphasisSpan);
  for (size_t k = open + n + 1; k + n <= last; ++k) {
    if (s.compare(k, n, std::string(n, '*')) != 0 || s[k - 1] == ' ') continue;
    if (n == 1 && k + 1 < s.size() && s[k + 1] == '*') { ++k; continue; }
    return k;
  }
  return std::string::npos;
}

void append_math_html(std::string& out, std::string_view text) {
  for (const MathRun& r : split_math_runs(text)) {
    const char* tag = r.kind == MathRunKind::Sub ? "sub" : r.kind == MathRunKind::Sup ? "sup" : nullptr;
    if (tag) out += std::string("<") + tag + ">";
    append_xml_escaped(out, r.text);
    if (tag) out += std::string("</") + tag + ">";
  }
}

std::string inline_html(const std::string& s, int depth = 0) {
  std::string out;
  size_t literal = 0;  // the start of the literal text not yet written
  auto flush = [&](size_t end) { append_math_html(out, std::string_view(s).substr(literal, end - literal)); };
  for (size_t i = 0; i < s.size(); ++i) {
    char c = s[i];
    if (c == '`') {
      size_t close = s.find('`', i + 1);
      if (close != std::string::npos) {
        flush(i);
        out += "<code>";
        append_xml_escaped(out, std::string_view(s).substr(i + 1, close - i - 1));
        out += "</code>";
        i = close;
        literal = i + 1;
        continue;
      }
    }
    if (c == '*' && depth < kMaxEmphasisDepth) {
      size_t n = (i + 1 < s.size() && s[i + 1] == '*') ? 2 : 1;
      size_t close = closing_stars(s, i, n);
      if (close != std::string::npos) {
        flush(i);
        const char* tag = n == 2 ? "strong" : "em";
        out += std::string("<") + tag + ">" + inline_html(s.substr(i + n, close - i - n), depth + 1) + "</" + tag + ">";
        i = close + n - 1;
        literal = i + 1;
        continue;
      }
    }
  }
  flush(s.size());
  return out;
}

}  // namespace

std::vector<std::string> markdown_lite_paragraphs(const std::string& text) {
  std::vector<std::string> out;
  std::vector<std::string> lines;
  auto flush = [&] {
    if (lines.empty()) return;
    bool list = std::all_of(lines.begin(), lines.end(), [](const std::string& l) { return l.rfind("- ", 0) == 0; });
    std::string p;
    for (const std::string& l : lines) p += (p.empty() ? "" : (list ? "\n" : " ")) + l;
    out.push_back(p);
    lines.clear();
  };
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    std::string line = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (is_blank(line)) flush();
    else lines.push_back(trim(line));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  flush();
  return out;
}

std::string markdown_lite_to_html(const std::string& text) {
  std::string html;
  for (const std::string& p : markdown_lite_paragraphs(text)) {
    if (is_list_paragraph(p)) {
      html += "<ul>\n";
      size_t start = 0;
      while (start < p.size()) {
        size_t end = p.find('\n', start);
        std::string item = p.substr(start + 2, end == std::string::npos ? std::string::npos : end - start - 2);
        html += "<li>" + inline_html(item) + "</li>\n";
        if (end == std::string::npos) break;
        start = end + 1;
      }
      html += "</ul>\n";
    } else {
      html += "<p>" + inline_html(p) + "</p>\n";
    }
  }
  return html;
}

}  // namespace hymesh
