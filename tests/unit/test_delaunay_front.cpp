// Unit tests of the Delaunay advancing-front triangulator (paper §3.2, after Lo 1989): on random
// points in general position in a convex square it gives exactly the Bowyer–Watson triangles; on
// a square with a square hole it gives a valid constrained Delaunay triangulation (inside the zone,
// area, boundary edges, empty circles w.r.t. visible points) equal to Bowyer–Watson + Sloan
// recovery + outside removal; lattices (cocircular ties everywhere) stay valid; the step record is
// coherent; invalid input stops with a status; output is deterministic. [.bench] times 100k points.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "geometry/predicates.hpp"
#include "mesh/delaunay.hpp"
#include "mesh/delaunay_front.hpp"
#include "mesh/hilbert.hpp"

using namespace hymesh;

namespace {

struct TestRng {  // splitmix64: fixed sequences independent of the standard library
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }
  double open_uniform() { return (double(next() >> 11) + 0.5) * 0x1.0p-53; }  // in (0, 1)
};

// The input of the triangulator: loops first (zone on their left), then interior points.
struct Zone {
  std::vector<Vec2> points;
  std::size_t boundary = 0;
  std::vector<std::uint32_t> offsets{0};
  void add_loop(const std::vector<Vec2>& loop) {
    points.insert(points.end(), loop.begin(), loop.end());
    boundary += loop.size();
    offsets.push_back(std::uint32_t(boundary));
  }
  // Boundary segments as index pairs, zone on the left.
  std::vector<std::array<std::uint32_t, 2>> segments() const {
    std::vector<std::array<std::uint32_t, 2>> out;
    for (std::size_t l = 0; l + 1 < offsets.size(); ++l)
      for (std::uint32_t i = offsets[l]; i < offsets[l + 1]; ++i)
        out.push_back({i, i + 1 < offsets[l + 1] ? i + 1 : offsets[l]});
    return out;
  }
};

// The boundary of the square [lo, hi]^2, counter-clockwise from (lo, lo), with `per_side` random
// points on each side (plus the corners); clockwise when `clockwise`.
std::vector<Vec2> square_loop(double lo, double hi, std::size_t per_side, TestRng& rng, bool clockwise) {
  std::vector<Vec2> loop;
  const Vec2 corners[4] = {{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}};
  for (int side = 0; side < 4; ++side) {
    std::vector<double> t;
    for (std::size_t i = 0; i < per_side; ++i) t.push_back(rng.open_uniform());
    std::sort(t.begin(), t.end());
    const Vec2 a = corners[side], b = corners[(side + 1) % 4];
    loop.push_back(a);
    for (double s : t) {
      Vec2 p = a + s * (b - a);
      if (side % 2 == 0) p.y = a.y;  // keep the side exactly straight
      else p.x = a.x;
      loop.push_back(p);
    }
  }
  if (clockwise) std::reverse(loop.begin(), loop.end());
  return loop;
}

Zone random_square(std::size_t interior, std::size_t per_side, std::uint64_t seed) {
  TestRng rng{seed};
  Zone z;
  z.add_loop(square_loop(0, 1, per_side, rng, false));
  for (std::size_t i = 0; i < interior; ++i) z.points.push_back({rng.open_uniform(), rng.open_uniform()});
  return z;
}

bool in_hole(Vec2 p, double lo, double hi) { return p.x >= lo && p.x <= hi && p.y >= lo && p.y <= hi; }

Zone random_square_with_hole(std::size_t interior, std::size_t per_side, std::uint64_t seed) {
  TestRng rng{seed};
  Zone z;
  z.add_loop(square_loop(0, 1, per_side, rng, false));
  z.add_loop(square_loop(0.35, 0.65, per_side / 2 + 1, rng, true));
  while (z.points.size() < z.boundary + interior) {
    Vec2 p{rng.open_uniform(), rng.open_uniform()};
    if (!in_hole(p, 0.35 - 1e-3, 0.65 + 1e-3)) z.points.push_back(p);
  }
  return z;
}

