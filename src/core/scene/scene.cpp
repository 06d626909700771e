// Scene helpers: role names, bounds, the stable text form used by snapshot tests, polylines,
// the two Okabe-Ito palettes (Okabe & Ito, "Color Universal Design", 2008); the text layout is
// in scene/text.cpp. No paper equation: this is the presentation layer of the step-by-step figures.
#include "scene/scene.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>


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
    case Role::Knot: return "knot";
    case Role::OuterCurve: return "outer_curve";
    case Role::Density: return "density";
    case Role::Guess: return "guess";
    case Role::Answer: return "answer";
    case Role::FlipRemoved: return "flip_removed";
    case Role::FlipAdded: return "flip_added";
    case Role::Removed: return "removed";
    case Role::Displacement: return "displacement";
    case Role::Refused: return "refused";
    case Role::Star: return "star";
    case Role::Annotation: return "annotation";
    case Role::Count: break;
  }
  return "unknown";
}

BBox Scene::bounds() const {
  BBox box;
  for (const auto& f : fields)
    for (Vec2 p : f.points) box.add(p);
  for (const auto& t : triangles)
    for (const auto& v : t.v) box.add(v);
  for (const auto& q : quads)
    for (const auto& v : q.v) box.add(v);
  for (const auto& c : circles) {
    box.add(c.center - Vec2{c.radius, c.radius});
    box.add(c.center + Vec2{c.radius, c.radius});
  }
  for (const auto& c : curves)
    for (Vec2 p : flatten(c.curve, 32)) box.add(p);
  for (const auto& s : segments) { box.add(s.a); box.add(s.b); }
  for (const auto& a : arrows) { box.add(a.from); box.add(a.to); }
  for (const auto& p : points) box.add(p.p);
  for (const auto& l : labels) box.add(l.p);
  return box;
}

