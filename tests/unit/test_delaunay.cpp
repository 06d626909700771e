// Unit tests of the Delaunay kernel (paper §3.2): Bowyer–Watson insertion on random, lattice,
// cocircular, collinear, duplicate and ulp-perturbed inputs (validity, exact empty-circle
// property, Euler count 2n - 2 - h), BRIO ordering, Sloan's constrained-edge recovery, Lawson
// restoration, removal of the outside of a square with a square hole, and determinism.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

#include "geometry/predicates.hpp"
#include "mesh/delaunay.hpp"
#include "mesh/hilbert.hpp"

using namespace hymesh;

namespace {

struct TestRng {  // splitmix64: fixed sequences independent of the standard library
  uint64_t s;
  uint64_t next() {
    uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

std::vector<Vec2> random_points(size_t n, uint64_t seed, double lo = 0, double hi = 1) {
  TestRng rng{seed};
  std::vector<Vec2> pts;
  for (size_t i = 0; i < n; ++i) pts.push_back({lo + (hi - lo) * rng.uniform(), lo + (hi - lo) * rng.uniform()});
  return pts;
}

// Vertices of the strictly convex hull, counter-clockwise (Andrew's monotone chain, exact).
std::vector<Vec2> strict_hull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  std::vector<Vec2> h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && orient2d(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && orient2d(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h;
}

// Number of distinct points on the boundary of the convex hull (collinear ones included).
size_t hull_boundary_count(const std::vector<Vec2>& pts) {
  const std::vector<Vec2> hull = strict_hull(pts);
  std::set<std::pair<double, double>> on;
  for (const Vec2& p : pts) {
    for (size_t i = 0; i < hull.size(); ++i) {
      const Vec2 a = hull[i], b = hull[(i + 1) % hull.size()];
      if (orient2d(a, b, p) == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
          std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y)) {
        on.insert({p.x, p.y});
        break;
      }
    }
  }
  return on.size();
}

double polygon_area(const std::vector<Vec2>& poly) {
  double a = 0;
  for (size_t i = 0; i < poly.size(); ++i) a += cross(poly[i], poly[(i + 1) % poly.size()]);
  return 0.5 * a;
}

double triangles_area(const Triangulation& dt) {
  double a = 0;
  for (const Tri& t : dt.triangles()) {
    const Vec2 p = dt.points()[t.v[0]], q = dt.points()[t.v[1]], r = dt.points()[t.v[2]];
    a += 0.5 * cross(q - p, r - p);
  }
  return a;
}

size_t distinct_count(const std::vector<Vec2>& pts) {
  std::set<std::pair<double, double>> s;
  for (const Vec2& p : pts) s.insert({p.x, p.y});
  return s.size();
}

Triangulation triangulate(const std::vector<Vec2>& pts, uint64_t seed = 7) {
  Triangulation dt(pts);
  dt.insert_all(brio_order(pts, seed));
  return dt;
}

void check_valid_delaunay(const Triangulation& dt, const std::vector<Vec2>& pts) {
  INFO(dt.check_topology());
  REQUIRE(dt.check_topology().empty());
  REQUIRE(dt.is_locally_delaunay());
  const auto n = static_cast<int>(distinct_count(pts));
  const auto h = static_cast<int>(hull_boundary_count(pts));
  CHECK(dt.triangle_count() == 2 * n - 2 - h);
  CHECK(dt.hull_edge_count() == h);
  CHECK(std::abs(triangles_area(dt) - polygon_area(strict_hull(pts))) <= 1e-12 * (1 + polygon_area(strict_hull(pts))));
}

}  // namespace

TEST_CASE("random points in a square form a valid Delaunay triangulation", "[delaunay]") {
  for (uint64_t seed : {1u, 2u, 3u}) {
    const std::vector<Vec2> pts = random_points(3000, seed);
    const Triangulation dt = triangulate(pts, seed);
    check_valid_delaunay(dt, pts);
    // Empty circles, checked globally on a subset: no point strictly inside any circumcircle.
    const std::vector<Tri> tris = dt.triangles();
    for (size_t t = 0; t < tris.size(); t += 97)
      for (const Vec2& p : pts)
        REQUIRE(incircle(pts[tris[t].v[0]], pts[tris[t].v[1]], pts[tris[t].v[2]], p) <= 0);
  }
}

TEST_CASE("30x30 lattice (cocircular and collinear everywhere)", "[delaunay]") {
  std::vector<Vec2> pts;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) pts.push_back({0.1 * i, 0.1 * j});
  const Triangulation dt = triangulate(pts);
  check_valid_delaunay(dt, pts);
  CHECK(dt.triangle_count() == 2 * 900 - 2 - 116);
}

TEST_CASE("points all on one circle (exactly cocircular integer points)", "[delaunay]") {
  const long long r = 5525;  // 5^2 * 13 * 17: many integer points on the circle
  std::vector<Vec2> pts;
  for (long long x = -r; x <= r; ++x) {
    const long long y2 = r * r - x * x;
    const auto y = static_cast<long long>(std::llround(std::sqrt(static_cast<double>(y2))));
    if (y * y != y2) continue;
    pts.push_back({static_cast<double>(x), static_cast<double>(y)});
    if (y != 0) pts.push_back({static_cast<double>(x), static_cast<double>(-y)});
  }
  REQUIRE(pts.size() > 50);
  const Triangulation dt = triangulate(pts);
  check_valid_delaunay(dt, pts);
  CHECK(dt.triangle_count() == static_cast<int>(pts.size()) - 2);
}

TEST_CASE("collinear points first, then a few off the line", "[delaunay]") {
  std::vector<Vec2> pts;
  for (int i = 0; i < 50; ++i) pts.push_back({0.5 * i, 0.25 * i});
  Triangulation dt(pts);
  for (int i = 0; i < 50; ++i) CHECK(dt.insert(49 - i).status == InsertStatus::Deferred);
  CHECK(dt.triangle_count() == 0);
  pts.push_back({3.0, 7.0});
  pts.push_back({20.0, -4.0});
  pts.push_back({30.0, 15.0});
  pts.push_back({26.0, 13.0});  // on the extension of the line beyond the last point
  for (size_t i = 50; i < pts.size(); ++i) {
    dt.add_point(pts[i]);
    CHECK(dt.insert(static_cast<int>(i)).status == InsertStatus::Inserted);
    REQUIRE(dt.check_topology().empty());
  }
  check_valid_delaunay(dt, pts);
}

TEST_CASE("duplicate points are reported and skipped", "[delaunay]") {
  std::vector<Vec2> pts = random_points(500, 11);
  for (size_t i = 0; i < 100; ++i) pts.push_back(pts[(i * 37) % 500]);
  Triangulation dt(pts);
  int duplicates = 0;
  for (int i : brio_order(pts, 5)) {
    const InsertResult r = dt.insert(i);
    if (r.status == InsertStatus::Duplicate) {
      ++duplicates;
      CHECK(pts[r.duplicate_of] == pts[i]);
      CHECK(r.duplicate_of != i);
    }
  }
  CHECK(duplicates == 100);
  CHECK(dt.insert(3).status == InsertStatus::Duplicate);  // the same index again
  check_valid_delaunay(dt, pts);
}

TEST_CASE("ulp-perturbed grid (near-degenerate incircle and orientation tests)", "[delaunay]") {
  TestRng rng{99};
  std::vector<Vec2> pts;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) {
      Vec2 p{1.0 + 0.01 * i, 1.0 + 0.01 * j};
      for (double* c : {&p.x, &p.y}) {
        const int steps = static_cast<int>(rng.next() % 4);
        const double toward = (rng.next() & 1) ? 10.0 : 0.0;
        for (int s = 0; s < steps; ++s) *c = std::nextafter(*c, toward);
      }
      pts.push_back(p);
    }
  check_valid_delaunay(triangulate(pts), pts);
}

