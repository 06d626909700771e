// Stage 4 (paper §3.2): the Delaunay triangulation of the zone's points. Bowyer-Watson insertion
// with exact predicates (mesh/delaunay.hpp; the set-up step orders the points in BRIO rounds,
// then one step inserts one point), the standard alternative to the paper's own triangulator; or,
// with Triangulator::DelaunayFront, Lo's Delaunay advancing front (mesh/delaunay_front.hpp; one
// step makes one triangle), which is constrained to the zone from the start, so its result is the
// zone's mesh at once and the recovery stage has nothing to do.
#pragma once
#include "mesh/delaunay.hpp"
#include "mesh/delaunay_front.hpp"
#include "stages/stage.hpp"
#include <array>
#include <optional>
#include <vector>

namespace hymesh {

// The zone's triangles (counter-clockwise, into points; the zone's boundary points first), once
// they are constrained to the zone: made by Lo's front at its end or by the recovery stage, then
// taken over and smoothed by the smoothing stage.
struct ZoneMesh {
  bool complete = false;
  std::vector<Vec2> points;
  std::vector<std::array<int, 3>> triangles;

  void fingerprint(StateHasher& h) const { h.put(int(complete)), h.put(points), h.put(triangles); }
  std::size_t bytes() const { return heap_bytes(points) + heap_bytes(triangles); }
};
static_assert(sizeof(void*) != 8 || sizeof(ZoneMesh) == 56, "ZoneMesh changed: hash the new field in fingerprint(), count it in bytes()");

struct TriangulationState {
  StageCursor cursor;
  // Bowyer-Watson
  Triangulation triangulation;
  std::vector<int> insert_order;
  std::size_t inserted = 0;
  InsertResult last_insert;
  // Lo's Delaunay front
  std::optional<DelaunayFront> delaunay_front;
  ZoneMesh result;

  void fingerprint(StateHasher& h) const;
  std::size_t bytes() const;
  // Drops the working data (the triangulation with its adjacency, about 30 bytes a triangle;
  // the Delaunay front) once the result has been taken over.
  void release();
  // What taking the result over and release() leave, built without copying the triangulation
  // (for a state a checkpoint shares).
  TriangulationState released() const {
    TriangulationState r;
    r.cursor = cursor;
    r.inserted = inserted;
    return r;
  }
};

class DelaunayStage final : public StageWithState<TriangulationState> {
 public:
  explicit DelaunayStage(PipelineOptions::Triangulator triangulator)
      : lo_front_(triangulator == PipelineOptions::Triangulator::DelaunayFront) {}
  std::string_view name() const override { return "delaunay"; }
  std::string_view title() const override { return lo_front_ ? "Delaunay front (Lo)" : "Delaunay insertion"; }
  bool applies(const PipelineState& state) const override;
  double progress(const PipelineState& state) const override;
  void draw(const PipelineState& state, SceneBuilder& out) const override;
  // Bowyer-Watson: each triangle the walk passes, the located one, each in-circle test, the
  // cavity, the new triangles. Lo's front: the active edge, each candidate's test, the triangle.
  std::size_t sub_step_count(const PipelineState& after) const override;
  void draw_sub_step(const PipelineState& before, const PipelineState& after, std::size_t k,
                     SceneBuilder& out) const override;

 protected:
  void set_up(PipelineState& state) const override;
  void advance(PipelineState& state) const override;
  std::string describe(const PipelineState& state) const override;

 private:
  void advance_delaunay_front(PipelineState& state) const;
  bool lo_front_ = false;  // Lo's Delaunay advancing front instead of Bowyer-Watson
};

// Draws the finite triangles of a triangulation with one role.
void draw_triangulation(const Triangulation& t, SceneBuilder& out, Role role);

}  // namespace hymesh