// Integer lattice on [0, m]^2 (scaled by `scale`), optionally with the square hole [h0, h1]^2.
Zone lattice(int m, double scale, int h0 = 0, int h1 = 0) {
  Zone z;
  auto ring = [&](int lo, int hi, bool clockwise) {
    std::vector<Vec2> loop;
    for (int i = lo; i < hi; ++i) loop.push_back(Vec2{double(i), double(lo)} * scale);
    for (int i = lo; i < hi; ++i) loop.push_back(Vec2{double(hi), double(i)} * scale);
    for (int i = hi; i > lo; --i) loop.push_back(Vec2{double(i), double(hi)} * scale);
    for (int i = hi; i > lo; --i) loop.push_back(Vec2{double(lo), double(i)} * scale);
    if (clockwise) std::reverse(loop.begin(), loop.end());
    return loop;
  };
  z.add_loop(ring(0, m, false));
  if (h1 > h0) z.add_loop(ring(h0, h1, true));
  for (int j = 1; j < m; ++j)
    for (int i = 1; i < m; ++i)
      if (!(h1 > h0 && i >= h0 && i <= h1 && j >= h0 && j <= h1)) z.points.push_back(Vec2{double(i), double(j)} * scale);
  return z;
}

using Triple = std::array<std::uint32_t, 3>;

std::set<Triple> as_sorted_set(const std::vector<Triple>& tris) {
  std::set<Triple> out;
  for (Triple t : tris) {
    std::sort(t.begin(), t.end());
    out.insert(t);
  }
  return out;
}

std::set<Triple> as_sorted_set(const std::vector<Tri>& tris) {
  std::vector<Triple> v;
  for (const Tri& t : tris) v.push_back({std::uint32_t(t.v[0]), std::uint32_t(t.v[1]), std::uint32_t(t.v[2])});
  return as_sorted_set(v);
}

DelaunayFront run_front(const Zone& z) {
  DelaunayFront f(z.points, z.boundary, z.offsets);
  f.run();
  return f;
}

std::vector<Tri> bowyer_watson(const Zone& z) {
  Triangulation t(z.points);
  t.set_batch(true);
  t.insert_all(brio_order(z.points, 7));
  return t.triangles();
}

double area2(const std::vector<Vec2>& p, const Triple& t) { return cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]); }

double polygon_area(const Zone& z) {
  double a = 0;
  for (auto [i, j] : z.segments()) a += cross(z.points[i], z.points[j]);
  return 0.5 * a;
}

// A valid triangulation of the zone: counter-clockwise triangles, each directed edge at most
// once, each interior edge in both directions, each boundary segment exactly once in its own
// direction, the Euler count and the polygon's area.
void check_valid_triangulation(const Zone& z, const std::vector<Triple>& tris, std::size_t expected_count) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  double area = 0;
  for (const Triple& t : tris) {
    REQUIRE(orient2d(z.points[t[0]], z.points[t[1]], z.points[t[2]]) > 0);
    area += 0.5 * area2(z.points, t);
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  std::set<std::pair<std::uint32_t, std::uint32_t>> boundary;
  for (auto [i, j] : z.segments()) {
    boundary.insert({i, j});
    CHECK(directed.count({i, j}) == 1);
    CHECK(directed.count({j, i}) == 0);
  }
  std::size_t bad = 0;
  for (const auto& [e, count] : directed) {
    if (count != 1) ++bad;  // the same directed edge twice: overlapping triangles
    if (!boundary.count(e) && !directed.count({e.second, e.first})) ++bad;  // a hole in the cover
  }
  CHECK(bad == 0);
  CHECK(tris.size() == expected_count);
  CHECK(std::abs(area - polygon_area(z)) <= 1e-12 * std::max(1.0, std::abs(polygon_area(z))));
}

