// Evaluation and validation of the density function h(x, y) (see density.hpp).
#include "sizing/density.hpp"
#include "io/input_error.hpp"
#include <algorithm>
#include <cmath>
#include <limits>

namespace hymesh {

static double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  Vec2 ab = b - a;
  double len2 = dot2(ab, ab);
  double t = len2 > 0 ? std::clamp(dot2(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return dist(p, a + t * ab);
}

double DensityTerm::distance_to_sources(Vec2 p) const {
  double d = std::numeric_limits<double>::infinity();
  for (Vec2 q : points) d = std::min(d, dist(p, q));
  for (const auto& [a, b] : segments) d = std::min(d, point_segment_distance(p, a, b));
  return d;
}

double DensityTerm::evaluate(Vec2 p) const {
  if (kind == Kind::Constant) return h0;
  double h = h0 + growth * distance_to_sources(p);
  if (hmin > 0) h = std::max(h, hmin);
  if (hmax > 0) h = std::min(h, hmax);
  return h;
}

double DensityFunction::operator()(Vec2 p) const {
  double h = std::numeric_limits<double>::infinity();
  for (const DensityTerm& t : terms) h = std::min(h, t.evaluate(p));
  return h;
}

void DensityFunction::validate(const std::string& file) const {
  auto fail = [&](const DensityTerm& t, const std::string& why) {
    throw InputError(file + ": " + t.json_path + ": " + why);
  };
  if (terms.empty()) throw InputError(file + ": density: no density term given");
  for (const DensityTerm& t : terms) {
    for (double v : {t.h0, t.growth, t.hmin, t.hmax})
      if (!std::isfinite(v)) fail(t, "density values must be finite numbers");
    if (t.kind == DensityTerm::Kind::Constant) {
      if (!(t.h0 > 0)) fail(t, "h must be positive, got " + std::to_string(t.h0));
      continue;
    }
    if (t.points.empty() && t.segments.empty()) fail(t, "distance density needs points or loops to measure from");
    if (t.hmin < 0 || t.hmax < 0) fail(t, "hmin and hmax must not be negative");
    if (t.hmax > 0 && t.hmin > t.hmax) fail(t, "hmin is larger than hmax");
    // h = h0 + growth*d with d >= 0: its least value is h0 when growth >= 0; with growth < 0 it
    // falls without bound, so only a positive hmin keeps it positive.
    bool lower_ok = t.hmin > 0 || (t.h0 > 0 && t.growth >= 0);
    if (!lower_ok)
      fail(t, t.growth < 0 ? "growth is negative and no positive hmin is set: h would reach zero"
                           : "h0 must be positive (or set a positive hmin)");
  }
}

double DensityFunction::lower_bound() const {
  double lb = std::numeric_limits<double>::infinity();
  for (const DensityTerm& t : terms) {
    double l = t.kind == DensityTerm::Kind::Constant ? t.h0
               : t.hmin > 0 ? std::max(t.hmin, t.growth >= 0 ? t.h0 : t.hmin)
                            : t.h0;
    lb = std::min(lb, l);
  }
  return lb;
}

}  // namespace hymesh
