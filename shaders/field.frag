// The colour map at the interpolated parameter: linear between COLOUR_MAP_SIZE equally spaced
// stops (scene/field.hpp colour_map_colour does the same on the CPU for the SVG writer). Opaque.
#version 330 core
in float v_t;
uniform vec3 u_map[COLOUR_MAP_SIZE];
out vec4 o_color;

void main() {
  float s = clamp(v_t, 0.0, 1.0) * float(COLOUR_MAP_SIZE - 1);
  int i = min(int(floor(s)), COLOUR_MAP_SIZE - 2);
  o_color = vec4(mix(u_map[i], u_map[i + 1], s - float(i)), 1.0);
}
