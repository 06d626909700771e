// libFuzzer target: the airfoil coordinate reader (io/airfoil.hpp, Selig and Lednicer formats) on
// arbitrary text. Every input is read into a counter-clockwise loop of at least 5 finite points
// or refused with a one-line InputError; anything else is a finding.
#include "io/airfoil.hpp"
#include "io/input_error.hpp"
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    hymesh::AirfoilPoints a = hymesh::parse_airfoil(text, "fuzz.dat");
    if (a.points.size() < 5) std::abort();
    double area = 0;
    for (std::size_t i = 0, n = a.points.size(); i < n; ++i) {
      hymesh::Vec2 p = a.points[i], q = a.points[(i + 1) % n];
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) std::abort();
      area += p.x * q.y - q.x * p.y;
    }
    if (!(area > 0)) std::abort();  // the documented counter-clockwise order
  } catch (const hymesh::InputError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos) std::abort();
  }
  return 0;
}
