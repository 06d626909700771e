// Canvas text (scene.hpp layout_text, scene/text.hpp): real DejaVu Sans glyphs for UTF-8 (Greek,
// arrows, operators, dashes, degree sign, sub/superscript digits; bad bytes as U+FFFD), the TeX
// subset's rule for sub/superscripts and what it leaves alone, whole-pixel glyph origins, line
// breaks and wrapping; the SVG writer placing exactly the layout's glyphs; and text that scales
// with the image: at 400x300 the title fits and the histogram's legend, labels, bars and axes do
// not overlap.
#include "io/svg.hpp"
#include "mesh/hybrid_mesh.hpp"
#include "scene/camera.hpp"
#include "scene/figure_geometry.hpp"
#include "scene/histogram_figure.hpp"
#include "scene/scene.hpp"
#include "scene/text.hpp"
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace hymesh;

namespace {

std::vector<int> glyphs_of(const TextLayout& l) {
  std::vector<int> out;
  for (const TextGlyph& g : l.glyphs) out.push_back(g.glyph);
  return out;
}

std::vector<float> sizes_of(const TextLayout& l) {
  std::vector<float> out;
  for (const TextGlyph& g : l.glyphs) out.push_back(g.size_px);
  return out;
}

int g(char32_t c) { return text::glyph_index(c); }

}  // namespace

TEST_CASE("text: non-Latin-1 characters are real glyphs, not '?'", "[text]") {
  const int question = g('?');
  // Σ τ → ≤ – — ° ₀ ² ∞ ×
  for (char32_t c : {U'\u03a3', U'\u03c4', U'\u2192', U'\u2264', U'\u2013', U'\u2014', U'\u00b0', U'\u2080',
                     U'\u00b2', U'\u221e', U'\u00d7'}) {
    INFO(static_cast<unsigned>(c));
    CHECK(g(c) != 0);
    CHECK(g(c) != question);
  }
  const TextLayout bw = layout_text("Bowyer\u2013Watson", 14);
  REQUIRE(bw.glyphs.size() == 13);
  CHECK(bw.glyphs[6].glyph == g(U'\u2013'));
  const TextLayout arrow = layout_text("P\u2080 \u2192 P", 14);  // "P₀ → P": the space has no glyph
  CHECK(glyphs_of(arrow) == std::vector<int>{g('P'), g(U'\u2080'), g(U'\u2192'), g('P')});
  // Malformed UTF-8 (a lone continuation byte, a truncated sequence) shows U+FFFD, one per byte.
  const TextLayout bad = layout_text("a\x80" "b\xe2\x86", 14);
  CHECK(glyphs_of(bad) == std::vector<int>{g('a'), g(U'\ufffd'), g('b'), g(U'\ufffd'), g(U'\ufffd')});
  CHECK(layout_text(" ", 14).glyphs.empty());
  CHECK(layout_text("", 14).width == 0);
}

TEST_CASE("text: glyphs sit on whole pixels, lines stack, size scales", "[text]") {
  const TextLayout one = layout_text("Ag", 14), two = layout_text("Ag\nAg", 14);
  REQUIRE(one.glyphs.size() == 2);
  for (const TextGlyph& t : two.glyphs) {
    CHECK(t.x == std::round(t.x));
    CHECK(t.y == std::round(t.y));
  }
  CHECK(one.glyphs[1].x > one.glyphs[0].x);
  CHECK(two.height == 2 * one.height);
  CHECK(two.width == one.width);
  CHECK(two.glyphs[2].x == 0);
  CHECK(two.glyphs[2].y - two.glyphs[0].y == one.height);
  // 14 px is the em: a line is ascent + descent (1.164 em in DejaVu Sans), the baseline 0.928 em down.
  CHECK(one.height == 16);
  CHECK(one.glyphs[0].y == 13);
  const TextLayout big = layout_text("Ag", 28);
  CHECK(big.width > 1.8 * one.width);
  CHECK(big.height > 1.8 * one.height);
}

