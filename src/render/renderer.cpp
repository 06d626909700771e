// The GL 3.3 core Scene renderer's drawing (see renderer.hpp; its GL set-up is gl_setup.cpp). The
// CPU side maps world to pixels in double, culls what lies outside the viewport (segments are
// clipped, so a line whose ends are far off-screen keeps exact float pixel coordinates), and
// fills one buffer per layer, or keeps the fills in world coordinates and finds by hashing
// which chunks of them changed; the GPU side is four programs: "fill" (triangles with barycentric
// edges), "sdf" (instanced capsules, circles, markers, arrows), "text" (glyph quads textured from
// the glyph atlas) and "field" (the colour-mapped density).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include "render/renderer.hpp"
#include "scene/curve_flattening.hpp"
#include "scene/field.hpp"
#include "scene/figure_geometry.hpp"
#include "scene/figure_layout.hpp"
#include "scene/label_layout.hpp"
#include "scene/text.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <functional>
#include <optional>
#include <stdexcept>
#include <utility>

namespace hymesh::render {

namespace {

// Flags of fill vertices (packed << 8).
constexpr std::uint32_t kHideEdge1 = 2, kHideEdge2 = 4;
// Flags of text vertices (packed << 8): a halo quad (else a glyph quad).
constexpr std::uint32_t kHalo = 1;
// Kinds of shape instances (packed << 8).
constexpr std::uint32_t kCapsule = 0, kCircle = 1, kMarker = 2, kArrow = 3;
using figure::kCullPadPx;
using figure::PixelBox;

// Items per chunk of a fill layer held in world coordinates: the unit of change detection and
// upload (a step that changes one triangle of a million uploads 16384 x 3 vertices, 590 kB).
constexpr std::size_t kChunkItems = 16384;
// A fill layer is held in world coordinates while its extent from its origin, and the origin from
// the camera centre, stay within this many pixels: float then places every vertex within
// 2 x 16384 x 2^-24 = 0.002 pixels of where double does. Beyond (deep zooms) it is drawn in pixels.
constexpr double kWorldLimitPx = 16384;

std::uint32_t pack(Role r, std::uint32_t high) {
  return static_cast<std::uint32_t>(r) | (high << 8);
}

// World -> pixel in double, relative to the camera centre.
struct PixelMap {
  explicit PixelMap(const Camera& c)
      : cx(c.center.x), cy(c.center.y), ppu(c.pixels_per_unit), half_w(0.5 * c.width),
        half_h(0.5 * c.height), w(c.width), h(c.height) {}
  Vec2 operator()(Vec2 p) const { return {(p.x - cx) * ppu + half_w, half_h - (p.y - cy) * ppu}; }
  bool outside(const Vec2* px, int n, double pad) const {
    bool left = true, right = true, top = true, bottom = true;
    for (int i = 0; i < n; ++i) {
      left = left && px[i].x < -pad;
      right = right && px[i].x > w + pad;
      top = top && px[i].y < -pad;
      bottom = bottom && px[i].y > h + pad;
    }
    return left || right || top || bottom;
  }
  double cx, cy, ppu, half_w, half_h, w, h;
};

// Liang-Barsky clipping of a pixel-space segment to the padded viewport; false if nothing is left.
bool clip_segment(Vec2& a, Vec2& b, const PixelMap& map, double pad) {
  const double lo_x = -pad, hi_x = map.w + pad, lo_y = -pad, hi_y = map.h + pad;
  const Vec2 d = b - a;
  double t0 = 0, t1 = 1;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x - lo_x, hi_x - a.x, a.y - lo_y, hi_y - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
    } else {
      const double t = q[i] / p[i];
      if (p[i] < 0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
    }
  }
  if (t0 > t1) return false;
  const Vec2 start = a;
  if (t0 > 0) a = start + t0 * d;
  if (t1 < 1) b = start + t1 * d;
  return true;
}

void push_fill_triangle(std::vector<Renderer::FillVertex>& out, Vec2 a, Vec2 b, Vec2 c,
                        std::uint32_t packed) {
  out.push_back({static_cast<float>(a.x), static_cast<float>(a.y), packed});
  out.push_back({static_cast<float>(b.x), static_cast<float>(b.y), packed});
  out.push_back({static_cast<float>(c.x), static_cast<float>(c.y), packed});
}

void push_shape(std::vector<Renderer::ShapeInstance>& out, Vec2 a, Vec2 b, double radius,
                std::uint32_t packed) {
  out.push_back({static_cast<float>(a.x), static_cast<float>(a.y), static_cast<float>(b.x),
                 static_cast<float>(b.y), static_cast<float>(radius), packed});
}

// The glyph quads of one text whose top-left corner is at the whole pixel (x, y): first the
// halos of all its glyphs (background colour), then the glyphs, so a text's halo never covers
// its own glyphs. False when the atlas is full.
bool push_text(std::vector<Renderer::TextVertex>& out, GlyphAtlas& atlas, const TextLayout& layout,
               float x, float y, Role role) {
  const std::size_t first = out.size();
  for (const TextGlyph& g : layout.glyphs) {
    const std::optional<GlyphAtlas::Entry> e = atlas.find_or_add(g.glyph, g.size_px);
    if (!e) return false;
    const float x0 = x + g.x + static_cast<float>(e->x0), y0 = y + g.y + static_cast<float>(e->y0);
    const float x1 = x0 + static_cast<float>(e->w), y1 = y0 + static_cast<float>(e->h);
    const float u0 = static_cast<float>(e->u), v0 = static_cast<float>(e->v);
    const float u1 = u0 + static_cast<float>(e->w), v1 = v0 + static_cast<float>(e->h);
    const std::uint32_t packed = pack(role, kHalo);
    for (const Renderer::TextVertex& v : {Renderer::TextVertex{x0, y0, u0, v0, packed}, {x1, y0, u1, v0, packed},
                                          {x1, y1, u1, v1, packed}, {x0, y0, u0, v0, packed},
                                          {x1, y1, u1, v1, packed}, {x0, y1, u0, v1, packed}})
      out.push_back(v);
  }
  const std::size_t halos = out.size();
  for (std::size_t k = first; k < halos; ++k) {
    Renderer::TextVertex v = out[k];
    v.packed = pack(role, 0);
    out.push_back(v);
  }
  return true;
}

// The hash of a chunk of items, of their coordinates' bits and roles (and the chunk's length).
inline std::uint64_t mix(std::uint64_t h, std::uint64_t w) {
  h ^= w * 0x9E3779B97F4A7C15ull;
  h = (h << 27 | h >> 37) * 0xBF58476D1CE4E5B9ull;
  return h;
}
inline std::uint64_t bits(double d) {
  std::uint64_t u;
  std::memcpy(&u, &d, sizeof u);
  return u;
}
template <std::size_t N>
std::uint64_t hash_item(std::uint64_t h, const std::array<Vec2, N>& v, Role role) {
  for (const Vec2& p : v) h = mix(mix(h, bits(p.x)), bits(p.y));
  return mix(h, static_cast<std::uint64_t>(role));
}

// The two triangles of a quad (its corners a, b, c, d in order) that split it along the diagonal
// separating the other two corners (right for non-convex quads too); that diagonal hidden: the
// edge opposite corner 1 of the first triangle and opposite corner 2 of the second. The split is
// the same for any uniform scale of the corners, flipped or not.
template <class Push>
void split_quad(const Vec2 (&px)[4], std::uint32_t role, Push push) {
  const Vec2 d02 = px[2] - px[0];
  const bool use02 = cross(d02, px[1] - px[0]) * cross(d02, px[3] - px[0]) < 0;
  const int s = use02 ? 0 : 1;
  const Vec2 a = px[s], b = px[s + 1], c = px[s + 2], d = px[(s + 3) % 4];
  push(a, b, c, role | (kHideEdge1 << 8));
  push(a, c, d, role | (kHideEdge2 << 8));
}

}  // namespace

