// Instanced quads for shapes drawn by signed distance in the fragment shader: capsules (line
// segments with round caps), circle outlines, point markers and arrows. Each instance is one
// item in pixel coordinates (y down); the four corners of a triangle strip come from
// gl_VertexID and cover the shape plus one pixel for the anti-aliased rim.
#version 330 core
layout(location = 0) in vec2 a_p0;
layout(location = 1) in vec2 a_p1;
layout(location = 2) in float a_radius;
layout(location = 3) in uint a_packed;  // role | kind << 8
uniform vec2 u_viewport;
uniform float u_line_px[ROLE_COUNT];
uniform float u_point_px[ROLE_COUNT];
flat out vec2 v_p0;
flat out vec2 v_p1;
flat out float v_radius;
flat out uint v_packed;
out vec2 v_pixel;

const uint kCapsule = 0u;
const uint kCircle = 1u;
const uint kMarker = 2u;
const uint kArrow = 3u;

// The figure geometry is #defined by the renderer from scene/figure_geometry.hpp.
float arrow_head_length(float line_px) { return ARROW_HEAD_PER_LINE * line_px + ARROW_HEAD_BASE_PX; }

void main() {
  uint role = a_packed & 255u;
  uint kind = a_packed >> 8u;
  float half_line = 0.5 * u_line_px[role];
  vec2 corner = vec2((gl_VertexID & 1) != 0 ? 1.0 : -1.0, (gl_VertexID & 2) != 0 ? 1.0 : -1.0);
  vec2 pixel;
  if (kind == kCapsule || kind == kArrow) {
    vec2 d = a_p1 - a_p0;
    float len = length(d);
    vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
    vec2 nrm = vec2(-dir.y, dir.x);
    float half_w = half_line + 1.0;
    if (kind == kArrow) half_w = max(half_w, 0.5 * arrow_head_length(u_line_px[role]) + 1.0);
    vec2 mid = 0.5 * (a_p0 + a_p1);
    pixel = mid + dir * corner.x * (0.5 * len + half_w) + nrm * corner.y * half_w;
  } else {
    float extent = kind == kCircle ? a_radius + half_line + 1.0
                                   : 0.5 * u_point_px[role] + half_line + 1.0;
    pixel = a_p0 + corner * extent;
  }
  v_p0 = a_p0;
  v_p1 = a_p1;
  v_radius = a_radius;
  v_packed = a_packed;
  v_pixel = pixel;
  gl_Position = vec4(2.0 * pixel.x / u_viewport.x - 1.0, 1.0 - 2.0 * pixel.y / u_viewport.y,
                     0.0, 1.0);
}
