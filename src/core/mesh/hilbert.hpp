// Point orderings for incremental Delaunay insertion (paper §3.2: the interior points are
// triangulated one by one). A Hilbert curve key gives spatial locality, so the point-location walk
// starting at the last created triangle is short; the biased randomised insertion order (BRIO, after
// Amenta, Choi and Rote, "Incremental constructions con BRIO", 2003) keeps the expected cost of a
// randomised construction while each round is sorted along the Hilbert curve. Both are
// deterministic: same points and seed -> same order on every platform (own PRNG, no <random>).
#pragma once
#include <cstdint>
#include <vector>

#include "geometry/vec.hpp"

namespace hymesh {

// Index of cell (x, y) of a 2^order x 2^order grid along the Hilbert curve (order <= 31).
uint64_t hilbert_index(uint32_t x, uint32_t y, int order);

// All indices of `points` sorted by the Hilbert key of each point in the bounding box of all the
// points (ties by index). hilbert_sort reorders the given indices the same way (the key grid is
// still the bounding box of all the points).
std::vector<int> hilbert_order(const std::vector<Vec2>& points);
void hilbert_sort(const std::vector<Vec2>& points, std::vector<int>& indices);

// Biased randomised insertion order: a seeded shuffle split into rounds of doubling size
// (each point is in the last round with probability 1/2, in the one before with 1/4, ...);
// each round is sorted along the Hilbert curve.
std::vector<int> brio_order(const std::vector<Vec2>& points, uint64_t seed);

}  // namespace hymesh
