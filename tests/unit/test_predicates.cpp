// Tests of the exact predicates (geometry/predicates.hpp, after Shewchuk 1997): signs of orient2d
// and incircle on near-degenerate input are compared with an independent exact reference, a
// small arbitrary-precision integer evaluation of the same determinants on the coordinates
// scaled to integers (every double is an integer times a power of two). Also checked: exact
// zeros for collinear and cocircular lattice points, the permutation identities of the
// determinants, and the segment intersection tests on touching and overlapping cases.
#include <catch2/catch.hpp>

#include "geometry/predicates.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

using hymesh::Vec2;

namespace {

// Signed arbitrary-precision integer: just enough for exact determinant signs.
struct BigInt {
  int sign = 0;                 // -1, 0, +1
  std::vector<uint32_t> mag;    // little-endian limbs, no leading zeros

  static int compare_mag(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b) {
    if (a.size() != b.size()) return a.size() < b.size() ? -1 : 1;
    for (size_t i = a.size(); i-- > 0;)
      if (a[i] != b[i]) return a[i] < b[i] ? -1 : 1;
    return 0;
  }
  static void trim(std::vector<uint32_t>& a) {
    while (!a.empty() && a.back() == 0) a.pop_back();
  }
  static std::vector<uint32_t> add_mag(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b) {
    std::vector<uint32_t> r(std::max(a.size(), b.size()) + 1, 0);
    uint64_t carry = 0;
    for (size_t i = 0; i < r.size(); ++i) {
      uint64_t s = carry;
      if (i < a.size()) s += a[i];
      if (i < b.size()) s += b[i];
      r[i] = static_cast<uint32_t>(s);
      carry = s >> 32;
    }
    trim(r);
    return r;
  }
  static std::vector<uint32_t> sub_mag(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b) {  // a >= b
    std::vector<uint32_t> r(a.size(), 0);
    int64_t borrow = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      int64_t s = static_cast<int64_t>(a[i]) - borrow - (i < b.size() ? static_cast<int64_t>(b[i]) : 0);
      borrow = s < 0 ? 1 : 0;
      if (s < 0) s += (int64_t{1} << 32);
      r[i] = static_cast<uint32_t>(s);
    }
    trim(r);
    return r;
  }
  friend BigInt operator+(const BigInt& a, const BigInt& b) {
    if (a.sign == 0) return b;
    if (b.sign == 0) return a;
    BigInt r;
    if (a.sign == b.sign) {
      r.sign = a.sign;
      r.mag = add_mag(a.mag, b.mag);
      return r;
    }
    const int c = compare_mag(a.mag, b.mag);
    if (c == 0) return r;
    r.sign = c > 0 ? a.sign : b.sign;
    r.mag = c > 0 ? sub_mag(a.mag, b.mag) : sub_mag(b.mag, a.mag);
    return r;
  }
  friend BigInt operator-(const BigInt& a, const BigInt& b) {
    BigInt nb = b;
    nb.sign = -nb.sign;
    return a + nb;
  }
  friend BigInt operator*(const BigInt& a, const BigInt& b) {
    BigInt r;
    if (a.sign == 0 || b.sign == 0) return r;
    std::vector<uint64_t> acc(a.mag.size() + b.mag.size() + 1, 0);
    for (size_t i = 0; i < a.mag.size(); ++i) {
      uint64_t carry = 0;
      for (size_t j = 0; j < b.mag.size(); ++j) {
        const uint64_t cur = acc[i + j] + static_cast<uint64_t>(a.mag[i]) * b.mag[j] + carry;
        acc[i + j] = cur & 0xffffffffu;
        carry = cur >> 32;
      }
      size_t k = i + b.mag.size();
      while (carry) {
        const uint64_t cur = acc[k] + carry;
        acc[k] = cur & 0xffffffffu;
        carry = cur >> 32;
        ++k;
      }
    }
    r.mag.assign(acc.begin(), acc.end());
    trim(r.mag);
    r.sign = a.sign * b.sign;
    return r;
  }
};

constexpr int kScaleExponent = 1100;  // 2^1100 * x is an integer for every double x >= 2^-1074

