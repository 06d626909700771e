// Canvas text from the glyph atlas: the glyph's coverage (red) in the role's stroke colour, or,
// for a halo quad, the dilated coverage (green) in the background colour. Quads sit on whole
// pixels and the atlas is sampled at texel centres (nearest), so each pixel gets exactly the
// coverage stb_truetype computed: anti-aliased, and the same on every run.
#version 330 core
flat in uint v_packed;
in vec2 v_texel;
uniform sampler2D u_atlas;
uniform vec2 u_atlas_size;
uniform vec4 u_stroke[ROLE_COUNT];
uniform vec4 u_background;
out vec4 o_color;

const uint kHalo = 1u;

void main() {
  uint role = v_packed & 255u;
  bool halo = ((v_packed >> 8u) & kHalo) != 0u;
  vec2 coverage = texture(u_atlas, v_texel / u_atlas_size).rg;
  vec4 colour = halo ? u_background : u_stroke[role];
  float alpha = colour.a * (halo ? coverage.g : coverage.r);
  if (alpha <= 0.0) discard;
  o_color = vec4(colour.rgb, alpha);
}