Renderer::Renderer() : programs_(gl::create_programs()) { atlas_texture_ = gl::create_atlas_texture(); }

Renderer::~Renderer() {
  glDeleteTextures(1, &atlas_texture_);
  for (std::unique_ptr<Pass>& p : passes_) {
    for (gl::VertexArray* va : {&p->field.va, &p->triangles.va, &p->quads.va, &p->circles.va, &p->segments.va,
                                &p->arrows.va, &p->points.va, &p->top_segments.va, &p->text.va})
      gl::destroy(*va);
  }
  gl::delete_programs(programs_);
}

template <class T>
void Renderer::sync(Layer<T>& layer) {
  const std::size_t bytes = layer.data.size() * sizeof(T);
  if (!layer.held_valid || layer.data.size() != layer.held.size() ||
      (bytes && std::memcmp(layer.data.data(), layer.held.data(), bytes) != 0)) {
    if (bytes) {
      gl::upload(layer.va, layer.data.data(), bytes);
      ++stats_.uploads;
      stats_.uploaded_bytes += bytes;
    }
    layer.held.swap(layer.data);
    layer.held_valid = true;
  }
  layer.drawn = layer.held.size();
}

void Renderer::sync_fill(FillLayer& layer) {
  if (!layer.world) {
    sync(layer);
    return;
  }
  const std::size_t bytes = layer.data.size() * sizeof(FillVertex);
  if (gl::reserve(layer.va, bytes)) layer.whole = true;
  if (layer.whole) {
    if (bytes) {
      gl::upload_range(layer.va, 0, layer.data.data(), bytes);
      ++stats_.uploads;
      stats_.uploaded_bytes += bytes;
    }
  } else {
    for (const auto& [first, count] : layer.dirty) {
      gl::upload_range(layer.va, first * sizeof(FillVertex), layer.data.data() + first, count * sizeof(FillVertex));
      ++stats_.uploads;
      stats_.uploaded_bytes += count * sizeof(FillVertex);
    }
  }
  layer.dirty.clear();
  layer.whole = false;
  layer.drawn = layer.data.size();
}

