// Advancing-front generation of the interior points of an unstructured zone (paper §3.2, step 3
// of the method; after Lo, 1985). The initial front is the zone's boundary polygon(s); the front
// advances into the zone, one front edge per step, placing points whose spacing follows the
// density function h(x, y). Only points are produced: the triangulation is a later stage.
//
// The algorithm, one numbered step per stage of a step():
//  1. Front = every boundary edge (a, b), oriented with the zone on its left, kept in a priority
//     queue: shortest edge first, ties by a stable edge id (boundary edges in loop order, then
//     new edges in creation order), so the result is deterministic.
//  2. Take the highest-priority edge (a, b) of length L. The ideal point p lies on its
//     perpendicular bisector, on the left, at height sqrt(3)/2 * s: the apex of an equilateral
//     triangle of side s = clamp(min(h(midpoint), 1.3 (σ_a + σ_b)/2), 0.55 L, 1.5 L). h is
//     evaluated once more at that apex and s = clamp(min(s, h(apex)), 0.55 L, 1.5 L), so the size
//     follows a falling h smoothly. σ is the size every point carries: for a boundary point the
//     mean of its two boundary edges, for a generated point the h_p it was accepted with (step 3).
//     The factor 1.3 is a gradation limit: where the boundary is sampled finer than h (a ring's
//     outer row at the leading and trailing edges, a density that grows fast), the triangles grow
//     by at most 30 % a row, along the front as well as away from it, instead of jumping to h,
//     which left slivers where the fine rows met the coarse ones (the paper's front has no such
//     limit; this is our departure).
//  3. Candidates are tried at heights scaled by 1, 0.8, 0.6. A candidate p is judged with the
//     local size h_p = min(h(p), s), the size the front is actually building there: it is
//     rejected when it is outside the zone (even-odd test over all loops), closer than beta*h_p to
//     a boundary segment, or closer than alpha*h_p to an existing point (boundary points
//     included). Judging with h(p) alone would reject every apex of a row built finer than h.
//     The spatial grid answers the three questions without scanning. Every rejection is
//     recorded with its reason and h_p (FrontCandidate::h).
//  4. The first accepted candidate joins the point set and the grid, and the edge (a, b) is
//     replaced in the front by (a, p) and (p, b).
//  5. When the ideal point (height 1) is rejected, an existing point q within alpha*h_p of it that
//     is a front neighbour of a or b (front edge (q, a) or (b, q)) and lies left of (a, b) closes
//     the triangle (a, b, q) instead: (a, b) becomes (a, q) and (q, b), and a new edge meets its
//     reverse in the front and both leave it. This is what turns the zig-zag left by a row of
//     apexes into the next row of the front (without it the front would stop after one row).
//     Of several such q the one nearest to the ideal point is taken.
//  6. When every candidate is rejected and no q closes the edge, the edge is retired: the points
//     already there close it.
//  7. Repeat 2-6 until the front is empty. This terminates: accepted points are pairwise at least
//     alpha*min(h) apart in a bounded zone, so only finitely many are accepted; an accepting step
//     grows the front by one edge, a closing step shrinks it by at least one, a retiring step by
//     one. A hard limit max_points (all points, boundary included) stops the run with
//     limit_reached().
//
// The state is a copyable value (indices, no pointers), so a pipeline can checkpoint it; the
// density function is passed to every step.
#pragma once
#include "geometry/spatial_grid.hpp"
#include "geometry/vec.hpp"
#include "sizing/density.hpp"
#include <array>
#include <cstdint>
#include <vector>

namespace hymesh {

// Closed polygons (last point not repeated), each with the zone on its left: the outer loop
// counter-clockwise, holes (and the outer rows of structured rings) clockwise.
struct FrontZone {
  std::vector<std::vector<Vec2>> loops;
};

struct FrontParams {
  double alpha = 0.75;  // proximity: reject a candidate closer than alpha*h_p to an existing point
  double beta = 0.5;    // clearance: reject a candidate closer than beta*h_p to a boundary segment
  std::size_t max_points = 20'000'000;  // hard limit on points().size(), boundary included
  double cell_size = 0;  // spatial grid cell side; 0 chooses it from the estimated point count
};

enum class CandidateOutcome : std::uint8_t {
  Accepted,
  Outside,             // not inside the zone
  TooCloseToBoundary,  // blocker = boundary segment index
  TooCloseToPoint,     // blocker = point index
  PointLimit,          // would pass, but max_points is reached
};
constexpr std::size_t kCandidateOutcomeCount = 5;
const char* candidate_outcome_name(CandidateOutcome o);

// A front edge: indices into points(); the zone is on the left of a -> b.
struct FrontEdge {
  std::uint32_t a = 0, b = 0;
  std::uint32_t id = 0;  // boundary edges 0..n-1 in loop order, then creation order
};

struct FrontCandidate {
  Vec2 position{0, 0};
  double h = 0;              // h_p = min(h(position), s): the size it is judged by
  double height_factor = 1;  // 1, 0.8, 0.6
  CandidateOutcome outcome = CandidateOutcome::Accepted;
  std::int64_t blocker = -1;  // the point or boundary segment that rejected it
  double blocker_distance = 0;
};

// What the last step() did, for drawing and narration.
struct FrontStepRecord {
  bool valid = false;  // false before the first step
  FrontEdge edge;      // the active edge
  double edge_length = 0;
  double size = 0;  // s, the side of the ideal equilateral triangle
  Vec2 midpoint{0, 0};
  std::vector<FrontCandidate> candidates;  // in the order tried
  bool accepted = false;
  std::uint32_t new_point = 0;  // index of the accepted point
  std::int64_t closing_point = -1;  // step 5: the existing point q that closed the edge, or -1
  std::uint32_t cancelled_edges = 0;  // step 5: front edges that met their reverse (0..2)
  // The proximity circle of the last candidate tried: centre and alpha*h_p.
  Vec2 circle_centre{0, 0};
  double circle_radius = 0;
};

class AdvancingFront {
 public:
  // h sizes the spatial grid (its cell follows the estimated point count). Throws
  // std::invalid_argument for a loop with fewer than 3 points or a non-finite coordinate.
  AdvancingFront(const FrontZone& zone, const DensityFunction& h, const FrontParams& params = {});

