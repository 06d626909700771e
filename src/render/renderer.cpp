// The GL 3.3 core Scene renderer (see renderer.hpp). The CPU side maps world to pixels in double,
// culls what lies outside the viewport (segments are clipped, so a line whose ends are far
// off-screen keeps exact float pixel coordinates), and fills one buffer per layer; the GPU side
// is three programs: "fill" (triangles with barycentric edges), "sdf" (instanced capsules,
// circles, markers, arrows) and "text" (glyph quads textured from the glyph atlas).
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
#include <cstdio>
#include <functional>
#include <optional>
#include <stdexcept>
#include <utility>

namespace hymesh::render {

extern const std::pair<std::string_view, std::string_view> kEmbeddedShaders[];
extern const int kEmbeddedShaderCount;

std::string_view embedded_shader(std::string_view file_name) {
  for (int i = 0; i < kEmbeddedShaderCount; ++i)
    if (kEmbeddedShaders[i].first == file_name) return kEmbeddedShaders[i].second;
  throw std::runtime_error("shader '" + std::string(file_name) +
                           "' is not embedded (is it in shaders/ and was cmake re-run?)");
}

namespace {

constexpr int kRoleCount = static_cast<int>(Role::Count);

// Flags of fill vertices (packed << 8).
constexpr std::uint32_t kHideEdge1 = 2, kHideEdge2 = 4;
// Flags of text vertices (packed << 8): a halo quad (else a glyph quad).
constexpr std::uint32_t kHalo = 1;
// Kinds of shape instances (packed << 8).
constexpr std::uint32_t kCapsule = 0, kCircle = 1, kMarker = 2, kArrow = 3;
using figure::kCullPadPx;
using figure::PixelBox;

std::uint32_t pack(Role r, std::uint32_t high) {
  return static_cast<std::uint32_t>(r) | (high << 8);
}

// Inserts "#define ROLE_COUNT" after the #version line, keeping the line numbers of the log.
std::string with_defines(std::string_view source) {
  const std::size_t version = source.find("#version");
  if (version == std::string_view::npos) throw std::runtime_error("shader has no #version line");
  const std::size_t eol = source.find('\n', version);
  const std::size_t split = eol == std::string_view::npos ? source.size() : eol + 1;
  const long line_after =
      1 + std::count(source.begin(), source.begin() + static_cast<std::ptrdiff_t>(split), '\n');
#ifdef __EMSCRIPTEN__
  // WebGL2 takes GLSL ES 3.00: the same source with its version line swapped for one on the
  // first line (WebGL allows nothing before it, not even comments) and default precisions (the
  // browser build, cmake/web.cmake).
  std::string out = "#version 300 es\nprecision highp float;\nprecision highp int;\nprecision highp sampler2D;\n";
  out += source.substr(0, version);
#else
  std::string out(source.substr(0, split));
#endif
  out += "#define ROLE_COUNT " + std::to_string(kRoleCount) + "\n";
  out += "#define COLOUR_MAP_SIZE " + std::to_string(kColourMapStops) + "\n";
  // The figure geometry the SVG writer shares (scene/figure_geometry.hpp).
  auto real = [](double v) { return std::to_string(v); };
  out += "#define ARROW_HEAD_PER_LINE " + real(figure::kArrowHeadPerLine) + "\n";
  out += "#define ARROW_HEAD_BASE_PX " + real(figure::kArrowHeadBasePx) + "\n";
  out += "#define ARROW_HALF_WIDTH " + real(figure::kArrowHalfWidth) + "\n";
  out += "#define ARROW_SHAFT_END " + real(figure::kArrowShaftEnd) + "\n";
  out += "#define SQUARE_HALF_SIDE " + real(figure::kSquareHalfSide) + "\n";
  out += "#define CROSS_ARM " + real(figure::kCrossArm) + "\n";
  out += "#line " + std::to_string(line_after) + "\n";
  out += source.substr(split);
  return out;
}

GLuint compile_shader(GLenum type, std::string_view file_name) {
  const std::string source = with_defines(embedded_shader(file_name));
  const GLuint shader = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    throw std::runtime_error("shader " + std::string(file_name) + " failed to compile: " + log);
  }
  return shader;
}

GLuint link_program(std::string_view vert, std::string_view frag) {
  const GLuint vs = compile_shader(GL_VERTEX_SHADER, vert);
  GLuint fs = 0;
  try {
    fs = compile_shader(GL_FRAGMENT_SHADER, frag);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    glDeleteProgram(program);
    throw std::runtime_error("shader program " + std::string(vert) + " + " + std::string(frag) +
                             " failed to link: " + log);
  }
  return program;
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

// Reallocates the bound buffer only when it must grow: a fresh 36 MB store every frame for a
// million triangles costs more in page faults than the copy itself.
template <class T>
void upload(const std::vector<T>& data, std::size_t& capacity) {
  const std::size_t bytes = data.size() * sizeof(T);
  if (bytes > capacity) {
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data.data(), GL_DYNAMIC_DRAW);
    capacity = bytes;
  } else {
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), data.data());
  }
}

