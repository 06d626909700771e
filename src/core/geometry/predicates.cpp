// Exact orientation and in-circle predicates (paper §3.2: the Delaunay triangulation and the loop
// crossing checks depend on their signs). The scheme follows Shewchuk, "Adaptive precision
// floating-point arithmetic and fast robust geometric predicates" (1997):
//  1. a floating-point filter: the plain formula plus Shewchuk's a-priori error bound
//     (ccwerrboundA, iccerrboundA); if |det| exceeds the bound its sign is certain (inline, in
//     predicates.hpp; defined here only where it cannot be inlined safely);
//  2. if the coordinate differences were computed without rounding (the usual case for lattice
//     and mesh input), the translated determinant is evaluated exactly: in plain doubles when the
//     differences are small integers up to a common power of two (lattices), otherwise as an
//     expansion;
//  3. otherwise the determinant of the untranslated coordinates is evaluated exactly.
// Expansions are sums of non-overlapping doubles in increasing magnitude built from the error-free
// transformations two-sum (Knuth) and two-product (Dekker splitting, no FMA; this file is compiled
// with -ffp-contract=off). Their largest component carries the sign of the exact value.
// Assumes no overflow or underflow in the products, as Shewchuk's predicates do.
#include "geometry/predicates.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

namespace hymesh {
namespace {

constexpr double kSplitter = 134217729.0;           // 2^27 + 1

// x + y == a + b exactly, x = fl(a + b).
inline void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double b_virtual = x - a;
  const double a_virtual = x - b_virtual;
  const double b_round = b - b_virtual;
  const double a_round = a - a_virtual;
  y = a_round + b_round;
}

// Requires |a| >= |b| (or a == 0).
inline void fast_two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double b_virtual = x - a;
  y = b - b_virtual;
}

// x + y == a - b exactly.
inline void two_diff(double a, double b, double& x, double& y) {
  x = a - b;
  const double b_virtual = a - x;
  const double a_virtual = x + b_virtual;
  const double b_round = b_virtual - b;
  const double a_round = a - a_virtual;
  y = a_round + b_round;
}

// a == hi + lo with both halves holding at most 26 significant bits.
inline void split(double a, double& hi, double& lo) {
  const double c = kSplitter * a;
  const double a_big = c - a;
  hi = c - a_big;
  lo = a - hi;
}

// x + y == a * b exactly, x = fl(a * b).
inline void two_product(double a, double b, double& x, double& y) {
  x = a * b;
  double a_hi, a_lo, b_hi, b_lo;
  split(a, a_hi, a_lo);
  split(b, b_hi, b_lo);
  const double err1 = x - a_hi * b_hi;
  const double err2 = err1 - a_lo * b_hi;
  const double err3 = err2 - a_hi * b_lo;
  y = a_lo * b_lo - err3;
}

// h = e + f; both inputs non-overlapping and ordered by increasing magnitude; zero components
// removed. Returns the length of h (at least 1). h must hold elen + flen doubles.
int expansion_sum(int elen, const double* e, int flen, const double* f, double* h) {
  // Merge by magnitude, then sweep once (Shewchuk's fast-expansion-sum, Theorem 13).
  double g[512];
  int ei = 0, fi = 0, gn = 0;
  while (ei < elen && fi < flen) {
    if (std::fabs(e[ei]) < std::fabs(f[fi])) g[gn++] = e[ei++];
    else g[gn++] = f[fi++];
  }
  while (ei < elen) g[gn++] = e[ei++];
  while (fi < flen) g[gn++] = f[fi++];

  if (gn == 0) {
    h[0] = 0.0;
    return 1;
  }
  int hn = 0;
  double q = g[0];
  if (gn > 1) {
    double hh;
    fast_two_sum(g[1], g[0], q, hh);
    if (hh != 0.0) h[hn++] = hh;
    for (int i = 2; i < gn; ++i) {
      double q_new;
      two_sum(q, g[i], q_new, hh);
      if (hh != 0.0) h[hn++] = hh;
      q = q_new;
    }
  }
  if (q != 0.0 || hn == 0) h[hn++] = q;
  return hn;
}

