// The renderer's GL set-up, apart from its drawing (renderer.cpp): the embedded shaders compiled
// and linked with the figure geometry #defined into them (GLSL 3.30 core natively, GLSL ES 3.00
// under Emscripten), one vertex array and buffer per layer with its attributes laid out for the
// layer's vertex type, buffer uploads that reallocate only to grow, the glyph atlas texture, and
// the palette's uniforms. Internal to render/; plain GL 3.3 core / WebGL2 calls only.
#pragma once
#include "scene/scene.hpp"

#include <cstddef>
#include <cstdint>

namespace hymesh::render::gl {

struct Programs {
  unsigned fill = 0, sdf = 0, text = 0, field = 0;
  // fill.vert's transform of a_pos to pixels: a_pos * u_scale + u_offset.
  int fill_scale = -1, fill_offset = -1;
};
// Compiles and links the four programs (std::runtime_error with the shader's name and log).
Programs create_programs();
void delete_programs(Programs& p);

// A vertex array with its one buffer; capacity is the buffer store's size in bytes.
struct VertexArray {
  unsigned vao = 0, vbo = 0;
  std::size_t capacity = 0;
};
enum class Layout { Fill, Shape, Field, Text };  // Renderer::FillVertex, ShapeInstance, FieldVertex, TextVertex
void create(VertexArray& va, Layout layout);
void destroy(VertexArray& va);
// Replaces the buffer's content with bytes (a new store only when it must grow: a fresh 36 MB
// store every frame for a million triangles costs more in page faults than the copy itself).
void upload(VertexArray& va, const void* data, std::size_t bytes);
// Writes bytes at offset into the buffer, whose store must already hold offset + bytes.
void upload_range(VertexArray& va, std::size_t offset, const void* data, std::size_t bytes);
// Makes a store of at least bytes (content undefined); true if it made a new one.
bool reserve(VertexArray& va, std::size_t bytes);

unsigned create_atlas_texture();
// The glyph atlas image (RG8, width x height) into the bound texture.
void upload_atlas(int width, int height, const std::uint8_t* pixels);

// The palette's colours, widths and markers, the viewport and the colour map, into every program.
void set_palette_uniforms(const Programs& p, const Palette& palette, int width, int height);

// Throws std::runtime_error naming the GL error code when glGetError reports one (what names the
// operation: "while drawing the scene").
void check_error(const char* what);

}  // namespace hymesh::render::gl