void setup_fill_vao(unsigned& vao, unsigned& vbo) {
  glGenVertexArrays(1, &vao);
  glGenBuffers(1, &vbo);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  const auto stride = static_cast<GLsizei>(sizeof(Renderer::FillVertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(Renderer::FillVertex, x)));
  glEnableVertexAttribArray(1);
  glVertexAttribIPointer(1, 1, GL_UNSIGNED_INT, stride,
                         reinterpret_cast<const void*>(offsetof(Renderer::FillVertex, packed)));
  glBindVertexArray(0);
}

void setup_shape_vao(unsigned& vao, unsigned& vbo) {
  glGenVertexArrays(1, &vao);
  glGenBuffers(1, &vbo);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  const auto stride = static_cast<GLsizei>(sizeof(Renderer::ShapeInstance));
  using SI = Renderer::ShapeInstance;
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(SI, x0)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(SI, x1)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(SI, radius)));
  glEnableVertexAttribArray(3);
  glVertexAttribIPointer(3, 1, GL_UNSIGNED_INT, stride,
                         reinterpret_cast<const void*>(offsetof(SI, packed)));
  for (GLuint i = 0; i < 4; ++i) glVertexAttribDivisor(i, 1);
  glBindVertexArray(0);
}

void setup_field_vao(unsigned& vao, unsigned& vbo) {
  glGenVertexArrays(1, &vao);
  glGenBuffers(1, &vbo);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  using FV = Renderer::FieldVertex;
  const auto stride = static_cast<GLsizei>(sizeof(FV));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(FV, x)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(FV, t)));
  glBindVertexArray(0);
}

void setup_text_vao(unsigned& vao, unsigned& vbo) {
  glGenVertexArrays(1, &vao);
  glGenBuffers(1, &vbo);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  using TV = Renderer::TextVertex;
  const auto stride = static_cast<GLsizei>(sizeof(TV));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(TV, x)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(TV, u)));
  glEnableVertexAttribArray(2);
  glVertexAttribIPointer(2, 1, GL_UNSIGNED_INT, stride, reinterpret_cast<const void*>(offsetof(TV, packed)));
  glBindVertexArray(0);
}

}  // namespace