// h = e * b, zero components removed. h must hold 2 * elen doubles.
int scale_expansion(int elen, const double* e, double b, double* h) {
  double q, hh;
  two_product(e[0], b, q, hh);
  int hn = 0;
  if (hh != 0.0) h[hn++] = hh;
  for (int i = 1; i < elen; ++i) {
    double product_hi, product_lo, sum;
    two_product(e[i], b, product_hi, product_lo);
    two_sum(q, product_lo, sum, hh);
    if (hh != 0.0) h[hn++] = hh;
    fast_two_sum(product_hi, sum, q, hh);
    if (hh != 0.0) h[hn++] = hh;
  }
  if (q != 0.0 || hn == 0) h[hn++] = q;
  return hn;
}

// a*b - c*d as an expansion of up to four components; h holds 4 doubles.
int two_products_difference(double a, double b, double c, double d, double* h) {
  double p1, p0, m1, m0;
  two_product(a, b, p1, p0);
  two_product(c, d, m1, m0);
  const double plus[2] = {p0, p1};
  const double minus[2] = {-m0, -m1};
  return expansion_sum(2, plus, 2, minus, h);
}

// e * (x^2 + y^2) for an expansion e of at most 12 components; h holds 96 doubles.
int scale_by_lift(int elen, const double* e, double x, double y, double* h) {
  std::array<double, 24> ex, ey;
  std::array<double, 48> exx, eyy;
  const int nx = scale_expansion(elen, e, x, ex.data());
  const int nxx = scale_expansion(nx, ex.data(), x, exx.data());
  const int ny = scale_expansion(elen, e, y, ey.data());
  const int nyy = scale_expansion(ny, ey.data(), y, eyy.data());
  return expansion_sum(nxx, exx.data(), nyy, eyy.data(), h);
}

double orient2d_exact_impl(Vec2 a, Vec2 b, Vec2 c) {
  double acx, acx_tail, bcx, bcx_tail, acy, acy_tail, bcy, bcy_tail;
  two_diff(a.x, c.x, acx, acx_tail);
  two_diff(b.x, c.x, bcx, bcx_tail);
  two_diff(a.y, c.y, acy, acy_tail);
  two_diff(b.y, c.y, bcy, bcy_tail);
  if (acx_tail == 0.0 && bcx_tail == 0.0 && acy_tail == 0.0 && bcy_tail == 0.0) {
    std::array<double, 4> det;
    const int n = two_products_difference(acx, bcy, acy, bcx, det.data());
    return det[n - 1];
  }
  // ax*by - ay*bx + bx*cy - by*cx + cx*ay - cy*ax, every product exact.
  std::array<double, 4> t1, t2, t3;
  const int n1 = two_products_difference(a.x, b.y, a.y, b.x, t1.data());
  const int n2 = two_products_difference(b.x, c.y, b.y, c.x, t2.data());
  const int n3 = two_products_difference(c.x, a.y, c.y, a.x, t3.data());
  std::array<double, 8> t12;
  std::array<double, 12> det;
  const int n12 = expansion_sum(n1, t1.data(), n2, t2.data(), t12.data());
  const int n = expansion_sum(n12, t12.data(), n3, t3.data(), det.data());
  return det[n - 1];
}

double incircle_exact_translated(double adx, double ady, double bdx, double bdy, double cdx,
                                 double cdy) {
  std::array<double, 4> bc, ca, ab;
  const int nbc = two_products_difference(bdx, cdy, cdx, bdy, bc.data());
  const int nca = two_products_difference(cdx, ady, adx, cdy, ca.data());
  const int nab = two_products_difference(adx, bdy, bdx, ady, ab.data());
  std::array<double, 32> adet, bdet, cdet;
  const int na = scale_by_lift(nbc, bc.data(), adx, ady, adet.data());
  const int nb = scale_by_lift(nca, ca.data(), bdx, bdy, bdet.data());
  const int nc = scale_by_lift(nab, ab.data(), cdx, cdy, cdet.data());
  std::array<double, 64> abdet;
  std::array<double, 96> det;
  const int nab_det = expansion_sum(na, adet.data(), nb, bdet.data(), abdet.data());
  const int n = expansion_sum(nab_det, abdet.data(), nc, cdet.data(), det.data());
  return det[n - 1];
}