void Renderer::draw_fill(FillLayer& layer) {
  sync_fill(layer);
  if (layer.drawn == 0) return;
  glUseProgram(programs_.fill);
  glUniform2f(programs_.fill_scale, layer.scale[0], layer.scale[1]);
  glUniform2f(programs_.fill_offset, layer.offset[0], layer.offset[1]);
  glBindVertexArray(layer.va.vao);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(layer.drawn));
  stats_.triangles += layer.drawn / 3;
  ++stats_.draw_calls;
}

void Renderer::draw_field() {
  auto& layer = pass().field;
  sync(layer);
  if (layer.drawn == 0) return;
  glUseProgram(programs_.field);
  glBindVertexArray(layer.va.vao);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(layer.drawn));
  ++stats_.draw_calls;
}

void Renderer::draw_shapes(ShapeLayer& layer) {
  sync(layer);
  if (layer.drawn == 0) return;
  glUseProgram(programs_.sdf);
  glBindVertexArray(layer.va.vao);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(layer.drawn));
  stats_.instances += layer.drawn;
  ++stats_.draw_calls;
}

void Renderer::draw_text() {
  auto& layer = pass().text;
  sync(layer);
  if (layer.drawn == 0) return;
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, atlas_texture_);
  if (atlas_.changed() || atlas_texture_height_ != atlas_.height()) {
    gl::upload_atlas(GlyphAtlas::kWidth, atlas_.height(), atlas_.pixels().data());
    ++stats_.uploads;
    stats_.uploaded_bytes += atlas_.pixels().size();
    atlas_texture_height_ = atlas_.height();
    atlas_.mark_uploaded();
  }
  glUseProgram(programs_.text);
  glUniform1i(glGetUniformLocation(programs_.text, "u_atlas"), 0);
  glUniform2f(glGetUniformLocation(programs_.text, "u_atlas_size"), static_cast<float>(GlyphAtlas::kWidth),
              static_cast<float>(atlas_.height()));
  glBindVertexArray(layer.va.vao);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(layer.drawn));
  glBindTexture(GL_TEXTURE_2D, 0);
  stats_.glyphs += layer.drawn / 12;
  ++stats_.draw_calls;
}

void Renderer::clear_layers() {
  Pass& p = pass();
  p.field.data.clear();
  for (ShapeLayer* l : {&p.circles, &p.segments, &p.arrows, &p.points, &p.top_segments}) l->data.clear();
  p.text.data.clear();
  text_fits_ = true;
}

void Renderer::add_text(const std::string& text, float size_px, double x, double y, Role role) {
  if (text_fits_ && !push_text(pass().text.data, atlas_, layout_text(text, size_px), static_cast<float>(x),
                               static_cast<float>(y), role))
    text_fits_ = false;
}

