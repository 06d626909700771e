// The TeX subset of lesson text and narration (io/math_text.hpp): which "_" and "^" become
// subscripts and superscripts, in the tokenizer the viewer draws from and in the lesson pages'
// HTML (io/markdown_lite.hpp), and that file names, identifiers and code spans stay as written.
#include "io/markdown_lite.hpp"
#include "io/math_text.hpp"
#include <catch2/catch.hpp>

using namespace hymesh;

namespace {

MathRun N(std::string t) { return {MathRunKind::Normal, std::move(t)}; }
MathRun Sub(std::string t) { return {MathRunKind::Sub, std::move(t)}; }
MathRun Sup(std::string t) { return {MathRunKind::Sup, std::move(t)}; }

std::vector<MathRun> runs(std::string_view s, bool code = false) { return split_math_runs(s, code); }

}  // namespace

TEST_CASE("split_math_runs: braced scripts after a letter, digit or bracket", "[math_text]") {
  CHECK(runs("B_{i,p}(t)") == std::vector<MathRun>{N("B"), Sub("i,p"), N("(t)")});
  CHECK(runs("(τ_{i+p+1} − t)") == std::vector<MathRun>{N("(τ"), Sub("i+p+1"), N(" − t)")});
  CHECK(runs("Σ_{j<i} x") == std::vector<MathRun>{N("Σ"), Sub("j<i"), N(" x")});
  CHECK(runs("h^{-1}") == std::vector<MathRun>{N("h"), Sup("-1")});
  CHECK(runs("u_{i+1}]") == std::vector<MathRun>{N("u"), Sub("i+1"), N("]")});
  CHECK(runs("f_{a{b}c}") == std::vector<MathRun>{N("f"), Sub("a{b}c")});  // nested braces kept inside
  CHECK(runs("a_{unclosed") == std::vector<MathRun>{N("a_{unclosed")});
  CHECK(runs("_{x} and  ^{y} and a_{}") == std::vector<MathRun>{N("_{x} and  ^{y} and a_{}")});
}

TEST_CASE("split_math_runs: bare scripts only on a one-letter word", "[math_text]") {
  CHECK(runs("P_0 → P_N1;") == std::vector<MathRun>{N("P"), Sub("0"), N(" → P"), Sub("N1"), N(";")});
  CHECK(runs("s'(u_i), r'(t_i/m)") == std::vector<MathRun>{N("s'(u"), Sub("i"), N("), r'(t"), Sub("i"), N("/m)")});
  CHECK(runs("|P_j − Q_i.") == std::vector<MathRun>{N("|P"), Sub("j"), N(" − Q"), Sub("i"), N(".")});
  CHECK(runs("P_ij=(1, 2)") == std::vector<MathRun>{N("P"), Sub("ij"), N("=(1, 2)")});
  CHECK(runs("x^2 + 10^6 + (a+b)^2") == std::vector<MathRun>{N("x"), Sup("2"), N(" + 10"), Sup("6"), N(" + (a+b)"), Sup("2")});
  CHECK(runs("x_1^2") == std::vector<MathRun>{N("x"), Sub("1"), Sup("2")});
  CHECK(runs("(1/n_i)") == std::vector<MathRun>{N("(1/n"), Sub("i"), N(")")});
}

TEST_CASE("split_math_runs: file names and identifiers stay as written", "[math_text]") {
  for (const char* s : {"naca0012_8-layers.json", "lessons/domains/naca0012_8-layers.json", "outer_start", "smoothing_sweeps",
                        "d_longword", "a_b_c", "dir/a_b.json", "x_1.5", "max_elements=3", "10_000", "snake_case_name",
                        "a_b-c", "__init__", "x_", "^", "_", "2_3"}) {
    INFO(s);
    CHECK(runs(s) == std::vector<MathRun>{N(s)});
    CHECK(math_plain_text(s) == s);
  }
  CHECK(runs("") .empty());
}

TEST_CASE("split_math_runs: code spans are one normal run without their backquotes", "[math_text]") {
  CHECK(runs("set `P_0` to P_0", true) == std::vector<MathRun>{N("set P_0 to P"), Sub("0")});
  CHECK(runs("`a` `b_{c}`", true) == std::vector<MathRun>{N("a b_{c}")});
  CHECK(runs("a `b", true) == std::vector<MathRun>{N("a `b")});  // unclosed: literal
  CHECK(runs("`P_0`") == std::vector<MathRun>{N("`P_0`")});  // without code_spans: a backquote is no word start
  CHECK(math_plain_text("B_{i,p}(t)") == "Bi,p(t)");
}

TEST_CASE("split_math_runs takes linear time on unclosed braces and long runs of marks", "[math_text]") {
  std::string unclosed, marks;
  for (int k = 0; k < 200000; ++k) unclosed += "a_{", marks += "x_1 ";
  CHECK(split_math_runs(unclosed) == std::vector<MathRun>{N(unclosed)});
  CHECK(split_math_runs(marks).size() == 400001);  // "x", "1", " x", ..., "1", " "
  CHECK(runs("a_{" + std::string(250, 'b') + "}") == std::vector<MathRun>{N("a_{" + std::string(250, 'b') + "}")});
}

TEST_CASE("Markdown-lite: subscripts and superscripts in HTML, code spans and file names untouched", "[lesson][math_text]") {
  CHECK(markdown_lite_to_html("B_{i,p}(t) and P_0") == "<p>B<sub>i,p</sub>(t) and P<sub>0</sub></p>\n");
  CHECK(markdown_lite_to_html("x^2 < y^{a&b}") == "<p>x<sup>2</sup> &lt; y<sup>a&amp;b</sup></p>\n");
  CHECK(markdown_lite_to_html("`P_0` and `B_{i,p}`") == "<p><code>P_0</code> and <code>B_{i,p}</code></p>\n");
  CHECK(markdown_lite_to_html("open naca0012_8-layers.json") == "<p>open naca0012_8-layers.json</p>\n");
  CHECK(markdown_lite_to_html("*τ_{i+1}* **Q_N2**") == "<p><em>τ<sub>i+1</sub></em> <strong>Q<sub>N2</sub></strong></p>\n");
  CHECK(markdown_lite_to_html("- h_p\n- outer_start") == "<ul>\n<li>h<sub>p</sub></li>\n<li>outer_start</li>\n</ul>\n");
}
