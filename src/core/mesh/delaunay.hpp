// Delaunay triangulation kernel of the unstructured zone (paper §3.2: the boundary and interior
// points are triangulated by Delaunay insertion, the boundary segments are then made edges of the
// mesh and everything outside the domain and inside the holes is removed).
//
// - Incremental Bowyer–Watson insertion (Bowyer 1981, Watson 1981): locate the point by a
//   visibility walk, collect the cavity of triangles whose circumcircle strictly contains it,
//   connect the cavity boundary to the point. All decisions use the exact predicates orient2d and
//   incircle, so cocircular, collinear and on-edge points are handled exactly. While the
//   triangulation is plain Delaunay (no constraint, no flip yet) the cavity and its boundary are
//   found in one pass without the star-shape safeguard, which cannot trigger then; the new
//   triangles are stored exactly as by the general search, so the output does not depend on it.
// - The unbounded outside is covered by "ghost" triangles: one per convex-hull edge, sharing a
//   symbolic vertex at infinity (kGhostVertex), as in Shewchuk's Triangle and CGAL. A ghost is in
//   conflict with p when p lies strictly outside its hull edge, or on the edge's open segment. No
//   far-away coordinates are ever used, so the convex hull is exactly the hull of the points and
//   can never be corrupted by a super-triangle that is "not far enough".
// - Constrained edges: Sloan's flip algorithm (Sloan 1993) makes a segment an edge by flipping the
//   edges it crosses; Lawson flips then restore the constrained Delaunay property; remove_outside
//   floods from the right side of the oriented boundary segments (and from the ghosts).
// The code: delaunay_insert.cpp (insertion), delaunay_constraints.cpp (flips, recovery, Lawson
// restore, outside removal), delaunay_checks.cpp (accessors and validation).
#pragma once
#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "geometry/vec.hpp"

namespace hymesh {

// Vertex index of the symbolic point at infinity; only ever at position 2 of a ghost triangle.
inline constexpr int kGhostVertex = -1;

// Per-edge flags of Tri::edge.
inline constexpr uint8_t kEdgeConstrained = 1;  // the edge is a constrained segment
inline constexpr uint8_t kEdgeOutsideSide = 2;  // this triangle lies right of the oriented segment

// A triangle: vertices counter-clockwise; nb[k] is the triangle across the edge opposite v[k]
// (the edge v[k+1] -> v[k+2]), -1 where there is none (only after remove_outside, or in the
// compacted copies returned by triangles() at the hull). edge[k] holds the flags of that edge.
struct Tri {
  std::array<int, 3> v{-1, -1, -1};
  std::array<int, 3> nb{-1, -1, -1};
  std::array<uint8_t, 3> edge{0, 0, 0};
  bool is_ghost() const { return v[2] == kGhostVertex; }
  bool operator==(const Tri&) const = default;
};

struct Circle {
  Vec2 center{0, 0};
  double radius = 0;
};

enum class InsertStatus {
  Inserted,   // the point is a vertex of the triangulation now
  Duplicate,  // the point coincides with an inserted one (duplicate_of); nothing changed
  Deferred,   // all points so far are collinear: kept until a point off their line arrives
};

// One in-circle test of the cavity search: a triangle (v[2] == kGhostVertex: a ghost, whose
// "circle" is the half-plane outside its hull edge; circle is then unset) and whether the point
// lies strictly inside its circumcircle (it then joins the cavity).
struct ConflictTest {
  std::array<int, 3> v{-1, -1, -1};
  bool in_conflict = false;
  Circle circle;
};

// What one insertion did, for a teaching viewer (empty vectors in batch mode). Only finite
// triangles are listed; ghost triangles have no drawable shape (outside_hull tells that the
// cavity reached the outside of the convex hull).
struct InsertResult {
  InsertStatus status = InsertStatus::Inserted;
  int duplicate_of = -1;
  bool outside_hull = false;
  // Vertices of the triangle containing the point (v[2] == kGhostVertex: outside the hull).
  std::array<int, 3> located{-1, -1, -1};
  std::vector<std::array<int, 3>> cavity;  // triangles destroyed (circumcircle contains the point)
  std::vector<Circle> cavity_circles;      // their circumcircles (floating point, for drawing)
  std::vector<std::array<int, 3>> created; // triangles connecting the cavity boundary to the point
  // The sub-steps (the viewer's "sub-step" granularity): the triangles the walk passed through
  // before reaching `located`, in order, and every in-circle test of the cavity search in the
  // order made (the located triangle, and the other side of an edge p lies on, join untested).
  std::vector<std::array<int, 3>> walk;
  std::vector<ConflictTest> tests;
};

enum class RecoverStatus {
  Recovered,          // the segment is an edge now and marked constrained
  VertexOnSegment,    // `vertex` lies exactly on the open segment: split the segment there
  CrossesConstraint,  // the segment crosses the constrained edge `blocking_edge`
  NotInserted,        // an endpoint is not a vertex of the triangulation (or a == b)
  Failed,             // no flip possible (cannot happen for a valid triangulation)
};

struct RecoverResult {
  RecoverStatus status = RecoverStatus::Recovered;
  int vertex = -1;
  std::array<int, 2> blocking_edge{-1, -1};
  int flips = 0;
};

// One edge flip: the diagonal `removed` of a convex quadrilateral replaced by `added`.
struct FlipEvent {
  std::array<int, 2> removed{-1, -1};
  std::array<int, 2> added{-1, -1};
};

// The state of one step-by-step recovery of segment a -> b (see Triangulation::step_recovery).
class EdgeRecovery {
 public:
  int a() const { return a_; }
  int b() const { return b_; }
  bool done() const { return done_; }
  const RecoverResult& result() const { return result_; }
  // Edges still crossing the segment (vertex pairs), in the order they will be tried.
  const std::deque<std::array<int, 2>>& crossing() const { return crossing_; }