TEST_CASE("text: the TeX subset sets sub- and superscripts and leaves names alone", "[text][tex]") {
  const float base = 14, script = 14 * 0.7f;
  SECTION("braces: always, not drawn") {
    const TextLayout l = layout_text("B_{i,p}", base);
    CHECK(glyphs_of(l) == std::vector<int>{g('B'), g('i'), g(','), g('p')});
    CHECK(sizes_of(l) == std::vector<float>{base, script, script, script});
    CHECK(l.glyphs[1].y > l.glyphs[0].y);  // lower
    const TextLayout tau = layout_text("\u03c4_{i+p+1}", base);
    CHECK(tau.glyphs.size() == 6);
    CHECK(tau.glyphs[0].glyph == g(U'\u03c4'));
    CHECK(tau.glyphs[5].size_px == script);
    const TextLayout sup = layout_text("x^{n}", base);
    CHECK(glyphs_of(sup) == std::vector<int>{g('x'), g('n')});
    CHECK(sup.glyphs[1].y < sup.glyphs[0].y);  // higher
    CHECK(sup.glyphs[1].size_px == script);
    // Nested: a script of a script is smaller still.
    const TextLayout nested = layout_text("e^{x_{i}}", base);
    REQUIRE(nested.glyphs.size() == 3);
    CHECK(nested.glyphs[2].size_px < script);
    CHECK(nested.glyphs[2].y > nested.glyphs[1].y);
  }
  SECTION("a single character after a letter, followed by no letter or digit") {
    for (const char* t : {"x_0", "h^2", "x_0 + 1", "(h^2)"}) {
      INFO(t);
      const TextLayout l = layout_text(t, base);
      const std::vector<float> sizes = sizes_of(l);
      const std::vector<int> glyphs = glyphs_of(l);
      CHECK(std::count(sizes.begin(), sizes.end(), script) == 1);
      CHECK(std::find(glyphs.begin(), glyphs.end(), g('_')) == glyphs.end());
      CHECK(std::find(glyphs.begin(), glyphs.end(), g('^')) == glyphs.end());
    }
    const TextLayout tau = layout_text("\u03c4_i", base);
    CHECK(glyphs_of(tau) == std::vector<int>{g(U'\u03c4'), g('i')});
  }
  SECTION("file names, identifiers and unbalanced braces are drawn as they are") {
    for (const char* t : {"naca0012_8", "my_file.json", "x_10", "a_{b", "2^3", "_x", "ring_mapping", "a^"}) {
      INFO(t);
      const TextLayout l = layout_text(t, base);
      std::size_t visible = 0;
      for (const char* c = t; *c; ++c) visible += *c != ' ';
      CHECK(l.glyphs.size() == visible);
      for (float s : sizes_of(l)) CHECK(s == base);
    }
  }
}

TEST_CASE("text: wrap_text keeps lines within the width", "[text]") {
  const std::string t = "Triangle minimum angle: NACA0012 in a circular far field, Bowyer\u2013Watson";
  const std::string w = wrap_text(t, 14, 200);
  CHECK(w.find('\n') != std::string::npos);
  std::string joined = w;
  for (char& c : joined)
    if (c == '\n') c = ' ';
  CHECK(joined == t);
  size_t start = 0;
  while (start <= w.size()) {
    size_t end = w.find('\n', start);
    if (end == std::string::npos) end = w.size();
    CHECK(layout_text(w.substr(start, end - start), 14).width <= 200);
    start = end + 1;
  }
  CHECK(wrap_text("one\ntwo", 14, 1000) == "one\ntwo");
  CHECK(wrap_text("averyveryverylongword x", 14, 20) == "averyveryverylongword\nx");
}