// Every edge between two triangles is locally Delaunay (the opposite vertex not strictly inside).
std::size_t non_delaunay_edges(const Zone& z, const std::vector<Triple>& tris) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> apex;
  for (const Triple& t : tris)
    for (int k = 0; k < 3; ++k) apex[{t[k], t[(k + 1) % 3]}] = t[(k + 2) % 3];
  std::size_t bad = 0;
  for (const auto& [e, c] : apex) {
    auto it = apex.find({e.second, e.first});
    if (it != apex.end() && incircle(z.points[e.first], z.points[e.second], z.points[c], z.points[it->second]) > 0) ++bad;
  }
  return bad;
}

}  // namespace

TEST_CASE("convex square, random points: the same triangles as Bowyer-Watson", "[delaunay-front]") {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    const std::size_t interior = 200 + 300 * seed;
    const Zone z = random_square(interior, 5 + 3 * seed, seed);
    DelaunayFront f = run_front(z);
    INFO("seed " << seed);
    REQUIRE(f.status() == DelaunayFrontStatus::Done);
    CHECK(f.front_size() == 0);
    CHECK(f.progress() == 1.0);
    check_valid_triangulation(z, f.triangles(), f.expected_triangle_count());
    CHECK(as_sorted_set(f.triangles()) == as_sorted_set(bowyer_watson(z)));
  }
}

TEST_CASE("square with a square hole: a constrained Delaunay triangulation of the zone", "[delaunay-front]") {
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    const Zone z = random_square_with_hole(400 * (seed - 10), 12, seed);
    INFO("seed " << seed);
    DelaunayFront f = run_front(z);
    REQUIRE(f.status() == DelaunayFrontStatus::Done);
    const std::vector<Triple>& tris = f.triangles();
    check_valid_triangulation(z, tris, f.expected_triangle_count());
    CHECK(std::abs(polygon_area(z) - (1 - 0.09)) < 1e-12);

    // Inside the zone: no centroid in the hole.
    for (const Triple& t : tris) {
      const Vec2 g = (z.points[t[0]] + z.points[t[1]] + z.points[t[2]]) / 3.0;
      CHECK_FALSE(in_hole(g, 0.35, 0.65));
    }
    // Empty circumcircles: a point strictly inside must be hidden from the triangle by a
    // boundary segment (segment centroid -> point meets a segment not ending at the point).
    const auto segs = z.segments();
    std::size_t visible_inside = 0, hidden_inside = 0;
    for (const Triple& t : tris) {
      const Vec2 g = (z.points[t[0]] + z.points[t[1]] + z.points[t[2]]) / 3.0;
      for (std::uint32_t p = 0; p < z.points.size(); ++p) {
        if (incircle(z.points[t[0]], z.points[t[1]], z.points[t[2]], z.points[p]) <= 0) continue;
        bool hidden = false;
        for (auto [i, j] : segs)
          if (i != p && j != p && segments_intersect(g, z.points[p], z.points[i], z.points[j])) hidden = true;
        ++(hidden ? hidden_inside : visible_inside);
      }
    }
    CHECK(visible_inside == 0);
    CHECK(hidden_inside > 0);  // the hole matters: the plain Delaunay triangulation differs
    CHECK(non_delaunay_edges(z, tris) == 0);

    // The same triangles as Bowyer-Watson + Sloan recovery + Lawson + outside removal.
    Triangulation bw(z.points);
    bw.set_batch(true);
    bw.insert_all(brio_order(z.points, 3));
    for (auto [i, j] : segs) REQUIRE(bw.recover_edge(int(i), int(j)).status == RecoverStatus::Recovered);
    bw.restore_delaunay_except_constraints();
    bw.remove_outside();
    CHECK(as_sorted_set(tris) == as_sorted_set(bw.triangles()));
  }
}