// x * 2^kScaleExponent as an exact integer.
BigInt to_big(double x) {
  BigInt r;
  if (x == 0.0) return r;
  int e = 0;
  const double f = std::frexp(std::fabs(x), &e);  // |x| = f 2^e, f in [0.5, 1)
  uint64_t mantissa = static_cast<uint64_t>(std::ldexp(f, 53));
  int shift = e - 53 + kScaleExponent;
  REQUIRE(shift >= 0);
  std::vector<uint32_t> mag(static_cast<size_t>(shift / 32) + 3, 0);
  const int word = shift / 32, bit = shift % 32;
  const uint64_t limbs[2] = {mantissa & 0xffffffffu, mantissa >> 32};
  for (size_t k = 0; k < 2; ++k) {
    const uint64_t part = limbs[k] << bit;  // < 2^63: a 32-bit limb shifted by < 32 bits
    mag[static_cast<size_t>(word) + k] |= static_cast<uint32_t>(part);
    mag[static_cast<size_t>(word) + k + 1] |= static_cast<uint32_t>(part >> 32);
  }
  BigInt::trim(mag);
  r.mag = mag;
  r.sign = x > 0 ? 1 : -1;
  return r;
}

int exact_orient_sign(Vec2 a, Vec2 b, Vec2 c) {
  const BigInt acx = to_big(a.x) - to_big(c.x), bcx = to_big(b.x) - to_big(c.x);
  const BigInt acy = to_big(a.y) - to_big(c.y), bcy = to_big(b.y) - to_big(c.y);
  return (acx * bcy - acy * bcx).sign;
}

int exact_incircle_sign(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const BigInt adx = to_big(a.x) - to_big(d.x), ady = to_big(a.y) - to_big(d.y);
  const BigInt bdx = to_big(b.x) - to_big(d.x), bdy = to_big(b.y) - to_big(d.y);
  const BigInt cdx = to_big(c.x) - to_big(d.x), cdy = to_big(c.y) - to_big(d.y);
  const BigInt alift = adx * adx + ady * ady;
  const BigInt blift = bdx * bdx + bdy * bdy;
  const BigInt clift = cdx * cdx + cdy * cdy;
  return (alift * (bdx * cdy - cdx * bdy) + blift * (cdx * ady - adx * cdy) +
          clift * (adx * bdy - bdx * ady))
      .sign;
}

int naive_orient_sign(Vec2 a, Vec2 b, Vec2 c) {
  const double det = (a.x - c.x) * (b.y - c.y) - (a.y - c.y) * (b.x - c.x);
  return (det > 0) - (det < 0);
}

double step_ulps(double x, int steps) {
  for (int i = 0; i < steps; ++i) x = std::nextafter(x, HUGE_VAL);
  for (int i = 0; i > steps; --i) x = std::nextafter(x, -HUGE_VAL);
  return x;
}

// Deterministic generator independent of the standard library's distributions.
struct SplitMix {
  uint64_t state;
  uint64_t next() {
    uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double unit() { return static_cast<double>(next() >> 11) * 0x1p-53; }  // [0, 1)
  double range(double lo, double hi) { return lo + (hi - lo) * unit(); }
  int integer(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<uint64_t>(hi - lo + 1)); }
};

void check_orient_identities(Vec2 a, Vec2 b, Vec2 c) {
  const int s = hymesh::orient_sign(a, b, c);
  REQUIRE(hymesh::orient_sign(b, a, c) == -s);
  REQUIRE(hymesh::orient_sign(b, c, a) == s);
  REQUIRE(hymesh::orient_sign(c, a, b) == s);
  REQUIRE(hymesh::orient_sign(a, c, b) == -s);
}

}  // namespace

TEST_CASE("reference big integers agree with machine integers", "[geometry][predicates]") {
  // Guards the reference itself: cases that fit in 64-bit integers, including exact ties.
  SplitMix rng{7};
  for (int i = 0; i < 2000; ++i) {
    const int64_t x = static_cast<int64_t>(rng.next() >> 34) - (int64_t{1} << 29);
    const int64_t y = static_cast<int64_t>(rng.next() >> 34) - (int64_t{1} << 29);
    const int64_t z = i % 3 == 0 ? x : static_cast<int64_t>(rng.next() >> 34) - (int64_t{1} << 29);
    const int64_t diff = x * y - y * z;
    const BigInt big = to_big(static_cast<double>(x)) * to_big(static_cast<double>(y)) -
                       to_big(static_cast<double>(y)) * to_big(static_cast<double>(z));
    REQUIRE(big.sign == (diff > 0) - (diff < 0));
    const BigInt sum = to_big(static_cast<double>(x)) + to_big(static_cast<double>(z));
    REQUIRE(sum.sign == (x + z > 0) - (x + z < 0));
  }
  // Fractions: 0.75 * 2^-3 - 3 * 2^-5 == 0.
  REQUIRE((to_big(0.75) * to_big(0x1p-3) - to_big(3.0) * to_big(0x1p-5)).sign == 0);
  REQUIRE((to_big(0.75) * to_big(0x1p-3) - to_big(3.0) * to_big(0x1p-6)).sign == 1);
}