Renderer::Renderer() {
  fill_program_ = link_program("fill.vert", "fill.frag");
  try {
    sdf_program_ = link_program("sdf.vert", "sdf.frag");
    text_program_ = link_program("text.vert", "text.frag");
    field_program_ = link_program("field.vert", "field.frag");
  } catch (...) {
    glDeleteProgram(fill_program_);
    if (sdf_program_) glDeleteProgram(sdf_program_);
    if (text_program_) glDeleteProgram(text_program_);
    throw;
  }
  setup_field_vao(field_.vao, field_.vbo);
  for (FillLayer* l : {&triangles_, &quads_}) setup_fill_vao(l->vao, l->vbo);
  for (ShapeLayer* l : {&circles_, &segments_, &arrows_, &points_, &top_segments_}) setup_shape_vao(l->vao, l->vbo);
  setup_text_vao(text_.vao, text_.vbo);
  glGenTextures(1, &atlas_texture_);
  glBindTexture(GL_TEXTURE_2D, atlas_texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
}

Renderer::~Renderer() {
  glDeleteTextures(1, &atlas_texture_);
  glDeleteBuffers(1, &text_.vbo);
  glDeleteVertexArrays(1, &text_.vao);
  glDeleteProgram(text_program_);
  glDeleteBuffers(1, &field_.vbo);
  glDeleteVertexArrays(1, &field_.vao);
  glDeleteProgram(field_program_);
  for (FillLayer* l : {&triangles_, &quads_}) {
    glDeleteBuffers(1, &l->vbo);
    glDeleteVertexArrays(1, &l->vao);
  }
  for (ShapeLayer* l : {&circles_, &segments_, &arrows_, &points_, &top_segments_}) {
    glDeleteBuffers(1, &l->vbo);
    glDeleteVertexArrays(1, &l->vao);
  }
  glDeleteProgram(fill_program_);
  glDeleteProgram(sdf_program_);
}

void Renderer::set_uniforms(const Palette& palette, const Camera& camera) {
  std::vector<float> fill(4 * kRoleCount), stroke(4 * kRoleCount), line(kRoleCount),
      point(kRoleCount);
  std::vector<GLint> marker(kRoleCount);
  for (int i = 0; i < kRoleCount; ++i) {
    const RoleStyle& s = palette.styles[static_cast<std::size_t>(i)];
    const float f[4] = {s.fill.r, s.fill.g, s.fill.b, s.fill.a};
    const float k[4] = {s.stroke.r, s.stroke.g, s.stroke.b, s.stroke.a};
    std::copy(f, f + 4, fill.begin() + 4 * i);
    std::copy(k, k + 4, stroke.begin() + 4 * i);
    line[static_cast<std::size_t>(i)] = s.line_px;
    point[static_cast<std::size_t>(i)] = s.point_px;
    marker[static_cast<std::size_t>(i)] = static_cast<GLint>(s.marker);
  }
  const float viewport[2] = {static_cast<float>(camera.width), static_cast<float>(camera.height)};
  glUseProgram(field_program_);
  glUniform2fv(glGetUniformLocation(field_program_, "u_viewport"), 1, viewport);
  std::vector<float> map;
  for (const Rgba& c : colour_map_stops("viridis")) map.insert(map.end(), {c.r, c.g, c.b});
  glUniform3fv(glGetUniformLocation(field_program_, "u_map"), kColourMapStops, map.data());
  for (GLuint program : {fill_program_, sdf_program_, text_program_}) {
    glUseProgram(program);
    glUniform2fv(glGetUniformLocation(program, "u_viewport"), 1, viewport);
    glUniform4fv(glGetUniformLocation(program, "u_fill"), kRoleCount, fill.data());
    glUniform4fv(glGetUniformLocation(program, "u_stroke"), kRoleCount, stroke.data());
    glUniform1fv(glGetUniformLocation(program, "u_line_px"), kRoleCount, line.data());
    const GLint point_loc = glGetUniformLocation(program, "u_point_px");
    if (point_loc >= 0) glUniform1fv(point_loc, kRoleCount, point.data());
    const GLint marker_loc = glGetUniformLocation(program, "u_marker");
    if (marker_loc >= 0) glUniform1iv(marker_loc, kRoleCount, marker.data());
    const GLint bg_loc = glGetUniformLocation(program, "u_background");
    const Rgba& bg = palette.background;
    if (bg_loc >= 0) glUniform4f(bg_loc, bg.r, bg.g, bg.b, bg.a);
  }
}

void Renderer::draw_fill(FillLayer& layer) {
  if (layer.data.empty()) return;
  glUseProgram(fill_program_);
  glBindVertexArray(layer.vao);
  glBindBuffer(GL_ARRAY_BUFFER, layer.vbo);
  upload(layer.data, layer.capacity);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(layer.data.size()));
  ++stats_.draw_calls;
}

void Renderer::draw_field() {
  if (field_.data.empty()) return;
  glUseProgram(field_program_);
  glBindVertexArray(field_.vao);
  glBindBuffer(GL_ARRAY_BUFFER, field_.vbo);
  upload(field_.data, field_.capacity);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(field_.data.size()));
  ++stats_.draw_calls;
}

