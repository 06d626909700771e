// Delaunay advancing-front triangulation of a point set in a non-convex, multiply connected planar
// zone (paper §3.2, after S. H. Lo, "Delaunay triangulation of non-convex planar domains", 1989):
// the paper's own triangulator, an alternative to Bowyer–Watson insertion plus boundary recovery.
//
// The front starts as the boundary edges (zone on their left). One step takes the oldest live
// front edge (a, b) (FIFO by edge id, so the order is deterministic) and looks, among the points
// strictly left of a -> b and visible from it, for the point c whose circle through a, b, c
// contains no other such point: the Delaunay point of the edge. A point p is visible when neither
// segment a-p nor b-p crosses a current front edge properly. The triangle (a, b, c) is formed;
// (a, b) leaves the front, and each of (a, c), (c, b) joins it unless its reverse is a front edge,
// in which case both disappear. The front is the boundary of the not yet triangulated region, so
// the result is the constrained Delaunay triangulation of the zone (on a convex zone without
// cocircular points: exactly the Delaunay triangulation).
//
// - All decisions use the exact predicates orient2d and incircle. Candidates are ordered by the
//   position of their circle's centre along the edge normal (exactly: p beats c when p is strictly
//   inside the circle through a, b, c); cocircular ties go to the smaller point index, a total
//   order, so the choice does not depend on the search order. Any tied point gives an empty
//   triangle, so ties never break validity.
// - The points are kept in the point quadtree (geometry/point_quadtree.hpp: one root cell, the
//   points' bounding box, leaves of at most 16 points, so graded point sets cost the same per
//   point as uniform ones). The search visits the leaves nearest to the edge's midpoint
//   first and stops once a leaf is farther than the left part of the best circle found so far
//   (whose farthest point from the midpoint is at most |centre - midpoint| + radius). After each
//   leaf the points that beat the best so far are tested for visibility best first, so usually
//   one test decides. Points enclosed by triangles (their last front edge gone) leave the tree.
//   Front edges are registered in the leaves their bounding box meets, for the visibility test.
// - A step creates exactly one triangle, so a run takes at most 2n + 2 loops steps; beyond that,
//   or when an edge finds no point (an invalid input, e.g. a loop with the zone on its right),
//   the run stops with a status naming the edge. It never loops forever.
//
// The state is a copyable value (indices into flat vectors, no pointers).
#pragma once
#include <array>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "geometry/point_quadtree.hpp"
#include "geometry/vec.hpp"
#include "mesh/delaunay.hpp"  // Circle

namespace hymesh {

enum class DelaunayFrontStatus : std::uint8_t {
  Running,
  Done,               // the front is empty: triangles() covers the zone
  NoPointFound,       // failed_edge() found no visible point on its left (invalid input)
  StepLimit,          // more steps than any triangulation of the points can have
  InconsistentFront,  // a new front edge already was a front edge (overlapping loops)
};
const char* delaunay_front_status_name(DelaunayFrontStatus s);

enum class DelaunayFrontOutcome : std::uint8_t {
  Chosen,         // the Delaunay point of the edge
  NotLeft,        // on the edge's line or to its right
  NotVisible,     // a-p or b-p crosses the front edge blocking_edge properly
  OutsideCircle,  // not strictly inside the circle of the best point found so far (or cocircular
                  // with a larger index); also every point that was the best for a while
};
const char* delaunay_front_outcome_name(DelaunayFrontOutcome o);

// A front edge: indices into points(); the untriangulated region is on the left of a -> b.
struct DelaunayFrontEdge {
  std::uint32_t a = 0, b = 0;
  std::uint32_t id = 0;  // boundary edges 0..B-1 in loop order, then creation order
};

struct DelaunayFrontCandidate {
  std::uint32_t point = 0;
  DelaunayFrontOutcome outcome = DelaunayFrontOutcome::OutsideCircle;
  std::int64_t blocking_edge = -1;  // NotVisible: the id of the crossed front edge
  std::array<std::uint32_t, 2> blocking_segment{0, 0};  // its endpoints
};

// What the last step() did, for a teaching viewer.
struct DelaunayFrontStep {
  bool valid = false;  // false before the first step
  DelaunayFrontEdge edge;  // the active edge
  bool found = false;      // false: no point (status() tells why)
  std::uint32_t chosen = 0;
  Circle circle;  // through a, b and the chosen point (floating point, for drawing)
  std::array<std::uint32_t, 3> triangle{0, 0, 0};  // (a, b, chosen), counter-clockwise
  std::vector<DelaunayFrontCandidate> candidates;  // in the order examined
  std::uint32_t edges_added = 0;      // of (a, c), (c, b): those that joined the front
  std::uint32_t edges_cancelled = 0;  // those that met their reverse (both left the front)
  std::uint32_t leaves_searched = 0;  // quadtree leaves visited, nearest to the midpoint first
  double search_radius = 0;  // every point closer than this to the midpoint was seen
};

class DelaunayFront {
 public:
  // points: the first boundary_count points are the loops, loop l being points
  // [loop_offsets[l], loop_offsets[l+1]) in order with the zone on its left (outer loop
  // counter-clockwise, holes clockwise); loop_offsets[0] == 0 and loop_offsets.back() ==
  // boundary_count (AdvancingFront::points(), boundary_point_count(), loop_offsets()). The other
  // points are interior points. Throws std::invalid_argument for inconsistent offsets, a loop
  // with fewer than 3 points, a non-finite coordinate or more than 2^31 points.
  DelaunayFront(std::vector<Vec2> points, std::size_t boundary_count,
                std::vector<std::uint32_t> loop_offsets);