TEST_CASE("orient2d basic signs and exact zeros", "[geometry][predicates]") {
  REQUIRE(hymesh::orient2d({0, 0}, {1, 0}, {0, 1}) > 0);
  REQUIRE(hymesh::orient2d({0, 0}, {0, 1}, {1, 0}) < 0);
  REQUIRE(hymesh::orient2d({0, 0}, {1, 1}, {2, 2}) == 0.0);
  REQUIRE(hymesh::orient2d({1, 1}, {1, 1}, {3, 7}) == 0.0);
  REQUIRE(hymesh::orient2d({0.1, 0.1}, {0.2, 0.2}, {0.3, 0.3}) == 0.0);
}

TEST_CASE("orient2d is exact on the classic grid around (0.5, 0.5)", "[geometry][predicates]") {
  // Shewchuk's / Kettner et al.'s failure example: a on a 64 x 64 ulp grid, b = (12, 12),
  // c = (24, 24); the naive formula gets many signs wrong.
  const Vec2 b{12, 12}, c{24, 24};
  int naive_wrong = 0, collinear = 0;
  for (int i = 0; i < 64; ++i) {
    for (int j = 0; j < 64; ++j) {
      const Vec2 a{step_ulps(0.5, i), step_ulps(0.5, j)};
      const int expected = exact_orient_sign(a, b, c);
      REQUIRE(hymesh::orient_sign(a, b, c) == expected);
      check_orient_identities(a, b, c);
      if (naive_orient_sign(a, b, c) != expected) ++naive_wrong;
      if (expected == 0) ++collinear;
    }
  }
  CHECK(naive_wrong > 0);   // the test really exercises the exact path
  CHECK(collinear == 64);   // exactly the diagonal i == j
}

TEST_CASE("orient2d on the line y = x perturbed by one ulp", "[geometry][predicates]") {
  SplitMix rng{11};
  for (int k = 0; k < 2000; ++k) {
    const double scale = std::ldexp(1.0, rng.integer(-30, 30));
    const double x1 = rng.range(-1, 1) * scale, x2 = rng.range(-1, 1) * scale;
    const double x3 = rng.range(-3, 3) * scale;
    const Vec2 a{x1, x1}, b{x2, x2};
    REQUIRE(hymesh::orient2d(a, b, {x3, x3}) == 0.0);
    const Vec2 up{x3, std::nextafter(x3, HUGE_VAL)};
    const Vec2 right{std::nextafter(x3, HUGE_VAL), x3};
    const int expected_up = exact_orient_sign(a, b, up);
    REQUIRE(hymesh::orient_sign(a, b, up) == expected_up);
    REQUIRE(hymesh::orient_sign(a, b, right) == exact_orient_sign(a, b, right));
    if (x1 < x2) REQUIRE(expected_up == 1);   // above the line, walking up-right: left turn
    if (x1 > x2) REQUIRE(expected_up == -1);
    check_orient_identities(a, b, up);
  }
}

TEST_CASE("orient2d on random near-collinear triples", "[geometry][predicates]") {
  SplitMix rng{13};
  for (int k = 0; k < 3000; ++k) {
    const double scale = std::ldexp(1.0, rng.integer(-40, 40));
    const Vec2 a{rng.range(-1, 1) * scale, rng.range(-1, 1) * scale};
    const Vec2 b{rng.range(-1, 1) * scale, rng.range(-1, 1) * scale};
    const double t = rng.range(-2, 3);
    Vec2 c = a + t * (b - a);
    c = {step_ulps(c.x, rng.integer(-2, 2)), step_ulps(c.y, rng.integer(-2, 2))};
    REQUIRE(hymesh::orient_sign(a, b, c) == exact_orient_sign(a, b, c));
    check_orient_identities(a, b, c);
  }
}

