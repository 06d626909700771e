// The TeX subset of the lessons' text and the stages' narration: subscripts and superscripts,
// split into runs of normal, subscript and superscript text, one rule for the HTML pages
// (io/markdown_lite.cpp: <sub>, <sup>) and the viewer's panels (drawn smaller and lowered). No
// GL. The rule (split_math_runs), chosen so that file names and identifiers stay as written:
//   - braced: "_{...}" and "^{...}" (braces may nest; the content is shown without the outer
//     braces, closing within 200 bytes) right after a letter, a digit, ')' or ']' (a Greek or
//     Latin-1 letter counts as a letter): "B_{i,p}", "τ_{i+p+1}", "Σ_{j<i}", "h^{-1}";
//   - bare: "_" or "^" and one to three ASCII letters or digits, right after a single letter
//     that starts a word (start of text, a space or one of "([{|,;:=+*<>/−" before it), and the
//     script must end the word (after it the end, or anything but a letter, a digit, '_', '-'
//     or a '.' followed by a letter or digit): "P_0", "P_N1", "u_i", "τ_i)", "t_i/m", "P_ij=",
//     "x^2", "Q_i." — but never "naca0012_8-layers.json", "outer_start", "d_longword", "a_b_c",
//     "dir/a_b.json";
//   - "^" bare also after a digit or ')' ("10^6", "(1+x)^2");
//   - with code_spans, text between backquotes is one normal run without the backquotes (the
//     HTML writer handles its own code spans and passes only the text outside them).
// Anything else, including a "_" or "^" that matches no rule, is normal text as written.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace hymesh {

enum class MathRunKind { Normal, Sub, Sup };

struct MathRun {
  MathRunKind kind = MathRunKind::Normal;
  std::string text;  // UTF-8, without the "_{" "}" marks
  bool operator==(const MathRun&) const = default;
};

// The runs of text in order (adjacent normal text merged; no empty runs).
std::vector<MathRun> split_math_runs(std::string_view text, bool code_spans = false);

// The text as plain UTF-8 with the marks dropped ("B_{i,p}" -> "Bi,p"): for a single-font line.
std::string math_plain_text(std::string_view text);

}  // namespace hymesh
