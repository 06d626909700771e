// The map of a structured zone (paper §3.1; equation numbers are the paper's, corrections are
// marked "Departure:" and explained where they are made): H from the unit square onto the ring
// between an inner loop (points P_i, the polyline r'(u), eqs. 1-5) and an outer loop (points Q_i,
// the closed B-spline s'(u), eqs. 6-12), H(u,v) = r'(u)(1-v) + s'(u)v (eqs. 13-16), and the grid
// nodes P_ij = H(t_i/m, v_j) (eq. 17 with the u of column i taken as t_i/m). Around it: matching
// the two loops (u = 0 on both must face each other), the grid and a fold check with exact
// predicates. Layer distributions v_j are in structured/layers.hpp, the quality of the quads in
// mesh/quality.hpp, the offset loop in geometry/polygon.hpp.
// Pure values and functions: no stage state, no drawing; the stage code calls these.
#pragma once
#include "geometry/curve.hpp"
#include "geometry/vec.hpp"
#include <array>
#include <optional>
#include <utility>
#include <vector>

namespace hymesh {

// How the outer points Q_i define s (eq. 6).
//  - Interpolate: s is the closed periodic B-spline *through* the Q_i at their chord-length
//    parameters. This is the default because then eq. 12, s'(tau_i/M) = Q_i, holds, and the
//    outer loop of the ring really passes through the points the user (or stage 1) put there,
//    so a neighbouring unstructured zone meets the ring on its own boundary points.
//  - ControlPoints: eq. 6 as printed, the Q_i are the control points of a closed periodic
//    B-spline (knots from the chord parameters of the control polygon, eqs. 7-8 with a periodic
//    instead of a clamped knot vector). The curve is smoother but does not pass through the Q_i,
//    so eq. 12 does not hold; u = 0 is placed at the Greville abscissa of Q_0.
//  - PointForPoint: the spline through the Q_i at the inner loop's parameters u_i (needs as many
//    outer points as inner ones), so s'(u_i) = Q_i and column i is the segment P_i Q_i. Not the
//    paper's: for an offset ring thinned by a near loop (structured/ring_thickness.hpp), where
//    the outer chord parameters drift from the inner ones along the thinned stretch and the
//    paper's columns sheared into folds in a slot of 0.1 % chord.
enum class OuterReading { Interpolate, ControlPoints, PointForPoint };

class RingMap {
 public:
  RingMap() = default;
  // inner: P_0 .. P_{N1-1}, outer: Q_0 .. Q_{N2-1}, both closed polygons given without the
  // repeated first point. Needs N1 >= 3, N2 >= 3 and no zero-length edge (throws
  // std::invalid_argument otherwise). The loops should already correspond (see
  // match_outer_to_inner): same orientation, Q_0 facing P_0.
  RingMap(std::vector<Vec2> inner, std::vector<Vec2> outer,
          OuterReading reading = OuterReading::Interpolate, int degree = 3);

  int columns() const { return static_cast<int>(inner_.size()); }  // N1
  const std::vector<Vec2>& inner() const { return inner_; }
  const std::vector<Vec2>& outer() const { return outer_; }
  OuterReading reading() const { return reading_; }
  // u_i = t_i / m (eqs. 1, 2, 4, 5), i = 0 .. N1-1, u_0 = 0; u = 1 is the return to P_0.
  const std::vector<double>& inner_params() const { return u_; }
  // tau_i / M (eqs. 8, 11, 12), i = 0 .. N2-1.
  const std::vector<double>& outer_params() const { return tau_; }
  double inner_length() const { return m_; }  // m, eq. 1
  double outer_length() const { return M_; }  // M, eq. 11 (closed control/point polygon)
  int inner_orientation() const { return inner_orientation_; }  // +1 CCW, -1 CW
  int outer_orientation() const { return outer_orientation_; }
  const BSpline& outer_curve() const { return std::get<BSpline>(spline_); }

  // r'(u), eqs. 3-5: the closed polyline through the P_i, u wrapped periodically into [0, 1].
  Vec2 r(double u) const;
  // s'(u), eqs. 6-12: the closed B-spline, parameter normalised to [0, 1], wrapped periodically.
  Vec2 s(double u) const;
  // H(u, v) = r'(u)(1 - v) + s'(u) v, eq. 14; H(u,0) == r'(u) and H(u,1) == s'(u) exactly.
  Vec2 H(double u, double v) const;
  // Eq. 17 (u of column i = t_i/m): the node of column i (periodic in i) at height v, H(t_i/m, v).
  Vec2 node(int i, double v) const;
  // Eq. 17 with uniform layers: H(t_i/m, j/k).
  Vec2 node(int i, int j, int k) const;
  // |s'(u_i) - r'(u_i)|: the length of column i (the segment H(u_i, [0,1])).
  double column_width(int i) const;

