// Fill colour of the role, with the element edges drawn over it: the distance in pixels to the
// nearest visible edge is the barycentric coordinate over the length of its screen gradient,
// and the edge coverage ramps over one pixel (analytic anti-aliasing). Each triangle draws half
// the line width on its side of an edge; neighbours together make the full width.
#version 330 core
flat in uint v_packed;
in vec3 v_bary;
uniform vec4 u_fill[ROLE_COUNT];
uniform vec4 u_stroke[ROLE_COUNT];
uniform float u_line_px[ROLE_COUNT];
out vec4 o_color;

vec4 over(vec4 top, vec4 bottom) {
  float a = top.a + bottom.a * (1.0 - top.a);
  if (a <= 0.0) return vec4(0.0);
  return vec4((top.rgb * top.a + bottom.rgb * bottom.a * (1.0 - top.a)) / a, a);
}

float gradient_length(float f) { return length(vec2(dFdx(f), dFdy(f))); }

void main() {
  uint role = v_packed & 255u;
  vec3 grad = max(vec3(gradient_length(v_bary.x), gradient_length(v_bary.y),
                       gradient_length(v_bary.z)), vec3(1e-20));
  vec3 dist_px = v_bary / grad;
  float d = min(dist_px.x, min(dist_px.y, dist_px.z));
  float half_width = 0.5 * u_line_px[role];
  float coverage = half_width > 0.0 ? clamp(half_width + 0.5 - d, 0.0, 1.0) : 0.0;
  vec4 stroke = u_stroke[role];
  o_color = over(vec4(stroke.rgb, stroke.a * coverage), u_fill[role]);
  if (o_color.a <= 0.0) discard;
}
