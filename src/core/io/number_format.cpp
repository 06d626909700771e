// Exact %.Pg and integer formatting (see number_format.hpp). The fast path: |v| = m 2^e with m
// the 53-bit significand; the decimal exponent X of v is floor(log10 |v|) (one of two candidates
// from e), and the P significant digits are D = round(|v| 10^(P-1-X)), computed as
// (m 10^k) >> -e in 128 bits with the remainder deciding the rounding (ties to even, as glibc's
// printf in the default rounding mode). D then lays out as printf's %g does.
#include "io/number_format.hpp"
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace hymesh {

namespace {

constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

constexpr std::uint64_t kPow10[20] = {1ull,
                                      10ull,
                                      100ull,
                                      1000ull,
                                      10000ull,
                                      100000ull,
                                      1000000ull,
                                      10000000ull,
                                      100000000ull,
                                      1000000000ull,
                                      10000000000ull,
                                      100000000000ull,
                                      1000000000000ull,
                                      10000000000000ull,
                                      100000000000000ull,
                                      1000000000000000ull,
                                      10000000000000000ull,
                                      100000000000000000ull,
                                      1000000000000000000ull,
                                      10000000000000000000ull};

// Exactly n decimal digits of v (v < 10^n, n <= 8, leading zeros written), at out.
inline void put_digits32(char* out, std::uint32_t v, int n) {
  char* p = out + n;
  while (n >= 2) {
    p -= 2;
    std::memcpy(p, kPairs + 2 * (v % 100), 2);
    v /= 100;
    n -= 2;
  }
  if (n) *--p = char('0' + v);
}

// Exactly n decimal digits of v (v < 10^n, leading zeros written), at out: in 32-bit pieces of
// eight digits.
inline void put_digits(char* out, std::uint64_t v, int n) {
  while (n > 8) {
    put_digits32(out + n - 8, std::uint32_t(v % 100000000), 8);
    v /= 100000000;
    n -= 8;
  }
  put_digits32(out, std::uint32_t(v), n);
}

inline int digit_count(std::uint64_t v) {
  int n = 1;
  while (n < 20 && v >= kPow10[n]) ++n;
  return n;
}

char* fallback(char* out, double v, int precision) {
  if (!std::isfinite(v)) {
    char buf[kMaxNumberChars];
    const int n = std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    std::memcpy(out, buf, size_t(n));
    return out + n;
  }
  return std::to_chars(out, out + kMaxNumberChars, v, std::chars_format::general, precision).ptr;
}

// |v| 10^k rounded to nearest, ties to even, for |v| = m 2^e (|v| < 2^54, k in 0..22, so m 10^k
// fits 128 bits); truncated_overflow when its integer part is limit or more (the exponent guess
// was one too small).
inline std::uint64_t scaled_rounded(std::uint64_t m, int e, int k, bool& truncated_overflow, std::uint64_t limit) {
  __extension__ typedef unsigned __int128 u128;
  u128 n = k <= 19 ? u128(m) * kPow10[k] : u128(m) * kPow10[19] * kPow10[k - 19];
  if (e >= 0) {
    n <<= e;
    truncated_overflow = n >= limit;
    return std::uint64_t(n);
  }
  const int s = -e;
  const u128 q = n >> s;
  truncated_overflow = q >= limit;
  if (truncated_overflow) return 0;
  const u128 r = n & ((u128(1) << s) - 1), half = u128(1) << (s - 1);
  std::uint64_t d = std::uint64_t(q);
  if (r > half || (r == half && (d & 1))) ++d;
  return d;
}

}  // namespace

char* format_u64(char* out, std::uint64_t v) {
  const int n = digit_count(v);
  put_digits(out, v, n);
  return out + n;
}

char* format_i64(char* out, std::int64_t v) {
  if (v < 0) {
    *out++ = '-';
    return format_u64(out, std::uint64_t(0) - std::uint64_t(v));
  }
  return format_u64(out, std::uint64_t(v));
}

char* format_g(char* out, double v, int precision) {
  const int P = precision;
  if (v == 0) {
    if (std::signbit(v)) *out++ = '-';
    *out++ = '0';
    return out;
  }
  const double a = std::fabs(v);
  if (!(a >= 1e-6 && a < 1e16) || P < 1 || P > 17) return fallback(out, v, P);
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(a);
  const std::uint64_t m = (bits & ((std::uint64_t(1) << 52) - 1)) | (std::uint64_t(1) << 52);
  const int e = int(bits >> 52) - 1075;
  // X0 = floor(log10 2^(e + 52)) <= X <= X0 + 1.
  int x = ((e + 52) * 78913) >> 18;
  int k = P - 1 - x;
  if (k < 0 || k > 22) return fallback(out, v, P);
  bool over = false;
  std::uint64_t d = scaled_rounded(m, e, k, over, kPow10[P]);
  if (over) {
    ++x, --k;
    if (k < 0) return fallback(out, v, P);
    d = scaled_rounded(m, e, k, over, kPow10[P]);
  }
  if (d == kPow10[P]) d = kPow10[P - 1], ++x;  // rounded up to a new power of ten

  char digits[20];
  put_digits(digits, d, P);
  int n = P;
  while (n > 1 && digits[n - 1] == '0') --n;
  if (v < 0) *out++ = '-';
  if (x >= -4 && x < P) {
    if (x >= 0) {
      std::memcpy(out, digits, size_t(x + 1));
      out += x + 1;
      if (n > x + 1) {
        *out++ = '.';
        std::memcpy(out, digits + x + 1, size_t(n - x - 1));
        out += n - x - 1;
      }
    } else {
      *out++ = '0';
      *out++ = '.';
      for (int z = 0; z < -x - 1; ++z) *out++ = '0';
      std::memcpy(out, digits, size_t(n));
      out += n;
    }
    return out;
  }
  *out++ = digits[0];
  if (n > 1) {
    *out++ = '.';
    std::memcpy(out, digits + 1, size_t(n - 1));
    out += n - 1;
  }
  *out++ = 'e';
  *out++ = x < 0 ? '-' : '+';
  const int ax = x < 0 ? -x : x;
  if (ax >= 100) *out++ = char('0' + ax / 100);
  std::memcpy(out, kPairs + 2 * (ax % 100), 2);
  return out + 2;
}

}  // namespace hymesh
