// Tests of the fast paths of the Delaunay kernel (mesh/delaunay, mesh/hilbert,
// geometry/predicates): the nibble-table Hilbert key against the textbook bit-by-bit curve, the
// radix-sorted Hilbert order against a plain sort by (key, index) with many equal keys, the
// small-integer exact incircle against 128-bit integer determinants on scaled lattices, and the
// two cavity searches (one-pass while the triangulation is plain Delaunay, general after flips
// and constraints) on cocircular input and on points inserted after a constraint.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "geometry/predicates.hpp"
#include "mesh/delaunay.hpp"
#include "mesh/hilbert.hpp"

using namespace hymesh;

namespace {

uint64_t splitmix(uint64_t& s) {
  uint64_t z = (s += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// Wikipedia's xy2d, one bit at a time, transforming x and y themselves.
uint64_t hilbert_reference(uint32_t x, uint32_t y, int order) {
  const uint32_t full = order >= 32 ? 0xffffffffu : ((1u << order) - 1u);
  uint64_t d = 0;
  for (uint32_t s = order >= 32 ? 0x80000000u : (1u << (order - 1)); s > 0; s >>= 1) {
    const uint32_t rx = (x & s) ? 1u : 0u, ry = (y & s) ? 1u : 0u;
    d += static_cast<uint64_t>(s) * s * ((3u * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        x = full - x;
        y = full - y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

// The key hilbert_order uses: 24-bit cells of the bounding box.
uint64_t box_key(Vec2 p, Vec2 lo, Vec2 extent) {
  auto q = [](double v, double l, double e) {
    if (!(e > 0)) return 0u;
    const double cells = static_cast<double>((1u << 24) - 1u);
    return static_cast<uint32_t>(std::clamp((v - l) / e * cells, 0.0, cells));
  };
  return hilbert_reference(q(p.x, lo.x, extent.x), q(p.y, lo.y, extent.y), 24);
}

// __extension__: a GCC/Clang type, not ISO C++ (-Wpedantic).
__extension__ typedef __int128 int128;

int sign_of(int128 v) { return (v > 0) - (v < 0); }

// Exact incircle sign of integer points (|coordinates| < 2^20: every term fits in 128 bits).
int incircle_int(const int64_t (&a)[2], const int64_t (&b)[2], const int64_t (&c)[2], const int64_t (&d)[2]) {
  const int128 adx = a[0] - d[0], ady = a[1] - d[1], bdx = b[0] - d[0], bdy = b[1] - d[1];
  const int128 cdx = c[0] - d[0], cdy = c[1] - d[1];
  return sign_of((adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) + (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                 (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady));
}

}  // namespace

TEST_CASE("the nibble-table Hilbert key is the textbook curve", "[hilbert]") {
  uint64_t s = 5;
  for (int order = 1; order <= 32; ++order) {
    const uint32_t mask = order >= 32 ? 0xffffffffu : ((1u << order) - 1u);
    for (int i = 0; i < 3000; ++i) {
      const uint32_t x = static_cast<uint32_t>(splitmix(s)) & mask, y = static_cast<uint32_t>(splitmix(s)) & mask;
      REQUIRE(hilbert_index(x, y, order) == hilbert_reference(x, y, order));
    }
  }
  // Every cell of a small grid once: a bijection onto 0 .. 4^order - 1.
  std::vector<uint64_t> keys;
  for (uint32_t x = 0; x < 32; ++x)
    for (uint32_t y = 0; y < 32; ++y) keys.push_back(hilbert_index(x, y, 5));
  std::sort(keys.begin(), keys.end());
  for (size_t i = 0; i < keys.size(); ++i) REQUIRE(keys[i] == i);
}

TEST_CASE("radix-sorted Hilbert order equals a sort by (key, index), duplicates included", "[hilbert]") {
  uint64_t s = 11;
  std::vector<Vec2> pts;
  for (int i = 0; i < 20000; ++i) {
    // A coarse grid (many equal keys, exact duplicates) mixed with scattered points.
    if (i % 3 == 0) pts.push_back({static_cast<double>(splitmix(s) % 17), static_cast<double>(splitmix(s) % 13)});
    else pts.push_back({static_cast<double>(splitmix(s) >> 11) * 0x1p-53 * 16, static_cast<double>(splitmix(s) >> 11) * 0x1p-53 * 12});
  }
  BBox box;
  for (Vec2 p : pts) box.add(p);
  std::vector<std::pair<uint64_t, int>> expected;
  for (int i = 0; i < static_cast<int>(pts.size()); ++i) expected.emplace_back(box_key(pts[static_cast<size_t>(i)], box.lo, box.size()), i);
  std::sort(expected.begin(), expected.end());
  const std::vector<int> order = hilbert_order(pts);
  REQUIRE(order.size() == expected.size());
  for (size_t k = 0; k < order.size(); ++k) REQUIRE(order[k] == expected[k].second);

  // hilbert_sort of a reversed index list gives the same (key, index) order.
  std::vector<int> some;
  for (int i = static_cast<int>(pts.size()) - 1; i >= 0; i -= 2) some.push_back(i);
  hilbert_sort(pts, some);
  for (size_t k = 1; k < some.size(); ++k) {
    const uint64_t ka = box_key(pts[static_cast<size_t>(some[k - 1])], box.lo, box.size());
    const uint64_t kb = box_key(pts[static_cast<size_t>(some[k])], box.lo, box.size());
    REQUIRE((ka < kb || (ka == kb && some[k - 1] < some[k])));
  }

  // BRIO: each round (the last half, the quarter before it, ...) is in (key, index) order.
  const std::vector<int> brio = brio_order(pts, 9);
  std::vector<size_t> starts;
  for (size_t start = pts.size(); start > 64;) starts.push_back(start /= 2);
  starts.push_back(0);
  std::reverse(starts.begin(), starts.end());
  starts.push_back(pts.size());
  for (size_t r = 0; r + 1 < starts.size(); ++r)
    for (size_t k = starts[r] + 1; k < starts[r + 1]; ++k) {
      const uint64_t ka = box_key(pts[static_cast<size_t>(brio[k - 1])], box.lo, box.size());
      const uint64_t kb = box_key(pts[static_cast<size_t>(brio[k])], box.lo, box.size());
      REQUIRE((ka < kb || (ka == kb && brio[k - 1] < brio[k])));
    }
}

TEST_CASE("incircle on scaled and shifted integer lattices matches 128-bit integers", "[geometry][predicates]") {
  uint64_t s = 3;
  for (int exponent : {-200, -60, -3, 0, 7, 40, 200}) {  // no under/overflow of the 4th powers
    const double scale = std::ldexp(1.0, exponent);
    for (int i = 0; i < 20000; ++i) {
      // Small cells (cocircular squares and rectangles are frequent) and wide ones (beyond the
      // 12-bit fast path, so the expansion arithmetic answers).
      const int64_t range = i % 2 ? 5 : (i % 4 == 0 ? 70000 : 3000);
      const int64_t ox = static_cast<int64_t>(splitmix(s) % 1000), oy = static_cast<int64_t>(splitmix(s) % 1000);
      int64_t q[4][2];
      for (auto& pt : q) {
        pt[0] = ox + static_cast<int64_t>(splitmix(s) % static_cast<uint64_t>(range));
        pt[1] = oy + static_cast<int64_t>(splitmix(s) % static_cast<uint64_t>(range));
      }
      auto v = [&](int k) { return Vec2{static_cast<double>(q[k][0]) * scale, static_cast<double>(q[k][1]) * scale}; };
      REQUIRE(incircle_sign(v(0), v(1), v(2), v(3)) == incircle_int(q[0], q[1], q[2], q[3]));
    }
  }
  // Exact zeros on a cocircular square far from the origin, and a tiny offset that breaks them.
  const Vec2 a{1e6, 1e6}, b{1e6 + 1, 1e6}, c{1e6 + 1, 1e6 + 1}, d{1e6, 1e6 + 1};
  CHECK(incircle(a, b, c, d) == 0);
  CHECK(incircle(a, b, c, {1e6, 1e6 + 1.0000001}) < 0);
  CHECK(incircle(a, b, c, {1e6, 1e6 + 0.9999999}) > 0);
}

TEST_CASE("a cavity of many cocircular triangles (centre of a circle of lattice points)", "[delaunay]") {
  // Integer points on x^2 + y^2 = 5^2 13^2 17^2: dozens of them, all cocircular; the centre's
  // cavity is every triangle (more than the one-pass search's list size, so mark_ takes over).
  std::vector<Vec2> pts;
  const int64_t r2 = 5 * 5 * 13 * 13 * 17 * 17;
  for (int64_t x = -1105; x <= 1105; ++x) {
    const int64_t y2 = r2 - x * x;
    const auto y = static_cast<int64_t>(std::llround(std::sqrt(static_cast<double>(y2))));
    if (y * y != y2) continue;
    pts.push_back({static_cast<double>(x), static_cast<double>(y)});
    if (y != 0) pts.push_back({static_cast<double>(x), static_cast<double>(-y)});
  }
  REQUIRE(pts.size() > 40);
  const int centre = static_cast<int>(pts.size());
  pts.push_back({0, 0});
  Triangulation dt(pts);
  for (int i = 0; i < centre; ++i) dt.insert(i);
  const int before = dt.triangle_count();
  const InsertResult r = dt.insert(centre);
  CHECK(r.status == InsertStatus::Inserted);
  CHECK(static_cast<int>(r.cavity.size()) == before);
  CHECK(r.created.size() == static_cast<size_t>(centre));
  CHECK(dt.check_topology().empty());
  CHECK(dt.is_locally_delaunay());
}

TEST_CASE("points inserted after constraints and flips use the general cavity search", "[delaunay]") {
  uint64_t s = 21;
  std::vector<Vec2> pts;
  for (int i = 0; i < 3000; ++i)
    pts.push_back({static_cast<double>(splitmix(s) >> 11) * 0x1p-53, static_cast<double>(splitmix(s) >> 11) * 0x1p-53});
  pts.push_back({0.05, 0.5});  // 3000
  pts.push_back({0.95, 0.52});  // 3001
  Triangulation dt(pts);
  std::vector<int> first;
  for (int i = 0; i < 1500; ++i) first.push_back(i);
  first.push_back(3000);
  first.push_back(3001);
  dt.insert_all(first);
  REQUIRE(dt.recover_edge(3000, 3001).status == RecoverStatus::Recovered);
  dt.restore_delaunay_except_constraints();
  dt.set_batch(false);
  for (int i = 1500; i < 3000; ++i) {
    const InsertResult r = dt.insert(i);
    REQUIRE(r.status == InsertStatus::Inserted);
    if (!r.outside_hull) REQUIRE(r.created.size() == r.cavity.size() + 2);
  }
  CHECK(dt.check_topology().empty());
  CHECK(dt.is_constrained(3000, 3001));
  CHECK(dt.is_locally_delaunay(true));
  CHECK_FALSE(dt.is_locally_delaunay(false));
}
