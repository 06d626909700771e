// See narrow_gaps.hpp.
#include "stages/narrow_gaps.hpp"
#include "geometry/point_quadtree.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>

namespace hymesh {

std::vector<NarrowGap> find_narrow_gaps(const std::vector<std::vector<Vec2>>& loops, const DensityFunction& h) {
  std::vector<NarrowGap> gaps;
  if (loops.size() < 2) return gaps;
  BBox box;
  std::size_t total = 0;
  for (const auto& loop : loops) {
    for (Vec2 p : loop) box.add(p);
    total += loop.size();
  }
  if (total == 0) return gaps;
  // Root cells about as many as points, at most 2^20.
  const Vec2 size = box.size();
  const double extent = std::max({size.x, size.y, 1e-300});
  const int side = int(std::clamp(std::sqrt(double(total)), 1.0, 1024.0));
  const Vec2 cell{std::max(size.x, extent * 1e-6) / side, std::max(size.y, extent * 1e-6) / side};
  PointQuadtree tree(box.lo, cell, side, side, 8, 24);
  std::vector<std::pair<int, std::uint32_t>> owner;  // tree index -> (loop, point)
  owner.reserve(total);
  for (std::size_t l = 0; l < loops.size(); ++l)
    for (std::size_t k = 0; k < loops[l].size(); ++k) {
      tree.insert(loops[l][k]);
      owner.emplace_back(int(l), std::uint32_t(k));
    }
  std::map<std::pair<int, int>, NarrowGap> narrowest;
  for (std::size_t l = 0; l < loops.size(); ++l)
    for (Vec2 p : loops[l]) {
      const double hp = h(p);
      if (!(hp > 0) || !std::isfinite(hp)) continue;
      tree.for_each_within(p, hp, [&](std::uint32_t i, double) {
        const auto [other, k] = owner[i];
        if (other == int(l)) return;
        const std::vector<Vec2>& q = loops[size_t(other)];
        const std::size_t n = q.size();
        const double width = std::min(point_segment_distance(p, q[(k + n - 1) % n], q[k]),
                                      point_segment_distance(p, q[k], q[(k + 1) % n]));
        if (width >= kNarrowGapFraction * hp) return;
        const std::pair<int, int> pair{std::min(int(l), other), std::max(int(l), other)};
        auto [at, inserted] = narrowest.try_emplace(pair, NarrowGap{pair.first, pair.second, p, width, hp});
        // Ties keep the first found (loop and point order): deterministic.
        if (!inserted && width / hp < at->second.width / at->second.h) at->second = NarrowGap{pair.first, pair.second, p, width, hp};
      });
    }
  for (const auto& [pair, gap] : narrowest) gaps.push_back(gap);
  return gaps;
}

}  // namespace hymesh