// The numbers of every `<use ... x=".." y=".."/>` in svg after the first occurrence of `after`,
// up to the closing `</g>` of that group.
static std::vector<std::pair<std::string, std::string>> uses_after(const std::string& svg, const std::string& after) {
  std::vector<std::pair<std::string, std::string>> out;
  size_t at = svg.find(after);
  if (at == std::string::npos) return out;
  const size_t end = svg.find("</g>", at);
  while ((at = svg.find("<use xlink:href=\"#", at)) < end) {
    const size_t id_end = svg.find('"', at + 18);
    const size_t x = svg.find(" x=\"", at) + 4, xe = svg.find('"', x);
    const size_t y = svg.find(" y=\"", at) + 4, ye = svg.find('"', y);
    std::string key = svg.substr(at + 18, id_end - at - 18);
    key += '@';
    key += svg.substr(x, xe - x);
    out.push_back({key, svg.substr(y, ye - y)});
    at = ye;
  }
  return out;
}

static std::string fmt3(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

static std::string id_of(const TextGlyph& t) {
  std::string id = "g";
  id += std::to_string(t.glyph);
  id += '_';
  id += fmt3(t.size_px);
  return id;
}

TEST_CASE("SVG text is the layout's glyphs at the layout's positions", "[text][svg]") {
  const Palette pal = light_palette();
  const Camera cam = Camera::fit(BBox{{0, 0}, {2, 1}}, 400, 300, 0);
  SceneBuilder b;
  const std::string label = "B_{i,p} \u2192 \u03c4\u2080";
  b.label({1, 0.5}, label);
  b.title("Bowyer\u2013Watson: a title long enough that it is wrapped to the 400 px image");
  const Scene scene = std::move(b).build();
  const std::string svg = scene_to_svg(scene, cam, pal);
  CHECK(svg == scene_to_svg(scene, cam, pal));

  const float scale = figure::image_scale(cam.width, cam.height);
  const float size = figure::text_height(pal.style(Role::Label), scale);
  const TextLayout layout = layout_text(label, size);
  const Vec2 p = cam.to_pixel({1, 0.5});
  const double x = std::round(p.x - 0.5 * layout.width), y = std::round(p.y - 0.5 * layout.height);
  // The label's fill group is the second group of uses after its <title>.
  const size_t halo = svg.find("<title>B_{i,p}");
  REQUIRE(halo != std::string::npos);
  const auto halos = uses_after(svg, "<title>B_{i,p}");
  const auto fills = uses_after(svg.substr(svg.find("</g>", halo) + 4), "<g");
  REQUIRE(halos.size() == layout.glyphs.size());
  CHECK(fills == halos);
  for (std::size_t k = 0; k < layout.glyphs.size(); ++k) {
    const TextGlyph& t = layout.glyphs[k];
    std::string key = id_of(t);
    key += '@';
    key += fmt3(x + t.x);
    CHECK(halos[k].first == key);
    CHECK(halos[k].second == fmt3(y + t.y));
    // Each glyph's outline is defined once.
    std::string def = "<path id=\"";
    def += id_of(t);
    def += "\" d=\"M";
    CHECK(svg.find(def) != std::string::npos);
    CHECK(svg.find(def) == svg.rfind(def));
  }

  // The title is wrapped to the image and its glyphs stay inside it.
  const std::string wrapped = figure::wrapped_title(scene.title, pal, cam.width, cam.height);
  CHECK(wrapped.find('\n') != std::string::npos);
  const TextLayout title = layout_text(wrapped, size);
  const double inset = figure::title_inset(scale);
  CHECK(inset + title.width <= cam.width - inset);
  CHECK(inset + title.height < cam.height);
  CHECK(uses_after(svg, "<g><title>Bowyer").size() == title.glyphs.size());
}

namespace {

struct Box {
  double x0, y0, x1, y1;
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  bool inside(double w, double h) const { return x0 >= 0 && y0 >= 0 && x1 <= w && y1 <= h; }
};

// What each item of the histogram figure covers in the image (pixels, y down), text as the
// renderer places it.
struct FigureBoxes {
  std::vector<Box> labels, quads, axes;
};

FigureBoxes boxes_of(const Scene& scene, int w, int h) {
  const float size = figure::text_height(light_palette().style(Role::Label), figure::image_scale(w, h));
  FigureBoxes out;
  for (const SceneLabel& l : scene.labels) {
    const TextLayout t = layout_text(l.text, size);
    const double x = std::round(l.p.x - 0.5 * t.width), y = std::round((h - l.p.y) - 0.5 * t.height);
    out.labels.push_back({x, y, x + t.width, y + t.height});
  }
  for (const SceneQuad& q : scene.quads) {
    Box b{1e300, 1e300, -1e300, -1e300};
    for (const Vec2& v : q.v) b = {std::min(b.x0, v.x), std::min(b.y0, h - v.y), std::max(b.x1, v.x), std::max(b.y1, h - v.y)};
    out.quads.push_back(b);
  }
  for (const SceneSegment& s : scene.segments)
    if (s.role == Role::Axis) {
      // Half a pixel of line width around the segment.
      out.axes.push_back({std::min(s.a.x, s.b.x) - 0.5, std::min(h - s.a.y, h - s.b.y) - 0.5,
                          std::max(s.a.x, s.b.x) + 0.5, std::max(h - s.a.y, h - s.b.y) + 0.5});
    }
  return out;
}

}  // namespace

TEST_CASE("histogram figure: text fits the image and nothing overlaps, at 400x300 too", "[text][histogram]") {
  const QualityMeasureInfo& angle = *find_quality_measure("min-angle");
  const QualityMeasureInfo& jac = *find_quality_measure("jacobian");
  std::vector<double> angles, jacobians;
  for (int i = 0; i < 6274; ++i) angles.push_back(31.3 + 28.6 * std::sqrt((i % 997) / 996.0));
  for (int i = 0; i < 500; ++i) jacobians.push_back(0.3 + 0.7 * (i % 101) / 100.0);
  const Palette pal = light_palette();
  for (auto [w, h] : {std::pair{400, 300}, {640, 480}, {1600, 1200}, {300, 400}}) {
    for (const QualityMeasureInfo* m : {&angle, &jac}) {
      const Histogram hist = make_histogram(m == &angle ? angles : jacobians, m->lo, m->hi, m->bins);
      const HistogramFigure f = histogram_figure(*m, hist, "Triangle minimum angle: NACA0012 in a circular far field",
                                                 "final mesh, step 9858", w, h);
      INFO(w << "x" << h << " " << m->elements);
      // The title, as the renderer draws it.
      const float scale = figure::image_scale(w, h);
      const TextLayout title = layout_text(figure::wrapped_title(f.scene.title, pal, w, h),
                                           figure::text_height(pal.style(Role::Label), scale));
      const double inset = figure::title_inset(scale);
      const Box title_box{inset, inset, inset + title.width, inset + title.height};
      CHECK(title_box.inside(w, h));
      const FigureBoxes b = boxes_of(f.scene, w, h);
      for (std::size_t i = 0; i < b.labels.size(); ++i) {
        INFO("label " << f.scene.labels[i].text);
        CHECK(b.labels[i].inside(w, h));
        CHECK_FALSE(b.labels[i].overlaps(title_box));
        for (std::size_t j = i + 1; j < b.labels.size(); ++j) CHECK_FALSE(b.labels[i].overlaps(b.labels[j]));
        for (const Box& q : b.quads) CHECK_FALSE(b.labels[i].overlaps(q));
        for (const Box& a : b.axes) CHECK_FALSE(b.labels[i].overlaps(a));
      }
      // Legend swatches and bars: side by side at most, never on top of each other or the axes
      // (bars stand on the baseline, so touch it).
      for (std::size_t i = 0; i < b.quads.size(); ++i) {
        CHECK(b.quads[i].inside(w, h));
        CHECK_FALSE(b.quads[i].overlaps(title_box));
        for (std::size_t j = i + 1; j < b.quads.size(); ++j) CHECK_FALSE(b.quads[i].overlaps(b.quads[j]));
      }
      const std::size_t swatches = std::isnan(m->poor) ? 0 : 3;
      for (std::size_t i = 0; i < swatches; ++i)
        for (const Box& a : b.axes) CHECK_FALSE(b.quads[i].overlaps(a));
    }
  }
}