TEST_CASE("points exactly on edges split them", "[delaunay]") {
  std::vector<Vec2> pts{{0, 0}, {1, 0}, {0, 1}, {1, 1}, {0.5, 0.5}, {0.5, 0}, {0.25, 0.25}};
  Triangulation dt(pts);
  for (int i = 0; i < 4; ++i) dt.insert(i);
  REQUIRE(dt.triangle_count() == 2);
  const InsertResult centre = dt.insert(4);  // on the diagonal, cocircular with the corners
  CHECK(centre.status == InsertStatus::Inserted);
  CHECK(centre.created.size() == 4);
  CHECK(centre.cavity.size() == 2);
  const InsertResult on_hull = dt.insert(5);
  CHECK(on_hull.outside_hull);
  CHECK(dt.insert(6).status == InsertStatus::Inserted);
  check_valid_delaunay(dt, pts);
}

TEST_CASE("insertion records located triangle, cavity circles and new triangles", "[delaunay]") {
  const std::vector<Vec2> pts = random_points(200, 21);
  Triangulation dt(pts);
  for (int i = 0; i < 199; ++i) dt.insert(i);
  const InsertResult r = dt.insert(199);
  REQUIRE(r.status == InsertStatus::Inserted);
  REQUIRE(!r.cavity.empty());
  REQUIRE(r.cavity.size() == r.cavity_circles.size());
  for (const Circle& c : r.cavity_circles) CHECK(dist(c.center, pts[199]) < c.radius);
  CHECK(std::find(r.cavity.begin(), r.cavity.end(), r.located) != r.cavity.end());
  for (const auto& t : r.created) CHECK(std::count(t.begin(), t.end(), 199) == 1);
  if (!r.outside_hull) CHECK(r.created.size() == r.cavity.size() + 2);
  dt.set_batch(true);
  dt.add_point({0.5, 0.5001});
  const InsertResult quiet = dt.insert(200);
  CHECK(quiet.cavity.empty());
  CHECK(quiet.created.empty());
}

