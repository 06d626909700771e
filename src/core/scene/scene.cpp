// Scene helpers: role names, bounds, the stable text form used by snapshot tests, polylines,
// the two Okabe-Ito palettes (Okabe & Ito, "Color Universal Design", 2008) and the stroke-font
// text layout shared by the GL renderer and the SVG writer. No paper equation: this is the
// presentation layer of the step-by-step figures.
#include "scene/scene.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wconversion"
#endif
#include <stb/stb_easy_font.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace hymesh {

const char* role_name(Role r) {
  switch (r) {
    case Role::Boundary: return "boundary";
    case Role::ControlPolygon: return "control_polygon";
    case Role::Sample: return "sample";
    case Role::Corner: return "corner";
    case Role::NewPoint: return "new_point";
    case Role::Quad: return "quad";
    case Role::Triangle: return "triangle";
    case Role::FrontEdge: return "front_edge";
    case Role::ActiveEdge: return "active_edge";
    case Role::Candidate: return "candidate";
    case Role::Accepted: return "accepted";
    case Role::Rejected: return "rejected";
    case Role::ProximityCircle: return "proximity_circle";
    case Role::Circumcircle: return "circumcircle";
    case Role::Cavity: return "cavity";
    case Role::NewTriangle: return "new_triangle";
    case Role::Located: return "located";
    case Role::Highlight: return "highlight";
    case Role::Label: return "label";
    case Role::QualityGood: return "quality_good";
    case Role::QualityFair: return "quality_fair";
    case Role::QualityPoor: return "quality_poor";
    case Role::Axis: return "axis";
    case Role::Threshold: return "threshold";
    case Role::Bar: return "bar";
    case Role::Count: break;
  }
  return "unknown";
}

BBox Scene::bounds() const {
  BBox box;
  for (const auto& t : triangles)
    for (const auto& v : t.v) box.add(v);
  for (const auto& q : quads)
    for (const auto& v : q.v) box.add(v);
  for (const auto& c : circles) {
    box.add(c.center - Vec2{c.radius, c.radius});
    box.add(c.center + Vec2{c.radius, c.radius});
  }
  for (const auto& s : segments) { box.add(s.a); box.add(s.b); }
  for (const auto& a : arrows) { box.add(a.from); box.add(a.to); }
  for (const auto& p : points) box.add(p.p);
  for (const auto& l : labels) box.add(l.p);
  return box;
}

bool Scene::empty() const {
  return triangles.empty() && quads.empty() && circles.empty() && segments.empty() &&
         arrows.empty() && points.empty() && labels.empty();
}

void SceneBuilder::polyline(const std::vector<Vec2>& pts, Role r, bool closed) {
  for (size_t i = 1; i < pts.size(); ++i) segment(pts[i - 1], pts[i], r);
  if (closed && pts.size() > 2) segment(pts.back(), pts.front(), r);
}

namespace {

// Shortest text that reads back as the same value at 9 significant digits ("%.9g" without the
// locale: std::to_chars never uses a decimal comma). -0 prints as 0.
void append_number(std::string& out, double v) {
  if (v == 0) v = 0;  // folds -0
  char buf[40];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 9);
  out.append(buf, res.ptr);
}

void append_points(std::string& out, const Vec2* v, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    out += ' ';
    append_number(out, v[i].x);
    out += ' ';
    append_number(out, v[i].y);
  }
}

void append_quoted(std::string& out, const std::string& text) {
  out += '"';
  for (char c : text) {
    if (c == '"' || c == '\\') { out += '\\'; out += c; }
    else if (c == '\n') out += "\\n";
    else out += c;
  }
  out += '"';
}

void begin_item(std::string& out, const char* kind, Role r) {
  out += kind;
  out += ' ';
  out += role_name(r);
}

}  // namespace

const char* inset_corner_name(InsetCorner c) {
  switch (c) {
    case InsetCorner::BottomRight: return "bottom_right";
    case InsetCorner::BottomLeft: return "bottom_left";
    case InsetCorner::TopRight: return "top_right";
    case InsetCorner::TopLeft: return "top_left";
  }
  return "unknown";
}

