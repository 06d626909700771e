// Evaluation and validation of the density function h(x, y) (see density.hpp).
// The distance to source segments: every candidate's squared distance is computed from the same
// foot-point vector as the reference scan; the final distance is std::hypot of that vector for
// every segment within a relative 1e-6 of the smallest squared distance, so the minimum is the
// very value a scan over all segments gives. Tree branches are pruned only with the same margin.
// Point sources go the same way through a tree of their own, every point within the margin
// contributing its dist() (std::hypot of p - q) to the minimum.
#include "sizing/density.hpp"
#include "io/input_error.hpp"
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace hymesh {

namespace {

constexpr double kTieMargin = 1e-6;         // relative, on squared distances
constexpr std::size_t kScanBelow = 16;      // fewer segments: a plain scan
constexpr std::uint32_t kLeafSize = 4;

double box_distance2(Vec2 p, Vec2 lo, Vec2 hi) {
  double dx = std::max({lo.x - p.x, 0.0, p.x - hi.x});
  double dy = std::max({lo.y - p.y, 0.0, p.y - hi.y});
  return dx * dx + dy * dy;
}

std::int32_t build_node(SegmentTree& tree, const std::vector<std::pair<Vec2, Vec2>>& segs, std::uint32_t begin,
                        std::uint32_t end) {
  BBox box;
  for (std::uint32_t k = begin; k < end; ++k) {
    box.add(segs[tree.order[k]].first);
    box.add(segs[tree.order[k]].second);
  }
  // Inflated so that rounding in box_distance2 never makes a box look farther than its segments.
  double pad = 1e-9 * (std::abs(box.lo.x) + std::abs(box.lo.y) + std::abs(box.hi.x) + std::abs(box.hi.y)) + 1e-300;
  auto index = std::int32_t(tree.nodes.size());
  tree.nodes.push_back({box.lo - Vec2{pad, pad}, box.hi + Vec2{pad, pad}, begin, end, -1, -1});
  if (end - begin <= kLeafSize) return index;
  Vec2 size = box.size();
  const int axis = size.x >= size.y ? 0 : 1;
  const std::uint32_t mid = begin + (end - begin) / 2;
  auto key = [&](std::uint32_t s) { return axis == 0 ? segs[s].first.x + segs[s].second.x : segs[s].first.y + segs[s].second.y; };
  std::nth_element(tree.order.begin() + begin, tree.order.begin() + mid, tree.order.begin() + end,
                   [&](std::uint32_t x, std::uint32_t y) { return key(x) != key(y) ? key(x) < key(y) : x < y; });
  std::int32_t left = build_node(tree, segs, begin, mid);
  std::int32_t right = build_node(tree, segs, mid, end);
  tree.nodes[std::size_t(index)].left = left;
  tree.nodes[std::size_t(index)].right = right;
  return index;
}

}  // namespace

const SegmentTree& LazySegmentTree::get(const std::vector<std::pair<Vec2, Vec2>>& segments) const {
  std::call_once(state_->once, [&] {
    SegmentTree& tree = state_->tree;
    tree.order.resize(segments.size());
    std::iota(tree.order.begin(), tree.order.end(), 0u);
    if (!segments.empty()) build_node(tree, segments, 0, std::uint32_t(segments.size()));
  });
  return state_->tree;
}

double DensityTerm::distance_to_sources(Vec2 p) const {
  return distance_to_sources_capped(p, std::numeric_limits<double>::infinity());
}

const SegmentTree& LazySegmentTree::get(const std::vector<Vec2>& points) const {
  std::call_once(state_->once, [&] {
    std::vector<std::pair<Vec2, Vec2>> degenerate;  // a point as a segment of length zero
    degenerate.reserve(points.size());
    for (Vec2 q : points) degenerate.emplace_back(q, q);
    SegmentTree& tree = state_->tree;
    tree.order.resize(points.size());
    std::iota(tree.order.begin(), tree.order.end(), 0u);
    if (!points.empty()) build_node(tree, degenerate, 0, std::uint32_t(points.size()));
  });
  return state_->tree;
}

double DensityTerm::distance_to_points_capped(Vec2 p, double cap) const {
  double d = std::numeric_limits<double>::infinity();
  if (points.size() < kScanBelow || !is_finite(p)) {
    for (Vec2 q : points) d = std::min(d, dist(p, q));
    return d;
  }
  // Every point whose squared distance is within the tie margin of the least found so far has
  // its distance computed as the scan does (dist = hypot of p - q); the point that gives the
  // scan's minimum is never pruned, so the minimum is the scan's, bit for bit.
  const SegmentTree& tree = point_index.get(points);
  const double cap2 = cap * cap;
  double best2 = std::numeric_limits<double>::infinity();
  std::array<std::int32_t, 64> stack{};
  std::size_t top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const SegmentTree::Node& node = tree.nodes[std::size_t(stack[--top])];
    const double reach2 = std::min(best2, cap2) * (1 + kTieMargin);
    if (box_distance2(p, node.lo, node.hi) > reach2) continue;
    if (node.left < 0) {
      for (std::uint32_t k = node.begin; k < node.end; ++k) {
        const Vec2 v = p - points[tree.order[k]];
        const double d2 = dot2(v, v);
        if (d2 > std::min(best2, cap2) * (1 + kTieMargin)) continue;
        best2 = std::min(best2, d2);
        d = std::min(d, std::hypot(v.x, v.y));
      }
      continue;
    }
    const SegmentTree::Node& l = tree.nodes[std::size_t(node.left)];
    const SegmentTree::Node& r = tree.nodes[std::size_t(node.right)];
    const bool left_first = box_distance2(p, l.lo, l.hi) <= box_distance2(p, r.lo, r.hi);
    if (top + 2 > stack.size()) {  // deeper than any tree of 2^60 points: scan instead
      for (Vec2 q : points) d = std::min(d, dist(p, q));
      return d;
    }
    stack[top++] = left_first ? node.right : node.left;
    stack[top++] = left_first ? node.left : node.right;
  }
  return d;
}

