// Max-min angle optimisation of one node's star (see star_optimisation.hpp).
#include "mesh/star_optimisation.hpp"
#include "geometry/predicates.hpp"
#include <algorithm>
#include <cmath>
#include <limits>

namespace hymesh {

namespace {

constexpr double kHalfSqrt3 = 0.86602540378443864676;
constexpr int kCompassIterations = 24;
constexpr double kInitialStep = 0.1;  // of the star's shortest edge

// The fan triangle t rotated so that `node` comes first: (node, b, c), counter-clockwise.
std::array<int, 3> rotated(const std::array<int, 3>& t, int node) {
  if (t[1] == node) return {t[1], t[2], t[0]};
  if (t[2] == node) return {t[2], t[0], t[1]};
  return t;
}

}  // namespace

double smallest_angle_sine(Vec2 a, Vec2 b, Vec2 c) {
  if (orient2d(a, b, c) <= 0) return -1.0;
  double e0 = dot2(b - c, b - c), e1 = dot2(c - a, c - a), e2 = dot2(a - b, a - b);
  double longer_product = e0 * e1 * e2 / std::min({e0, e1, e2});
  return std::abs(cross(b - a, c - a)) / std::sqrt(longer_product);
}

double star_worst_sine(const std::vector<Vec2>& points, std::span<const std::array<int, 3>> fan) {
  double worst = 1;
  for (const auto& v : fan) {
    double s = smallest_angle_sine(points[std::size_t(v[0])], points[std::size_t(v[1])], points[std::size_t(v[2])]);
    if (s < 0) return -1.0;
    worst = std::min(worst, s);
  }
  return worst;
}

bool improve_star(std::vector<Vec2>& points, std::span<const std::array<int, 3>> fan, std::size_t node) {
  if (fan.empty()) return false;
  const Vec2 start = points[node];
  const double start_quality = star_worst_sine(points, fan);
  auto quality_at = [&](Vec2 p) {
    points[node] = p;
    return star_worst_sine(points, fan);
  };

  // Candidates: the mean of the ideal positions (for each fan triangle (node, b, c), the apex of
  // the equilateral triangle on b-c) and the mean of the fan's other nodes (the Laplacian point).
  Vec2 ideal_sum{0, 0}, mean_sum{0, 0};
  double shortest = std::numeric_limits<double>::infinity();
  for (const auto& t : fan) {
    auto v = rotated(t, int(node));
    Vec2 b = points[std::size_t(v[1])], c = points[std::size_t(v[2])];
    ideal_sum += 0.5 * (b + c) + kHalfSqrt3 * perp_left(c - b);
    mean_sum += b;
    shortest = std::min({shortest, dist(b, c), dist(start, b)});
  }
  const double n = double(fan.size());
  Vec2 best = start;
  double best_quality = start_quality;
  for (Vec2 candidate : {ideal_sum / n, mean_sum / n}) {
    double q = quality_at(candidate);
    if (q > best_quality) best = candidate, best_quality = q;
  }

  // Compass search from the best candidate.
  double step = kInitialStep * shortest;
  const Vec2 directions[] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  for (int it = 0; it < kCompassIterations && step > 0; ++it) {
    bool improved = false;
    for (Vec2 d : directions) {
      Vec2 candidate = best + step * d;
      double q = quality_at(candidate);
      if (q > best_quality) {
        best = candidate, best_quality = q, improved = true;
        break;
      }
    }
    if (!improved) step *= 0.5;
  }

  if (best_quality > start_quality && best_quality > 0) {
    points[node] = best;
    return true;
  }
  points[node] = start;
  return false;
}

}  // namespace hymesh
