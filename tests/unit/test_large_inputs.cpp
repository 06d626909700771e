// The indexed checks that keep large inputs from being quadratic agree with the brute force they
// replace, on random inputs large enough to fill many leaves of their trees: the first contact of
// find_first_contact with testing every pair in order, PolygonSet::containing with
// point_in_polygon on every polygon, the density's point-source search with a scan over every
// point (the same double, not merely close), loop_signed_area with the area of loop_polygon;
// and the memory budget refuses what does not fit, with the figures.
#include "domain/domain.hpp"
#include "geometry/polygon.hpp"
#include "geometry/predicates.hpp"
#include "io/domain_json.hpp"
#include "sizing/density.hpp"
#include "sizing/memory_estimate.hpp"

#include "brute_force_contacts.hpp"
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <tuple>

using namespace hymesh;
using testing::at;
using testing::first_pair;

namespace {

// A star-shaped loop round c: simple, so without contacts unless another loop meets it.
std::vector<Vec2> star(std::mt19937& rng, Vec2 c, double r, int n) {
  std::uniform_real_distribution<double> radius(0.3 * r, r);
  std::vector<Vec2> loop;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    const double s = radius(rng);
    loop.push_back({c.x + s * std::cos(t), c.y + s * std::sin(t)});
  }
  return loop;
}

}  // namespace

TEST_CASE("large inputs: the tree's first contact is that of testing every pair", "[polygon][large]") {
  std::mt19937 rng(2024);
  int contacts = 0, clean = 0;
  for (int trial = 0; trial < 300; ++trial) {
    INFO("trial " << trial);
    std::vector<std::vector<Vec2>> loops;
    if (trial % 3 == 0) {
      // Small integer coordinates: crossings, collinear overlaps and shared vertices are common.
      std::uniform_int_distribution<int> coordinate(0, 12 + trial % 30);
      const int count = 1 + trial % 4;
      for (int l = 0; l < count; ++l) {
        std::vector<Vec2> loop;
        const int n = 20 + int(rng() % 60);
        while (int(loop.size()) < n) {
          const Vec2 p{double(coordinate(rng)), double(coordinate(rng))};
          if (loop.empty() || !(loop.back() == p)) loop.push_back(p);
        }
        loops.push_back(loop);
      }
    } else {
      // Stars on a grid, some overlapping their neighbours: most trials have no contact at all.
      const int side = 2 + trial % 4;
      const double r = trial % 3 == 1 ? 0.45 : 0.62;
      for (int i = 0; i < side; ++i)
        for (int j = 0; j < side; ++j) loops.push_back(star(rng, {double(i), double(j)}, r, 12 + int(rng() % 40)));
    }
    const auto expected = first_pair(loops);
    const auto found = find_first_contact(loops);
    REQUIRE(found.has_value() == expected.has_value());
    if (!found) {
      ++clean;
      continue;
    }
    ++contacts;
    CHECK(std::tuple{found->loop_a, found->edge_a, found->loop_b, found->edge_b} == *expected);
  }
  CHECK(contacts > 50);
  CHECK(clean > 50);
}

TEST_CASE("large inputs: PolygonSet gives point_in_polygon's answer for every polygon", "[polygon][large]") {
  std::mt19937 rng(77);
  for (int trial = 0; trial < 40; ++trial) {
    INFO("trial " << trial);
    std::vector<std::vector<Vec2>> polys;
    const int side = 2 + trial % 5;
    for (int i = 0; i < side; ++i)
      for (int j = 0; j < side; ++j) polys.push_back(star(rng, {double(i), double(j)}, 0.7, 8 + int(rng() % 30)));
    if (trial % 2) {  // integer vertices too, so that query points fall on vertices and edges
      std::uniform_int_distribution<int> coordinate(-1, side);
      std::vector<Vec2> loop;
      while (loop.size() < 30) loop.push_back({double(coordinate(rng)), double(coordinate(rng))});
      polys.push_back(loop);
    }
    const PolygonSet set(polys);
    std::uniform_real_distribution<double> u(-1.0, double(side));
    std::uniform_int_distribution<int> k(-1, side);
    for (int q = 0; q < 300; ++q) {
      const Vec2 p = q % 3 == 0 ? Vec2{double(k(rng)), double(k(rng))}
                     : q % 3 == 1 ? polys[rng() % polys.size()][0]
                                  : Vec2{u(rng), u(rng)};
      std::vector<int> expected;
      for (size_t l = 0; l < polys.size(); ++l)
        if (point_in_polygon(polys[l], p)) expected.push_back(int(l));
      REQUIRE(set.containing(p) == expected);
    }
  }
}

