// Snapshot tests (Scene text + PNG) of the sub-step drawings (Stage::draw_sub_step): one
// Bowyer-Watson insertion on the square with a hole seen as its locate walk (the triangles
// passed so far and the path), the located triangle, an in-circle test that admits a triangle
// and one that does not (the circle and the verdict), the whole cavity with its boundary, and
// the retriangulation (the step itself); and one candidate of Lo's Delaunay front. Each figure
// is framed as a lesson beat frames it (the follow camera on the scene's focus).
#include "io/domain_json.hpp"
#include "scene/camera.hpp"
#include "snapshot_check.hpp"
#include "stages/pipeline.hpp"
#include <catch2/catch.hpp>

using namespace hymesh;

namespace {

std::shared_ptr<const Domain> square_hole() {
  return std::make_shared<Domain>(read_domain_file(std::string(HYMESH_SOURCE_DIR) + "/lessons/domains/square-hole.json"));
}

void check(const std::string& name, const Pipeline& p) {
  const Scene scene = p.draw();
  snapshot::check_snapshot(name, scene, 640, 480, light_palette(), follow_view(scene.focus, scene.bounds()));
}

// The index of the first event of type E in the step's events at or after `from`, or -1.
template <class E>
int find_index(const std::vector<StepEvent>& events, std::size_t from, bool inside = false) {
  for (std::size_t i = from; i < events.size(); ++i)
    if (const E* e = std::get_if<E>(&events[i])) {
      if constexpr (std::is_same_v<E, event::InCircleTested>)
        if (e->inside != inside || e->triangle[2] < 0) continue;
      return int(i);
    }
  return -1;
}

}  // namespace

TEST_CASE("sub-steps of a Bowyer-Watson insertion: walk, located, in-circle tests, cavity, new triangles",
          "[snapshot][substeps]") {
  Pipeline p(square_hole());
  p.run_to_stage("delaunay");
  const std::uint64_t first = p.step_count();
  // The first insertion from step 150 of the stage on whose walk crosses 4 to 8 triangles: a walk
  // worth seeing that stays local (a walk across the domain would be framed at the domain's size).
  std::uint64_t n = 0;
  std::size_t longest = 0;
  for (std::uint64_t s = first + 150; s <= first + 400 && !n; ++s) {
    p.seek(s);
    const std::size_t w = count_events<event::WalkVisited>(p.events());
    if (w >= 4 && w <= 8) longest = w, n = s;
  }
  REQUIRE(n > 0);
  p.seek(n);
  const std::vector<StepEvent> events = p.events();
  const int walk_mid = int(longest / 2) + 1;  // sub-steps count from 1: events[k - 1] is the last drawn
  const int located = find_index<event::Located>(events, 0) + 1;
  const int admitted = find_index<event::InCircleTested>(events, 0, true) + 1;
  const int refused = find_index<event::InCircleTested>(events, 0, false) + 1;
  const int cavity = find_index<event::CavityFound>(events, 0) + 1;
  REQUIRE(located > 0);
  REQUIRE(admitted > 0);
  REQUIRE(refused > 0);
  REQUIRE(cavity > 0);
  const std::pair<const char*, int> shots[] = {{"substep-walk", walk_mid},
                                               {"substep-located", located},
                                               {"substep-incircle-inside", admitted},
                                               {"substep-incircle-outside", refused},
                                               {"substep-cavity", cavity}};
  for (const auto& [name, k] : shots) {
    INFO(name);
    REQUIRE(p.seek_sub_step(n, std::size_t(k)) == events.size());
    check(name, p);
  }
  p.seek(n);  // the last sub-step: the retriangulated cavity, as the whole step draws it
  check("substep-retriangulated", p);
}

TEST_CASE("sub-step of Lo's Delaunay front: the chosen candidate's in-circle test", "[snapshot][substeps]") {
  PipelineOptions o;
  o.triangulator = PipelineOptions::Triangulator::DelaunayFront;
  Pipeline p(square_hole(), o);
  p.run_to_stage("delaunay");
  const std::uint64_t n = p.step_count() + 300;
  p.seek(n);
  int candidate = -1;  // the last candidate examined: the chosen one, its circle empty
  for (int i = find_index<event::DelaunayCandidate>(p.events(), 0); i >= 0;
       i = find_index<event::DelaunayCandidate>(p.events(), std::size_t(i) + 1))
    candidate = i;
  REQUIRE(candidate > 0);
  REQUIRE(p.seek_sub_step(n, std::size_t(candidate) + 1) > std::size_t(candidate) + 1);
  check("substep-lo-candidate", p);
}