TEST_CASE("BRIO order is a deterministic permutation", "[delaunay]") {
  const std::vector<Vec2> pts = random_points(5000, 3);
  const std::vector<int> a = brio_order(pts, 42), b = brio_order(pts, 42), c = brio_order(pts, 43);
  CHECK(a == b);
  CHECK(a != c);
  std::vector<int> sorted = a;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 5000; ++i) REQUIRE(sorted[i] == i);
  // Hilbert order inside the last round keeps consecutive points close.
  double step_sum = 0;
  for (size_t i = 2501; i < a.size(); ++i) step_sum += dist(pts[a[i]], pts[a[i - 1]]);
  CHECK(step_sum / 2499 < 0.05);
  CHECK(hilbert_index(0, 0, 2) == 0);
  CHECK(hilbert_index(0, 1, 1) == 1);
  CHECK(hilbert_index(1, 1, 1) == 2);
  CHECK(hilbert_index(1, 0, 1) == 3);
}

TEST_CASE("constrained edge recovery across a dense random cloud", "[delaunay]") {
  std::vector<Vec2> pts = random_points(6000, 17);
  pts.push_back({0.013, 0.027});   // 6000
  pts.push_back({0.991, 0.968});   // 6001
  pts.push_back({0.021, 0.977});   // 6002
  pts.push_back({0.981, 0.0123});  // 6003
  Triangulation dt = triangulate(pts);
  REQUIRE(!dt.has_edge(6000, 6001));
  int observed = 0;
  const RecoverResult r = dt.recover_edge(6000, 6001, [&](const FlipEvent& f) {
    ++observed;
    CHECK(f.removed != f.added);
  });
  REQUIRE(r.status == RecoverStatus::Recovered);
  CHECK(r.flips == observed);
  CHECK(r.flips > 10);
  CHECK(dt.is_constrained(6000, 6001));
  REQUIRE(dt.check_topology().empty());

  // The crossing diagonal is blocked by the first constraint.
  const RecoverResult blocked = dt.recover_edge(6002, 6003);
  CHECK(blocked.status == RecoverStatus::CrossesConstraint);

  // Step API: one flip per step, same final state as the one-shot call on a copy.
  Triangulation copy = triangulate(pts);
  EdgeRecovery rec = copy.begin_recovery(6000, 6001);
  int steps = 0;
  FlipEvent ev;
  while (!rec.done())
    if (copy.step_recovery(rec, &ev)) ++steps;
  CHECK(steps == r.flips);
  Triangulation one_shot = triangulate(pts);
  one_shot.recover_edge(6000, 6001);
  CHECK(copy.triangles() == one_shot.triangles());

  const int flips = dt.restore_delaunay_except_constraints();
  CHECK(flips > 0);
  CHECK(dt.is_constrained(6000, 6001));
  REQUIRE(dt.check_topology().empty());
  CHECK(dt.is_locally_delaunay(true));
  CHECK_FALSE(dt.is_locally_delaunay(false));

  // Insertion into the constrained Delaunay triangulation keeps it one (cavities stop at the
  // constraint), including points near the constrained segment.
  TestRng rng{23};
  for (int i = 0; i < 1500; ++i) {
    const double t = rng.uniform();
    const Vec2 on_line = pts[6000] + t * (pts[6001] - pts[6000]);
    const Vec2 p = i % 3 == 0 ? on_line + Vec2{1e-9 * (rng.uniform() - 0.5), 0} : Vec2{rng.uniform(), rng.uniform()};
    REQUIRE(dt.insert(dt.add_point(p)).status == InsertStatus::Inserted);
  }
  INFO(dt.check_topology());
  REQUIRE(dt.check_topology().empty());
  CHECK(dt.is_locally_delaunay(true));
}

