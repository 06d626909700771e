// Coverage from signed distances in pixels (negative inside), ramped over one pixel: crisp,
// anti-aliased lines of any width, round points and markers, circle outlines and arrows.
#version 330 core
flat in vec2 v_p0;
flat in vec2 v_p1;
flat in float v_radius;
flat in uint v_packed;
in vec2 v_pixel;
uniform vec4 u_fill[ROLE_COUNT];
uniform vec4 u_stroke[ROLE_COUNT];
uniform float u_line_px[ROLE_COUNT];
uniform float u_point_px[ROLE_COUNT];
uniform int u_marker[ROLE_COUNT];  // 0 disc, 1 ring, 2 cross, 3 square
out vec4 o_color;

const uint kCapsule = 0u;
const uint kCircle = 1u;
const uint kMarker = 2u;
const uint kArrow = 3u;

// The figure geometry is #defined by the renderer from scene/figure_geometry.hpp.
float arrow_head_length(float line_px) { return ARROW_HEAD_PER_LINE * line_px + ARROW_HEAD_BASE_PX; }

vec4 over(vec4 top, vec4 bottom) {
  float a = top.a + bottom.a * (1.0 - top.a);
  if (a <= 0.0) return vec4(0.0);
  return vec4((top.rgb * top.a + bottom.rgb * bottom.a * (1.0 - top.a)) / a, a);
}

float coverage(float signed_dist) { return clamp(0.5 - signed_dist, 0.0, 1.0); }

float segment_distance(vec2 p, vec2 a, vec2 b) {
  vec2 ab = b - a;
  float t = clamp(dot(p - a, ab) / max(dot(ab, ab), 1e-12), 0.0, 1.0);
  return length(p - a - t * ab);
}

// Fill and stroke of a shape whose outline is the zero set of dist; the stroke lies inside it.
vec4 filled_outlined(float dist, vec4 fill, vec4 stroke, float line_px) {
  vec4 base = vec4(fill.rgb, fill.a * coverage(dist));
  if (line_px <= 0.0) return base;
  float ring = abs(dist + 0.5 * line_px) - 0.5 * line_px;
  return over(vec4(stroke.rgb, stroke.a * coverage(ring)), base);
}

void main() {
  uint role = v_packed & 255u;
  uint kind = v_packed >> 8u;
  vec4 fill = u_fill[role];
  vec4 stroke = u_stroke[role];
  float line_px = u_line_px[role];
  float half_line = 0.5 * line_px;
  vec4 color;
  if (kind == kCapsule) {
    color = vec4(stroke.rgb, stroke.a * coverage(segment_distance(v_pixel, v_p0, v_p1) - half_line));
  } else if (kind == kCircle) {
    float r = length(v_pixel - v_p0);
    vec4 inside = vec4(fill.rgb, fill.a * coverage(r - v_radius));
    float ring = abs(r - v_radius) - half_line;
    color = over(vec4(stroke.rgb, stroke.a * coverage(ring)), inside);
  } else if (kind == kMarker) {
    vec2 q = v_pixel - v_p0;
    float radius = 0.5 * u_point_px[role];
    int marker = u_marker[role];
    if (marker == 2) {  // cross: two diagonal capsules inside the marker circle
      float k = max(radius - half_line, 0.0) * CROSS_ARM;
      float d = min(segment_distance(q, vec2(-k, -k), vec2(k, k)),
                    segment_distance(q, vec2(-k, k), vec2(k, -k)));
      color = vec4(stroke.rgb, stroke.a * coverage(d - half_line));
    } else if (marker == 3) {  // square of the same area as the disc
      float s = radius * SQUARE_HALF_SIDE;
      color = filled_outlined(max(abs(q.x), abs(q.y)) - s, fill, stroke, line_px);
    } else {
      color = filled_outlined(length(q) - radius, fill, stroke, line_px);
    }
  } else {  // arrow: shaft up to the base of a solid triangular head at v_p1
    vec2 d = v_p1 - v_p0;
    float len = length(d);
    vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
    float head = min(arrow_head_length(line_px), len);
    float half_head = ARROW_HALF_WIDTH * head;
    float shaft = segment_distance(v_pixel, v_p0, v_p1 - dir * ARROW_SHAFT_END * head) - half_line;
    vec2 rel = v_pixel - v_p1;
    float u = -dot(rel, dir);                 // distance behind the tip
    float v = abs(dot(rel, vec2(-dir.y, dir.x)));
    float side = (v * head - half_head * u) / max(length(vec2(head, half_head)), 1e-6);
    float tri = max(side, u - head);
    color = vec4(stroke.rgb, stroke.a * coverage(min(shaft, tri)));
  }
  if (color.a <= 0.0) discard;
  o_color = color;
}
