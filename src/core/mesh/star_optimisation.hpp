// Optimisation-based smoothing of one node, for the few triangles plain Laplacian smoothing
// leaves below the quality target (the "smart" step after the paper's Laplacian smoothing,
// §3.2 step 5; in the spirit of Freitag and Ollivier-Gooch's max-min angle smoothing).
//
// The star of an interior node is the fan of triangles round it. Its quality is the smallest
// sine of the smallest angle over the fan (the smallest angle of a triangle is at most 60
// degrees, where the sine grows with the angle, so the sines order the angles). The node is moved
// to the best of a few candidates, then refined by a compass search (four directions, the step
// halved when no direction improves), and the move is kept only when the star's smallest sine
// grows and no triangle turns over. Only the node moves; the fan's other nodes, boundary nodes
// and ring nodes never do, so the interface with the quads is untouched. Deterministic: fixed
// candidates, fixed directions, fixed iteration counts.
#pragma once
#include "geometry/vec.hpp"
#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace hymesh {

// The sine of the smallest angle of triangle abc, 2 area / (product of the two longer edges), or
// -1 when abc is not counter-clockwise. Smoothing's move test uses the same function.
double smallest_angle_sine(Vec2 a, Vec2 b, Vec2 c);

// The smallest sine of the smallest angle over the triangles `fan` (vertex indices into points),
// or -1 when one of them is not counter-clockwise (inverted or flat).
double star_worst_sine(const std::vector<Vec2>& points, std::span<const std::array<int, 3>> fan);

// Tries to raise the star's smallest sine by moving points[node]; `fan` lists the triangles
// round it (each has node as a vertex). Returns true when the node moved (to a position with a
// strictly larger smallest sine, every triangle still counter-clockwise).
bool improve_star(std::vector<Vec2>& points, std::span<const std::array<int, 3>> fan, std::size_t node);

}  // namespace hymesh
