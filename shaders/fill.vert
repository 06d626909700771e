// Filled triangles (mesh elements) in pixel coordinates, y down.
// Each vertex gets the barycentric coordinate of its corner from gl_VertexID (triangles are
// drawn unindexed, three vertices each), so the fragment shader can draw the element edges in
// the same pass. Flag bits 0..2 hide the edge opposite corner 0..2 (the diagonal of a quad).
#version 330 core
layout(location = 0) in vec2 a_pixel;
layout(location = 1) in uint a_packed;  // role | flags << 8
uniform vec2 u_viewport;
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
  gl_Position = vec4(2.0 * a_pixel.x / u_viewport.x - 1.0, 1.0 - 2.0 * a_pixel.y / u_viewport.y,
                     0.0, 1.0);
}