// emit(item, map, push) pushes the item's triangles through push(a, b, c, packed), in pixels
// (map: world to pixels) or world coordinates relative to the origin (map: p - origin).
template <class Item, class Emit>
void Renderer::collect_fill(FillLayer& layer, const std::vector<Item>& items, const Camera& camera, Emit emit) {
  constexpr std::size_t kVerts = std::tuple_size_v<decltype(Item::v)> == 3 ? 3 : 6;
  // One pass over the items: the chunks' hashes and the box of all corners.
  const std::size_t n = items.size(), chunks = (n + kChunkItems - 1) / kChunkItems;
  std::vector<std::uint64_t> hashes(chunks);
  BBox box;
  for (std::size_t c = 0; c < chunks; ++c) {
    const std::size_t end = std::min(n, (c + 1) * kChunkItems);
    std::uint64_t h = end - c * kChunkItems;
    double lo_x = HUGE_VAL, lo_y = HUGE_VAL, hi_x = -HUGE_VAL, hi_y = -HUGE_VAL;
    for (std::size_t i = c * kChunkItems; i < end; ++i) {
      h = hash_item(h, items[i].v, items[i].role);
      for (const Vec2& p : items[i].v) {
        lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x);
        lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
      }
    }
    hashes[c] = h;
    box.add({lo_x, lo_y}), box.add({hi_x, hi_y});
  }
  const double ppu = camera.pixels_per_unit;
  auto fits = [&](Vec2 origin) {
    if (box.empty()) return true;
    const double extent = std::max({std::abs(box.lo.x - origin.x), std::abs(box.hi.x - origin.x),
                                    std::abs(box.lo.y - origin.y), std::abs(box.hi.y - origin.y)});
    const double offset = std::max(std::abs(origin.x - camera.center.x), std::abs(origin.y - camera.center.y));
    return std::isfinite(extent) && extent * ppu < kWorldLimitPx && offset * ppu + camera.width + camera.height < kWorldLimitPx;
  };
  // The origin is a function of the box alone (its centre rounded to a power of two near its
  // size), not of earlier frames: the same Scene and camera draw the same pixels whatever was
  // drawn before, and a step that changes the box a little keeps the origin and the buffer.
  Vec2 origin = box.empty() ? Vec2{0, 0} : box.center();
  const double span = std::max(box.size().x, box.size().y);
  if (span > 0 && std::isfinite(span)) {
    const double q = std::exp2(std::floor(std::log2(span)));
    origin = {std::round(origin.x / q) * q, std::round(origin.y / q) * q};
  }
  if (!fits(origin)) {
    // Pixels, culled, as every other layer.
    layer.world = false;
    layer.chunk_hash.clear();
    layer.scale[0] = layer.scale[1] = 1;
    layer.offset[0] = layer.offset[1] = 0;
    layer.data.clear();
    layer.data.reserve(kVerts * n);
    const PixelMap map(camera);
    auto push = [&](Vec2 a, Vec2 b, Vec2 c, std::uint32_t packed) { push_fill_triangle(layer.data, a, b, c, packed); };
    for (const Item& item : items) emit(item, [&](Vec2 p) { return map(p); }, push, &map);
    return;
  }
  const bool fresh = !layer.world || layer.origin != origin;
  if (fresh) {
    layer.world = true;
    layer.origin = origin;
    layer.chunk_hash.clear();
    layer.held_valid = false;  // the pixel copy no longer is what the buffer holds
    std::vector<FillVertex>().swap(layer.held);
    layer.whole = true;
  }
  layer.scale[0] = static_cast<float>(ppu);
  layer.scale[1] = static_cast<float>(-ppu);
  layer.offset[0] = static_cast<float>((origin.x - camera.center.x) * ppu + 0.5 * camera.width);
  layer.offset[1] = static_cast<float>(0.5 * camera.height - (origin.y - camera.center.y) * ppu);
  layer.data.resize(kVerts * n);
  for (std::size_t c = 0; c < chunks; ++c) {
    if (!fresh && c < layer.chunk_hash.size() && layer.chunk_hash[c] == hashes[c]) continue;
    const std::size_t first = c * kChunkItems, end = std::min(n, first + kChunkItems);
    FillVertex* out = layer.data.data() + kVerts * first;
    auto push = [&](Vec2 a, Vec2 b, Vec2 c3, std::uint32_t packed) {
      for (Vec2 p : {a, b, c3}) *out++ = {static_cast<float>(p.x), static_cast<float>(p.y), packed};
    };
    for (std::size_t i = first; i < end; ++i) emit(items[i], [&](Vec2 p) { return p - origin; }, push, nullptr);
    if (!fresh) {
      if (!layer.dirty.empty() && layer.dirty.back().first + layer.dirty.back().second == kVerts * first)
        layer.dirty.back().second += kVerts * (end - first);
      else
        layer.dirty.push_back({kVerts * first, kVerts * (end - first)});
    }
  }
  layer.chunk_hash = std::move(hashes);
  layer.items = n;
}