 private:
  friend class Triangulation;
  int a_ = -1, b_ = -1;
  bool done_ = false;
  int failed_attempts_ = 0;
  std::deque<std::array<int, 2>> crossing_;
  RecoverResult result_;
};

class Triangulation {
 public:
  Triangulation() = default;
  explicit Triangulation(std::vector<Vec2> points);

  // Appends a point (not inserted yet); returns its index.
  int add_point(Vec2 p);
  // Batch mode: insert() records nothing in its InsertResult (for speed).
  void set_batch(bool batch) { batch_ = batch; }
  bool batch() const { return batch_; }

  // Bowyer–Watson insertion of points()[point_index]. Throws std::logic_error after
  // remove_outside() or for an index out of range.
  InsertResult insert(int point_index);
  // Inserts all the given indices in that order without recording.
  void insert_all(const std::vector<int>& order);

  // Step-by-step Sloan recovery: begin, then step until done(); each step performs one flip
  // (reported in *flip when given). The segment is oriented: the domain is on its left.
  EdgeRecovery begin_recovery(int a, int b);
  bool step_recovery(EdgeRecovery& recovery, FlipEvent* flip = nullptr);
  // All steps at once; on_flip (optional) sees every flip.
  RecoverResult recover_edge(int a, int b,
                             const std::function<void(const FlipEvent&)>& on_flip = {});
  // Lawson flips of every non-locally-Delaunay edge that is not constrained; returns the count.
  int restore_delaunay_except_constraints(const std::function<void(const FlipEvent&)>& on_flip = {});
  // Deletes the ghosts, every triangle on the right of a constrained segment, the triangles
  // containing any of `hole_seeds`, and everything connected to those without crossing a
  // constrained edge; compacts the storage. Returns the number of finite triangles removed.
  int remove_outside(const std::vector<Vec2>& hole_seeds = {});
  // What remove_outside(hole_seeds) would delete, without deleting it: 1 per raw_triangles()
  // entry that is outside (ghosts included), so a figure can mark them before they vanish.
  std::vector<uint8_t> outside_marks(const std::vector<Vec2>& hole_seeds = {}) const;