// Laplace expansion of | x y x^2+y^2 1 | over the rows a, b, c, d along the lift column:
// alift*|bcd| - blift*|cda| + clift*|dab| - dlift*|abc|, each 3x3 orientation determinant
// being a sum of three 2x2 cross terms of the untranslated coordinates.
double incircle_exact_general(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  std::array<double, 4> ab, bc, cd, da, ac, bd;
  const int nab = two_products_difference(a.x, b.y, b.x, a.y, ab.data());
  const int nbc = two_products_difference(b.x, c.y, c.x, b.y, bc.data());
  const int ncd = two_products_difference(c.x, d.y, d.x, c.y, cd.data());
  const int nda = two_products_difference(d.x, a.y, a.x, d.y, da.data());
  const int nac = two_products_difference(a.x, c.y, c.x, a.y, ac.data());
  const int nbd = two_products_difference(b.x, d.y, d.x, b.y, bd.data());
  std::array<double, 4> ca, db;
  for (int i = 0; i < nac; ++i) ca[i] = -ac[i];
  for (int i = 0; i < nbd; ++i) db[i] = -bd[i];

  auto sum3 = [](int n1, const double* e1, int n2, const double* e2, int n3, const double* e3,
                 double* out) {
    std::array<double, 8> tmp;
    const int nt = expansion_sum(n1, e1, n2, e2, tmp.data());
    return expansion_sum(nt, tmp.data(), n3, e3, out);
  };
  std::array<double, 12> bcd, cda, dab, abc;
  const int nbcd = sum3(nbc, bc.data(), ncd, cd.data(), nbd, db.data(), bcd.data());
  const int ncda = sum3(ncd, cd.data(), nda, da.data(), nac, ac.data(), cda.data());
  const int ndab = sum3(nda, da.data(), nab, ab.data(), nbd, bd.data(), dab.data());
  const int nabc = sum3(nab, ab.data(), nbc, bc.data(), nac, ca.data(), abc.data());
  for (int i = 0; i < ncda; ++i) cda[i] = -cda[i];
  for (int i = 0; i < nabc; ++i) abc[i] = -abc[i];

  std::array<double, 96> adet, bdet, cdet, ddet;
  const int na = scale_by_lift(nbcd, bcd.data(), a.x, a.y, adet.data());
  const int nb = scale_by_lift(ncda, cda.data(), b.x, b.y, bdet.data());
  const int nc = scale_by_lift(ndab, dab.data(), c.x, c.y, cdet.data());
  const int nd = scale_by_lift(nabc, abc.data(), d.x, d.y, ddet.data());
  std::array<double, 192> abdet, cddet;
  std::array<double, 384> det;
  const int nab_det = expansion_sum(na, adet.data(), nb, bdet.data(), abdet.data());
  const int ncd_det = expansion_sum(nc, cdet.data(), nd, ddet.data(), cddet.data());
  const int n = expansion_sum(nab_det, abdet.data(), ncd_det, cddet.data(), det.data());
  return det[n - 1];
}