bool Scene::empty() const {
  return fields.empty() && triangles.empty() && quads.empty() && circles.empty() && curves.empty() && segments.empty() &&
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

// "segment AX AY BX BY", "arc AX AY BX BY CX CY ccw|cw" or
// "bspline degree P open|periodic ctrl N X Y ... knots M K ...".
void append_curve(std::string& out, const Curve& c) {
  out += ' ';
  out += curve_type_name(c);
  if (const auto* s = std::get_if<Segment>(&c)) {
    append_points(out, &s->a, 1);
    append_points(out, &s->b, 1);
  } else if (const auto* a = std::get_if<Arc>(&c)) {
    append_points(out, &a->a, 1);
    append_points(out, &a->b, 1);
    append_points(out, &a->center, 1);
    out += a->ccw ? " ccw" : " cw";
  } else {
    const auto& b = std::get<BSpline>(c);
    out += " degree " + std::to_string(b.degree) + (b.periodic ? " periodic" : " open");
    out += " ctrl " + std::to_string(b.ctrl.size());
    append_points(out, b.ctrl.data(), b.ctrl.size());
    out += " knots " + std::to_string(b.knots.size());
    for (double k : b.knots) {
      out += ' ';
      append_number(out, k);
    }
  }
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

// FNV-1a, 64 bits, over bytes.
void fnv1a(std::uint64_t& h, const std::string& bytes) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
}

// The summary line of a field (see to_text in scene.hpp).
void append_field(std::string& out, const SceneField& f) {
  begin_item(out, "field", f.role);
  out += ' ';
  append_quoted(out, f.title);
  out += ' ' + f.colour_map + (f.log_scale ? " log" : " linear") + " range ";
  append_number(out, f.lo);
  out += ' ';
  append_number(out, f.hi);
  BBox box;
  for (Vec2 p : f.points) box.add(p);
  out += " box";
  if (f.points.empty()) out += " empty";
  else {
    append_points(out, &box.lo, 1);
    append_points(out, &box.hi, 1);
  }
  out += " points " + std::to_string(f.points.size()) + " triangles " + std::to_string(f.triangles.size());
  if (!f.values.empty()) {
    out += " min ";
    append_number(out, *std::min_element(f.values.begin(), f.values.end()));
    out += " max ";
    append_number(out, *std::max_element(f.values.begin(), f.values.end()));
  }
  std::uint64_t h = 0xcbf29ce484222325ULL;
  std::string text;
  for (Vec2 p : f.points) {
    text.clear();
    append_points(text, &p, 1);
    fnv1a(h, text);
  }
  for (double v : f.values) {
    text.clear();
    append_number(text, v);
    fnv1a(h, text);
  }
  for (const auto& t : f.triangles) fnv1a(h, std::to_string(t[0]) + ' ' + std::to_string(t[1]) + ' ' + std::to_string(t[2]) + ';');
  char hex[24];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  out += " checksum ";
  out += hex;
}

// The items of s, one a line, each line starting with indent.
void append_items(std::string& out, const Scene& s, const char* indent) {
  for (const auto& f : s.fields) {
    out += indent;
    append_field(out, f);
    out += '\n';
  }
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
  for (const auto& c : s.curves) {
    begin_item(out, "curve", c.role);
    append_curve(out, c.curve);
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
  if (s.point_spacing > 0) {
    out += "point_spacing ";
    append_number(out, s.point_spacing);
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
    if (inset.area) {
      out += " area";
      for (double v : *inset.area) out += ' ', append_number(out, v);
    }
    if (!inset.view.empty()) {
      out += " view";
      for (double v : {inset.view.lo.x, inset.view.lo.y, inset.view.hi.x, inset.view.hi.y}) out += ' ', append_number(out, v);
    }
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
    {Role::ControlPolygon, {kBluishGreen, kBluishGreen, 1.0f, 5, Marker::Square},
     {kBluishGreen, kBluishGreen, 1.0f, 5, Marker::Square}},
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
    {Role::Knot, {kNone, kOrange, 1.5f, 7, Marker::Ring},
     {kNone, kOrange, 1.5f, 7, Marker::Ring}},
    {Role::OuterCurve, {kNone, with_alpha(kReddishPurple, 0.9f), 1.5f, 0, Marker::Disc},
     {kNone, kReddishPurple, 1.5f, 0, Marker::Disc}},
    // The field's colours come from its colour map; this is its legend's frame and ticks.
    {Role::Density, {kNone, kInkLight, 1.0f, 0, Marker::Disc},
     {kNone, kInkDark, 1.0f, 0, Marker::Disc}},
    {Role::Guess, {with_alpha(kBlue, 0.30f), kBlue, 2.5f, 14, Marker::Cross},
     {with_alpha(kSkyBlue, 0.30f), kSkyBlue, 2.5f, 14, Marker::Cross}},
    {Role::Answer, {kNone, kInkLight, 3.0f, 15, Marker::Ring},
     {kNone, kYellow, 3.0f, 15, Marker::Ring}},
    {Role::FlipRemoved, {kNone, kVermillion, 3.0f, 0, Marker::Disc},
     {kNone, kVermillion, 3.0f, 0, Marker::Disc}},
    {Role::FlipAdded, {kNone, kBluishGreen, 4.0f, 0, Marker::Disc},
     {kNone, kBluishGreen, 4.0f, 0, Marker::Disc}},
    {Role::Removed, {rgb(110, 110, 110, 0.55f), rgb(60, 60, 60), 1.0f, 0, Marker::Disc},
     {rgb(150, 150, 150, 0.45f), rgb(200, 200, 200), 1.0f, 0, Marker::Disc}},
    {Role::Displacement, {kNone, kBlue, 1.5f, 0, Marker::Disc},
     {kNone, kSkyBlue, 1.5f, 0, Marker::Disc}},
    {Role::Refused, {kNone, kVermillion, 2.0f, 9, Marker::Cross},
     {kNone, kVermillion, 2.0f, 9, Marker::Cross}},
    {Role::Star, {with_alpha(kSkyBlue, 0.40f), kBlue, 1.5f, 0, Marker::Disc},
     {with_alpha(kSkyBlue, 0.35f), kSkyBlue, 1.5f, 0, Marker::Disc}},
    {Role::Annotation, {kNone, kVermillion, 1.0f, 14, Marker::Disc},
     {kNone, kVermillion, 1.0f, 14, Marker::Disc}},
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

}  // namespace hymesh
