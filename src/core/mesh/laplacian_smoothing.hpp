// Laplacian smoothing of a triangle mesh's interior nodes (paper §3.2, step 5), one Gauss-Seidel
// sweep at a time, with the safeguards that keep it from spoiling the mesh: a node moves to the
// mean of its neighbours unless that would turn one of its triangles over, or would make the
// smallest angle round it both smaller than before and smaller than kSmoothingAngleBound (30
// degrees, the quality target: smoothing never takes a triangle below it that was above it). A
// node still below the bound afterwards gets the max-min angle search of star_optimisation.hpp.
// Nodes [0, first) (the zone's boundary and ring nodes) never move. Knows nothing of stepping:
// the smoothing stage calls one sweep per step.
#pragma once
#include "geometry/vec.hpp"
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace hymesh {

constexpr double kSmoothingAngleBound = 30.0;  // degrees

// The star of every interior node (points first.. of the mesh) as compressed rows: node i's
// neighbours (ascending, the order of the Laplacian sum) are neighbours[neighbour_start[r] ..
// neighbour_start[r + 1]) and its triangles' vertices (copied, so a visit reads no triangle list)
// corners[corner_start[r] .. corner_start[r + 1]), with r = i - first.
struct StarRows {
  std::vector<int> neighbour_start, neighbours;
  std::vector<int> corner_start;
  std::vector<std::array<int, 3>> corners;
  bool empty() const { return corner_start.empty(); }
};
StarRows build_star_rows(std::span<const std::array<int, 3>> triangles, std::size_t first, std::size_t point_count);

enum class SmoothingMove : std::uint8_t {
  Moved,             // to the neighbours' mean
  RefusedInverted,   // the mean would turn a triangle over
  RefusedAngleWorse, // the mean would make the smallest angle worse, below the bound
};
// What the sweep did to one node (listed only when asked for: stepping mode).
struct NodeMoveRecord {
  int node = 0;
  Vec2 from{0, 0}, mean{0, 0}, to{0, 0};  // to: the final position (after the max-min search)
  SmoothingMove move = SmoothingMove::Moved;
  bool optimised = false;  // moved by the max-min angle search
};
struct SweepSummary {
  std::size_t moved = 0, refused = 0, optimised = 0;
  double largest_move = 0;
};

// One sweep in point order over points [first, points.size()). With `record`, every node visited
// is appended to it.
SweepSummary laplacian_sweep(std::vector<Vec2>& points, const StarRows& stars, std::size_t first,
                             std::vector<NodeMoveRecord>* record = nullptr);

}  // namespace hymesh
