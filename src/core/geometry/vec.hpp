// Basic 2-D types shared by every layer: points and vectors are glm::dvec2 (world coordinates in
// double precision), plus an axis-aligned box and the few helpers the meshers use everywhere.
#pragma once
#include <glm/vec2.hpp>
#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>
#include <limits>

namespace hymesh {

using Vec2 = glm::dvec2;

inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double dot2(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double norm(Vec2 a) { return std::hypot(a.x, a.y); }
inline double dist(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }
inline Vec2 perp_left(Vec2 a) { return {-a.y, a.x}; }  // a rotated by +90 degrees
inline bool is_finite(Vec2 a) { return std::isfinite(a.x) && std::isfinite(a.y); }

// The vector from the nearest point of segment ab to p (a degenerate segment is its point a).
inline Vec2 segment_foot_vector(Vec2 p, Vec2 a, Vec2 b) {
  Vec2 ab = b - a;
  double len2 = dot2(ab, ab);
  double t = len2 > 0 ? std::clamp(dot2(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return p - (a + t * ab);
}
inline double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) { return norm(segment_foot_vector(p, a, b)); }

struct BBox {
  Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};

  bool empty() const { return lo.x > hi.x || lo.y > hi.y; }
  void add(Vec2 p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  void add(const BBox& b) {
    if (!b.empty()) { add(b.lo); add(b.hi); }
  }
  Vec2 size() const { return empty() ? Vec2{0, 0} : hi - lo; }
  Vec2 center() const { return 0.5 * (lo + hi); }
  double diagonal() const { return empty() ? 0.0 : norm(hi - lo); }
  bool contains(Vec2 p) const { return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y; }
  bool overlaps(const BBox& b) const {
    return !(b.lo.x > hi.x || b.hi.x < lo.x || b.lo.y > hi.y || b.hi.y < lo.y);
  }
  BBox inflated(double d) const { BBox b = *this; b.lo -= Vec2{d, d}; b.hi += Vec2{d, d}; return b; }
};

}  // namespace hymesh
