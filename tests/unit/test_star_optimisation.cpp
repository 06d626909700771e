// The max-min angle search of one node's star (src/core/mesh/star_optimisation.hpp).
#include "mesh/star_optimisation.hpp"
#include <catch2/catch.hpp>
#include <cmath>

using namespace hymesh;

namespace {

// A regular hexagon of radius 1 round node 0, fanned into six counter-clockwise triangles.
struct Hexagon {
  std::vector<Vec2> points;
  std::vector<std::array<int, 3>> triangles;
  Hexagon() {
    points.push_back({0, 0});
    for (int k = 0; k < 6; ++k) points.push_back({std::cos(k * M_PI / 3), std::sin(k * M_PI / 3)});
    for (int k = 0; k < 6; ++k) triangles.push_back({0, 1 + k, 1 + (k + 1) % 6});
  }
};

}  // namespace

TEST_CASE("star optimisation: a node pushed towards an edge comes back to the middle", "[smooth]") {
  Hexagon h;
  h.points[0] = {0.8, 0.1};  // all six triangles still counter-clockwise, two of them slivers
  double before = star_worst_sine(h.points, h.triangles);
  REQUIRE(before > 0);
  REQUIRE(before < std::sin(20 * M_PI / 180));
  REQUIRE(improve_star(h.points, h.triangles, 0));
  double after = star_worst_sine(h.points, h.triangles);
  CHECK(after > before);
  CHECK(after > std::sin(55 * M_PI / 180));  // the centre gives 60 degrees everywhere
  CHECK(norm(h.points[0]) < 0.05);
  // Only the node moved.
  for (int k = 0; k < 6; ++k) CHECK(norm(h.points[size_t(1 + k)]) == Approx(1.0));
}

TEST_CASE("star optimisation: the optimum stays where it is", "[smooth]") {
  Hexagon h;
  CHECK_FALSE(improve_star(h.points, h.triangles, 0));
  CHECK(h.points[0] == Vec2{0, 0});
}

TEST_CASE("star optimisation: an inverted star is reported, and never made worse", "[smooth]") {
  Hexagon h;
  h.points[0] = {1.5, 0};  // outside the hexagon: some triangles clockwise
  CHECK(star_worst_sine(h.points, h.triangles) < 0);
  Vec2 before = h.points[0];
  bool moved = improve_star(h.points, h.triangles, 0);
  if (moved) CHECK(star_worst_sine(h.points, h.triangles) > 0);
  else CHECK(h.points[0] == before);
}
