// The mathematics of a structured zone (paper §3.1, as corrected in /work/shared/paper/NOTES.md):
// the map H from the unit square onto the ring between an inner loop (points P_i, the polyline
// r'(u), eqs. 1-5) and an outer loop (points Q_i, the closed B-spline s'(u), eqs. 6-12),
// H(u,v) = r'(u)(1-v) + s'(u)v (eqs. 13-16), and the grid nodes P_ij = H(t_i/m, v_j) (eq. 17 as
// corrected). Around it: matching the two loops (u = 0 on both must face each other), layer
// distributions v_j (uniform, geometric, two-sided tanh), the grid, a fold check with exact
// predicates, per-quad quality, and an offset loop to serve as the outer loop of a ring.
// Pure values and functions: no stage state, no drawing; the stage code calls these.
#pragma once
#include "geometry/curve.hpp"
#include "geometry/vec.hpp"
#include <array>
#include <optional>
#include <utility>
#include <vector>

namespace hymesh {

// The signed area of the closed polygon pts (shoelace formula), > 0 when it runs CCW.
double signed_area(const std::vector<Vec2>& pts);

// How the outer points Q_i define s (eq. 6).
//  - Interpolate: s is the closed periodic B-spline *through* the Q_i at their chord-length
//    parameters. This is the default because then eq. 12, s'(tau_i/M) = Q_i, holds, and the
//    outer loop of the ring really passes through the points the user (or stage 1) put there,
//    so a neighbouring unstructured zone meets the ring on its own boundary points.
//  - ControlPoints: eq. 6 as printed, the Q_i are the control points of a closed periodic
//    B-spline (knots from the chord parameters of the control polygon, eqs. 7-8 with a periodic
//    instead of a clamped knot vector). The curve is smoother but does not pass through the Q_i,
//    so eq. 12 does not hold; u = 0 is placed at the Greville abscissa of Q_0.
enum class OuterReading { Interpolate, ControlPoints };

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
  // Eq. 17 corrected: the node of column i (periodic in i) at height v, H(t_i/m, v).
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

// --- Layer distributions: v_0 = 0 < v_1 < ... < v_k = 1 ---
enum class LayerKind { Uniform, Geometric, Tanh };
struct LayerSpec {
  LayerKind kind = LayerKind::Uniform;
  int layers = 1;  // k
  // Geometric only: the height of the first layer in length units. When set, the growth ratio is
  // solved for so that the first layer has this height; otherwise `ratio` is used.
  std::optional<double> first_height;
  double ratio = 1.2;      // Geometric: height of layer j+1 / height of layer j
  double tanh_beta = 3.0;  // Tanh: clustering strength (> 0; small beta is nearly uniform)
};
// Uniform: v_j = j/k. Geometric: v_j = (r^j - 1)/(r^k - 1) (r = 1 is uniform); with a first
// height h1, v_1 = h1 / ring_width and r is found by bisection (to ~1e-13 relative, far inside
// the 1% asked for). Tanh (two-sided, Vinokur-like, clustered at both loops):
// v_j = 0.5 (1 + tanh(beta (j/k - 0.5)) / tanh(beta/2)).
// ring_width is only used for a first height. Throws std::invalid_argument for k < 1, a
// non-positive ratio or beta, or a first height that cannot be met (h1 >= ring_width, or k = 1
// and h1 != ring_width).
std::vector<double> layer_params(const LayerSpec& spec, double ring_width);
// The ratio r with (r - 1)/(r^k - 1) = v1 (0 < v1 < 1, k >= 2).
double geometric_ratio_for_first_layer(double v1, int k);

// One v-vector per column i. The ring width varies with u, so with a first height each column
// gets its own ratio from width_i = |s'(u_i) - r'(u_i)|; the first cell is then exactly h1 long
// measured along the column (the segment from P_i to s'(u_i)); its height normal to the inner
// loop is h1 times the sine of the angle between column and loop, which is 1 on a straight ring.
// Without a first height every column gets layer_params(spec, width) (identical vectors).
std::vector<std::vector<double>> column_layer_params(const RingMap& map, const LayerSpec& spec);

// --- The grid ---
struct StructuredGrid {
  int ni = 0;  // columns (N1); with periodic, column ni is column 0 again
  int nk = 0;  // layers k; rows of nodes j = 0 .. k
  bool periodic = true;
  // +1 when the inner row (j = 0) runs CCW, -1 CW. The quad (i,j),(i+1,j),(i+1,j+1),(i,j+1) of
  // an unfolded ring then runs with orientation -inner_orientation.
  int inner_orientation = 1;
  std::vector<Vec2> nodes;  // (nk + 1) * ni, node (i, j) at j * ni + i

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
// corner value <= 0 is folded (or degenerate); they are listed in order j, then i.
std::vector<FoldedCell> find_folded_cells(const StructuredGrid& grid);

// --- Quality ---
struct QuadQuality {
  double scaled_jacobian = 0;  // min over corners of cross(e1,e2)/(|e1||e2|), oriented; 1 best
  double edge_ratio = 0;       // longest / shortest edge (Verdict's "edge ratio"); 1 best
  double skewness = 0;         // equiangle: max(theta_max - 90, 90 - theta_min) / 90; 0 best
};
// Corners a, b, c, d in order; orientation +1 when an unfolded quad runs CCW, -1 when CW.
// Angles are interior angles in (0, 360) so a reflex corner gives skewness > 1.
QuadQuality quad_quality(Vec2 a, Vec2 b, Vec2 c, Vec2 d, int orientation);

struct Stat {
  double min = 0, max = 0, mean = 0;
  int count = 0;  // 0: no values (then min = max = mean = 0)
  void add(double x);
  void finish();  // turns the running sum into the mean
};
struct GridQuality {
  Stat scaled_jacobian, edge_ratio, skewness;
  // Along each column: |node(i,j+2) - node(i,j+1)| / |node(i,j+1) - node(i,j)|, j = 0 .. k-2.
  Stat growth_ratio;
};
GridQuality grid_quality(const StructuredGrid& grid);

// --- Offset loop (an outer loop for a ring around a profile) ---
struct LoopCrossing {
  int segment_a = -1, segment_b = -1;  // segment s runs from point s to point s+1 (mod n)
};
// The first pair (a < b, lexicographic) of edges of the closed polygon that touch or cross,
// adjacent edges counting only when they overlap beyond their common point. Exact predicates,
// O(n^2) with a box test (fine for n < 5000).
std::optional<LoopCrossing> find_self_intersection(const std::vector<Vec2>& loop);
// The first edge pair (edge of a, edge of b) of two closed polygons that touch or cross.
std::optional<LoopCrossing> find_loop_crossing(const std::vector<Vec2>& a,
                                               const std::vector<Vec2>& b);

struct OffsetLoop {
  std::vector<Vec2> points;  // one per inner point, same orientation, same start
  std::optional<LoopCrossing> self_intersection;  // set when the result is not a simple loop
  std::optional<LoopCrossing> inner_crossing;     // (inner edge, offset edge) when they meet
  bool ok() const { return !self_intersection && !inner_crossing; }
};
// Each inner point moved by `distance` along its averaged unit normal (the mean of the unit
// normals of its two edges), outwards: away from the region the inner loop encloses, whichever
// way round it runs, since the ring lies outside the inner profile. Then `smoothing_passes`
// Laplacian passes (Jacobi, q += 0.5 (mean of neighbours - q)), each followed by putting q_i
// back at `distance` from P_i along its smoothed direction: this rounds off the corner a sharp
// trailing edge leaves without pulling the loop in (every |Q_i - P_i| stays `distance`). The
// result is checked for self-intersection and for crossing the inner loop; both are reported,
// not repaired.
OffsetLoop offset_loop(const std::vector<Vec2>& inner, double distance, int smoothing_passes);

}  // namespace hymesh
