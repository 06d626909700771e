// The Scene: the one thing that is drawn (see README "Architecture"). An immutable, GL-free value
// of typed layers in world coordinates. Items carry a Role, not a colour; a Palette maps roles to
// colours, line widths and point sizes, so the PNG renderer and the SVG writer draw the same
// figure. to_text() gives a stable serialisation for snapshot tests that do not depend on Mesa.
#pragma once
#include "geometry/curve.hpp"
#include "geometry/vec.hpp"
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hymesh {

enum class Role : std::uint8_t {
  Boundary,        // domain curves (SceneCurve, flattened per camera)
  ControlPolygon,  // B-spline control polygon (segments) and its control points (points)
  Sample,          // points placed on the boundary
  Corner,          // curve end points (kept by sampling)
  NewPoint,        // the point placed by the last step
  Quad,            // filled quadrilateral element
  Triangle,        // filled triangle element
  FrontEdge,       // an edge of the advancing front
  ActiveEdge,      // the front edge being processed
  Candidate,       // a candidate point under test
  Accepted,        // an accepted candidate
  Rejected,        // a rejected candidate
  ProximityCircle, // the circle of a proximity check
  Circumcircle,    // circumcircle tested by Delaunay insertion
  Cavity,          // triangles removed by Bowyer-Watson insertion
  NewTriangle,     // triangles created by the last step
  Located,         // triangle containing the point being inserted
  Highlight,       // user selection, bad elements
  Label,           // node / element numbers and annotations
  QualityGood,     // element coloured by quality (triangle min angle >= 30 deg, quad scaled Jacobian >= 0.7)
  QualityFair,     // 20..30 deg, 0.4..0.7
  QualityPoor,     // below
  Axis,            // axes and ticks of a chart (the quality histogram)
  Threshold,       // a threshold marked on a chart (dashed)
  Bar,             // a histogram bar with no quality class
  Knot,            // a B-spline's knot, marked on the curve at the knot's parameter
  OuterCurve,      // the outer curve s'(u) of a structured ring (paper eqs. 6-12)
  Density,         // a colour-mapped field (SceneField: the density h(x, y)) and its legend
  Guess,           // a student's guess of the next step (stages/exercise.hpp), and its score label
  Answer,          // the truth it is scored against, drawn beside the guess at the reveal
  FlipRemoved,     // the diagonal a flip takes out (recovery; drawn dashed, as world-space dashes)
  FlipAdded,       // the diagonal the flip puts in
  Removed,         // triangles outside the zone, marked before hole and ring removal deletes them
  Displacement,    // a smoothing move, an arrow from the node's old to its new position
  Refused,         // a refused smoothing move: arrow to where the mean was, and a cross there
  Star,            // the triangles round a node (its star) in the max-min angle search
  Annotation,      // the reason for an operation's outcome ("too close to point 12"), shown with it
  Count
};
const char* role_name(Role r);

struct ScenePoint { Vec2 p; Role role; };
struct SceneSegment { Vec2 a, b; Role role; };
struct SceneTriangle { std::array<Vec2, 3> v; Role role; };
struct SceneQuad { std::array<Vec2, 4> v; Role role; };
struct SceneCircle { Vec2 center; double radius; Role role; };
struct SceneArrow { Vec2 from, to; Role role; };
struct SceneLabel { Vec2 p; std::string text; Role role; };
// An exact curve (segment, arc, B-spline), flattened by the renderer and the SVG writer for
// their camera (scene/curve_flattening.hpp), so it is never faceted at any zoom.
struct SceneCurve { Curve curve; Role role; };

// A continuous scalar field drawn as a colour map under everything else (the density h(x, y)):
// triangles with a value at each corner, the colour interpolated between them; only the
// triangles are coloured (they cover the domain, not its holes or the outside). A legend (a colour
// bar with ticks in the units of the values, titled `title`) goes in the figure's top-right corner
// (scene/figure_layout.hpp legend_frame). Values map to [0, 1] over [lo, hi], logarithmically when
// log_scale (scene/field.hpp), then to the colour map (only "viridis").
struct SceneField {
  std::vector<Vec2> points;
  std::vector<double> values;  // one per point
  std::vector<std::array<std::uint32_t, 3>> triangles;
  double lo = 0, hi = 0;
  bool log_scale = false;
  std::string colour_map = "viridis";
  std::string title;
  Role role = Role::Density;
};

struct SceneInset;

struct Scene {
  std::string title;                 // e.g. "sample boundary: step 12/240" (an overlay, top-left)
  // A figure's caption ("Fig. 4. Hybrid grid ..."): drawn centred in a band below the picture,
  // wrapped to the figure's width (scene/figure_layout.hpp). Empty: no band.
  std::string caption;
  std::vector<SceneField> fields;    // drawn first, under everything; each with its legend
  std::vector<SceneTriangle> triangles;  // fills, with their edges
  std::vector<SceneQuad> quads;
  std::vector<SceneCircle> circles;
  std::vector<SceneCurve> curves;    // drawn with the segments, before them
  std::vector<SceneSegment> segments;
  std::vector<SceneArrow> arrows;
  std::vector<ScenePoint> points;
  std::vector<SceneLabel> labels;    // drawn last
  // Where the current operation is (the point placed, the column mapped, the front edge and its
  // candidates, the cavity, the segment recovered): what a "follow" camera frames (camera.hpp
  // follow_view). Empty when the step has none. Not part of to_text: it is framing, not drawing.
  BBox focus;
  // The typical distance between neighbouring points (world units), for the crowd's markers
  // (figure_geometry.hpp spaced_markers): 0 draws every marker at its palette size. In to_text.
  double point_spacing = 0;
  // Small figures drawn in a corner panel of their own over the picture (the (u, v) unit square of
  // the H mapping), each with its own fit camera: not in bounds() or focus, not moved by the main
  // camera's zoom, and not filtered by the layer toggles (io/scene_filter.hpp keeps them whole).
  std::vector<SceneInset> insets;

  // Box of everything in the scene (circles included, curves by a 32-piece flattening) but its
  // insets; empty for an empty scene.
  BBox bounds() const;
  bool empty() const;  // no item (insets not counted)
};

// The corner of the figure an inset sits in (figure_layout.hpp places it).
enum class InsetCorner : std::uint8_t { BottomRight, BottomLeft, TopRight, TopLeft };
const char* inset_corner_name(InsetCorner c);

// An inset: its content in its own world coordinates (fitted into the panel), a caption drawn
// above it and the names of its horizontal and vertical axes drawn below and left of it. The
// caption and the axis names are always drawn, whatever the label layer says.
struct SceneInset {
  std::string caption;
  std::string x_axis, y_axis;
  InsetCorner corner = InsetCorner::BottomRight;
  Scene content;  // its title and insets are ignored
  // A panel placed at a box of its own instead of a corner (the side-by-side panels of
  // scene/compare_figure.hpp): x0, y0, x1, y1 as fractions of the picture area from its top-left
  // corner; corner is then unused.
  std::optional<std::array<double, 4>> area;
  // The world box its camera fits, with the figure camera's 5 % margin (two panels given the same
  // box draw at the same scale); empty: the content's bounds with kInsetContentMargin.
  BBox view;
};

// Stable text form: the title, a "caption" line when there is one, then one item per line (a
// field as one summary line: "field ROLE TITLE MAP log|linear range LO HI box X0 Y0 X1 Y1
// points N triangles M min MIN max MAX checksum HEX", HEX an FNV-1a hash of its points, values
// and triangles as printed at 9 significant digits),
// coordinates with 9 significant digits, in layer order;
// then each inset as an "inset CORNER CAPTION X_AXIS Y_AXIS [area X0 Y0 X1 Y1] [view X0 Y0 X1 Y1] {" line, its items indented by two
// spaces, and "}".
std::string to_text(const Scene& s);

class SceneBuilder {
 public:
  void title(std::string t) { scene_.title = std::move(t); }
  void point(Vec2 p, Role r) { scene_.points.push_back({p, r}); }
  void segment(Vec2 a, Vec2 b, Role r) { scene_.segments.push_back({a, b, r}); }
  void polyline(const std::vector<Vec2>& pts, Role r, bool closed = false);
  void curve(const Curve& c, Role r) { scene_.curves.push_back({c, r}); }
  void triangle(Vec2 a, Vec2 b, Vec2 c, Role r) { scene_.triangles.push_back({{a, b, c}, r}); }
  void quad(Vec2 a, Vec2 b, Vec2 c, Vec2 d, Role r) { scene_.quads.push_back({{a, b, c, d}, r}); }
  void circle(Vec2 c, double radius, Role r) { scene_.circles.push_back({c, radius, r}); }
  void arrow(Vec2 from, Vec2 to, Role r) { scene_.arrows.push_back({from, to, r}); }
  void label(Vec2 p, std::string text, Role r = Role::Label) {
    scene_.labels.push_back({p, std::move(text), r});
  }
  // Adds to the Scene's focus (the current operation). Stages add the items of the operation,
  // not its circumcircles: one of a large triangle would frame the whole domain.
  void focus(Vec2 p) { scene_.focus.add(p); }
  void focus(Vec2 a, Vec2 b) { scene_.focus.add(a), scene_.focus.add(b); }
  void inset(SceneInset i) { scene_.insets.push_back(std::move(i)); }
  void field(SceneField f) { scene_.fields.push_back(std::move(f)); }
  void point_spacing(double d) { scene_.point_spacing = d; }
  const Scene& peek() const { return scene_; }
  Scene build() && { return std::move(scene_); }

 private:
  Scene scene_;
};

struct Rgba {
  float r, g, b, a;
};

// Shape of a point marker (added for the renderer: candidate/accepted/rejected must differ in
// shape as well as colour, so they stay distinct in greyscale print).
enum class Marker : std::uint8_t { Disc, Ring, Cross, Square };

// How a role is drawn: fill/stroke colour, line width and point diameter in pixels.
struct RoleStyle {
  Rgba fill;        // triangles, quads, points
  Rgba stroke;      // lines, outlines of elements and circles, arrows, label text
  float line_px;    // line width (outlines of elements included)
  float point_px;   // point diameter; for labels the text height
  // (for labels, line_px is the width of the leader from a label moved off its anchor)
  Marker marker = Marker::Disc;  // shape of points of this role
};

struct Palette {
  std::string name;
  Rgba background;
  std::array<RoleStyle, static_cast<size_t>(Role::Count)> styles;
  const RoleStyle& style(Role r) const { return styles[static_cast<size_t>(r)]; }
};

// Light palette for print, dark for the screen; both from the Okabe-Ito colour-blind-safe set.
Palette light_palette();
Palette dark_palette();
// "light" or "dark"; throws std::invalid_argument otherwise.
Palette palette_by_name(const std::string& name);

// Text of labels, titles and legends is set in DejaVu Sans, embedded in the program at build time
// (scene/text.hpp reads its glyphs), from UTF-8: Greek, arrows, math operators, dashes, the degree
// sign and sub/superscript digits are real glyphs; a character the font lacks shows as U+FFFD and
// '\n' breaks the line. The GL renderer and the SVG writer draw the same layout, so a PNG and an
// SVG of a Scene place every glyph at the same pixel.
//
// A small TeX subset sets subscripts and superscripts (70 % of the size, shifted; braces are not
// drawn), by a rule that leaves file names and identifiers alone:
//   - `_{...}` and `^{...}` always: the braced group (balanced braces; scripts may nest) is the
//     script: "B_{i,p}", "τ_{i+p+1}", "x^{n}", "P_{N-1}";
//   - `_c` and `^c` with c one letter or digit only when a letter (Latin or Greek) comes right
//     before the `_`/`^` and no letter or digit right after c: "x_0", "h^2", "τ_i" are scripts;
//     "naca0012_8" (a digit before), "my_file" (letters after) and "x_10" (write x_{10}) are
//     drawn as they are;
//   - any other `_`, `^`, `{`, `}` is drawn as a character.
// The layout is in pixels relative to the text's top-left corner, y down, for a text whose em
// size is height_px pixels; every glyph's origin is a whole pixel, so glyphs are crisp.
struct TextGlyph {
  int glyph = 0;        // glyph index in the embedded font (scene/text.hpp rasterizes or outlines it)
  float x = 0, y = 0;   // its origin: the left end of its baseline
  float size_px = 0;    // its em size (smaller in a script)
};
struct TextLayout {
  std::vector<TextGlyph> glyphs;  // glyphs with ink only (no spaces)
  float width = 0, height = 0;    // extent of the whole text in pixels (whole lines)
};
TextLayout layout_text(const std::string& text, float height_px);

// Breaks text at spaces into lines that layout_text(text, height_px) keeps within max_width
// pixels (a longer word keeps a line of its own); existing line breaks stay.
std::string wrap_text(const std::string& text, float height_px, double max_width);

}  // namespace hymesh