TEST_CASE("incircle exact zeros on cocircular lattice points", "[geometry][predicates]") {
  const Vec2 square[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k)
        for (int l = 0; l < 4; ++l)
          REQUIRE(hymesh::incircle(square[i], square[j], square[k], square[l]) == 0.0);

  // Integer points on the circle of radius 5 about the origin, scaled and moved exactly.
  const Vec2 circle[8] = {{3, 4}, {5, 0}, {0, 5}, {-4, 3}, {4, -3}, {-5, 0}, {-3, -4}, {0, -5}};
  const double scales[4] = {1.0, 7.0, 0x1p-20, 0x1p30};
  const Vec2 shifts[3] = {{0, 0}, {1000, -777}, {-3, 12}};
  for (double s : scales)
    for (Vec2 shift : shifts)
      for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 8; ++j)
          for (int k = 0; k < 8; ++k) {
            const int l = (i + j + k) % 8;
            const Vec2 a = circle[i] * s + shift, b = circle[j] * s + shift;
            const Vec2 c = circle[k] * s + shift, d = circle[l] * s + shift;
            REQUIRE(hymesh::incircle(a, b, c, d) == 0.0);
          }
}

TEST_CASE("incircle signs inside and outside", "[geometry][predicates]") {
  const Vec2 a{0, 0}, b{1, 0}, c{1, 1};
  REQUIRE(hymesh::incircle(a, b, c, {0.5, 0.5}) > 0);   // counter-clockwise, inside
  REQUIRE(hymesh::incircle(a, c, b, {0.5, 0.5}) < 0);   // clockwise flips the sign
  REQUIRE(hymesh::incircle(a, b, c, {3, 3}) < 0);
  REQUIRE(hymesh::incircle(a, b, c, {0, 1}) == 0.0);
}

TEST_CASE("incircle is exact near cocircular configurations", "[geometry][predicates]") {
  // Points of the radius-5 circle moved by inexact offsets are only nearly cocircular; the
  // fourth point is then moved by a few ulps. Every sign must match the exact reference.
  const Vec2 circle[8] = {{3, 4}, {5, 0}, {0, 5}, {-4, 3}, {4, -3}, {-5, 0}, {-3, -4}, {0, -5}};
  const Vec2 offsets[3] = {{0.1, 0.3}, {1e-3, 7.7}, {123.456, -0.001}};
  const double scales[3] = {1.0, 1e-5, 3e4};
  int zero = 0, total = 0;
  for (Vec2 off : offsets)
    for (double s : scales)
      for (int i = 0; i < 8; ++i) {
        const Vec2 a = circle[i] * s + off;
        const Vec2 b = circle[(i + 1) % 8] * s + off;
        const Vec2 c = circle[(i + 3) % 8] * s + off;
        const Vec2 d0 = circle[(i + 5) % 8] * s + off;
        for (int dx = -3; dx <= 3; ++dx)
          for (int dy = -3; dy <= 3; ++dy) {
            const Vec2 d{step_ulps(d0.x, dx), step_ulps(d0.y, dy)};
            const int expected = exact_incircle_sign(a, b, c, d);
            REQUIRE(hymesh::incircle_sign(a, b, c, d) == expected);
            // Row swaps of the 4x4 determinant flip the sign; cyclic shifts of a, b, c keep it.
            REQUIRE(hymesh::incircle_sign(b, a, c, d) == -expected);
            REQUIRE(hymesh::incircle_sign(b, c, a, d) == expected);
            REQUIRE(hymesh::incircle_sign(d, b, c, a) == -expected);
            if (expected == 0) ++zero;
            ++total;
          }
      }
  CHECK(zero < total);
}

TEST_CASE("incircle on random near-cocircular points", "[geometry][predicates]") {
  SplitMix rng{17};
  for (int k = 0; k < 1500; ++k) {
    const double r = std::ldexp(rng.range(0.5, 1.0), rng.integer(-20, 20));
    const Vec2 center{rng.range(-1, 1) * r * 4, rng.range(-1, 1) * r * 4};
    Vec2 p[4];
    for (auto& q : p) {
      const double angle = rng.range(0, 6.283185307179586);
      q = center + r * Vec2{std::cos(angle), std::sin(angle)};
    }
    p[3] = {step_ulps(p[3].x, rng.integer(-1, 1)), step_ulps(p[3].y, rng.integer(-1, 1))};
    REQUIRE(hymesh::incircle_sign(p[0], p[1], p[2], p[3]) ==
            exact_incircle_sign(p[0], p[1], p[2], p[3]));
  }
}