namespace {

// The items of s, one a line, each line starting with indent.
void append_items(std::string& out, const Scene& s, const char* indent) {
  for (const auto& t : s.triangles) {
    out += indent;
    begin_item(out, "triangle", t.role);
    append_points(out, t.v.data(), 3);
    out += '\n';
  }
  for (const auto& q : s.quads) {
    out += indent;
    begin_item(out, "quad", q.role);
    append_points(out, q.v.data(), 4);
    out += '\n';
  }
  for (const auto& c : s.circles) {
    out += indent;
    begin_item(out, "circle", c.role);
    append_points(out, &c.center, 1);
    out += ' ';
    append_number(out, c.radius);
    out += '\n';
  }
  for (const auto& g : s.segments) {
    out += indent;
    begin_item(out, "segment", g.role);
    append_points(out, &g.a, 1);
    append_points(out, &g.b, 1);
    out += '\n';
  }
  for (const auto& a : s.arrows) {
    out += indent;
    begin_item(out, "arrow", a.role);
    append_points(out, &a.from, 1);
    append_points(out, &a.to, 1);
    out += '\n';
  }
  for (const auto& p : s.points) {
    out += indent;
    begin_item(out, "point", p.role);
    append_points(out, &p.p, 1);
    out += '\n';
  }
  for (const auto& l : s.labels) {
    out += indent;
    begin_item(out, "label", l.role);
    append_points(out, &l.p, 1);
    out += ' ';
    append_quoted(out, l.text);
    out += '\n';
  }
}

}  // namespace

std::string to_text(const Scene& s) {
  std::string out;
  out += "title ";
  append_quoted(out, s.title);
  out += '\n';
  if (!s.caption.empty()) {
    out += "caption ";
    append_quoted(out, s.caption);
    out += '\n';
  }
  append_items(out, s, "");
  for (const SceneInset& inset : s.insets) {
    out += "inset ";
    out += inset_corner_name(inset.corner);
    out += ' ';
    append_quoted(out, inset.caption);
    out += ' ';
    append_quoted(out, inset.x_axis);
    out += ' ';
    append_quoted(out, inset.y_axis);
    out += " {\n";
    append_items(out, inset.content, "  ");
    out += "}\n";
  }
  return out;
}