TEST_CASE("a vertex on the segment is reported, then both halves recover", "[delaunay]") {
  std::vector<Vec2> pts = random_points(400, 5);
  pts.push_back({0.1, 0.1});  // 400
  pts.push_back({0.9, 0.9});  // 401
  pts.push_back({0.5, 0.5});  // 402, exactly on the segment
  Triangulation dt = triangulate(pts);
  const RecoverResult r = dt.recover_edge(400, 401);
  REQUIRE(r.status == RecoverStatus::VertexOnSegment);
  CHECK(r.vertex == 402);
  CHECK(dt.recover_edge(400, 402).status == RecoverStatus::Recovered);
  CHECK(dt.recover_edge(402, 401).status == RecoverStatus::Recovered);
  REQUIRE(dt.check_topology().empty());
  // A point inserted exactly on a constrained edge splits it into two constrained halves.
  const int mid = dt.add_point({0.25, 0.25});
  REQUIRE(dt.insert(mid).status == InsertStatus::Inserted);
  CHECK(dt.is_constrained(400, mid));
  CHECK(dt.is_constrained(mid, 402));
  CHECK_FALSE(dt.has_edge(400, 402));
  REQUIRE(dt.check_topology().empty());
  dt.restore_delaunay_except_constraints();
  CHECK(dt.is_locally_delaunay(true));
}

TEST_CASE("remove_outside leaves exactly a square with a square hole", "[delaunay]") {
  std::vector<Vec2> pts;
  std::vector<int> outer, inner;
  const int per_side = 12;
  const Vec2 outer_corners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};        // counter-clockwise
  const Vec2 inner_corners[4] = {{0.3, 0.3}, {0.3, 0.7}, {0.7, 0.7}, {0.7, 0.3}};  // clockwise
  for (int s = 0; s < 4; ++s)
    for (int i = 0; i < per_side; ++i) {
      const double t = static_cast<double>(i) / per_side;
      outer.push_back(static_cast<int>(pts.size()));
      pts.push_back(outer_corners[s] + t * (outer_corners[(s + 1) % 4] - outer_corners[s]));
    }
  for (int s = 0; s < 4; ++s)
    for (int i = 0; i < per_side / 2; ++i) {
      const double t = static_cast<double>(i) / (per_side / 2);
      inner.push_back(static_cast<int>(pts.size()));
      pts.push_back(inner_corners[s] + t * (inner_corners[(s + 1) % 4] - inner_corners[s]));
    }
  // Interior points of the annulus, and clutter outside the outer square.
  for (const Vec2& p : random_points(3000, 8, -0.5, 1.5)) {
    const bool in_square = p.x > 0.01 && p.x < 0.99 && p.y > 0.01 && p.y < 0.99;
    const bool in_hole = p.x > 0.28 && p.x < 0.72 && p.y > 0.28 && p.y < 0.72;
    const bool outside = p.x < -0.01 || p.x > 1.01 || p.y < -0.01 || p.y > 1.01;
    if ((in_square && !in_hole) || outside) pts.push_back(p);
  }
  Triangulation dt = triangulate(pts, 3);
  for (const std::vector<int>* loop : {&outer, &inner})
    for (size_t i = 0; i < loop->size(); ++i) {
      const RecoverResult r = dt.recover_edge((*loop)[i], (*loop)[(i + 1) % loop->size()]);
      REQUIRE(r.status == RecoverStatus::Recovered);
    }
  dt.restore_delaunay_except_constraints();
  REQUIRE(dt.check_topology().empty());
  const int removed = dt.remove_outside();
  CHECK(removed > 0);
  INFO(dt.check_topology());
  REQUIRE(dt.check_topology().empty());
  CHECK(std::abs(triangles_area(dt) - 0.84) <= 1e-12);
  CHECK(dt.is_locally_delaunay(true));
  for (const Tri& t : dt.triangles()) {
    const Vec2 c = (pts[t.v[0]] + pts[t.v[1]] + pts[t.v[2]]) / 3.0;
    REQUIRE((c.x > 0 && c.x < 1 && c.y > 0 && c.y < 1));
    REQUIRE(!(c.x > 0.3 && c.x < 0.7 && c.y > 0.3 && c.y < 0.7));
  }
  CHECK_THROWS(dt.insert(0));
}