  // Processes one front edge (steps 2-6). No effect when done().
  void step(const DensityFunction& h);
  // Steps until done().
  void run(const DensityFunction& h);

  bool done() const { return limit_reached_ || live_edges_ == 0; }
  bool limit_reached() const { return limit_reached_; }
  double progress() const;  // processed / (processed + front size)

  // Boundary points first (loop order, the input points bitwise), then generated points.
  const std::vector<Vec2>& points() const { return grid_.points(); }
  std::size_t boundary_point_count() const { return boundary_points_; }
  // points() index where loop l starts (loop_offsets().back() == boundary_point_count()).
  const std::vector<std::uint32_t>& loop_offsets() const { return loop_offsets_; }
  std::size_t generated_count() const { return points().size() - boundary_points_; }
  std::size_t edges_processed() const { return processed_; }
  std::size_t edges_retired() const { return retired_; }
  std::size_t edges_closed() const { return closed_; }  // by an existing point (step 5)
  std::size_t front_size() const { return live_edges_; }
  // The current front, ordered by edge id.
  std::vector<FrontEdge> front_edges() const;
  // Candidates tried so far, by outcome (index = CandidateOutcome).
  const std::array<std::size_t, kCandidateOutcomeCount>& outcome_counts() const { return outcome_counts_; }

  const FrontStepRecord& last_step() const { return last_; }
  const FrontParams& params() const { return params_; }
  // Boundary segment i joins points i and its successor in the same loop (as edge id i).
  const SpatialGrid& grid() const { return grid_; }

 private:
  struct QueuedEdge {
    double length;
    FrontEdge edge;
  };
  struct LowerPriority {  // heap order: shortest first, then smallest id
    bool operator()(const QueuedEdge& x, const QueuedEdge& y) const {
      return x.length != y.length ? x.length > y.length : x.edge.id > y.edge.id;
    }
  };
  // Every point starts at most one front edge: the initial loops give each point one, an
  // accepted point gets one, and replacing or closing an edge never gives a point a second one.
  // So the front is stored per point: out_target_[a] = b for the front edge (a, b), -1 if none.
  bool in_front(std::uint32_t a, std::uint32_t b) const { return out_target_[a] == std::int32_t(b); }
  bool is_live(const FrontEdge& e) const { return out_target_[e.a] == std::int32_t(e.b) && out_id_[e.a] == e.id; }
  void remove_edge(std::uint32_t a);
  void push_edge(std::uint32_t a, std::uint32_t b);
  // Adds (a, b) to the front, or removes (b, a) when that is in the front; returns true if removed.
  bool add_or_cancel(std::uint32_t a, std::uint32_t b);
  FrontCandidate judge(Vec2 p, double hp) const;
  std::int64_t find_closing_point(const FrontEdge& e, Vec2 ideal, double radius) const;

  FrontParams params_;
  SpatialGrid grid_;
  std::vector<float> sizes_;  // per point: the size it was made with (step 2's gradation limit)
  std::vector<QueuedEdge> heap_;  // may hold edges that already left the front (see is_live)
  std::vector<std::int32_t> out_target_;  // per point
  std::vector<std::uint32_t> out_id_;     // per point: id of its front edge
  std::size_t live_edges_ = 0;
  std::vector<std::uint32_t> loop_offsets_;
  std::size_t boundary_points_ = 0;
  std::uint32_t next_edge_id_ = 0;
  std::size_t processed_ = 0, retired_ = 0, closed_ = 0;
  bool limit_reached_ = false;
  std::array<std::size_t, kCandidateOutcomeCount> outcome_counts_{};
  FrontStepRecord last_;
};

}  // namespace hymesh
