// Colour map, scale, ticks and palette of a Scene's fields (see field.hpp).
#include "scene/field.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace hymesh {

namespace {

constexpr Rgba hex(unsigned v) {
  return {float((v >> 16) & 255) / 255.0f, float((v >> 8) & 255) / 255.0f, float(v & 255) / 255.0f, 1.0f};
}

// matplotlib's viridis at t = 0, 1/8, ..., 1.
constexpr std::array<Rgba, kColourMapStops> kViridis = {hex(0x440154), hex(0x472c7a), hex(0x3b518b),
                                                        hex(0x2c718e), hex(0x21908d), hex(0x27ad81),
                                                        hex(0x5cc863), hex(0xaadc32), hex(0xfde725)};

}  // namespace

const std::array<Rgba, kColourMapStops>& colour_map_stops(const std::string& name) {
  if (name == "viridis") return kViridis;
  throw std::invalid_argument("unknown colour map '" + name + "' (expected viridis)");
}

Rgba colour_map_colour(const std::string& name, double t) {
  const auto& stops = colour_map_stops(name);
  const double s = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, 1.0) * (kColourMapStops - 1);
  const int i = std::min(int(std::floor(s)), kColourMapStops - 2);
  const float f = float(s - i);
  const Rgba a = stops[size_t(i)], b = stops[size_t(i + 1)];
  return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f, 1.0f};
}

bool wants_log_scale(double lo, double hi) { return lo > 0 && hi > 10 * lo; }

double field_parameter(const SceneField& f, double v) {
  if (!(f.hi > f.lo)) return 0.5;
  double t = 0;
  if (f.log_scale && f.lo > 0 && v > 0) t = std::log(v / f.lo) / std::log(f.hi / f.lo);
  else t = (v - f.lo) / (f.hi - f.lo);
  return std::clamp(std::isnan(t) ? 0.0 : t, 0.0, 1.0);
}

std::vector<double> field_ticks(const SceneField& f) {
  std::vector<double> ticks;
  const double lo = f.lo, hi = f.hi;
  if (!(hi > lo)) return {lo};
  // A little slack so that a tick equal to an end (rounded) is kept.
  const double slack = 1e-9 * (hi - lo);
  auto inside = [&](double v) { return v >= lo - slack && v <= hi + slack; };
  if (f.log_scale && lo > 0) {
    const bool fine = hi / lo < 1000;
    for (int e = int(std::floor(std::log10(lo))) - 1; e <= int(std::ceil(std::log10(hi))) + 1; ++e) {
      const double p = std::pow(10.0, e);
      for (double m : {1.0, 2.0, 5.0}) {
        if (m != 1.0 && !fine) continue;
        const double v = m * p;
        if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) ticks.push_back(v);
      }
    }
  } else {
    const double raw = (hi - lo) / 5;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    double step = p;
    for (double m : {1.0, 2.0, 5.0, 10.0})
      if (m * p >= raw * 0.7) {
        step = m * p;
        break;
      }
    for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + slack; k += 1)
      if (inside(k * step)) ticks.push_back(k * step == 0 ? 0.0 : k * step);
  }
  if (ticks.empty()) ticks = {lo, hi};
  return ticks;
}

std::string tick_text(double v) {
  if (v == 0) return "0";
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 3);
  return std::string(buf, res.ptr);
}

Palette palette_over_field(Palette p) {
  for (Role r : {Role::Triangle, Role::Quad}) p.styles[size_t(r)].fill.a = 0;
  return p;
}

}  // namespace hymesh