  // "" when the structure is valid, otherwise the first problem found.
  std::string check_topology() const;
  // Every edge between two finite triangles passes the exact empty-circle test (constrained
  // ones skipped when ignore_constrained) and the hull is convex.
  bool is_locally_delaunay(bool ignore_constrained = true) const;

  bool has_edge(int a, int b) const;
  bool is_constrained(int a, int b) const;
  bool is_vertex(int point_index) const;
  bool outside_removed() const { return outside_removed_; }

  const std::vector<Vec2>& points() const { return points_; }
  // Finite triangles only, renumbered densely; nb is -1 where the neighbour was a ghost.
  std::vector<Tri> triangles() const;
  // The storage as is, ghosts included (indices as used in nb).
  const std::vector<Tri>& raw_triangles() const { return tris_; }
  int triangle_count() const { return finite_count_; }
  int hull_edge_count() const { return static_cast<int>(tris_.size()) - finite_count_; }

 private:
  enum PointState : uint8_t { kNotInserted, kPending, kVertex, kSkipped };

  // The constrained edge p splits, when it lies on one: its ends u -> w (as seen from the located
  // triangle), the triangle on its other side and the flags of both directed halves.
  struct SplitEdge {
    int u = -1, w = -1, other = -1;
    uint8_t flags_here = 0, flags_there = 0;
  };

  InsertResult insert_collinear_phase(int point_index);
  // The three steps of insert() (delaunay_insert.cpp).
  int locate_for_insert(int point_index, Vec2 p, int* split_slot, InsertResult& result);
  SplitEdge collect_cavity(Vec2 p, int located, int split_slot, InsertResult& result);
  void stitch(int point_index, const SplitEdge& split, InsertResult& result);
  void build_initial(int apex);
  int locate(Vec2 p) const;
  // trace (narrate mode only; nullptr in batch mode): receives the triangles passed through.
  int walk(Vec2 p, int* on_edge, std::vector<std::array<int, 3>>* trace = nullptr) const;
  int locate_by_scan(Vec2 p) const;
  bool in_conflict(int t, Vec2 p) const;
  uint32_t new_stamp();
  // tests (nullptr in batch mode): receives every in-circle test, in the order made.
  void grow_cavity(size_t from, Vec2 p, std::vector<ConflictTest>* tests);
  void collect_cavity_delaunay(Vec2 p, std::vector<ConflictTest>* tests);
  void collect_cavity_general(Vec2 p, int located, int split_other, std::vector<ConflictTest>* tests);
  int find_directed_edge(int a, int b, int* slot) const;
  void set_edge_flags(int t, int k, uint8_t flags_here, uint8_t flags_there);
  bool flip_is_convex(int t, int k) const;
  void flip(int t, int k);
  void mark_constrained(int a, int b);
  void finish_recovery(EdgeRecovery& recovery);
  Circle circumcircle(const Tri& t) const;

  std::vector<Vec2> points_;
  std::vector<uint8_t> point_state_;
  std::vector<int> vertex_tri_;  // one triangle incident to each vertex, -1 if none
  std::vector<int> pending_;     // collinear points waiting for the first triangle
  std::vector<Tri> tris_;
  int finite_count_ = 0;
  int last_ = -1;  // a finite triangle created by the last insertion (walk start)
  bool batch_ = false;
  bool outside_removed_ = false;
  // No constraint and no flip so far: the triangulation is exactly Delaunay, which lets insert()
  // use the one-pass cavity search (see collect_cavity_delaunay).
  bool plain_delaunay_ = true;

  // Scratch (contents irrelevant between calls; copied with the value, harmless).
  std::vector<uint32_t> mark_;
  uint32_t stamp_ = 0;
  std::vector<int> cavity_;
  std::vector<int> rejected_;  // neighbours of the cavity tested and not in conflict
  struct BoundaryEdge {
    int u, w, outer, outer_slot;
    uint8_t flags;
  };
  std::vector<BoundaryEdge> boundary_;
  std::vector<int> next_, prev_;           // neighbours of the new triangles around the point
  std::vector<int> starts_at_, ends_at_;  // by vertex; allocated only for a large cavity
};

}  // namespace hymesh