double SourceBox::distance(Vec2 p) const {
  const Vec2 q = p - center;
  const double du = std::max(0.0, std::abs(dot2(q, axis)) - half.x);
  const double dv = std::max(0.0, std::abs(dot2(q, perp_left(axis))) - half.y);
  return std::hypot(du, dv);
}

double DensityTerm::distance_to_sources_capped(Vec2 p, double cap) const {
  double d = distance_to_points_capped(p, cap);
  for (const SourceBox& b : boxes) d = std::min(d, b.distance(p));
  if (segments.size() < kScanBelow || !is_finite(p)) {
    for (const auto& [a, b] : segments) d = std::min(d, point_segment_distance(p, a, b));
    return d;
  }
  const SegmentTree& tree = segment_index.get(segments);
  // Squared distance beyond which nothing matters: past the nearest point source, past the cap.
  const double limit2 = std::min(d * d, cap * cap) * (1 + kTieMargin);
  double best2 = std::numeric_limits<double>::infinity();
  // Near-ties of the smallest squared distance: their hypot decides the exact minimum.
  std::array<std::uint32_t, 16> near{};
  std::size_t near_count = 0;
  bool near_overflow = false;
  std::array<std::int32_t, 64> stack{};
  std::size_t top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const SegmentTree::Node& node = tree.nodes[std::size_t(stack[--top])];
    const double bound2 = box_distance2(p, node.lo, node.hi);
    if (bound2 > std::min(best2, limit2) * (1 + kTieMargin)) continue;
    if (node.left < 0) {
      for (std::uint32_t k = node.begin; k < node.end; ++k) {
        const std::uint32_t s = tree.order[k];
        const Vec2 v = segment_foot_vector(p, segments[s].first, segments[s].second);
        const double d2 = dot2(v, v);
        if (d2 > best2 * (1 + kTieMargin) || d2 > limit2) continue;
        if (d2 < best2) {
          best2 = d2;
          std::size_t kept = 0;  // drop the ties the new best leaves behind
          for (std::size_t i = 0; i < near_count; ++i) {
            const Vec2 w = segment_foot_vector(p, segments[near[i]].first, segments[near[i]].second);
            if (dot2(w, w) <= best2 * (1 + kTieMargin)) near[kept++] = near[i];
          }
          near_count = kept;
        }
        if (near_count < near.size()) near[near_count++] = s;
        else near_overflow = true;
      }
      continue;
    }
    // Nearer child last, so it is searched first.
    const SegmentTree::Node& l = tree.nodes[std::size_t(node.left)];
    const SegmentTree::Node& r = tree.nodes[std::size_t(node.right)];
    const bool left_first = box_distance2(p, l.lo, l.hi) <= box_distance2(p, r.lo, r.hi);
    if (top + 2 > stack.size()) {  // deeper than any tree of 2^60 segments: scan instead
      for (const auto& [a, b] : segments) d = std::min(d, point_segment_distance(p, a, b));
      return d;
    }
    stack[top++] = left_first ? node.right : node.left;
    stack[top++] = left_first ? node.left : node.right;
  }
  if (near_overflow) {  // many exact ties: decide them by the reference scan
    for (const auto& [a, b] : segments) d = std::min(d, point_segment_distance(p, a, b));
    return d;
  }
  for (std::size_t i = 0; i < near_count; ++i)
    d = std::min(d, point_segment_distance(p, segments[near[i]].first, segments[near[i]].second));
  return d;
}

double DensityTerm::evaluate(Vec2 p) const { return evaluate_below(p, std::numeric_limits<double>::infinity()); }

double DensityTerm::evaluate_below(Vec2 p, double below) const {
  if (kind == Kind::Constant) return h0;
  // Beyond distance (hmax - h0) / growth, h is hmax whatever the exact distance: the search stops
  // there (with a margin, so that the clamp below decides exactly as with the exact distance).
  // Likewise beyond (below - h0) / growth, where h is at least `below` (a smaller term of the
  // minimum decides): the point term of an airfoil's edges cuts the loop term's search short.
  double cap = std::numeric_limits<double>::infinity();
  auto cap_at = [&](double h_level) {
    double c = std::max(0.0, (h_level - h0) / growth) * (1 + 1e-6) + 1e-9 * h_level / growth;
    if (std::isfinite(c)) cap = std::min(cap, c);
  };
  if (growth > 0 && std::isfinite(h0)) {
    if (hmax > 0) cap_at(hmax);
    // Only when hmax cannot bring the term under `below` by itself (hmax >= below).
    if (std::isfinite(below) && below > 0 && (hmax <= 0 || hmax >= below)) cap_at(below);
  }
  double h = h0 + growth * distance_to_sources_capped(p, cap);
  if (hmin > 0) h = std::max(h, hmin);
  if (hmax > 0) h = std::min(h, hmax);
  return h;
}
double DensityFunction::operator()(Vec2 p) const {
  double h = std::numeric_limits<double>::infinity();
  for (const DensityTerm& t : terms) h = std::min(h, t.evaluate_below(p, h));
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
    if (t.points.empty() && t.segments.empty() && t.boxes.empty())
      fail(t, "distance density needs points, loops, lines, boxes or a wake to measure from");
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
