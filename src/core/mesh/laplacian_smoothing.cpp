// Laplacian smoothing sweeps (see laplacian_smoothing.hpp; paper §3.2, step 5).
#include "mesh/laplacian_smoothing.hpp"
#include "geometry/predicates.hpp"
#include "mesh/star_optimisation.hpp"
#include <algorithm>
#include <cmath>

namespace hymesh {

// Two passes over the triangles (count, then fill) make the compressed rows with no vector per
// node. A node's corners come in triangle order; its neighbours are the other vertices of its
// triangles, sorted and without repeats.
StarRows build_star_rows(std::span<const std::array<int, 3>> triangles, std::size_t first, std::size_t point_count) {
  StarRows s;
  const size_t rows = point_count > first ? point_count - first : 0;
  s.corner_start.assign(rows + 1, 0);
  for (const auto& t : triangles)
    for (int v : t)
      if (size_t(v) >= first) ++s.corner_start[size_t(v) - first + 1];
  for (size_t r = 0; r < rows; ++r) s.corner_start[r + 1] += s.corner_start[r];
  s.corners.resize(size_t(s.corner_start[rows]));
  std::vector<std::uint8_t> slot(s.corners.size());  // where the node is in each corner's triangle
  {
    std::vector<int> next(s.corner_start.begin(), s.corner_start.end() - 1);
    for (const auto& t : triangles)
      for (int k = 0; k < 3; ++k)
        if (size_t(t[size_t(k)]) >= first) {
          const size_t c = size_t(next[size_t(t[size_t(k)]) - first]++);
          s.corners[c] = t;
          slot[c] = std::uint8_t(k);
        }
  }
  s.neighbour_start.assign(rows + 1, 0);
  s.neighbours.reserve(s.corners.size());  // an interior node's star is closed: one neighbour per triangle
  // Round a closed star the vertex after i in each triangle (counter-clockwise) is every neighbour
  // once, and so is the vertex before i: the first are sorted, the second only checked against
  // them (a mark per node; half the sorting), unless one is missing (an open star), when both are
  // sorted together.
  std::vector<int> star, mark(point_count, -1);
  for (size_t r = 0; r < rows; ++r) {
    const int i = int(first + r);
    const int c0 = s.corner_start[r], c1 = s.corner_start[r + 1];
    auto after = [&](int c) { return s.corners[size_t(c)][(slot[size_t(c)] + 1u) % 3u]; };
    auto before = [&](int c) { return s.corners[size_t(c)][(slot[size_t(c)] + 2u) % 3u]; };
    star.clear();
    for (int c = c0; c < c1; ++c) star.push_back(after(c));
    std::sort(star.begin(), star.end());
    star.erase(std::unique(star.begin(), star.end()), star.end());
    for (int v : star) mark[size_t(v)] = i;
    bool closed = true;
    for (int c = c0; c < c1; ++c) closed &= mark[size_t(before(c))] == i;
    if (!closed) {
      for (int c = c0; c < c1; ++c) star.push_back(before(c));
      std::sort(star.begin(), star.end());
      star.erase(std::unique(star.begin(), star.end()), star.end());
    }
    s.neighbours.insert(s.neighbours.end(), star.begin(), star.end());
    s.neighbour_start[r + 1] = int(s.neighbours.size());
  }
  return s;
}

SweepSummary laplacian_sweep(std::vector<Vec2>& points, const StarRows& stars, std::size_t first,
                             std::vector<NodeMoveRecord>* record) {
  const size_t n = points.size();
  const auto& corner_start = stars.corner_start;
  const auto& corners = stars.corners;
  const auto& neighbour_start = stars.neighbour_start;
  const auto& neighbours = stars.neighbours;
  // Angles are compared through their sines (the smallest angle of a triangle is at most 60
  // degrees, where the sine grows with the angle): sin = 2 area / (product of the two longer edges).
  const double sine_bound = std::sin(kSmoothingAngleBound * M_PI / 180.0);
  // A move is decided by whether the worst sine is below the bound and, only then, by its value
  // (see the loop below). So a triangle whose sine is clearly above the bound is left out of the
  // minimum, which spares the two divisions and the square root of most triangles: with
  // sin = |cross| / sqrt(P), P = e0 e1 e2 / shortest, "sin >= bound (1 + 1e-9)" is
  // "cross^2 shortest >= bound^2 (1 + 1e-9)^2 e0 e1 e2", and the few roundings of either side
  // (relative 1e-15 while the squared edges lie in [1e-90, 1e90], where nothing that passes can
  // underflow or overflow) cannot make the computed sine fall below the bound. Every other
  // triangle takes the exact expression, smallest_angle_sine (star_optimisation.hpp, shared with the
  // max-min angle search), so the result is bit for bit the full minimum whenever
  // that is below the bound, and at least the bound otherwise.
  const double clear_factor = sine_bound * sine_bound * (1 + 1e-9) * (1 + 1e-9);
  auto worst_sine_round = [&](size_t r) {
    double worst = 1;
    for (int k = corner_start[r], end = corner_start[r + 1]; k < end; ++k) {
      const auto& v = corners[size_t(k)];
      const Vec2 a = points[size_t(v[0])], b = points[size_t(v[1])], c = points[size_t(v[2])];
      if (orient2d(a, b, c) <= 0) return -1.0;  // inverted
      double e0 = dot2(b - c, b - c), e1 = dot2(c - a, c - a), e2 = dot2(a - b, a - b);
      double shortest = std::min({e0, e1, e2});
      const double twice_area = std::abs(cross(b - a, c - a)), product = e0 * e1 * e2;
      if (shortest >= 1e-90 && std::max({e0, e1, e2}) <= 1e90 &&
          twice_area * twice_area * shortest >= clear_factor * product)
        continue;  // clearly above the bound
      worst = std::min(worst, smallest_angle_sine(a, b, c));
    }
    return worst;
  };
  SweepSummary sum;
  // The neighbours' points are the cache misses of a sweep (the points are in front order, the
  // triangles' vertices in any): those of the node kAhead on are fetched while this one is done.
  constexpr size_t kAhead = 4;
  for (size_t i = first; i < n; ++i) {
    const size_t r = i - first;
    const int* nb = neighbours.data() + neighbour_start[r];
    const int count = neighbour_start[r + 1] - neighbour_start[r];
    if (r + kAhead < neighbour_start.size() - 1)
      for (int k = neighbour_start[r + kAhead], end = neighbour_start[r + kAhead + 1]; k < end; ++k)
        __builtin_prefetch(&points[size_t(neighbours[size_t(k)])]);
    if (count == 0) continue;
    Vec2 mean{0, 0};
    for (int k = 0; k < count; ++k) mean += points[size_t(nb[k])];
    mean /= double(count);
    Vec2 old = points[i];
    points[i] = mean;
    double new_worst = worst_sine_round(r);
    const bool inverted = new_worst < 0;
    bool refuse = inverted;
    double old_worst = 1;
    if (new_worst < sine_bound) {  // only then does the old worst angle matter
      points[i] = old;
      old_worst = worst_sine_round(r);
      points[i] = mean;
      refuse = refuse || new_worst < old_worst;
    }
    if (refuse) {
      points[i] = old;
      ++sum.refused;
    } else {
      ++sum.moved;
    }
    // Still below the bound: the max-min angle search of star_optimisation.hpp for this node.
    bool optimised = false;
    if ((refuse ? old_worst : new_worst) < sine_bound &&
        improve_star(points, std::span<const std::array<int, 3>>(corners.data() + corner_start[r], size_t(corner_start[r + 1] - corner_start[r])), i)) {
      ++sum.optimised;
      optimised = true;
    }
    sum.largest_move = std::max(sum.largest_move, dist(old, points[i]));
    if (record)
      record->push_back({int(i), old, mean, points[i],
                         !refuse ? SmoothingMove::Moved : inverted ? SmoothingMove::RefusedInverted : SmoothingMove::RefusedAngleWorse,
                         optimised});
  }
  return sum;
}

}  // namespace hymesh
