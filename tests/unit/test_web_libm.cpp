// The browser build's hypot (cmake/web_libm.cpp, linked in place of emscripten's musl hypot) must
// give the bits the native build's glibc hypot gives, or the page's meshes go another way than
// the native ones (the front queues edges by length). Checked natively over inputs where the last
// bit is hard to get right: nearly equal legs, legs far apart in size, and random pairs.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>

extern "C" double hymesh_glibc_hypot(double x, double y);

namespace {

std::uint64_t bits(double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

}  // namespace

TEST_CASE("the browser build's hypot equals the native std::hypot bit for bit", "[web][hypot]") {
  std::uint64_t s = 0x9e3779b97f4a7c15ull;
  auto uniform = [&] {  // xorshift64, in [0, 1)
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return double(s >> 11) * 0x1p-53;
  };
  long mismatches = 0, musl_like = 0;
  for (int i = 0; i < 2000000; ++i) {
    const double x = (uniform() - 0.5) * std::ldexp(1.0, int(uniform() * 80) - 40);
    double y = (uniform() - 0.5) * std::ldexp(1.0, int(uniform() * 80) - 40);
    if (i % 3 == 0) y = x * (1 + uniform() * 1e-3);
    const double want = std::hypot(x, y);
    if (bits(hymesh_glibc_hypot(x, y)) != bits(want)) ++mismatches;
    if (bits(std::sqrt(x * x + y * y)) != bits(want)) ++musl_like;  // the test can tell: a plain formula differs
  }
  CHECK(mismatches == 0);
  CHECK(musl_like > 0);
  CHECK(hymesh_glibc_hypot(3.0, 4.0) == 5.0);
  CHECK(hymesh_glibc_hypot(1e300, 1e300) == std::hypot(1e300, 1e300));
  CHECK(hymesh_glibc_hypot(1e-320, 3e-320) == std::hypot(1e-320, 3e-320));
  CHECK(std::isinf(hymesh_glibc_hypot(INFINITY, NAN)));
  CHECK(std::isnan(hymesh_glibc_hypot(1.0, NAN)));
}