TEST_CASE("loop orientation decides what is outside; seeds remove more", "[delaunay]") {
  std::vector<Vec2> pts{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.4, 0.4}, {0.6, 0.4}, {0.5, 0.6}};
  for (const Vec2& p : random_points(200, 4, 0.02, 0.98)) pts.push_back(p);
  const Triangulation base = triangulate(pts);
  const double small = 0.5 * 0.2 * 0.2;
  auto with_loops = [&](bool inner_clockwise) {
    Triangulation dt = base;
    for (auto [a, b] : {std::pair{0, 1}, {1, 2}, {2, 3}, {3, 0}})
      REQUIRE(dt.recover_edge(a, b).status == RecoverStatus::Recovered);
    for (auto [a, b] : {std::pair{4, 5}, {5, 6}, {6, 4}}) {
      const RecoverResult r = inner_clockwise ? dt.recover_edge(b, a) : dt.recover_edge(a, b);
      REQUIRE(r.status == RecoverStatus::Recovered);
    }
    return dt;
  };
  Triangulation hole = with_loops(true);  // clockwise inner loop: a hole
  hole.remove_outside();
  CHECK(std::abs(triangles_area(hole) - (1.0 - small)) <= 1e-12);
  CHECK(hole.check_topology().empty());
  Triangulation island = with_loops(false);  // counter-clockwise: the annulus is outside it
  island.remove_outside();
  CHECK(std::abs(triangles_area(island) - small) <= 1e-12);
  CHECK(island.check_topology().empty());
  Triangulation seeded = with_loops(true);
  seeded.remove_outside({Vec2{0.1, 0.9}});  // a seed in the annulus removes it too
  CHECK(seeded.triangle_count() == 0);
  Triangulation seeded_island = with_loops(false);
  seeded_island.remove_outside({Vec2{0.5, 0.47}});
  CHECK(seeded_island.triangle_count() == 0);
}

TEST_CASE("same input gives identical triangles; copies continue identically", "[delaunay]") {
  const std::vector<Vec2> pts = random_points(4000, 77);
  const std::vector<int> order = brio_order(pts, 9);
  Triangulation a(pts), b(pts);
  a.insert_all(order);
  for (int i : order) b.insert(i);  // recording mode makes the same decisions
  CHECK(a.triangles() == b.triangles());
  Triangulation first(pts);
  first.insert_all(std::vector<int>(order.begin(), order.begin() + 2000));
  Triangulation checkpoint = first;
  first.insert_all(std::vector<int>(order.begin() + 2000, order.end()));
  checkpoint.insert_all(std::vector<int>(order.begin() + 2000, order.end()));
  CHECK(first.raw_triangles() == checkpoint.raw_triangles());
  CHECK(first.triangles() == a.triangles());
}

TEST_CASE("random picks from a small grid: duplicates, collinear and cocircular at once", "[delaunay]") {
  for (uint64_t seed : {31u, 32u, 33u}) {
    TestRng rng{seed};
    std::vector<Vec2> pts;
    for (int i = 0; i < 1500; ++i)
      pts.push_back({static_cast<double>(rng.next() % 25), static_cast<double>(rng.next() % 9)});
    Triangulation dt(pts);
    for (int i = 0; i < static_cast<int>(pts.size()); ++i) dt.insert(i);  // input order, no BRIO
    check_valid_delaunay(dt, pts);
  }
  // Points that stay collinear never form a triangle and are all deferred.
  std::vector<Vec2> line;
  for (int i = 0; i < 20; ++i) line.push_back({1.0 * i, 3.0 * i});
  Triangulation flat(line);
  for (int i = 0; i < 20; ++i) CHECK(flat.insert(i).status == InsertStatus::Deferred);
  CHECK(flat.triangle_count() == 0);
  CHECK(flat.check_topology().empty());
}
