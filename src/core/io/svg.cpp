// Scene -> SVG writer (see svg.hpp). Items are grouped per run of equal roles so a large mesh
// costs one <path> per run, not one element per triangle. Coordinates are pixels with at most
// three decimals, printed with std::to_chars (locale-independent, deterministic).
#include "io/svg.hpp"
#include "io/names.hpp"
#include "io/svg_field.hpp"
#include "scene/field.hpp"
#include "scene/curve_flattening.hpp"
#include "scene/figure_geometry.hpp"
#include "scene/figure_layout.hpp"
#include "scene/label_layout.hpp"
#include "scene/text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>
#include <utility>

namespace hymesh {
namespace {

void num(std::string& out, double v) {
  double r = std::round(v * 1000.0) / 1000.0;
  if (r == 0) r = 0;  // folds -0
  char buf[48];
  auto res = std::to_chars(buf, buf + sizeof buf, r, std::chars_format::fixed, 3);
  char* end = res.ptr;
  while (end > buf && end[-1] == '0') --end;
  if (end > buf && end[-1] == '.') --end;
  out.append(buf, end);
}

void xy(std::string& out, Vec2 p) {
  num(out, p.x);
  out += ',';
  num(out, p.y);
}

void colour_attr(std::string& out, const char* name, const Rgba& c) {
  out += ' ';
  out += name;
  out += "=\"";
  if (c.a <= 0) {
    out += "none\"";
    return;
  }
  char hex[8];
  auto channel = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
  std::snprintf(hex, sizeof hex, "#%02x%02x%02x", channel(c.r), channel(c.g), channel(c.b));
  out += hex;
  out += '"';
  if (c.a < 1) {
    out += ' ';
    out += name;
    out += "-opacity=\"";
    num(out, c.a);
    out += '"';
  }
}

void width_attr(std::string& out, float w) {
  out += " stroke-width=\"";
  num(out, w);
  out += '"';
}

// The same culling as the GL renderer (scene/figure_geometry.hpp).
struct View {
  const Camera& cam;
  bool outside(const Vec2* px, int n, double pad = figure::kCullPadPx) const {
    bool l = true, r = true, t = true, b = true;
    for (int i = 0; i < n; ++i) {
      l = l && px[i].x < -pad;
      r = r && px[i].x > cam.width + pad;
      t = t && px[i].y < -pad;
      b = b && px[i].y > cam.height + pad;
    }
    return l || r || t || b;
  }
};

// Calls emit(item) for each item in runs of equal role, wrapping each run in open/close.
template <class Items, class Open, class Emit>
void runs(std::string& out, const Items& items, Open open, Emit emit, const char* close) {
  bool in_run = false;
  Role current = Role::Count;
  for (const auto& item : items) {
    if (!in_run || item.role != current) {
      if (in_run) out += close;
      open(item.role);
      current = item.role;
      in_run = true;
    }
    emit(item);
  }
  if (in_run) out += close;
}

// Each glyph outline (at one em size) is written once, in the <defs> at the end, as a path in
// pixels from its origin, and each text places its glyphs with <use> at the layout's positions:
// first the halo (the outline stroked 2 px wide in the background colour, as the renderer's
// halo), then the glyphs. The SVG so shows the font's own outlines, whatever fonts the viewer has.
using GlyphKey = std::pair<int, float>;
std::string glyph_id(const GlyphKey& k) {
  std::string id = "g";
  id += std::to_string(k.first);
  id += '_';
  num(id, k.second);
  return id;
}

// The <use> of each glyph of layout with its top-left corner at (x, y); closes the open group.
void glyph_uses(std::string& out, const TextLayout& layout, double x, double y) {
  for (const TextGlyph& g : layout.glyphs) {
    out += "<use xlink:href=\"#";
    out += glyph_id({g.glyph, g.size_px});
    out += "\" x=\"";
    num(out, x + g.x);
    out += "\" y=\"";
    num(out, y + g.y);
    out += "\"/>";
  }
  out += "</g>\n";
}

void text_block(std::string& out, std::set<GlyphKey>& glyphs, const std::string& text, float size_px,
                double x, double y, const RoleStyle& style, const Rgba& background) {
  const TextLayout layout = layout_text(text, size_px);
  if (layout.glyphs.empty()) return;
  for (const TextGlyph& g : layout.glyphs) glyphs.insert({g.glyph, g.size_px});
  out += "<g><title>";
  append_xml_escaped(out, text);
  out += "</title>\n<g";
  colour_attr(out, "fill", background);
  colour_attr(out, "stroke", background);
  out += " stroke-width=\"2\" stroke-linejoin=\"round\">";
  glyph_uses(out, layout, x, y);
  out += "<g";
  colour_attr(out, "fill", style.stroke);
  out += '>';
  glyph_uses(out, layout, x, y);
  out += "</g>\n";
}

void glyph_defs(std::string& out, const std::set<GlyphKey>& glyphs) {
  if (glyphs.empty()) return;
  out += "<defs>\n";
  for (const GlyphKey& k : glyphs) {
    out += "<path id=\"";
    out += glyph_id(k);
    out += "\" d=\"";
    bool open = false;
    for (const text::OutlineCommand& c : text::glyph_outline(k.first, k.second)) {
      if (c.op == 'M') {
        if (open) out += 'Z';
        open = true;
      }
      out += c.op;
      if (c.op == 'Q') {
        xy(out, {c.cx, c.cy});
        out += ' ';
      }
      xy(out, {c.x, c.y});
    }
    if (open) out += 'Z';
    out += "\"/>\n";
  }
  out += "</defs>\n";
}

// The items of scene through cam (no title, no insets), its labels clear of the obstacles; the
// glyphs they use are collected for the <defs>.
void emit_items(std::string& out, std::set<GlyphKey>& glyphs, const Scene& scene, const Camera& cam,
                const Palette& palette, const std::vector<figure::PixelBox>& obstacles) {
  const View view{cam};
  auto open_element_group = [&](Role r) {
    const RoleStyle& s = palette.style(r);
    out += "<g class=\"";
    out += role_name(r);
    out += "\"";
    colour_attr(out, "fill", s.fill);
    if (s.line_px > 0) {
      colour_attr(out, "stroke", s.stroke);
      width_attr(out, s.line_px);
      out += " stroke-linejoin=\"round\"";
    }
    out += ">\n";
  };
  auto polygon = [&](const Vec2* v, int n) {
    Vec2 px[4];
    for (int i = 0; i < n; ++i) px[i] = cam.to_pixel(v[i]);
    if (view.outside(px, n)) return;
    out += "<polygon points=\"";
    for (int i = 0; i < n; ++i) {
      if (i) out += ' ';
      xy(out, px[i]);
    }
    out += "\"/>\n";
  };
  runs(out, scene.triangles, open_element_group,
       [&](const SceneTriangle& t) { polygon(t.v.data(), 3); }, "</g>\n");
  runs(out, scene.quads, open_element_group, [&](const SceneQuad& q) { polygon(q.v.data(), 4); },
       "</g>\n");

  runs(out, scene.circles, open_element_group, [&](const SceneCircle& c) {
    const Vec2 p = cam.to_pixel(c.center);
    out += "<circle cx=\"";
    num(out, p.x);
    out += "\" cy=\"";
    num(out, p.y);
    out += "\" r=\"";
    num(out, c.radius * cam.pixels_per_unit);
    out += "\"/>\n";
  }, "</g>\n");

  auto open_line_group = [&](Role r) {
    const RoleStyle& s = palette.style(r);
    out += "<g class=\"";
    out += role_name(r);
    out += "\" fill=\"none\"";
    colour_attr(out, "stroke", s.stroke);
    width_attr(out, s.line_px);
    out += " stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
  };
  // One path per curve, flattened for this camera as the GL renderer does; pieces wholly outside
  // the padded viewport are left out (the path moves on).
  runs(out, scene.curves, open_line_group, [&](const SceneCurve& c) {
    const std::vector<Vec2> px = flatten_for_camera(c.curve, cam, kCurveTolerancePx, figure::kCullPadPx);
    std::string d;
    bool pen_down = false;
    for (std::size_t i = 1; i < px.size(); ++i) {
      if (view.outside(&px[i - 1], 2)) {
        pen_down = false;
        continue;
      }
      if (!pen_down) {
        d += 'M';
        xy(d, px[i - 1]);
        pen_down = true;
      }
      d += 'L';
      xy(d, px[i]);
    }
    if (d.empty()) return;
    out += "<path d=\"";
    out += d;
    out += "\"/>\n";
  }, "</g>\n");
  // Segments in two passes, as the GL renderer draws them: those of figure::drawn_over_points
  // roles after the points.
  std::vector<SceneSegment> under_points, over_points;
  for (const SceneSegment& g : scene.segments) (figure::drawn_over_points(g.role) ? over_points : under_points).push_back(g);
  auto emit_segment = [&](const SceneSegment& s) {
    const Vec2 px[2] = {cam.to_pixel(s.a), cam.to_pixel(s.b)};
    if (view.outside(px, 2)) return;
    out += "<path d=\"M";
    xy(out, px[0]);
    out += 'L';
    xy(out, px[1]);
    out += "\"/>\n";
  };
  runs(out, under_points, open_line_group, emit_segment, "</g>\n");

  runs(out, scene.arrows, open_line_group, [&](const SceneArrow& a) {
    const Vec2 p0 = cam.to_pixel(a.from), p1 = cam.to_pixel(a.to);
    const Vec2 px[2] = {p0, p1};
    if (view.outside(px, 2)) return;
    const double line_px = palette.style(a.role).line_px;
    const double len = dist(p0, p1);
    const Vec2 dir = len > 1e-9 ? (p1 - p0) / len : Vec2{1, 0};
    const Vec2 nrm = perp_left(dir);
    const double head = std::min(figure::arrow_head_length(line_px), len);
    const double half_head = figure::kArrowHalfWidth * head;
    out += "<path d=\"M";
    xy(out, p0);
    out += 'L';
    xy(out, p1 - dir * (figure::kArrowShaftEnd * head));
    out += "\"/>\n<polygon stroke=\"none\"";
    colour_attr(out, "fill", palette.style(a.role).stroke);
    out += " points=\"";
    xy(out, p1);
    out += ' ';
    xy(out, p1 - dir * head + nrm * half_head);
    out += ' ';
    xy(out, p1 - dir * head - nrm * half_head);
    out += "\"/>\n";
  }, "</g>\n");

  auto open_point_group = [&](Role r) {
    out += "<g class=\"";
    out += role_name(r);
    out += "\">\n";
  };
  runs(out, scene.points, open_point_group, [&](const ScenePoint& pt) {
    const Vec2 p = cam.to_pixel(pt.p);
    if (view.outside(&p, 1)) return;
    const RoleStyle& s = palette.style(pt.role);
    const double radius = 0.5 * s.point_px;
    const double half_line = 0.5 * s.line_px;
    if (s.marker == Marker::Cross) {
      const double k = std::max(radius - half_line, 0.0) * figure::kCrossArm;
      out += "<path fill=\"none\" stroke-linecap=\"round\"";
      colour_attr(out, "stroke", s.stroke);
      width_attr(out, s.line_px);
      out += " d=\"M";
      xy(out, p + Vec2{-k, -k});
      out += 'L';
      xy(out, p + Vec2{k, k});
      out += 'M';
      xy(out, p + Vec2{-k, k});
      out += 'L';
      xy(out, p + Vec2{k, -k});
      out += "\"/>\n";
      return;
    }
    // The outline lies inside the marker's radius, as in the GL renderer.
    const double inner = (s.marker == Marker::Square ? radius * figure::kSquareHalfSide : radius) - half_line;
    if (s.marker == Marker::Square) {
      out += "<rect x=\"";
      num(out, p.x - inner);
      out += "\" y=\"";
      num(out, p.y - inner);
      out += "\" width=\"";
      num(out, 2 * inner);
      out += "\" height=\"";
      num(out, 2 * inner);
      out += '"';
    } else {
      out += "<circle cx=\"";
      num(out, p.x);
      out += "\" cy=\"";
      num(out, p.y);
      out += "\" r=\"";
      num(out, std::max(inner, 0.0));
      out += '"';
    }
    colour_attr(out, "fill", s.fill);
    if (s.line_px > 0) {
      colour_attr(out, "stroke", s.stroke);
      width_attr(out, s.line_px);
    }
    out += "/>\n";
  }, "</g>\n");

  runs(out, over_points, open_line_group, emit_segment, "</g>\n");

  // Labels where the placement pass puts them (scene/label_layout.hpp), as the GL renderer does;
  // a moved label's leader first, under its text.
  const figure::LabelLayout placed = figure::layout_labels(scene.labels, cam, palette, obstacles);
  for (const figure::PlacedLabel& l : placed.placed) {
    const SceneLabel& label = scene.labels[l.index];
    const RoleStyle& s = palette.style(label.role);
    if (l.moved) {
      out += "<path class=\"leader\" fill=\"none\" stroke-linecap=\"round\"";
      colour_attr(out, "stroke", s.stroke);
      width_attr(out, s.line_px);
      out += " d=\"M";
      xy(out, l.anchor);
      out += 'L';
      xy(out, l.leader_end);
      out += "\"/>\n";
    }
    text_block(out, glyphs, label.text, figure::text_height(s, figure::image_scale(cam.width, cam.height)), l.x, l.y, s,
               palette.background);
  }
}

// An inset in its corner panel (scene/figure_layout.hpp): the panel filled with the background
// and framed, its content clipped to it, then its caption and axis names.
void emit_inset(std::string& out, std::set<GlyphKey>& glyphs, const SceneInset& inset, const figure::InsetFrame& frame, std::size_t index,
                const Palette& palette, float text_px) {
  const RoleStyle& text_style = palette.style(Role::Label);
  const figure::PixelBox& p = frame.panel;
  const std::string id = "inset-" + std::to_string(index);
  auto rect = [&](double inset_px) {
    out += "<rect x=\"";
    num(out, p.x0 + inset_px);
    out += "\" y=\"";
    num(out, p.y0 + inset_px);
    out += "\" width=\"";
    num(out, p.width() - 2 * inset_px);
    out += "\" height=\"";
    num(out, p.height() - 2 * inset_px);
    out += '"';
  };
  out += "<g class=\"inset\">\n<clipPath id=\"" + id + "\">";
  rect(0);
  out += "/></clipPath>\n";
  rect(0);
  colour_attr(out, "fill", palette.background);
  out += "/>\n<g clip-path=\"url(#" + id + ")\">\n";
  emit_items(out, glyphs, inset.content, frame.camera, palette, {});
  // The frame inside the panel by half its line width, as the GL renderer draws it.
  const RoleStyle& axis = palette.style(Role::Axis);
  rect(0.5 * axis.line_px);
  out += " fill=\"none\"";
  colour_attr(out, "stroke", axis.stroke);
  width_attr(out, axis.line_px);
  out += " stroke-linejoin=\"round\"/>\n</g>\n";
  for (const figure::PlacedText& t : frame.texts)
    text_block(out, glyphs, t.text, text_px, t.x, t.y, text_style, palette.background);
  out += "</g>\n";
}

// A field's legend (scene/figure_layout.hpp legend_frames): the panel filled and framed, the
// colour bar as a gradient through the colour map's stops, the ticks and their values, the title.
void emit_legend(std::string& out, std::set<GlyphKey>& glyphs, const SceneField& field, const figure::LegendFrame& frame,
                 std::size_t index, const Palette& palette, float text_px) {
  const RoleStyle& frame_style = palette.style(field.role);
  const RoleStyle& text_style = palette.style(Role::Label);
  auto rect = [&](const figure::PixelBox& b, double inset_px) {
    out += "<rect x=\"";
    num(out, b.x0 + inset_px);
    out += "\" y=\"";
    num(out, b.y0 + inset_px);
    out += "\" width=\"";
    num(out, b.width() - 2 * inset_px);
    out += "\" height=\"";
    num(out, b.height() - 2 * inset_px);
    out += '"';
  };
  const std::string id = "legend-" + std::to_string(index);
  out += "<g class=\"legend\">\n<linearGradient id=\"" + id + "\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">";
  const auto& stops = colour_map_stops(field.colour_map);
  for (std::size_t k = 0; k < stops.size(); ++k) {
    out += "<stop offset=\"";
    num(out, double(k) / double(stops.size() - 1));
    out += '"';
    colour_attr(out, "stop-color", stops[k]);
    out += "/>";
  }
  out += "</linearGradient>\n";
  rect(frame.panel, 0);
  colour_attr(out, "fill", palette.background);
  out += "/>\n";
  rect(frame.panel, 0.5 * frame_style.line_px);
  out += " fill=\"none\"";
  colour_attr(out, "stroke", frame_style.stroke);
  width_attr(out, frame_style.line_px);
  out += "/>\n";
  rect(frame.bar, 0);
  out += " fill=\"url(#" + id + ")\"/>\n";
  out += "<path d=\"";
  for (const figure::LegendTick& t : frame.ticks) {
    out += 'M';
    xy(out, {frame.bar.x1, t.y});
    out += 'H';
    num(out, frame.bar.x1 + figure::kLegendTickPx);
  }
  out += "\" fill=\"none\"";
  colour_attr(out, "stroke", frame_style.stroke);
  width_attr(out, frame_style.line_px);
  out += "/>\n";
  for (const figure::LegendTick& t : frame.ticks)
    text_block(out, glyphs, t.text.text, text_px, t.text.x, t.text.y, text_style, palette.background);
  text_block(out, glyphs, frame.title.text, text_px, frame.title.x, frame.title.y, text_style, palette.background);
  out += "</g>\n";
}

}  // namespace
std::string scene_to_svg(const Scene& scene, const Camera& cam, const Palette& base_palette) {
  // Over a field the element fills are transparent, as in the GL renderer.
  const Palette given_palette = figure::spaced_markers(base_palette, scene.point_spacing, cam.pixels_per_unit);
  const Palette palette = scene.fields.empty() ? given_palette : palette_over_field(given_palette);
  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"" + std::to_string(cam.width) +
         "\" height=\"" + std::to_string(cam.height) + "\" viewBox=\"0 0 " +
         std::to_string(cam.width) + " " + std::to_string(cam.height) + "\">\n";
  if (const std::string& name = scene.title.empty() ? scene.caption : scene.title; !name.empty()) {
    out += "<title>";
    append_xml_escaped(out, name);
    out += "</title>\n";
  }
  out += "<rect width=\"100%\" height=\"100%\"";
  colour_attr(out, "fill", palette.background);
  out += "/>\n";
  const RoleStyle& label_style = palette.style(Role::Label);
  // Text as the renderer draws it: sized by the image (figure_geometry.hpp image_scale).
  const float text_px = figure::text_height(label_style, figure::image_scale(cam.width, cam.height));
  const figure::FigureFrame frame = figure::figure_frame(scene, cam.width, cam.height, text_px, true);
  std::set<GlyphKey> glyphs;
  std::vector<figure::InsetFrame> insets;
  std::vector<figure::PixelBox> obstacles = frame.obstacles();
  for (const SceneInset& inset : scene.insets) {
    insets.push_back(
        figure::inset_frame(inset, frame.picture, cam.width, cam.height, text_px));
    obstacles.push_back(insets.back().panel);
  }
  const std::vector<figure::LegendFrame> legends = figure::legend_frames(scene, frame.picture, text_px);
  for (const figure::LegendFrame& l : legends) obstacles.push_back(l.panel);
  for (const SceneField& f : scene.fields) out += svg_field_image(f, cam);
  emit_items(out, glyphs, scene, cam, palette, obstacles);
  for (const figure::PlacedText& t : frame.title)
    text_block(out, glyphs, t.text, text_px, t.x, t.y, label_style, palette.background);
  for (std::size_t k = 0; k < insets.size(); ++k) emit_inset(out, glyphs, scene.insets[k], insets[k], k, palette, text_px);
  for (std::size_t k = 0; k < legends.size(); ++k) emit_legend(out, glyphs, scene.fields[k], legends[k], k, palette, text_px);
  if (!frame.caption.empty()) {
    // The caption band below the picture, over whatever of the picture reached into it.
    const figure::PixelBox& b = frame.band;
    out += "<g class=\"caption\">\n<rect x=\"0\" y=\"";
    num(out, b.y0);
    out += "\" width=\"" + std::to_string(cam.width) + "\" height=\"";
    num(out, b.height());
    out += '"';
    colour_attr(out, "fill", palette.background);
    out += "/>\n";
    RoleStyle caption_style = label_style;
    caption_style.point_px = figure::kCaptionTextPx;
    for (const figure::PlacedText& t : frame.caption)
      text_block(out, glyphs, t.text, figure::kCaptionTextPx, t.x, t.y, caption_style, palette.background);
    out += "</g>\n";
  }
  glyph_defs(out, glyphs);
  out += "</svg>\n";
  return out;
}

}  // namespace hymesh