TEST_CASE("large inputs: the point-source tree gives the scan's distance and h bit for bit", "[density][large]") {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 12; ++trial) {
    INFO("trial " << trial);
    DensityTerm t;
    t.kind = DensityTerm::Kind::Distance;
    t.h0 = 0.01;
    t.growth = 0.3;
    t.hmax = trial % 2 ? 0.2 : 0.0;
    // A lattice (exact ties at its cell centres and on its lines) or random points.
    if (trial % 3 == 0) {
      for (int i = 0; i < 40; ++i)
        for (int j = 0; j < 40; ++j) t.points.push_back({0.025 * i, 0.025 * j});
    } else {
      std::uniform_real_distribution<double> u(0.0, 1.0);
      for (int i = 0; i < 200 + trial * 300; ++i) t.points.push_back({u(rng), u(rng)});
    }
    if (trial % 4 == 1) t.segments = {{{0.2, 0.2}, {0.8, 0.3}}, {{0.8, 0.3}, {0.5, 0.9}}};
    for (int s = 0; trial % 4 == 3 && s < 40; ++s) t.segments.push_back({{0.02 * s, 0.5}, {0.02 * s + 0.02, 0.51}});
    std::uniform_real_distribution<double> q(-0.5, 1.5);
    for (int k = 0; k < 3000; ++k) {
      const Vec2 p = k % 4 == 0 ? Vec2{0.0125 + 0.025 * double(k % 40), 0.0125 + 0.025 * double((k / 40) % 40)}
                                : Vec2{q(rng), q(rng)};
      double d = std::numeric_limits<double>::infinity();
      for (Vec2 s : t.points) d = std::min(d, dist(p, s));
      for (const auto& [a, b] : t.segments) d = std::min(d, point_segment_distance(p, a, b));
      double h = t.h0 + t.growth * d;
      if (t.hmax > 0) h = std::min(h, t.hmax);
      REQUIRE(t.distance_to_sources(p) == d);
      REQUIRE(t.evaluate(p) == h);
      // Under another term's value the result is exact below it and at least it otherwise.
      const double below = 0.05;
      const double hb = t.evaluate_below(p, below);
      if (h < below) REQUIRE(hb == h);
      else REQUIRE(hb >= below);
    }
  }
}

TEST_CASE("large inputs: loop_signed_area is the area of loop_polygon", "[domain][large]") {
  for (const char* name : {"square-hole", "annulus", "naca0012", "four-curves", "e211"}) {
    INFO(name);
    const Domain d = read_domain_file(std::string(HYMESH_SOURCE_DIR) + "/lessons/domains/" + name + ".json");
    for (const Loop& l : d.loops) {
      const double expected = polygon_signed_area(loop_polygon(l, 64));
      CHECK(loop_signed_area(l, 64) == Approx(expected).epsilon(1e-12));
    }
  }
}

TEST_CASE("memory budget: refused with the figures when the estimate does not fit", "[estimate]") {
  Domain d = read_domain_file(std::string(HYMESH_SOURCE_DIR) + "/lessons/domains/square-hole.json");
  CHECK_NOTHROW(enforce_memory_budget(d, 1e6, kBatchBytesPerElement, {1e9, 1e9}));
  CHECK_NOTHROW(enforce_memory_budget(d, 1e6, kBatchBytesPerElement, {}));  // nothing known
  try {
    enforce_memory_budget(d, 1e7, kSteppingBytesPerElement, {2e9, std::nullopt});
    FAIL("no OutOfMemoryError");
  } catch (const OutOfMemoryError& e) {
    CHECK(std::string(e.what()).find("square-hole.json: density: about 1e+07 elements need about 19073 MiB (2000 bytes "
                                     "each), more than the 1907 MiB available (under ulimit -v / ulimit -d)") !=
          std::string::npos);
  }
  CHECK_THROWS_AS(enforce_memory_budget(d, 1e7, kBatchBytesPerElement, {std::nullopt, 1e9}), OutOfMemoryError);
  const AvailableMemory avail = available_memory();
  REQUIRE(avail.resident);  // Linux: MemAvailable
  CHECK(*avail.resident > 0);
}
