// Fast exact number formatting for the mesh writers: the bytes of printf's "%.17g" / "%.9g"
// (precision P significant digits, style %g: trailing zeros dropped, exponent form below 1e-4 or
// from 10^P) and of "%d" / "%zu", without printf's per-call parsing and locale. A double whose
// magnitude lies in [1e-6, 1e16) (every mesh coordinate in practice) is rounded exactly with
// 128-bit integer arithmetic (m 2^e 10^k, ties to even as glibc does); any other value (zero
// excepted) falls back to std::to_chars with the same precision, which the standard defines as
// printf's output. Every function writes at most kMaxNumberChars bytes at `out` and returns the
// end.
#pragma once
#include <cstdint>

namespace hymesh {

inline constexpr int kMaxNumberChars = 32;

// printf("%.*g", precision, v) for precision 1..17.
char* format_g(char* out, double v, int precision);
inline char* format_g17(char* out, double v) { return format_g(out, v, 17); }
char* format_u64(char* out, std::uint64_t v);
char* format_i64(char* out, std::int64_t v);

}  // namespace hymesh