namespace {

constexpr Rgba kNone{0, 0, 0, 0};
constexpr Rgba rgb(int r, int g, int b, float a = 1.0f) {
  return {static_cast<float>(r) / 255.0f, static_cast<float>(g) / 255.0f,
          static_cast<float>(b) / 255.0f, a};
}
constexpr Rgba with_alpha(Rgba c, float a) { return {c.r, c.g, c.b, a}; }
// Okabe-Ito colours.
constexpr Rgba kOrange = rgb(230, 159, 0);
constexpr Rgba kSkyBlue = rgb(86, 180, 233);
constexpr Rgba kBluishGreen = rgb(0, 158, 115);
constexpr Rgba kYellow = rgb(240, 228, 66);
constexpr Rgba kBlue = rgb(0, 114, 178);
constexpr Rgba kVermillion = rgb(213, 94, 0);
constexpr Rgba kReddishPurple = rgb(204, 121, 167);

// One row per role: its style on the light palette (print) and on the dark one (screen).
struct PaletteRow {
  Role role;
  RoleStyle light, dark;
};
constexpr Rgba kInkLight = rgb(25, 25, 25), kInkDark = rgb(235, 235, 235);
const PaletteRow kPaletteTable[] = {
    {Role::Boundary, {kNone, kInkLight, 2.5f, 0, Marker::Disc},
     {kNone, kInkDark, 2.5f, 0, Marker::Disc}},
    {Role::ControlPolygon, {kNone, with_alpha(kReddishPurple, 0.9f), 1.0f, 0, Marker::Disc},
     {kNone, kReddishPurple, 1.0f, 0, Marker::Disc}},
    {Role::Sample, {kBlue, kNone, 0, 6, Marker::Disc},
     {kSkyBlue, kNone, 0, 6, Marker::Disc}},
    {Role::Corner, {kInkLight, kNone, 0, 8, Marker::Square},
     {kInkDark, kNone, 0, 8, Marker::Square}},
    {Role::NewPoint, {kVermillion, kInkLight, 1.5f, 11, Marker::Disc},
     {kVermillion, kInkDark, 1.5f, 11, Marker::Disc}},
    {Role::Quad, {rgb(204, 231, 247), kBlue, 1.2f, 0, Marker::Disc},
     {rgb(24, 62, 88), kSkyBlue, 1.2f, 0, Marker::Disc}},
    {Role::Triangle, {rgb(253, 248, 214), rgb(90, 90, 90), 1.0f, 0, Marker::Disc},
     {rgb(52, 56, 66), rgb(160, 160, 160), 1.0f, 0, Marker::Disc}},
    {Role::FrontEdge, {kNone, kOrange, 3.0f, 0, Marker::Disc},
     {kNone, kOrange, 3.0f, 0, Marker::Disc}},
    {Role::ActiveEdge, {kNone, kVermillion, 5.0f, 0, Marker::Disc},
     {kNone, kVermillion, 5.0f, 0, Marker::Disc}},
    {Role::Candidate, {kNone, kBlue, 2.0f, 11, Marker::Ring},
     {kNone, kSkyBlue, 2.0f, 11, Marker::Ring}},
    {Role::Accepted, {kBluishGreen, kInkLight, 1.2f, 11, Marker::Disc},
     {kBluishGreen, kInkDark, 1.2f, 11, Marker::Disc}},
    {Role::Rejected, {kNone, kVermillion, 2.5f, 11, Marker::Cross},
     {kNone, kVermillion, 2.5f, 11, Marker::Cross}},
    {Role::ProximityCircle, {with_alpha(kSkyBlue, 0.12f), kSkyBlue, 1.5f, 0, Marker::Disc},
     {with_alpha(kSkyBlue, 0.15f), kSkyBlue, 1.5f, 0, Marker::Disc}},
    {Role::Circumcircle, {kNone, kReddishPurple, 1.0f, 0, Marker::Disc},
     {kNone, kReddishPurple, 1.0f, 0, Marker::Disc}},
    {Role::Cavity, {with_alpha(kVermillion, 0.35f), kVermillion, 1.5f, 0, Marker::Disc},
     {with_alpha(kVermillion, 0.40f), kVermillion, 1.5f, 0, Marker::Disc}},
    {Role::NewTriangle, {with_alpha(kBluishGreen, 0.40f), kBluishGreen, 1.5f, 0, Marker::Disc},
     {with_alpha(kBluishGreen, 0.45f), kBluishGreen, 1.5f, 0, Marker::Disc}},
    {Role::Located, {with_alpha(kYellow, 0.65f), kOrange, 2.0f, 0, Marker::Disc},
     {with_alpha(kYellow, 0.45f), kYellow, 2.0f, 0, Marker::Disc}},
    {Role::Highlight, {with_alpha(kReddishPurple, 0.45f), kReddishPurple, 3.0f, 13, Marker::Ring},
     {with_alpha(kReddishPurple, 0.45f), kReddishPurple, 3.0f, 13, Marker::Ring}},
    {Role::Label, {kNone, kInkLight, 1.0f, 14, Marker::Disc},
     {kNone, kInkDark, 1.0f, 14, Marker::Disc}},
    {Role::QualityGood, {with_alpha(kBluishGreen, 0.35f), kInkLight, 0.8f, 0, Marker::Disc},
     {with_alpha(kBluishGreen, 0.35f), kInkDark, 0.8f, 0, Marker::Disc}},
    {Role::QualityFair, {with_alpha(kYellow, 0.75f), kInkLight, 0.8f, 0, Marker::Disc},
     {with_alpha(kYellow, 0.75f), kInkDark, 0.8f, 0, Marker::Disc}},
    {Role::QualityPoor, {with_alpha(kVermillion, 0.85f), kInkLight, 0.8f, 0, Marker::Disc},
     {with_alpha(kVermillion, 0.85f), kInkDark, 0.8f, 0, Marker::Disc}},
    {Role::Axis, {kNone, kInkLight, 1.5f, 0, Marker::Disc},
     {kNone, kInkDark, 1.5f, 0, Marker::Disc}},
    {Role::Threshold, {kNone, rgb(90, 90, 90), 1.5f, 0, Marker::Disc},
     {kNone, rgb(170, 170, 170), 1.5f, 0, Marker::Disc}},
    {Role::Bar, {with_alpha(kSkyBlue, 0.55f), kInkLight, 0.8f, 0, Marker::Disc},
     {with_alpha(kSkyBlue, 0.45f), kInkDark, 0.8f, 0, Marker::Disc}},
};

Palette palette_from_table(const char* name, Rgba background, RoleStyle PaletteRow::*column) {
  Palette p;
  p.name = name;
  p.background = background;
  for (const PaletteRow& row : kPaletteTable) p.styles[static_cast<size_t>(row.role)] = row.*column;
  return p;
}

}  // namespace