TEST_CASE("segment intersection tests", "[geometry][predicates]") {
  using hymesh::segments_cross_properly;
  using hymesh::segments_intersect;
  // Proper crossing.
  REQUIRE(segments_intersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  REQUIRE(segments_cross_properly({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  // Shared endpoint and T-junction: intersect, no proper crossing.
  REQUIRE(segments_intersect({0, 0}, {1, 0}, {1, 0}, {2, 5}));
  REQUIRE_FALSE(segments_cross_properly({0, 0}, {1, 0}, {1, 0}, {2, 5}));
  REQUIRE(segments_intersect({0, 0}, {2, 0}, {1, 0}, {1, 3}));
  REQUIRE_FALSE(segments_cross_properly({0, 0}, {2, 0}, {1, 0}, {1, 3}));
  // Disjoint, parallel.
  REQUIRE_FALSE(segments_intersect({0, 0}, {1, 0}, {0, 1}, {1, 1}));
  REQUIRE_FALSE(segments_intersect({0, 0}, {1, 1}, {3, 0}, {0, 3.5}));
  // Collinear: overlapping, touching, disjoint, contained; vertical.
  REQUIRE(segments_intersect({0, 0}, {2, 2}, {1, 1}, {3, 3}));
  REQUIRE(segments_intersect({0, 0}, {1, 1}, {1, 1}, {3, 3}));
  REQUIRE_FALSE(segments_intersect({0, 0}, {1, 1}, {2, 2}, {3, 3}));
  REQUIRE(segments_intersect({0, 0}, {4, 4}, {2, 2}, {1, 1}));
  REQUIRE(segments_intersect({0, 0}, {0, 4}, {0, 3}, {0, 9}));
  REQUIRE_FALSE(segments_intersect({0, 0}, {0, 4}, {0, 5}, {0, 9}));
  REQUIRE_FALSE(segments_cross_properly({0, 0}, {2, 2}, {1, 1}, {3, 3}));
  // Degenerate (point) segments.
  REQUIRE(segments_intersect({1, 1}, {1, 1}, {0, 0}, {2, 2}));
  REQUIRE_FALSE(segments_intersect({1, 1}, {1, 1}, {0, 0}, {2, 2.5}));
  REQUIRE(segments_intersect({1, 1}, {1, 1}, {1, 1}, {1, 1}));
  REQUIRE_FALSE(segments_intersect({1, 1}, {1, 1}, {1, 2}, {1, 2}));

  // Near-degenerate: an endpoint one ulp off the other segment's supporting line y = x.
  const double x = 0.3;
  const Vec2 p1{0.1, 0.1}, p2{0.7, 0.7};
  REQUIRE(segments_intersect(p1, p2, {x, x}, {0.3, 0.9}));
  REQUIRE_FALSE(segments_intersect(p1, p2, {x, std::nextafter(x, 1.0)}, {0.3, 0.9}));
  REQUIRE(segments_intersect(p1, p2, {x, std::nextafter(x, 0.0)}, {0.3, 0.9}));
  REQUIRE(segments_cross_properly(p1, p2, {x, std::nextafter(x, 0.0)}, {0.3, 0.9}));
  REQUIRE_FALSE(segments_cross_properly(p1, p2, {x, x}, {0.3, 0.9}));
}

TEST_CASE("segment intersection agrees with exact orientation on random near-touching input",
          "[geometry][predicates]") {
  SplitMix rng{19};
  for (int k = 0; k < 2000; ++k) {
    const Vec2 p1{rng.range(0, 1), rng.range(0, 1)}, p2{rng.range(0, 1), rng.range(0, 1)};
    const double t = rng.range(0, 1);
    Vec2 touch = p1 + t * (p2 - p1);
    touch = {step_ulps(touch.x, rng.integer(-1, 1)), step_ulps(touch.y, rng.integer(-1, 1))};
    const Vec2 q2{rng.range(0, 1), rng.range(0, 1)};
    const int o1 = exact_orient_sign(p1, p2, touch), o2 = exact_orient_sign(p1, p2, q2);
    const int o3 = exact_orient_sign(touch, q2, p1), o4 = exact_orient_sign(touch, q2, p2);
    const bool proper = o1 * o2 < 0 && o3 * o4 < 0;
    REQUIRE(hymesh::segments_cross_properly(p1, p2, touch, q2) == proper);
    if (proper) REQUIRE(hymesh::segments_intersect(p1, p2, touch, q2));
    if (o1 * o2 > 0) REQUIRE_FALSE(hymesh::segments_intersect(p1, p2, touch, q2));
    REQUIRE(hymesh::segments_intersect(p1, p2, touch, q2) ==
            hymesh::segments_intersect(q2, touch, p2, p1));
  }
}
