// Hilbert-curve keys and the biased randomised insertion order (BRIO) used to feed the incremental
// Delaunay triangulation of paper §3.2. See hilbert.hpp for the references. The shuffle uses
// splitmix64 and its own Fisher-Yates shuffle, so the order is the same on every standard library.
#include "mesh/hilbert.hpp"

#include <algorithm>
#include <utility>

namespace hymesh {

// The curve is generated one level (one bit of x and of y) at a time, from the top. What the
// levels above have done to the coordinates is always "maybe swap x and y, maybe complement both"
// (the two commute), so a 2-bit state describes it; the textbook formulation (Wikipedia's xy2d,
// which this reproduces bit for bit) applies the same transformations to x and y themselves.
// One level: the quadrant digit (3 rx) ^ ry of the transformed bits, then the state update.
namespace {

struct HilbertLevel {
  uint32_t digit;  // 0..3
  uint32_t state;  // bit 0: complement, bit 1: swap
};

constexpr HilbertLevel hilbert_level(uint32_t state, uint32_t bx, uint32_t by) {
  const uint32_t complement = state & 1u, swap = state >> 1;
  const uint32_t rx = (swap ? by : bx) ^ complement;
  const uint32_t ry = (swap ? bx : by) ^ complement;
  uint32_t next = state;
  if (ry == 0) {  // lower quadrants: the sub-curve is the parent mirrored on a diagonal
    if (rx == 1) next ^= 1u;
    next ^= 2u;
  }
  return {(3u * rx) ^ ry, next};
}

// Four levels at once: entry [state][x nibble][y nibble] = 8 key bits | next state << 8.
struct HilbertNibbleTable {
  uint16_t entry[4][16][16];
};

constexpr HilbertNibbleTable make_nibble_table() {
  HilbertNibbleTable t{};
  for (uint32_t s0 = 0; s0 < 4; ++s0)
    for (uint32_t x = 0; x < 16; ++x)
      for (uint32_t y = 0; y < 16; ++y) {
        uint32_t s = s0, key = 0;
        for (int bit = 3; bit >= 0; --bit) {
          const HilbertLevel l = hilbert_level(s, (x >> bit) & 1u, (y >> bit) & 1u);
          key = (key << 2) | l.digit;
          s = l.state;
        }
        t.entry[s0][x][y] = static_cast<uint16_t>(key | (s << 8));
      }
  return t;
}

constexpr HilbertNibbleTable kNibbles = make_nibble_table();

}  // namespace

uint64_t hilbert_index(uint32_t x, uint32_t y, int order) {
  if (order <= 0) return 0;
  if (order > 32) order = 32;
  uint64_t d = 0;
  uint32_t state = 0;
  int bit = order - 1;
  for (; (bit + 1) % 4 != 0; --bit) {  // leading levels until a whole number of nibbles remains
    const HilbertLevel l = hilbert_level(state, (x >> bit) & 1u, (y >> bit) & 1u);
    d = (d << 2) | l.digit;
    state = l.state;
  }
  for (bit -= 3; bit >= 0; bit -= 4) {
    const uint32_t e = kNibbles.entry[state][(x >> bit) & 15u][(y >> bit) & 15u];
    d = (d << 8) | (e & 0xffu);
    state = e >> 8;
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

struct Keyed {
  uint64_t key;
  int index;
};

uint64_t key_in_box(Vec2 p, const BBox& box, Vec2 extent) {
  return hilbert_index(quantize(p.x, box.lo.x, extent.x), quantize(p.y, box.lo.y, extent.y), kHilbertOrder);
}

// Sorts keyed[0..n) by (key, index). Small inputs use std::sort; large ones a least-significant-
// digit radix sort of the 2 * kHilbertOrder key bits (stable, 12 bits a pass, a pass whose digit
// is the same for every key skipped; scratch holds n entries), after which each run of equal keys
// is put in index order (nothing to do when the input was in index order). Both give exactly the
// order of std::sort on (key, index), the radix sort in a fraction of the time.
void sort_keyed(Keyed* keyed, size_t n, Keyed* scratch) {
  auto by_key_then_index = [](const Keyed& a, const Keyed& b) {
    return a.key < b.key || (a.key == b.key && a.index < b.index);
  };
  if (n < 2048) {
    std::sort(keyed, keyed + n, by_key_then_index);
    return;
  }
  constexpr int kBits = 12;
  constexpr uint64_t kMask = (1u << kBits) - 1;
  std::vector<uint32_t> count(size_t{1} << kBits);
  Keyed* from = keyed;
  Keyed* to = scratch;
  for (int shift = 0; shift < 2 * kHilbertOrder; shift += kBits) {
    std::fill(count.begin(), count.end(), 0u);
    for (size_t i = 0; i < n; ++i) ++count[(from[i].key >> shift) & kMask];
    if (count[(from[0].key >> shift) & kMask] == n) continue;
    uint32_t sum = 0;
    for (uint32_t& c : count) {
      const uint32_t here = c;
      c = sum;
      sum += here;
    }
    for (size_t i = 0; i < n; ++i) to[count[(from[i].key >> shift) & kMask]++] = from[i];
    std::swap(from, to);
  }
  if (from != keyed) std::copy(from, from + n, keyed);
  for (size_t i = 0; i < n;) {
    size_t j = i + 1;
    while (j < n && keyed[j].key == keyed[i].key) ++j;
    if (j - i > 1) std::sort(keyed + i, keyed + j, by_key_then_index);
    i = j;
  }
}

BBox bounding_box(const std::vector<Vec2>& points) {
  BBox box;
  for (const Vec2& p : points) box.add(p);
  return box;
}

}  // namespace

void hilbert_sort(const std::vector<Vec2>& points, std::vector<int>& indices) {
  const BBox box = bounding_box(points);
  const Vec2 extent = box.size();
  std::vector<Keyed> keyed(indices.size()), scratch(indices.size());
  for (size_t k = 0; k < indices.size(); ++k)
    keyed[k] = {key_in_box(points[static_cast<size_t>(indices[k])], box, extent), indices[k]};
  sort_keyed(keyed.data(), keyed.size(), scratch.data());
  for (size_t k = 0; k < keyed.size(); ++k) indices[k] = keyed[k].index;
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

  // The shuffle only decides which round a point is in; inside a round the order is by (Hilbert
  // key, index). So each point's round is noted (random writes into n bytes), then the points are
  // read in index order (sequentially: reading them in shuffled order missed the cache on nearly
  // every point) and dealt into their rounds, which thus come out in index order.
  std::vector<uint8_t> round_of(n);
  for (size_t r = 0; r + 1 < starts.size(); ++r)
    for (size_t k = starts[r]; k < starts[r + 1]; ++k) round_of[static_cast<size_t>(order[k])] = static_cast<uint8_t>(r);
  const BBox box = bounding_box(points);
  const Vec2 extent = box.size();
  std::vector<Keyed> keyed(n);
  std::vector<size_t> cursor(starts.begin(), starts.end() - 1);
  for (size_t i = 0; i < n; ++i) keyed[cursor[round_of[i]]++] = {key_in_box(points[i], box, extent), static_cast<int>(i)};
  std::vector<Keyed> scratch(n - starts[starts.size() - 2]);  // the largest round is the last
  for (size_t r = 0; r + 1 < starts.size(); ++r)
    sort_keyed(keyed.data() + starts[r], starts[r + 1] - starts[r], scratch.data());
  for (size_t k = 0; k < n; ++k) order[k] = keyed[k].index;
  return order;
}

}  // namespace hymesh
