// Thickness limits of an offset ring (see ring_thickness.hpp).
#include "structured/ring_thickness.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hymesh {

std::vector<double> ring_thickness_limits(const std::vector<Vec2>& inner, double wanted,
                                          const std::vector<std::vector<Vec2>>& others,
                                          const RingThicknessOptions& options, RingThicknessLimit* where) {
  const std::size_t n = inner.size();
  if (n < 3) throw std::invalid_argument("a ring's inner loop needs at least 3 points");
  if (!(wanted > 0) || !std::isfinite(wanted)) throw std::invalid_argument("ring thickness must be positive");
  if (!(options.gap_fraction > 0 && options.gap_fraction < 1))
    throw std::invalid_argument("ring gap fraction must be between 0 and 1");
  if (!(options.max_slope > 0) || !std::isfinite(options.max_slope))
    throw std::invalid_argument("ring thickness slope must be positive");
  // Only segments within reach = wanted / fraction of the inner loop's box can lower a thickness.
  const double reach = wanted / options.gap_fraction;
  Vec2 lo = inner[0], hi = inner[0];
  for (Vec2 p : inner) lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)}, hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  struct Segment {
    Vec2 a, b, lo, hi;
    int polyline;
  };
  std::vector<Segment> near;
  for (std::size_t l = 0; l < others.size(); ++l) {
    const std::vector<Vec2>& q = others[l];
    for (std::size_t k = 0; k < q.size(); ++k) {
      const Vec2 a = q[k], b = q[(k + 1) % q.size()];
      const Vec2 slo{std::min(a.x, b.x), std::min(a.y, b.y)}, shi{std::max(a.x, b.x), std::max(a.y, b.y)};
      if (slo.x > hi.x + reach || shi.x < lo.x - reach || slo.y > hi.y + reach || shi.y < lo.y - reach) continue;
      near.push_back({a, b, slo, shi, int(l)});
    }
  }
  std::vector<double> t(n, wanted);
  std::vector<int> by(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = inner[i];
    double best = reach;
    for (const Segment& s : near) {
      if (s.lo.x > p.x + best || s.hi.x < p.x - best || s.lo.y > p.y + best || s.hi.y < p.y - best) continue;
      const double g = point_segment_distance(p, s.a, s.b);
      if (g < best) best = g, by[i] = s.polyline;
    }
    if (by[i] >= 0) t[i] = std::min(wanted, options.gap_fraction * best);
  }
  // The slope limit: twice round each way relaxes every point against every other along the
  // shorter arc (the least t_j + slope * arc(j, i) is reached going one way round, within one turn).
  std::vector<double> edge(n);
  for (std::size_t i = 0; i < n; ++i) edge[i] = norm(inner[(i + 1) % n] - inner[i]);
  for (std::size_t k = 1; k <= 2 * n; ++k) {
    const std::size_t i = k % n, prev = (k - 1) % n;
    t[i] = std::min(t[i], t[prev] + options.max_slope * edge[prev]);
  }
  for (std::size_t k = 2 * n; k-- > 0;) {
    const std::size_t i = k % n, next = (k + 1) % n;
    t[i] = std::min(t[i], t[next] + options.max_slope * edge[i]);
  }
  if (where) {
    *where = RingThicknessLimit{};
    std::size_t least = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (t[i] < wanted) ++where->count;
      if (t[i] < t[least]) least = i;
    }
    where->limited = where->count > 0;
    where->point = least;
    where->at = inner[least];
    where->thickness = t[least];
    where->by = by[least];
  }
  return t;
}

}  // namespace hymesh
