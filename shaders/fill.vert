// Filled triangles (mesh elements). a_pos * u_scale + u_offset is the vertex in pixels, y down:
// pixels themselves (scale 1, offset 0), or world coordinates relative to the layer's origin, which
// the renderer keeps on the GPU across frames while the camera moves (render/renderer.hpp).
// Each vertex gets the barycentric coordinate of its corner from gl_VertexID (triangles are
// drawn unindexed, three vertices each), so the fragment shader can draw the element edges in
// the same pass. Flag bits 0..2 hide the edge opposite corner 0..2 (the diagonal of a quad).
#version 330 core
layout(location = 0) in vec2 a_pos;
layout(location = 1) in uint a_packed;  // role | flags << 8
uniform vec2 u_viewport;
uniform vec2 u_scale;
uniform vec2 u_offset;
flat out uint v_packed;
out vec3 v_bary;

void main() {
  uint flags = a_packed >> 8u;
  int corner = gl_VertexID % 3;
  vec3 bary = vec3(corner == 0 ? 1.0 : 0.0, corner == 1 ? 1.0 : 0.0, corner == 2 ? 1.0 : 0.0);
  // A constant coordinate has no gradient, so its edge is infinitely far away.
  if ((flags & 1u) != 0u) bary.x = 1.0;
  if ((flags & 2u) != 0u) bary.y = 1.0;
  if ((flags & 4u) != 0u) bary.z = 1.0;
  v_bary = bary;
  v_packed = a_packed;
  vec2 pixel = a_pos * u_scale + u_offset;
  gl_Position = vec4(2.0 * pixel.x / u_viewport.x - 1.0, 1.0 - 2.0 * pixel.y / u_viewport.y,
                     0.0, 1.0);
}
