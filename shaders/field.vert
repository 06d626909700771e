// A colour-mapped field (the density h(x, y)): triangles in pixel coordinates, y down, each
// vertex with its value already mapped to [0, 1] (scene/field.hpp field_parameter), which the
// rasterizer interpolates across the triangle before the fragment shader looks up the colour.
#version 330 core
layout(location = 0) in vec2 a_pixel;
layout(location = 1) in float a_t;
uniform vec2 u_viewport;
out float v_t;

void main() {
  v_t = a_t;
  gl_Position = vec4(2.0 * a_pixel.x / u_viewport.x - 1.0, 1.0 - 2.0 * a_pixel.y / u_viewport.y,
                     0.0, 1.0);
}