void Renderer::collect(const Scene& scene, const Camera& camera, const Palette& palette,
                       const std::vector<PixelBox>& obstacles) {
  const PixelMap map(camera);
  for (const SceneField& f : scene.fields) {
    for (const auto& t : f.triangles) {
      const Vec2 px[3] = {map(f.points[t[0]]), map(f.points[t[1]]), map(f.points[t[2]])};
      if (map.outside(px, 3, kCullPadPx)) continue;
      for (int k = 0; k < 3; ++k)
        pass().field.data.push_back({static_cast<float>(px[k].x), static_cast<float>(px[k].y),
                                     static_cast<float>(field_parameter(f, f.values[t[size_t(k)]]))});
    }
  }
  // to(p): p in the layer's coordinates; cull: the pixel map when culling (pixel coordinates).
  collect_fill(pass().triangles, scene.triangles, camera, [](const SceneTriangle& t, auto to, auto push, const PixelMap* cull) {
    const Vec2 px[3] = {to(t.v[0]), to(t.v[1]), to(t.v[2])};
    if (cull && cull->outside(px, 3, kCullPadPx)) return;
    push(px[0], px[1], px[2], pack(t.role, 0));
  });
  collect_fill(pass().quads, scene.quads, camera, [](const SceneQuad& q, auto to, auto push, const PixelMap* cull) {
    const Vec2 px[4] = {to(q.v[0]), to(q.v[1]), to(q.v[2]), to(q.v[3])};
    if (cull && cull->outside(px, 4, kCullPadPx)) return;
    split_quad(px, pack(q.role, 0), push);
  });

  const double viewport_diag = std::hypot(map.w, map.h);
  for (const SceneCircle& c : scene.circles) {
    const Vec2 center = map(c.center);
    const double r = c.radius * map.ppu;
    const double dx = std::max({-kCullPadPx - center.x, 0.0, center.x - map.w - kCullPadPx});
    const double dy = std::max({-kCullPadPx - center.y, 0.0, center.y - map.h - kCullPadPx});
    if (std::hypot(dx, dy) > r) continue;  // entirely outside
    const bool no_fill = palette.style(c.role).fill.a <= 0;
    const double farthest = std::hypot(std::max(center.x, map.w - center.x),
                                       std::max(center.y, map.h - center.y));
    if (no_fill && r > farthest + kCullPadPx && r > viewport_diag) continue;  // ring is off-screen
    push_shape(pass().circles.data, center, center, r, pack(c.role, kCircle));
  }
  std::vector<Vec2> curve_px;
  for (const SceneCurve& c : scene.curves) {
    curve_px = flatten_for_camera(c.curve, camera, kCurveTolerancePx, kCullPadPx);
    for (std::size_t i = 1; i < curve_px.size(); ++i) {
      Vec2 a = curve_px[i - 1], b = curve_px[i];
      if (!clip_segment(a, b, map, kCullPadPx)) continue;
      push_shape(pass().segments.data, a, b, 0, pack(c.role, kCapsule));
    }
  }
  for (const SceneSegment& s : scene.segments) {
    Vec2 a = map(s.a), b = map(s.b);
    if (!clip_segment(a, b, map, kCullPadPx)) continue;
    push_shape((figure::drawn_over_points(s.role) ? pass().top_segments : pass().segments).data, a, b, 0, pack(s.role, kCapsule));
  }
  for (const SceneArrow& ar : scene.arrows) {
    const Vec2 px[2] = {map(ar.from), map(ar.to)};
    if (map.outside(px, 2, kCullPadPx)) continue;
    push_shape(pass().arrows.data, px[0], px[1], 0, pack(ar.role, kArrow));
  }
  for (const ScenePoint& p : scene.points) {
    const Vec2 px = map(p.p);
    if (map.outside(&px, 1, kCullPadPx)) continue;
    push_shape(pass().points.data, px, px, 0, pack(p.role, kMarker));
  }
  // Labels where the placement pass puts them (scene/label_layout.hpp): at their anchors, or
  // moved with a leader, or dropped; on whole pixels so the glyphs stay crisp. Text size follows
  // the image's size (figure::image_scale), as in the SVG writer.
  const float scale = figure::image_scale(camera.width, camera.height);
  const figure::LabelLayout placed = figure::layout_labels(scene.labels, camera, palette, obstacles);
  for (const figure::PlacedLabel& l : placed.placed) {
    const Role role = scene.labels[l.index].role;
    if (l.moved) push_shape(pass().segments.data, l.anchor, l.leader_end, 0, pack(role, kCapsule));
    add_text(scene.labels[l.index].text, figure::text_height(palette.style(role), scale), l.x, l.y, role);
  }
  stats_.labels_moved += placed.moved;
  stats_.labels_dropped += placed.dropped;
}

