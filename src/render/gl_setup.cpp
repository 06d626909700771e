// The renderer's GL set-up (see gl_setup.hpp): shader compilation, vertex layouts, buffer and
// texture uploads, the palette's uniforms.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include "render/gl_setup.hpp"
#include "render/renderer.hpp"
#include "scene/field.hpp"
#include "scene/figure_geometry.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace hymesh::render {

extern const std::pair<std::string_view, std::string_view> kEmbeddedShaders[];
extern const int kEmbeddedShaderCount;

std::string_view embedded_shader(std::string_view file_name) {
  for (int i = 0; i < kEmbeddedShaderCount; ++i)
    if (kEmbeddedShaders[i].first == file_name) return kEmbeddedShaders[i].second;
  throw std::runtime_error("shader '" + std::string(file_name) +
                           "' is not embedded (is it in shaders/ and was cmake re-run?)");
}

namespace gl {

namespace {

constexpr int kRoleCount = static_cast<int>(Role::Count);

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

void layout_fill() {
  const auto stride = static_cast<GLsizei>(sizeof(Renderer::FillVertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(Renderer::FillVertex, x)));
  glEnableVertexAttribArray(1);
  glVertexAttribIPointer(1, 1, GL_UNSIGNED_INT, stride,
                         reinterpret_cast<const void*>(offsetof(Renderer::FillVertex, packed)));
}

void layout_shape() {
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
}

void layout_field() {
  using FV = Renderer::FieldVertex;
  const auto stride = static_cast<GLsizei>(sizeof(FV));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(FV, x)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(FV, t)));
}

void layout_text() {
  using TV = Renderer::TextVertex;
  const auto stride = static_cast<GLsizei>(sizeof(TV));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(TV, x)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(TV, u)));
  glEnableVertexAttribArray(2);
  glVertexAttribIPointer(2, 1, GL_UNSIGNED_INT, stride, reinterpret_cast<const void*>(offsetof(TV, packed)));
}

}  // namespace

Programs create_programs() {
  Programs p;
  p.fill = link_program("fill.vert", "fill.frag");
  try {
    p.sdf = link_program("sdf.vert", "sdf.frag");
    p.text = link_program("text.vert", "text.frag");
    p.field = link_program("field.vert", "field.frag");
  } catch (...) {
    delete_programs(p);
    throw;
  }
  p.fill_scale = glGetUniformLocation(p.fill, "u_scale");
  p.fill_offset = glGetUniformLocation(p.fill, "u_offset");
  return p;
}

void delete_programs(Programs& p) {
  for (unsigned* program : {&p.fill, &p.sdf, &p.text, &p.field}) {
    if (*program) glDeleteProgram(*program);
    *program = 0;
  }
}

void create(VertexArray& va, Layout layout) {
  glGenVertexArrays(1, &va.vao);
  glGenBuffers(1, &va.vbo);
  glBindVertexArray(va.vao);
  glBindBuffer(GL_ARRAY_BUFFER, va.vbo);
  switch (layout) {
    case Layout::Fill: layout_fill(); break;
    case Layout::Shape: layout_shape(); break;
    case Layout::Field: layout_field(); break;
    case Layout::Text: layout_text(); break;
  }
  glBindVertexArray(0);
  va.capacity = 0;
}

void destroy(VertexArray& va) {
  if (va.vbo) glDeleteBuffers(1, &va.vbo);
  if (va.vao) glDeleteVertexArrays(1, &va.vao);
  va = {};
}

void upload(VertexArray& va, const void* data, std::size_t bytes) {
  glBindBuffer(GL_ARRAY_BUFFER, va.vbo);
  if (bytes > va.capacity) {
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_DYNAMIC_DRAW);
    va.capacity = bytes;
  } else {
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), data);
  }
}

void upload_range(VertexArray& va, std::size_t offset, const void* data, std::size_t bytes) {
  glBindBuffer(GL_ARRAY_BUFFER, va.vbo);
  glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
}

bool reserve(VertexArray& va, std::size_t bytes) {
  if (bytes <= va.capacity) return false;
  // Half as much again when growing, so a layer growing by a few items a step is not reallocated
  // (and uploaded whole) at every step.
  const std::size_t size = va.capacity ? std::max(bytes, va.capacity + va.capacity / 2) : bytes;
  glBindBuffer(GL_ARRAY_BUFFER, va.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(size), nullptr, GL_DYNAMIC_DRAW);
  va.capacity = size;
  return true;
}

unsigned create_atlas_texture() {
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  return texture;
}

void upload_atlas(int width, int height, const std::uint8_t* pixels) {
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RG8, width, height, 0, GL_RG, GL_UNSIGNED_BYTE, pixels);
}

void set_palette_uniforms(const Programs& p, const Palette& palette, int width, int height) {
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
  const float viewport[2] = {static_cast<float>(width), static_cast<float>(height)};
  glUseProgram(p.field);
  glUniform2fv(glGetUniformLocation(p.field, "u_viewport"), 1, viewport);
  std::vector<float> map;
  for (const Rgba& c : colour_map_stops("viridis")) map.insert(map.end(), {c.r, c.g, c.b});
  glUniform3fv(glGetUniformLocation(p.field, "u_map"), kColourMapStops, map.data());
  for (GLuint program : {p.fill, p.sdf, p.text}) {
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

void check_error(const char* what) {
  const GLenum error = glGetError();
  if (error == GL_NO_ERROR) return;
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(error));
  throw std::runtime_error(std::string("OpenGL error ") + code + " " + what);
}

}  // namespace gl
}  // namespace hymesh::render