TEST_CASE("lattices (cocircular ties everywhere) give valid triangulations", "[delaunay-front]") {
  SECTION("convex 16x16 lattice") {
    const Zone z = lattice(16, 1.0);
    DelaunayFront f = run_front(z);
    REQUIRE(f.status() == DelaunayFrontStatus::Done);
    CHECK(f.expected_triangle_count() == 2 * 15 * 15 + 64 - 2);
    check_valid_triangulation(z, f.triangles(), f.expected_triangle_count());
    CHECK(non_delaunay_edges(z, f.triangles()) == 0);
  }
  SECTION("scaled 24x24 lattice with an 8x8 hole") {
    const Zone z = lattice(24, 0.1, 8, 16);
    DelaunayFront f = run_front(z);
    REQUIRE(f.status() == DelaunayFrontStatus::Done);
    check_valid_triangulation(z, f.triangles(), f.expected_triangle_count());
    for (const Triple& t : f.triangles()) {
      const Vec2 g = (z.points[t[0]] + z.points[t[1]] + z.points[t[2]]) / 3.0;
      CHECK_FALSE(in_hole(g, 0.8, 1.6));
    }
    CHECK(non_delaunay_edges(z, f.triangles()) == 0);
  }
  SECTION("boundary only: a regular polygon (all points cocircular)") {
    Zone z;
    // Exactly cocircular integer points on the circle of radius 5, counter-clockwise.
    const std::vector<Vec2> loop = {{5, 0}, {4, 3}, {3, 4}, {0, 5}, {-3, 4}, {-4, 3}, {-5, 0}, {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}};
    z.add_loop(loop);
    DelaunayFront f = run_front(z);
    REQUIRE(f.status() == DelaunayFrontStatus::Done);
    check_valid_triangulation(z, f.triangles(), 10);
  }
}

TEST_CASE("the step record explains every decision", "[delaunay-front]") {
  const Zone z = random_square_with_hole(300, 8, 21);
  DelaunayFront f(z.points, z.boundary, z.offsets);
  CHECK_FALSE(f.last_step().valid);
  CHECK(f.front_edges().size() == z.boundary);
  double last_progress = 0;
  std::size_t not_left = 0, not_visible = 0, outside = 0;
  while (!f.done()) {
    const std::vector<DelaunayFrontEdge> front = f.front_edges();
    REQUIRE(front.size() == f.front_size());
    f.step();
    const DelaunayFrontStep& s = f.last_step();
    REQUIRE(s.valid);
    REQUIRE(s.found);
    CHECK(s.edge.id == front.front().id);  // FIFO: the oldest live edge
    const Vec2 a = z.points[s.edge.a], b = z.points[s.edge.b], c = z.points[s.chosen];
    CHECK(s.triangle == Triple{s.edge.a, s.edge.b, s.chosen});
    CHECK(f.triangles().back() == s.triangle);
    CHECK(s.edges_added + s.edges_cancelled == 2);
    for (Vec2 p : {a, b, c}) CHECK(std::abs(dist(p, s.circle.center) - s.circle.radius) < 1e-9);
    std::size_t chosen = 0;
    for (const DelaunayFrontCandidate& cand : s.candidates) {
      const Vec2 p = z.points[cand.point];
      switch (cand.outcome) {
        case DelaunayFrontOutcome::Chosen:
          ++chosen;
          CHECK(cand.point == s.chosen);
          break;
        case DelaunayFrontOutcome::NotLeft:
          ++not_left;
          CHECK(orient2d(a, b, p) <= 0);
          break;
        case DelaunayFrontOutcome::NotVisible: {
          ++not_visible;
          const Vec2 q0 = z.points[cand.blocking_segment[0]], q1 = z.points[cand.blocking_segment[1]];
          CHECK((segments_cross_properly(a, p, q0, q1) || segments_cross_properly(b, p, q0, q1)));
          break;
        }
        case DelaunayFrontOutcome::OutsideCircle: {
          ++outside;
          const double s_in = incircle(a, b, c, p);
          CHECK((s_in < 0 || (s_in == 0 && cand.point > s.chosen)));
          break;
        }
      }
    }
    CHECK(chosen == 1);
    CHECK(s.search_radius >= 0);
    CHECK(f.progress() >= last_progress);
    last_progress = f.progress();
  }
  CHECK(f.status() == DelaunayFrontStatus::Done);
  CHECK(f.progress() == 1.0);
  CHECK(not_left > 0);
  CHECK(not_visible > 0);
  CHECK(outside > 0);
}

