// The browser build's hypot (cmake/web.cmake links it into hymesh_core in place of emscripten's
// musl one). Meshes are decided by last-bit differences: the front's edge queue orders edges by
// length, and emscripten's musl hypot differs from glibc's in the last bit for about one input in
// a thousand, so the page's meshes went another way than the native ones from the first front
// steps on. This is the algorithm glibc 2.35 and later use on x86-64 (C. F. Borges, "An improved
// algorithm for hypot(a, b)", arXiv:1904.09481, 2019, the correction without a fused multiply-add):
// plain double arithmetic, so it gives the same bits on wasm32 as glibc natively.
// tests/unit/test_web_libm.cpp checks natively that it equals std::hypot bit for bit.
#include <cmath>

namespace {

double corrected_sqrt(double ax, double ay) {  // ax >= ay, neither huge nor tiny
  double h = std::sqrt(ax * ax + ay * ay);
  double t1, t2;
  if (h <= 2.0 * ay) {
    const double delta = h - ay;
    t1 = ax * (2.0 * delta - ax);
    t2 = (delta - 2.0 * (ax - ay)) * delta;
  } else {
    const double delta = h - ax;
    t1 = 2.0 * delta * (ax - 2.0 * ay);
    t2 = (4.0 * delta - ay) * ay + delta * delta;
  }
  h -= (t1 + t2) / (2.0 * h);
  return h;
}

}  // namespace

extern "C" double hymesh_glibc_hypot(double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return std::isinf(x) || std::isinf(y) ? HUGE_VAL : x + y;
  x = std::fabs(x);
  y = std::fabs(y);
  const double ax = x < y ? y : x, ay = x < y ? x : y;
  constexpr double kScale = 0x1p-600, kLarge = 0x1p+511, kTiny = 0x1p-511, kEps = 0x1p-54;
  if (ax > kLarge) return ay <= ax * kEps ? ax + ay : corrected_sqrt(ax * kScale, ay * kScale) / kScale;
  if (ay < kTiny) return ax >= ay / kEps ? ax + ay : corrected_sqrt(ax / kScale, ay / kScale) * kScale;
  if (ay <= ax * kEps) return ax + ay;
  return corrected_sqrt(ax, ay);
}

#ifdef __EMSCRIPTEN__
extern "C" double hypot(double x, double y) { return hymesh_glibc_hypot(x, y); }
#endif