void Renderer::submit() {
  Pass& p = pass();
  draw_field();
  draw_fill(p.triangles);
  draw_fill(p.quads);
  draw_shapes(p.circles);
  draw_shapes(p.segments);
  draw_shapes(p.arrows);
  draw_shapes(p.points);
  draw_shapes(p.top_segments);
  draw_text();
}

void Renderer::collect_pass(const std::function<void()>& fill) {
  current_ = next_pass_++;
  if (current_ == passes_.size()) {
    auto p = std::make_unique<Pass>();
    gl::create(p->field.va, gl::Layout::Field);
    for (gl::VertexArray* va : {&p->triangles.va, &p->quads.va}) gl::create(*va, gl::Layout::Fill);
    for (gl::VertexArray* va : {&p->circles.va, &p->segments.va, &p->arrows.va, &p->points.va, &p->top_segments.va})
      gl::create(*va, gl::Layout::Shape);
    gl::create(p->text.va, gl::Layout::Text);
    passes_.push_back(std::move(p));
  }
  clear_layers();
  fill();
  if (text_fits_) return;
  // A pass whose glyphs do not fit the atlas beside those of earlier passes starts it afresh
  // (what GL drew before keeps the atlas it was drawn with).
  atlas_.clear();
  const DrawStats kept = stats_;
  clear_layers();
  fill();
  stats_ = kept;
  if (!text_fits_) throw std::runtime_error("the glyphs of the scene's text do not fit the glyph atlas");
}

void Renderer::clear_box(const PixelBox& box, const Camera& camera, const Palette& palette) {
  // GL's scissor box counts rows from the bottom.
  const GLint x0 = static_cast<GLint>(std::floor(box.x0)), x1 = static_cast<GLint>(std::ceil(box.x1));
  const GLint y0 = static_cast<GLint>(std::floor(box.y0)), y1 = static_cast<GLint>(std::ceil(box.y1));
  glEnable(GL_SCISSOR_TEST);
  glScissor(x0, camera.height - y1, x1 - x0, y1 - y0);
  const Rgba& bg = palette.background;
  glClearColor(bg.r, bg.g, bg.b, bg.a);
  glClear(GL_COLOR_BUFFER_BIT);
}

void Renderer::draw_inset(const SceneInset& inset, const figure::InsetFrame& frame, const Camera& camera,
                          const Palette& palette, float text_px) {
  const PixelBox& p = frame.panel;
  collect_pass([&] {
    collect(inset.content, frame.camera, palette, {});
    // The frame inside the panel by half its line width, so the clipping keeps all of it.
    const double half = 0.5 * palette.style(Role::Axis).line_px;
    const Vec2 corners[4] = {{p.x0 + half, p.y0 + half}, {p.x1 - half, p.y0 + half}, {p.x1 - half, p.y1 - half},
                             {p.x0 + half, p.y1 - half}};
    for (int k = 0; k < 4; ++k)
      push_shape(pass().segments.data, corners[k], corners[(k + 1) % 4], 0, pack(Role::Axis, kCapsule));
    for (const figure::PlacedText& t : frame.texts) add_text(t.text, text_px, t.x, t.y, Role::Label);
  });
  // The panel cleared to the background, and everything drawn in it clipped to it.
  clear_box(p, camera, palette);
  submit();
  glDisable(GL_SCISSOR_TEST);
}