  // Processes one front edge and records it in last_step(). No effect when done().
  void step();
  // Steps until done(), without recording (last_step() is left as it was).
  void run();

  bool done() const { return status_ != DelaunayFrontStatus::Running; }
  DelaunayFrontStatus status() const { return status_; }
  // The edge that stopped the run (NoPointFound, InconsistentFront).
  const DelaunayFrontEdge& failed_edge() const { return failed_edge_; }
  // Triangles made / the count a triangulation of the zone has (2 I + B - 2 + 2 holes); 1 when
  // the run is Done.
  double progress() const;
  std::size_t expected_triangle_count() const { return expected_triangles_; }
  std::size_t steps() const { return triangles_.size(); }
  std::size_t max_steps() const { return max_steps_; }

  const std::vector<Vec2>& points() const { return tree_.points(); }
  std::size_t boundary_point_count() const { return boundary_count_; }
  const std::vector<std::uint32_t>& loop_offsets() const { return loop_offsets_; }
  // Counter-clockwise vertex triples into points(), in creation order.
  const std::vector<std::array<std::uint32_t, 3>>& triangles() const { return triangles_; }
  std::size_t front_size() const { return live_edges_; }
  // The current front, ordered by edge id.
  std::vector<DelaunayFrontEdge> front_edges() const;
  const DelaunayFrontStep& last_step() const { return last_; }

 private:
  struct Edge {
    std::uint32_t a, b;
    bool alive;
  };
  void process_next_edge(bool record);
  void add_edge(std::uint32_t a, std::uint32_t b);
  void kill_edge(std::uint32_t id);
  std::int64_t find_live_edge(std::uint32_t a, std::uint32_t b) const;
  // Id of a front edge crossing segment p-q properly, -1 if none.
  std::int64_t crossing_front_edge(Vec2 p, Vec2 q);
  void retire_enclosed_point(std::uint32_t p);
  // Sets leaves_scratch_ to the quadtree leaves whose box meets `box`.
  void collect_leaves(const BBox& box);
  static std::uint64_t key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t(a) << 32) | b; }

  PointQuadtree tree_;  // all points (points()); those enclosed by triangles leave it
  std::size_t boundary_count_ = 0;
  std::vector<std::uint32_t> loop_offsets_;

  // Front edges: every edge ever created (dead ones kept, ids stable); per quadtree leaf a linked
  // list of the edges whose bounding box meets the leaf (edge_head_ per node, entry_edge_ /
  // entry_next_; dead ones unlinked when met).
  std::vector<Edge> edges_;
  std::unordered_map<std::uint64_t, std::uint32_t> live_by_key_;
  std::vector<std::int32_t> edge_head_;
  std::vector<std::uint32_t> entry_edge_;
  std::vector<std::int32_t> entry_next_;
  std::vector<std::uint32_t> edge_stamp_;  // visibility-query dedupe
  std::uint32_t stamp_ = 0;
  std::size_t next_edge_ = 0;  // FIFO cursor: every live edge has id >= next_edge_
  std::size_t live_edges_ = 0;

  std::vector<std::uint32_t> front_degree_;  // live front edges at each point

  // Scratch of the searches (contents irrelevant between calls).
  std::vector<std::uint32_t> pending_;
  std::vector<PointQuadtree::QueuedNode> heap_;
  std::vector<std::int32_t> leaves_scratch_;

  std::vector<std::array<std::uint32_t, 3>> triangles_;
  std::size_t expected_triangles_ = 0;
  std::size_t max_steps_ = 0;
  DelaunayFrontStatus status_ = DelaunayFrontStatus::Running;
  DelaunayFrontEdge failed_edge_;
  DelaunayFrontStep last_;
};

}  // namespace hymesh
