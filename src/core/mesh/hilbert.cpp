// Hilbert-curve keys and the biased randomised insertion order (BRIO) used to feed the incremental
// Delaunay triangulation of paper §3.2. See hilbert.hpp for the references. The shuffle uses
// splitmix64 and its own Fisher-Yates shuffle, so the order is the same on every standard library.
#include "mesh/hilbert.hpp"

#include <algorithm>
#include <utility>

namespace hymesh {

uint64_t hilbert_index(uint32_t x, uint32_t y, int order) {
  uint64_t d = 0;
  const uint32_t full = order >= 32 ? 0xffffffffu : ((1u << order) - 1u);
  for (uint32_t s = order >= 32 ? 0x80000000u : (1u << (order - 1)); s > 0; s >>= 1) {
    const uint32_t rx = (x & s) ? 1u : 0u;
    const uint32_t ry = (y & s) ? 1u : 0u;
    d += static_cast<uint64_t>(s) * s * ((3u * rx) ^ ry);
    if (ry == 0) {  // rotate the quadrant so the sub-curve is traversed in standard orientation
      if (rx == 1) {
        x = full - x;
        y = full - y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

namespace {

constexpr int kHilbertOrder = 24;

uint32_t quantize(double v, double lo, double extent) {
  if (!(extent > 0)) return 0;
  const double cells = static_cast<double>((1u << kHilbertOrder) - 1u);
  double q = (v - lo) / extent * cells;
  q = std::clamp(q, 0.0, cells);
  return static_cast<uint32_t>(q);
}

struct SplitMix64 {
  uint64_t state;
  uint64_t next() {
    uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // Draw in [0, bound); the modulo bias is below bound / 2^64, irrelevant for an insertion order.
  uint64_t below(uint64_t bound) { return next() % bound; }
};

void sort_in_box(const std::vector<Vec2>& points, const BBox& box, std::vector<int>& indices) {
  const Vec2 extent = box.size();
  std::vector<std::pair<uint64_t, int>> keyed;
  keyed.reserve(indices.size());
  for (int i : indices) {
    const Vec2& p = points[static_cast<size_t>(i)];
    keyed.emplace_back(hilbert_index(quantize(p.x, box.lo.x, extent.x),
                                     quantize(p.y, box.lo.y, extent.y), kHilbertOrder),
                       i);
  }
  std::sort(keyed.begin(), keyed.end());
  for (size_t k = 0; k < keyed.size(); ++k) indices[k] = keyed[k].second;
}

BBox bounding_box(const std::vector<Vec2>& points) {
  BBox box;
  for (const Vec2& p : points) box.add(p);
  return box;
}

}  // namespace

void hilbert_sort(const std::vector<Vec2>& points, std::vector<int>& indices) {
  sort_in_box(points, bounding_box(points), indices);
}

std::vector<int> hilbert_order(const std::vector<Vec2>& points) {
  std::vector<int> order(points.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  hilbert_sort(points, order);
  return order;
}

std::vector<int> brio_order(const std::vector<Vec2>& points, uint64_t seed) {
  const size_t n = points.size();
  std::vector<int> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = static_cast<int>(i);
  SplitMix64 rng{seed};
  for (size_t i = n; i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);

  // Round boundaries from the back: the last round is the second half, the one before it the
  // second quarter, ... down to a first round of at most kFirstRound points.
  constexpr size_t kFirstRound = 64;
  std::vector<size_t> starts;
  size_t start = n;
  while (start > kFirstRound) {
    start /= 2;
    starts.push_back(start);
  }
  starts.push_back(0);
  std::reverse(starts.begin(), starts.end());
  starts.push_back(n);
  const BBox box = bounding_box(points);
  std::vector<int> round;
  for (size_t r = 0; r + 1 < starts.size(); ++r) {
    round.assign(order.begin() + static_cast<std::ptrdiff_t>(starts[r]),
                 order.begin() + static_cast<std::ptrdiff_t>(starts[r + 1]));
    sort_in_box(points, box, round);
    std::copy(round.begin(), round.end(), order.begin() + static_cast<std::ptrdiff_t>(starts[r]));
  }
  return order;
}

}  // namespace hymesh