void Renderer::draw_legend(const SceneField& field, const figure::LegendFrame& frame, const Camera& camera,
                           const Palette& palette, float text_px) {
  const PixelBox& p = frame.panel;
  collect_pass([&] {
    // The bar: strips whose ends carry t, so the shader interpolates the map as on the field.
    const PixelBox& b = frame.bar;
    constexpr int kStrips = 4 * (kColourMapStops - 1);
    for (int k = 0; k < kStrips; ++k) {
      const float t0 = float(k) / kStrips, t1 = float(k + 1) / kStrips;
      const auto y0 = static_cast<float>(b.y1 - t0 * b.height()), y1 = static_cast<float>(b.y1 - t1 * b.height());
      const auto x0 = static_cast<float>(b.x0), x1 = static_cast<float>(b.x1);
      for (const FieldVertex& v : {FieldVertex{x0, y0, t0}, {x1, y0, t0}, {x1, y1, t1}, {x0, y0, t0}, {x1, y1, t1},
                                   {x0, y1, t1}})
        pass().field.data.push_back(v);
    }
    const double half = 0.5 * palette.style(field.role).line_px;
    const Vec2 corners[4] = {{p.x0 + half, p.y0 + half}, {p.x1 - half, p.y0 + half}, {p.x1 - half, p.y1 - half},
                             {p.x0 + half, p.y1 - half}};
    for (int k = 0; k < 4; ++k)
      push_shape(pass().segments.data, corners[k], corners[(k + 1) % 4], 0, pack(field.role, kCapsule));
    for (const figure::LegendTick& t : frame.ticks) {
      push_shape(pass().segments.data, {b.x1, t.y}, {b.x1 + figure::kLegendTickPx, t.y}, 0, pack(field.role, kCapsule));
      add_text(t.text.text, text_px, t.text.x, t.text.y, Role::Label);
    }
    add_text(frame.title.text, text_px, frame.title.x, frame.title.y, Role::Label);
  });
  clear_box(p, camera, palette);
  submit();
  glDisable(GL_SCISSOR_TEST);
}

void Renderer::draw(const Scene& scene, const Camera& camera, const Palette& base_palette) {
  stats_ = {};
  next_pass_ = 0;
  const Palette spaced = figure::spaced_markers(base_palette, scene.point_spacing, camera.pixels_per_unit);
  // Over a field the element fills are transparent, so its colours show between the edges.
  const Palette palette = scene.fields.empty() ? spaced : palette_over_field(spaced);
  const float text_px = figure::text_height(palette.style(Role::Label), figure::image_scale(camera.width, camera.height));
  const figure::FigureFrame frame =
      figure::figure_frame(scene, camera.width, camera.height, text_px, options_.draw_title);
  std::vector<figure::InsetFrame> insets;
  std::vector<PixelBox> obstacles = frame.obstacles();
  for (const SceneInset& inset : scene.insets) {
    insets.push_back(figure::inset_frame(inset, frame.picture, camera.width, camera.height, text_px));
    obstacles.push_back(insets.back().panel);
  }
  const std::vector<figure::LegendFrame> legends = figure::legend_frames(scene, frame.picture, text_px);
  for (const figure::LegendFrame& l : legends) obstacles.push_back(l.panel);
  collect_pass([&] {
    collect(scene, camera, palette, obstacles);
    for (const figure::PlacedText& t : frame.title) add_text(t.text, text_px, t.x, t.y, Role::Label);
  });

  glViewport(0, 0, camera.width, camera.height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  if (options_.clear) {
    const Rgba& bg = palette.background;
    glClearColor(bg.r, bg.g, bg.b, bg.a);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  gl::set_palette_uniforms(programs_, palette, camera.width, camera.height);
  submit();
  for (std::size_t k = 0; k < insets.size(); ++k) draw_inset(scene.insets[k], insets[k], camera, palette, text_px);
  for (std::size_t k = 0; k < legends.size(); ++k) draw_legend(scene.fields[k], legends[k], camera, palette, text_px);
  if (!frame.caption.empty()) {
    // The caption band below the picture: whatever of the picture reached into it is cleared.
    collect_pass([&] {
      for (const figure::PlacedText& t : frame.caption) add_text(t.text, figure::kCaptionTextPx, t.x, t.y, Role::Label);
    });
    clear_box(frame.band, camera, palette);
    submit();
    glDisable(GL_SCISSOR_TEST);
  }
  glBindVertexArray(0);
  glUseProgram(0);
  gl::check_error("while drawing the scene");
}

}  // namespace hymesh::render
