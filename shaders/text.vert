// Glyph quads of canvas text in pixel coordinates, y down, each with its texels in the glyph
// atlas (render/glyph_atlas.hpp): one quad for the halo, one for the glyph.
#version 330 core
layout(location = 0) in vec2 a_pixel;
layout(location = 1) in vec2 a_texel;
layout(location = 2) in uint a_packed;  // role | flags << 8
uniform vec2 u_viewport;
flat out uint v_packed;
out vec2 v_texel;

void main() {
  v_texel = a_texel;
  v_packed = a_packed;
  gl_Position = vec4(2.0 * a_pixel.x / u_viewport.x - 1.0, 1.0 - 2.0 * a_pixel.y / u_viewport.y,
                     0.0, 1.0);
}