Palette light_palette() { return palette_from_table("light", rgb(255, 255, 255), &PaletteRow::light); }
Palette dark_palette() { return palette_from_table("dark", rgb(28, 30, 36), &PaletteRow::dark); }

Palette palette_by_name(const std::string& name) {
  if (name == "light") return light_palette();
  if (name == "dark") return dark_palette();
  throw std::invalid_argument("unknown palette '" + name + "' (expected light or dark)");
}

namespace {

// The rectangles stb_easy_font draws for one line of printable ASCII whose top-left is at (x, y)
// in font units, appended to out; returns the line's advance in font units.
float print_ascii(std::string text, float x, float y, std::vector<TextRect>& out) {
  if (text.empty()) return 0;
  // Each quad takes 64 bytes; no glyph of the font has more than 20 segments.
  std::vector<char> buffer((text.size() + 1) * 64 * 24);
  const int quads = stb_easy_font_print(x, y, text.data(), nullptr, buffer.data(),
                                        static_cast<int>(buffer.size()));
  for (int q = 0; q < quads; ++q) {
    const char* base = buffer.data() + static_cast<size_t>(q) * 64;
    float x0, y0, x1, y1;
    std::memcpy(&x0, base + 0, 4);  // vertex 0: top-left
    std::memcpy(&y0, base + 4, 4);
    std::memcpy(&x1, base + 32, 4);  // vertex 2: bottom-right
    std::memcpy(&y1, base + 36, 4);
    out.push_back({x0, y0, x1, y1});
  }
  return static_cast<float>(stb_easy_font_width(text.data()));
}

constexpr char kDegree = '\x01';  // stands for U+00B0 while laying out

}  // namespace

TextLayout layout_text(const std::string& text, float height_px) {
  // stb_easy_font glyphs are about 7 units tall; an integer scale keeps strokes pixel-aligned.
  const float scale = std::max(1.0f, std::round(height_px / 7.0f));
  // The font is ASCII only. The degree sign (UTF-8 C2 B0) is drawn here as a small ring of four
  // rectangles; any other byte outside printable ASCII shows as '?'.
  std::string ascii;
  ascii.reserve(text.size());
  bool degrees = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\xC2' && i + 1 < text.size() && text[i + 1] == '\xB0') {
      ascii += kDegree;
      degrees = true;
      ++i;
    } else {
      ascii += c != '\n' && (c < 32 || c > 126) ? '?' : c;
    }
  }
  std::vector<TextRect> units;
  if (!degrees) {
    print_ascii(ascii, 0, 0, units);  // stb_easy_font breaks lines itself (12 units apart)
  } else {
    float y = 0;
    size_t start = 0;
    while (start <= ascii.size()) {
      size_t end = ascii.find('\n', start);
      if (end == std::string::npos) end = ascii.size();
      float x = 0;
      size_t piece = start;
      for (size_t i = start; i <= end; ++i) {
        if (i < end && ascii[i] != kDegree) continue;
        x += print_ascii(ascii.substr(piece, i - piece), x, y, units);
        if (i < end) {  // a 3 x 3 ring at the top of the line, then one unit of space
          units.push_back({x, y, x + 3, y + 1});
          units.push_back({x, y + 2, x + 3, y + 3});
          units.push_back({x, y + 1, x + 1, y + 2});
          units.push_back({x + 2, y + 1, x + 3, y + 2});
          x += 4;
        }
        piece = i + 1;
      }
      y += 12;
      start = end + 1;
    }
  }
  TextLayout layout;
  layout.rects.reserve(units.size());
  for (const TextRect& u : units) {
    TextRect r{u.x0 * scale, u.y0 * scale, u.x1 * scale, u.y1 * scale};
    layout.width = std::max(layout.width, r.x1);
    layout.height = std::max(layout.height, r.y1);
    layout.rects.push_back(r);
  }
  return layout;
}

}  // namespace hymesh
