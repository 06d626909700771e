// The TeX subset's tokenizer (see math_text.hpp for the rule). Works on UTF-8 bytes: the marks
// and the characters the rule looks at around them are ASCII, except the base letter and the
// character before it, which are decoded as code points (Greek letters are letters).
#include "io/math_text.hpp"

#include <cstdint>

namespace hymesh {

namespace {

constexpr std::size_t kMaxBareScript = 3;
// A braced script closes within this many bytes or is text (so a text of unclosed "a_{" costs
// linear time, not quadratic).
constexpr std::size_t kMaxBracedScript = 200;

bool ascii_alnum(char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool ascii_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

// The code point ending just before byte `end` and where it starts (ASCII or a well-formed
// UTF-8 sequence; anything else counts as an unknown character, ~0).
struct Previous {
  std::uint32_t cp = 0;
  std::size_t start = 0;
  bool none = true;  // start of the text
};

Previous previous_codepoint(std::string_view s, std::size_t end) {
  Previous p;
  if (end == 0) return p;
  p.none = false;
  std::size_t i = end - 1;
  const auto u = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  if (u(i) < 0x80) {
    p.cp = u(i);
    p.start = i;
    return p;
  }
  std::size_t n = 0;
  while (i > 0 && (u(i) & 0xC0) == 0x80 && n < 3) --i, ++n;
  const unsigned char lead = u(i);
  const std::size_t len = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 0;
  p.start = i;
  if (len != n + 1) {
    p.cp = ~0u;
    return p;
  }
  std::uint32_t cp = lead & (len == 2 ? 0x1F : len == 3 ? 0x0F : 0x07);
  for (std::size_t k = i + 1; k < end; ++k) cp = (cp << 6) | (u(k) & 0x3F);
  p.cp = cp;
  return p;
}

// Letters for the rule: ASCII, Latin-1 and Latin Extended-A letters, Greek.
bool is_letter(std::uint32_t cp) {
  if (cp < 0x80) return ascii_letter(char(cp));
  if (cp >= 0xC0 && cp <= 0x17F) return cp != 0xD7 && cp != 0xF7;
  return cp >= 0x370 && cp <= 0x3FF;
}

// What may stand before a bare script's base letter: a word starts there.
bool starts_word_after(const Previous& p) {
  if (p.none) return true;
  if (p.cp == 0x2212) return true;  // − (minus sign)
  if (p.cp >= 0x80) return false;
  const char c = char(p.cp);
  for (char ok : std::string_view(" \t\n([{|,;:=+*<>/")) if (c == ok) return true;
  return false;
}

// A bare script ends the word: nothing, or a character that does not continue a name.
bool ends_word_at(std::string_view s, std::size_t i) {
  if (i >= s.size()) return true;
  const char c = s[i];
  if (ascii_alnum(c) || c == '_' || c == '-') return false;
  if (c == '.' && i + 1 < s.size() && ascii_alnum(s[i + 1])) return false;
  return true;
}

// The script starting at s[i] ('_' or '^'): its text and the index after it, or false.
bool match_script(std::string_view s, std::size_t i, std::string& script, std::size_t& next) {
  const Previous base = previous_codepoint(s, i);
  if (base.none) return false;
  if (i + 1 < s.size() && s[i + 1] == '{') {
    if (!(is_letter(base.cp) || (base.cp < 0x80 && (ascii_alnum(char(base.cp)) || base.cp == ')' || base.cp == ']'))))
      return false;
    int depth = 0;
    for (std::size_t k = i + 1; k < s.size() && k <= i + 2 + kMaxBracedScript; ++k) {
      if (s[k] == '{') ++depth;
      else if (s[k] == '}' && --depth == 0) {
        if (k == i + 2) return false;  // "_{}"
        script.assign(s.substr(i + 2, k - i - 2));
        next = k + 1;
        return true;
      }
    }
    return false;
  }
  std::size_t k = i + 1;
  while (k < s.size() && k - i - 1 < kMaxBareScript + 1 && ascii_alnum(s[k])) ++k;
  const std::size_t n = k - i - 1;
  if (n == 0 || n > kMaxBareScript || !ends_word_at(s, k)) return false;
  const bool single_letter_word = is_letter(base.cp) && starts_word_after(previous_codepoint(s, base.start));
  const bool power_base = s[i] == '^' && base.cp < 0x80 && ((base.cp >= '0' && base.cp <= '9') || base.cp == ')');
  if (!single_letter_word && !power_base) return false;
  script.assign(s.substr(i + 1, n));
  next = k;
  return true;
}

}  // namespace

std::vector<MathRun> split_math_runs(std::string_view s, bool code_spans) {
  std::vector<MathRun> runs;
  auto add = [&](MathRunKind kind, std::string_view text) {
    if (text.empty()) return;
    if (kind == MathRunKind::Normal && !runs.empty() && runs.back().kind == MathRunKind::Normal) runs.back().text += text;
    else runs.push_back({kind, std::string(text)});
  };
  std::size_t literal = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (code_spans && c == '`') {
      const std::size_t close = s.find('`', i + 1);
      if (close == std::string_view::npos) continue;
      add(MathRunKind::Normal, s.substr(literal, i - literal));
      add(MathRunKind::Normal, s.substr(i + 1, close - i - 1));
      i = close;
      literal = close + 1;
      continue;
    }
    if (c != '_' && c != '^') continue;
    std::string script;
    std::size_t next = 0;
    if (!match_script(s, i, script, next)) continue;
    add(MathRunKind::Normal, s.substr(literal, i - literal));
    add(c == '_' ? MathRunKind::Sub : MathRunKind::Sup, script);
    literal = next;
    i = next - 1;
  }
  add(MathRunKind::Normal, s.substr(literal));
  return runs;
}

std::string math_plain_text(std::string_view text) {
  std::string out;
  for (const MathRun& r : split_math_runs(text)) out += r.text;
  return out;
}

}  // namespace hymesh