// The determinant of exactly translated coordinates when they are small integers up to a common
// power of two (lattice and grid input: the filter fails on every cocircular square there). Let m
// be the largest |difference| and 2^k the power of two taking m into [2^11, 2^12); if every
// difference times 2^k is an integer, all are integers of magnitude below 2^12, so every product
// and sum of the plain formula is an integer below 2^52 and exact: its sign is the sign sought.
// The value is scaled back by 2^-4k (exact here). Returns false when the test does not apply.
bool incircle_small_integers(const double (&v)[6], double& det) {
  double m = 0;
  for (double x : v) m = std::max(m, std::fabs(x));
  if (m == 0.0) {
    det = 0.0;
    return true;
  }
  const int exponent = static_cast<int>((std::bit_cast<uint64_t>(m) >> 52) & 0x7ff) - 1023;
  if (exponent < -180 || exponent > 180) return false;  // keep 2^(4k) far from under/overflow
  const int k = 11 - exponent;
  const double scale = std::bit_cast<double>(static_cast<uint64_t>(k + 1023) << 52);
  double w[6];
  for (int i = 0; i < 6; ++i) {
    w[i] = v[i] * scale;  // exact when the result is an integer >= 1 (a normal double)
    if (w[i] != static_cast<double>(static_cast<int32_t>(w[i])) || ((w[i] == 0.0) != (v[i] == 0.0)))
      return false;  // not an integer, or a tiny difference that underflowed to zero
  }
  const double adx = w[0], ady = w[1], bdx = w[2], bdy = w[3], cdx = w[4], cdy = w[5];
  const double scaled = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                        (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                        (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
  const double unscale = std::bit_cast<double>(static_cast<uint64_t>(1023 - 4 * k) << 52);
  det = scaled * unscale;  // a nonzero integer times 2^-4k, |4k| <= 764: a normal double
  return true;
}

double incircle_exact_impl(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  double adx, adx_tail, ady, ady_tail, bdx, bdx_tail, bdy, bdy_tail, cdx, cdx_tail, cdy, cdy_tail;
  two_diff(a.x, d.x, adx, adx_tail);
  two_diff(a.y, d.y, ady, ady_tail);
  two_diff(b.x, d.x, bdx, bdx_tail);
  two_diff(b.y, d.y, bdy, bdy_tail);
  two_diff(c.x, d.x, cdx, cdx_tail);
  two_diff(c.y, d.y, cdy, cdy_tail);
  if (adx_tail == 0.0 && ady_tail == 0.0 && bdx_tail == 0.0 && bdy_tail == 0.0 &&
      cdx_tail == 0.0 && cdy_tail == 0.0) {
    double det;
    if (incircle_small_integers({adx, ady, bdx, bdy, cdx, cdy}, det)) return det;
    return incircle_exact_translated(adx, ady, bdx, bdy, cdx, cdy);
  }
  return incircle_exact_general(a, b, c, d);
}

// p is collinear with [s1, s2]; does it lie on the closed segment? (exact: comparisons only)
bool on_collinear_segment(Vec2 s1, Vec2 s2, Vec2 p) {
  return std::min(s1.x, s2.x) <= p.x && p.x <= std::max(s1.x, s2.x) &&
         std::min(s1.y, s2.y) <= p.y && p.y <= std::max(s1.y, s2.y);
}

}  // namespace

namespace predicates_detail {
double orient2d_exact(Vec2 a, Vec2 b, Vec2 c) { return orient2d_exact_impl(a, b, c); }
double incircle_exact(Vec2 a, Vec2 b, Vec2 c, Vec2 d) { return incircle_exact_impl(a, b, c, d); }
}  // namespace predicates_detail

#if !HYMESH_INLINE_PREDICATES
double orient2d(Vec2 a, Vec2 b, Vec2 c) { return predicates_detail::orient2d_filtered(a, b, c); }
double incircle(Vec2 a, Vec2 b, Vec2 c, Vec2 d) { return predicates_detail::incircle_filtered(a, b, c, d); }
#endif

bool segments_intersect(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2) {
  const int o1 = orient_sign(p1, p2, q1);
  const int o2 = orient_sign(p1, p2, q2);
  const int o3 = orient_sign(q1, q2, p1);
  const int o4 = orient_sign(q1, q2, p2);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  if (o1 == 0 && on_collinear_segment(p1, p2, q1)) return true;
  if (o2 == 0 && on_collinear_segment(p1, p2, q2)) return true;
  if (o3 == 0 && on_collinear_segment(q1, q2, p1)) return true;
  if (o4 == 0 && on_collinear_segment(q1, q2, p2)) return true;
  return false;
}

bool segments_cross_properly(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2) {
  return orient_sign(p1, p2, q1) * orient_sign(p1, p2, q2) < 0 &&
         orient_sign(q1, q2, p1) * orient_sign(q1, q2, p2) < 0;
}

}  // namespace hymesh