 private:
  std::vector<Vec2> inner_, outer_;
  OuterReading reading_ = OuterReading::Interpolate;
  std::vector<double> u_, tau_;
  double m_ = 0, M_ = 0;
  int inner_orientation_ = 1, outer_orientation_ = 1;
  Curve spline_;  // always a BSpline; held as a Curve so evaluate() needs no copy
  double spline_shift_ = 0;  // s'(u) = spline((u + shift) mod 1); non-zero for ControlPoints
};

// --- Correspondence of the two loops ---
struct Correspondence {
  std::vector<Vec2> outer;  // the outer list to use: Q_0 first, same orientation as the inner
  int start_index = 0;      // index, in the given outer list, of the point that became Q_0
  bool reversed = false;    // the outer loop ran the other way round and was reversed
  bool explicit_start = false;
  double start_distance = 0;  // |Q_0 - P_0|
};
// Makes u = 0 face u = 0: checks the orientations (signed areas); when they differ, the outer
// list is reversed (keeping the start point first) and `reversed` is set so the caller can warn.
// Q_0 is the given outer_start (an index into `outer` as given) or else the outer point nearest
// to P_0 (the trailing edge of an airfoil; ties go to the lowest index). For a loop made by
// offset_loop pass outer_start = 0: it corresponds point for point, and the rounded cap round
// a sharp trailing edge holds several points at nearly the same distance from P_0.
Correspondence match_outer_to_inner(const std::vector<Vec2>& inner, const std::vector<Vec2>& outer,
                                    std::optional<int> outer_start = std::nullopt);

// --- The grid ---
struct StructuredGrid {
  int ni = 0;  // columns (N1); with periodic, column ni is column 0 again
  int nk = 0;  // layers k; rows of nodes j = 0 .. k
  bool periodic = true;
  // +1 when the inner row (j = 0) runs CCW, -1 CW. The quad (i,j),(i+1,j),(i+1,j+1),(i,j+1) of
  // an unfolded ring then runs with orientation -inner_orientation.
  int inner_orientation = 1;
  std::vector<Vec2> nodes;  // (nk + 1) * ni, node (i, j) at j * ni + i
  // Normal columns (structured/normal_columns.hpp) only: the inner point column i rises from;
  // a fan repeats a corner point, and the first-layer cell between two such columns is a
  // triangle. Empty (the paper's map): column i rises from inner point i.
  std::vector<int> column_point;
  // Normal columns only: rows 0 .. shared_rows[i] - 1 of column i are column i-1's nodes (one
  // mesh node each). A fan's columns share row 0 (the corner point); a column born further out
  // in a fan shares rows 0 .. b with its left neighbour and leaves it at row b + 1, halving a
  // sector. Empty (the paper's map) or 0: the column's nodes are its own. Column 0 shares none.
  std::vector<int> shared_rows;

  // The kind of cell (i, j) (corners (i,j), (i+1,j), (i+1,j+1), (i,j+1)):
  //  Quad;  Triangle: (i,j), (i+1,j+1), (i,j+1), its two lower corners one node (a fan's first
  //  cell, or the left half of a sector where column i+1 is born at row j);  Pair: the quad whose
  //  left edge is a newborn column's slanted first edge, split into the triangles (i,j), (i+1,j),
  //  (i,j+1) and (i+1,j), (i+1,j+1), (i,j+1);  Empty: all its corners are column i's (rows a
  //  newborn column shares).
  enum class CellKind { Quad, Triangle, Pair, Empty };
  CellKind cell_kind(int i, int j) const;
  bool shares(int i, int j) const {  // node (i, j) is node (i-1, j)
    return !shared_rows.empty() && j < shared_rows[static_cast<size_t>(((i % ni) + ni) % ni)];
  }
  bool collapsed(int i, int j) const { return cell_kind(i, j) == CellKind::Triangle; }
  struct CellCounts {
    int quads = 0, triangles = 0;
  };
  CellCounts cell_counts() const;  // Pair counts two triangles

  int index(int i, int j) const;  // i taken modulo ni when periodic
  Vec2 node(int i, int j) const { return nodes[static_cast<size_t>(index(i, j))]; }
  int cells_per_row() const { return periodic ? ni : ni - 1; }
  int cell_count() const { return cells_per_row() * nk; }
  // The four corners of cell (i, j) in the order (i,j), (i+1,j), (i+1,j+1), (i,j+1).
  std::array<Vec2, 4> cell(int i, int j) const;
};
// Row j holds map.node(i, v[j]); v as from layer_params (checked: v[0] = 0, v[k] = 1, increasing).
StructuredGrid build_grid(const RingMap& map, const std::vector<double>& v);
// Column i holds map.node(i, v[i][j]); all v[i] of one size.
StructuredGrid build_grid(const RingMap& map, const std::vector<std::vector<double>>& v);

// --- Fold check ---
struct FoldedCell {
  int i = 0, j = 0;
  double worst_corner = 0;  // the smallest oriented corner value (<= 0)
};
// For every cell, the corner value at each of its 4 corners is orient2d(corner, next, previous)
// times the expected cell orientation (-inner_orientation): twice the area of the corner
// triangle, positive when unfolded. Its sign is exact (geometry/predicates). A cell with any
// corner value <= 0 is folded (or degenerate); they are listed in order j, then i. A Triangle
// or Pair cell (grid.cell_kind) is checked as its triangles; an Empty one is skipped.
std::vector<FoldedCell> find_folded_cells(const StructuredGrid& grid);
}  // namespace hymesh
