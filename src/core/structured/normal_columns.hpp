// Rings with columns normal to the wall, an option beside the paper's chord-length map H(u,v)
// (ring_map.hpp): each column rises from an inner point along the unit normal pointing away from
// the hole (the mean of its two edge normals, smoothed along the loop by a few Jacobi passes that
// do not cross sharp corners); at a sharp convex corner (a trailing edge, the two corners of a
// blunt trailing-edge base) a fan of collapsed columns all rising from the corner point turns
// from the incoming edge's normal to the outgoing one, so the cells between two of them in the
// first layer are triangles. A fan starts with few sectors (each at most fan_step wide, so the
// first-layer triangles at the corner are not slivers) and halves them layer by layer as its
// rows widen, until its outer row is spaced no wider than the wall: a column born at row b+1
// bisects its sector and shares rows 0 .. b with its left neighbour, and the sector's cell at row
// b becomes three triangles (StructuredGrid::CellKind). The nodes of column i are base + scale_i d_j dir_i, where d_j are
// the wall-normal heights (geometric d_j = h1 (r^j - 1)/(r - 1), or thickness times a uniform or
// tanh v_j) and scale_i >= 1 makes the first node's distance to the inner polyline exactly d_1
// where the column leans off the local normal (at concave points and after smoothing).
// Pure values and functions; the stage (stages/structured_zones.cpp) calls them.
#pragma once
#include "geometry/vec.hpp"
#include "structured/layers.hpp"
#include "structured/ring_map.hpp"
#include <vector>

namespace hymesh {

struct NormalColumnSpec {
  LayerKind kind = LayerKind::Geometric;
  int layers = 1;             // k
  double first_height = 0;    // Geometric: d_1 (> 0)
  double ratio = 1.2;         // Geometric: d_{j+1} - d_j over d_j - d_{j-1}
  double thickness = 0;       // Uniform / Tanh: d_k (> 0); ignored for Geometric
  double tanh_beta = 2.0;     // Tanh
  double fan_angle_deg = 60;  // a convex corner turning more than this gets a fan
  double fan_step_deg = 30;   // a fan has at least floor(turn / step) sectors, at least 2 (more: make_normal_columns)
  int smoothing_passes = 4;
};

struct NormalColumns {
  std::vector<Vec2> base;       // the inner node of each column (a corner point repeats in a fan)
  std::vector<int> point;       // the inner point each column rises from (non-decreasing, 0 first)
  std::vector<Vec2> direction;  // unit column directions
  std::vector<double> scale;    // >= 1: node (i, j) = base + scale * heights[i][j] * direction
  std::vector<std::vector<double>> heights;  // per column d_0 = 0 .. d_k, wall-normal
  std::vector<bool> capped;     // the column's thickness was limited by max_thickness
  std::vector<int> shared;       // rows 0 .. shared[i]-1 are column i-1's nodes (StructuredGrid::shared_rows)
  std::vector<int> fan_corners;  // inner points with a fan, ascending
  int orientation = 1;          // +1: the inner loop runs CCW

  int columns() const { return int(base.size()); }
  Vec2 node(int i, int j) const {
    while (j < shared[size_t(i)]) --i;  // column 0 shares none
    return base[size_t(i)] + scale[size_t(i)] * heights[size_t(i)][size_t(j)] * direction[size_t(i)];
  }
  bool collapsed_after(int i) const {  // columns i and i+1 (periodic) rise from one point
    return point[size_t(i)] == point[size_t((i + 1) % columns())];
  }
};

// The wall-normal heights d_0 = 0 < d_1 < ... < d_k of a spec (throws std::invalid_argument for
// k < 1, a non-positive first height, ratio, thickness or beta).
std::vector<double> wall_heights(const NormalColumnSpec& spec);

// The columns of a ring round the closed polygon `inner` (no repeated point, >= 3 points, no
// zero-length edge; throws std::invalid_argument otherwise). max_thickness, when given, holds one
// limit per inner point: a column whose thickness d_k is above its limit keeps d_1 and gets its
// own geometric ratio so that d_k equals the limit; when that needs a ratio below 1 (d_1 k above
// the limit) its layers are uniform with d_k the limit (the first height then shrinks).
NormalColumns make_normal_columns(const std::vector<Vec2>& inner, const NormalColumnSpec& spec,
                                  const std::vector<double>* max_thickness = nullptr);

// The grid of the columns (row 0 = the inner points, bit-identical), with column_point set so the
// fold check and the quality see the first-layer cells of a fan as triangles.
StructuredGrid build_grid(const NormalColumns& columns);

}  // namespace hymesh