void Renderer::draw_shapes(ShapeLayer& layer) {
  if (layer.data.empty()) return;
  glUseProgram(sdf_program_);
  glBindVertexArray(layer.vao);
  glBindBuffer(GL_ARRAY_BUFFER, layer.vbo);
  upload(layer.data, layer.capacity);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(layer.data.size()));
  stats_.instances += layer.data.size();
  ++stats_.draw_calls;
}

void Renderer::draw_text() {
  if (text_.data.empty()) return;
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, atlas_texture_);
  if (atlas_.changed() || atlas_texture_height_ != atlas_.height()) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RG8, GlyphAtlas::kWidth, atlas_.height(), 0, GL_RG, GL_UNSIGNED_BYTE,
                 atlas_.pixels().data());
    atlas_texture_height_ = atlas_.height();
    atlas_.mark_uploaded();
  }
  glUseProgram(text_program_);
  glUniform1i(glGetUniformLocation(text_program_, "u_atlas"), 0);
  glUniform2f(glGetUniformLocation(text_program_, "u_atlas_size"), static_cast<float>(GlyphAtlas::kWidth),
              static_cast<float>(atlas_.height()));
  glBindVertexArray(text_.vao);
  glBindBuffer(GL_ARRAY_BUFFER, text_.vbo);
  upload(text_.data, text_.capacity);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(text_.data.size()));
  glBindTexture(GL_TEXTURE_2D, 0);
  ++stats_.draw_calls;
}

void Renderer::clear_layers() {
  field_.data.clear();
  for (FillLayer* l : {&triangles_, &quads_}) l->data.clear();
  for (ShapeLayer* l : {&circles_, &segments_, &arrows_, &points_, &top_segments_}) l->data.clear();
  text_.data.clear();
  text_fits_ = true;
}

void Renderer::add_text(const std::string& text, float size_px, double x, double y, Role role) {
  if (text_fits_ && !push_text(text_.data, atlas_, layout_text(text, size_px), static_cast<float>(x),
                               static_cast<float>(y), role))
    text_fits_ = false;
}

