// The one loop-crossing check (geometry/polygon.hpp): its tree finds the same first contact as
// testing every pair of edges in order, on random loops full of crossings, collinear overlaps and
// shared vertices (small integer coordinates make such contacts common).
#include "geometry/polygon.hpp"
#include "geometry/predicates.hpp"

#include "brute_force_contacts.hpp"
#include <catch2/catch.hpp>

#include <random>
#include <tuple>

using namespace hymesh;
using testing::at;
using testing::first_pair;

namespace {

std::vector<Vec2> random_loop(std::mt19937& rng, int n) {
  std::uniform_int_distribution<int> coordinate(0, 6);
  std::vector<Vec2> loop;
  while (int(loop.size()) < n) {
    const Vec2 p{double(coordinate(rng)), double(coordinate(rng))};
    if (loop.empty() || !(loop.back() == p)) loop.push_back(p);
  }
  return loop;
}

}  // namespace

TEST_CASE("polygon: the tree finds the first contact of testing every pair", "[polygon]") {
  std::mt19937 rng(12345);
  int contacts = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<std::vector<Vec2>> loops;
    const int count = 1 + trial % 3;
    for (int l = 0; l < count; ++l) loops.push_back(random_loop(rng, 3 + int(rng() % 6)));
    INFO("trial " << trial);
    const auto expected = first_pair(loops);
    const auto found = find_first_contact(loops);
    REQUIRE(found.has_value() == expected.has_value());
    if (!found) continue;
    ++contacts;
    CHECK(std::tuple{found->loop_a, found->edge_a, found->loop_b, found->edge_b} == *expected);
  }
  CHECK(contacts > 100);
}

TEST_CASE("polygon: self-intersection and loop crossing are the two kinds of contact", "[polygon]") {
  const std::vector<Vec2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<Vec2> shifted{{0.5, 0.5}, {2, 0.5}, {2, 2}, {0.5, 2}};
  CHECK_FALSE(find_self_intersection(square));
  CHECK_FALSE(find_loop_crossing(square, {{2, 2}, {3, 2}, {3, 3}}));
  const auto c = find_loop_crossing(square, shifted);
  REQUIRE(c);
  CHECK(c->segment_a == 1);  // square edge (1,0)-(1,1) meets shifted edge (0.5,0.5)-(2,0.5)
  CHECK(c->segment_b == 0);
  CHECK(polygon_signed_area(square) == 1.0);
}

TEST_CASE("the signed area of a loop small against its distance from the origin keeps its sign", "[polygon]") {
  // With the shoelace terms taken about the origin they are about 1 each and cancel to rounding
  // noise: a counter-clockwise square 1e-8 across at (1, 1) came out clockwise.
  for (double side : {1e-6, 1e-8, 1e-10, 1e-12}) {
    INFO(side);
    const std::vector<Vec2> square{{1, 1}, {1 + side, 1}, {1 + side, 1 + side}, {1, 1 + side}};
    CHECK(polygon_signed_area(square) == Approx(side * side).epsilon(1e-3));
  }
}
