// Closed polygons (points given once, the edge from the last point back to the first implied):
// signed area, the even-odd inside test, the simplicity and crossing checks every boundary loop
// goes through (paper §2: boundary loops are simple closed curves that do not cross each other),
// and the offset loop that serves as the outer loop of a structured ring round a profile (§3.1).
// The crossing checks decide with the exact predicates of geometry/predicates.hpp.
#pragma once
#include "geometry/vec.hpp"
#include <memory>
#include <optional>
#include <vector>

namespace hymesh {

// The signed area (shoelace formula), > 0 when the polygon runs counter-clockwise.
double polygon_signed_area(const std::vector<Vec2>& poly);
// Even-odd rule (floating point; for points well inside or outside, e.g. a loop's first point).
bool point_in_polygon(const std::vector<Vec2>& poly, Vec2 p);
// Throws std::invalid_argument ("<what> loop ...") for fewer than 3 points, a non-finite point or
// a zero-length edge.
void check_polygon(const std::vector<Vec2>& poly, const char* what);

// Two edges of closed polygons that touch or cross: edge e of loop l runs from point e to point
// e + 1 (mod n). (loop_a, edge_a) comes before (loop_b, edge_b) in (loop, edge) order.
struct EdgeContact {
  int loop_a = -1, edge_a = -1, loop_b = -1, edge_b = -1;
  bool adjacent = false;  // consecutive edges of one loop folding back along each other
};
// The first contact, in (loop_a, edge_a, loop_b, edge_b) order, among the edges of `loops`:
// consecutive edges of one loop count only when they overlap beyond their common point, every
// other pair when the closed segments share a point. A bounding-box tree over the edges gives
// each edge the later edges whose boxes meet its own, so the cost is about n log n plus the pairs
// whose boxes meet (edges that are long, thin and packed closely side by side along a diagonal
// have many such pairs; no loop of curves flattened as the domain's are comes near).
std::optional<EdgeContact> find_first_contact(const std::vector<std::vector<Vec2>>& loops);

// The point_in_polygon test of many points against many polygons, through a bounding-box tree
// over all their edges: containing(p) visits only the edges whose y-range holds p.y and that
// reach (within a margin far wider than any rounding) to the right of p, and applies to each
// the very expression point_in_polygon does, so the answer is the same bit for bit; the cost
// is about log n plus the edges a ray from p to the right meets. The first four queries scan
// every polygon instead (the tree is built at the fifth), so a domain of few loops does not pay
// for it. Not for concurrent use (containing builds the tree).
class PolygonSet {
 public:
  explicit PolygonSet(const std::vector<std::vector<Vec2>>& polygons);
  ~PolygonSet();
  PolygonSet(const PolygonSet&) = delete;
  PolygonSet& operator=(const PolygonSet&) = delete;
  // The indices, increasing, of the polygons p is inside of (point_in_polygon(polygons[i], p)).
  std::vector<int> containing(Vec2 p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct LoopCrossing {
  int segment_a = -1, segment_b = -1;  // segment s runs from point s to point s+1 (mod n)
};
// The first pair (a < b, lexicographic) of edges of the closed polygon that touch or cross,
// adjacent edges counting only when they overlap beyond their common point.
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
// Those passes act on positions, so below the spacing of the inner points they mostly smooth
// the inner loop's own shape: an offset thinner than the spacing at a sharp trailing edge had
// its lone TE point pulled back past P_0, to the inside (every offset of 0.002 chord and less
// round the shipped NACA0012 crossed it). When the position passes leave a point on the inner
// side of its averaged normal, or a loop that is not simple or crosses the inner loop, the
// passes are run again on the unit directions instead (u_i += 0.5 (mean of neighbours - u_i),
// normalised; Q_i = P_i + distance u_i), which does not depend on the distance's scale.
OffsetLoop offset_loop(const std::vector<Vec2>& inner, double distance, int smoothing_passes);
// The same with a distance per inner point (all > 0): a ring whose thickness varies along the
// loop (structured/ring_thickness.hpp). A constant vector gives offset_loop(inner, d, passes)
// bit for bit.
OffsetLoop offset_loop(const std::vector<Vec2>& inner, const std::vector<double>& distance, int smoothing_passes);

}  // namespace hymesh