TEST_CASE("invalid input stops with a status naming the edge", "[delaunay-front]") {
  SECTION("outer loop clockwise: nothing on the left of the first edge") {
    Zone z;
    z.add_loop({{0, 0}, {0, 1}, {1, 1}, {1, 0}});
    DelaunayFront f(z.points, z.boundary, z.offsets);
    f.step();
    CHECK(f.done());
    CHECK(f.status() == DelaunayFrontStatus::NoPointFound);
    CHECK(f.failed_edge().a == 0);
    CHECK(f.failed_edge().b == 1);
    CHECK(f.last_step().valid);
    CHECK_FALSE(f.last_step().found);
    CHECK(f.triangles().empty());
    f.run();  // no effect
    CHECK(f.triangles().empty());
  }
  SECTION("bad offsets and coordinates throw") {
    std::vector<Vec2> pts{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    CHECK_THROWS_AS(DelaunayFront(pts, 4, {0, 2, 4}), std::invalid_argument);
    CHECK_THROWS_AS(DelaunayFront(pts, 5, {0, 5}), std::invalid_argument);
    CHECK_THROWS_AS(DelaunayFront(pts, 4, {0, 3}), std::invalid_argument);
    pts[2].x = std::nan("");
    CHECK_THROWS_AS(DelaunayFront(pts, 4, {0, 4}), std::invalid_argument);
  }
  SECTION("no loops: done at once") {
    DelaunayFront f({}, 0, {0});
    CHECK(f.done());
    CHECK(f.status() == DelaunayFrontStatus::Done);
  }
}

TEST_CASE("deterministic: repeated runs, stepping and copies agree", "[delaunay-front]") {
  const Zone z = random_square_with_hole(500, 10, 31);
  const DelaunayFront first = run_front(z);
  const DelaunayFront second = run_front(z);
  CHECK(first.triangles() == second.triangles());

  DelaunayFront stepped(z.points, z.boundary, z.offsets);
  for (int i = 0; i < 200; ++i) stepped.step();
  DelaunayFront copy = stepped;
  while (!stepped.done()) stepped.step();
  copy.run();
  CHECK(stepped.triangles() == first.triangles());
  CHECK(copy.triangles() == first.triangles());

  const Zone grid = lattice(12, 0.25, 4, 8);
  CHECK(run_front(grid).triangles() == run_front(grid).triangles());
}

TEST_CASE("100k random points: Delaunay front vs Bowyer-Watson timing", "[.bench]") {
  const Zone z = random_square(100'000, 316, 99);
  const auto w0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  DelaunayFront f = run_front(z);
  const auto w1 = std::chrono::steady_clock::now();
  const std::clock_t c1 = std::clock();
  const std::vector<Tri> bw = bowyer_watson(z);
  const auto w2 = std::chrono::steady_clock::now();
  const std::clock_t c2 = std::clock();
  REQUIRE(f.status() == DelaunayFrontStatus::Done);
  CHECK(as_sorted_set(f.triangles()) == as_sorted_set(bw));
  auto seconds = [](std::clock_t from, std::clock_t to) { return double(to - from) / CLOCKS_PER_SEC; };
  WARN("points " << z.points.size() << ", triangles " << f.triangles().size() << ": delaunay front "
                 << std::chrono::duration<double>(w1 - w0).count() << " s wall, " << seconds(c0, c1)
                 << " s cpu; Bowyer-Watson (BRIO) " << std::chrono::duration<double>(w2 - w1).count()
                 << " s wall, " << seconds(c1, c2) << " s cpu");
}
