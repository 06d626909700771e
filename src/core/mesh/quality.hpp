// Element quality (paper §3, step 6 reports the mesh quality): the usual measures, Verdict-style
// scaled Jacobian, edge ratio and equiangle skewness for quads, smallest and largest angle and the
// radius ratio 2 r_in / r_circ for triangles; the statistics of a structured grid; and the
// thresholds that colour an element good, fair or poor, shared by the quality view, the
// histogram figures and the viewer.
#pragma once
#include "geometry/vec.hpp"

namespace hymesh {

// Quality thresholds: a triangle is good from kGoodMinAngleDeg of smallest angle, fair from
// kFairMinAngleDeg, poor below; a quad likewise by its scaled Jacobian. They are bar edges of the
// default histograms (quality_measures() in mesh/hybrid_mesh.hpp).
inline constexpr double kGoodMinAngleDeg = 30.0;
inline constexpr double kFairMinAngleDeg = 20.0;
inline constexpr double kGoodScaledJacobian = 0.7;
inline constexpr double kFairScaledJacobian = 0.4;

struct TriangleQuality {
  double min_angle_deg;
  double max_angle_deg;
  double radius_ratio;  // 2 r_in / r_circ; 1 for equilateral
};
TriangleQuality triangle_quality(Vec2 a, Vec2 b, Vec2 c);
// triangle_quality(a, b, c).radius_ratio, bit for bit, without the angles.
double triangle_radius_ratio(Vec2 a, Vec2 b, Vec2 c);

// What a loop over many triangles needs to find the exact figures of triangle_quality without
// its two atan2: the cosines of the angles triangle_quality measures (the largest cosine of those
// it compares for the smallest angle, the cosine of the one it takes as the largest), each within
// a few units in the last place of the cosine of triangle_quality's angle, and the radius ratio
// bit for bit. A loop orders triangles by these cosines (a smaller angle, a larger cosine) and
// calls triangle_quality only where a comparison is closer than kAngleCosineSlack, far above the
// cosines' error. well_shaped false (a nearly degenerate triangle, where triangle_quality compares
// all three angles): no cosines, ask triangle_quality.
struct TriangleCosines {
  double min_angle_cos = 0, max_angle_cos = 0;
  double radius_ratio = 0;
  bool well_shaped = false;
};
inline constexpr double kAngleCosineSlack = 1e-9;
TriangleCosines triangle_cosines(Vec2 a, Vec2 b, Vec2 c);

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

struct StructuredGrid;  // structured/ring_map.hpp
struct GridQuality {
  Stat scaled_jacobian, edge_ratio, skewness;
  // Along each column: |node(i,j+2) - node(i,j+1)| / |node(i,j+1) - node(i,j)|, j = 0 .. k-2.
  Stat growth_ratio;
};
GridQuality grid_quality(const StructuredGrid& grid);

}  // namespace hymesh