void Renderer::collect(const Scene& scene, const Camera& camera, const Palette& palette,
                       const std::vector<PixelBox>& obstacles) {
  const PixelMap map(camera);
  for (const SceneField& f : scene.fields) {
    for (const auto& t : f.triangles) {
      const Vec2 px[3] = {map(f.points[t[0]]), map(f.points[t[1]]), map(f.points[t[2]])};
      if (map.outside(px, 3, kCullPadPx)) continue;
      for (int k = 0; k < 3; ++k)
        field_.data.push_back({static_cast<float>(px[k].x), static_cast<float>(px[k].y),
                               static_cast<float>(field_parameter(f, f.values[t[size_t(k)]]))});
    }
  }
  triangles_.data.reserve(3 * scene.triangles.size());
  for (const SceneTriangle& t : scene.triangles) {
    const Vec2 px[3] = {map(t.v[0]), map(t.v[1]), map(t.v[2])};
    if (map.outside(px, 3, kCullPadPx)) continue;
    push_fill_triangle(triangles_.data, px[0], px[1], px[2], pack(t.role, 0));
  }
  quads_.data.reserve(6 * scene.quads.size());
  for (const SceneQuad& q : scene.quads) {
    Vec2 px[4] = {map(q.v[0]), map(q.v[1]), map(q.v[2]), map(q.v[3])};
    if (map.outside(px, 4, kCullPadPx)) continue;
    // Split along the diagonal that separates the other two corners (right for non-convex quads
    // too) and hide that diagonal: the edge opposite corner 1 of the first triangle and
    // opposite corner 2 of the second.
    const Vec2 d02 = px[2] - px[0];
    const bool use02 = cross(d02, px[1] - px[0]) * cross(d02, px[3] - px[0]) < 0;
    const int s = use02 ? 0 : 1;
    const Vec2 a = px[s], b = px[s + 1], c = px[s + 2], d = px[(s + 3) % 4];
    push_fill_triangle(quads_.data, a, b, c, pack(q.role, kHideEdge1));
    push_fill_triangle(quads_.data, a, c, d, pack(q.role, kHideEdge2));
  }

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
    push_shape(circles_.data, center, center, r, pack(c.role, kCircle));
  }
  std::vector<Vec2> curve_px;
  for (const SceneCurve& c : scene.curves) {
    curve_px = flatten_for_camera(c.curve, camera, kCurveTolerancePx, kCullPadPx);
    for (std::size_t i = 1; i < curve_px.size(); ++i) {
      Vec2 a = curve_px[i - 1], b = curve_px[i];
      if (!clip_segment(a, b, map, kCullPadPx)) continue;
      push_shape(segments_.data, a, b, 0, pack(c.role, kCapsule));
    }
  }
  for (const SceneSegment& s : scene.segments) {
    Vec2 a = map(s.a), b = map(s.b);
    if (!clip_segment(a, b, map, kCullPadPx)) continue;
    push_shape((figure::drawn_over_points(s.role) ? top_segments_ : segments_).data, a, b, 0, pack(s.role, kCapsule));
  }
  for (const SceneArrow& ar : scene.arrows) {
    const Vec2 px[2] = {map(ar.from), map(ar.to)};
    if (map.outside(px, 2, kCullPadPx)) continue;
    push_shape(arrows_.data, px[0], px[1], 0, pack(ar.role, kArrow));
  }
  for (const ScenePoint& p : scene.points) {
    const Vec2 px = map(p.p);
    if (map.outside(&px, 1, kCullPadPx)) continue;
    push_shape(points_.data, px, px, 0, pack(p.role, kMarker));
  }
  // Labels where the placement pass puts them (scene/label_layout.hpp): at their anchors, or
  // moved with a leader, or dropped; on whole pixels so the glyphs stay crisp. Text size follows
  // the image's size (figure::image_scale), as in the SVG writer.
  const float scale = figure::image_scale(camera.width, camera.height);
  const figure::LabelLayout placed = figure::layout_labels(scene.labels, camera, palette, obstacles);
  for (const figure::PlacedLabel& l : placed.placed) {
    const Role role = scene.labels[l.index].role;
    if (l.moved) push_shape(segments_.data, l.anchor, l.leader_end, 0, pack(role, kCapsule));
    add_text(scene.labels[l.index].text, figure::text_height(palette.style(role), scale), l.x, l.y, role);
  }
  stats_.labels_moved += placed.moved;
  stats_.labels_dropped += placed.dropped;
}

void Renderer::submit() {
  stats_.triangles += triangles_.data.size() / 3 + quads_.data.size() / 3;
  stats_.glyphs += text_.data.size() / 12;
  draw_field();
  draw_fill(triangles_);
  draw_fill(quads_);
  draw_shapes(circles_);
  draw_shapes(segments_);
  draw_shapes(arrows_);
  draw_shapes(points_);
  draw_shapes(top_segments_);
  draw_text();
}

void Renderer::collect_pass(const std::function<void()>& fill) {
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
      push_shape(segments_.data, corners[k], corners[(k + 1) % 4], 0, pack(Role::Axis, kCapsule));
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
        field_.data.push_back(v);
    }
    const double half = 0.5 * palette.style(field.role).line_px;
    const Vec2 corners[4] = {{p.x0 + half, p.y0 + half}, {p.x1 - half, p.y0 + half}, {p.x1 - half, p.y1 - half},
                             {p.x0 + half, p.y1 - half}};
    for (int k = 0; k < 4; ++k)
      push_shape(segments_.data, corners[k], corners[(k + 1) % 4], 0, pack(field.role, kCapsule));
    for (const figure::LegendTick& t : frame.ticks) {
      push_shape(segments_.data, {b.x1, t.y}, {b.x1 + figure::kLegendTickPx, t.y}, 0, pack(field.role, kCapsule));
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
  set_uniforms(palette, camera);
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
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(error));
    throw std::runtime_error(std::string("OpenGL error ") + code + " while drawing the scene");
  }
}

}  // namespace hymesh::render
