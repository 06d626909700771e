// Advancing-front interior point generation (paper §3.2, after Lo 1985): the numbered steps are
// in advancing_front.hpp; this file follows them in order.
#include "front/advancing_front.hpp"
#include "geometry/predicates.hpp"
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hymesh {

namespace {

constexpr double kHalfSqrt3 = 0.86602540378443864676;
constexpr double kMinSizeOverLength = 0.55;
constexpr double kMaxSizeOverLength = 1.5;
constexpr double kGrowthPerRow = 1.3;  // the gradation limit of step 2
constexpr double kHeightFactors[] = {1.0, 0.8, 0.6};

double checked_h(const DensityFunction& h, Vec2 p) {
  double v = h(p);
  if (!(v > 0) || !std::isfinite(v))
    throw std::invalid_argument("advancing front: the density h(" + std::to_string(p.x) + ", " +
                                std::to_string(p.y) + ") = " + std::to_string(v) +
                                " is not positive and finite");
  return v;
}

// A grid cell about the mean point spacing: the number of points is estimated as
// ∫ 2/(sqrt(3) h²) dA over the zone, sampled at the centres of a 64 x 64 raster of the box.
double automatic_cell_size(const BBox& box, const std::vector<GridSegment>& boundary,
                           const DensityFunction& h, std::size_t boundary_points) {
  constexpr int kRaster = 64;
  Vec2 size = box.size();
  double extent = std::max(size.x, size.y);
  SpatialGrid coarse(box, extent / kRaster);
  coarse.set_boundary(boundary);
  Vec2 step = size / double(kRaster);
  double sample_area = step.x * step.y;
  double estimate = 0, inside_area = 0;
  for (int j = 0; j < kRaster; ++j)
    for (int i = 0; i < kRaster; ++i) {
      Vec2 p = box.lo + Vec2{(i + 0.5) * step.x, (j + 0.5) * step.y};
      if (!coarse.inside(p)) continue;
      double hp = checked_h(h, p);
      estimate += sample_area * 2.0 / (std::sqrt(3.0) * hp * hp);
      inside_area += sample_area;
    }
  if (inside_area <= 0) inside_area = std::max(size.x * size.y, extent * extent * 1e-6);
  estimate = std::max({estimate, double(boundary_points), 1.0});
  return std::sqrt(inside_area / estimate);
}

}  // namespace

const char* candidate_outcome_name(CandidateOutcome o) {
  switch (o) {
    case CandidateOutcome::Accepted: return "accepted";
    case CandidateOutcome::Outside: return "outside the zone";
    case CandidateOutcome::TooCloseToBoundary: return "too close to the boundary";
    case CandidateOutcome::TooCloseToPoint: return "too close to a point";
    case CandidateOutcome::PointLimit: return "point limit reached";
  }
  return "?";
}

AdvancingFront::AdvancingFront(const FrontZone& zone, const DensityFunction& h, const FrontParams& params)
    : params_(params) {
  BBox box;
  std::vector<GridSegment> boundary;
  loop_offsets_.push_back(0);
  for (std::size_t l = 0; l < zone.loops.size(); ++l) {
    const std::vector<Vec2>& loop = zone.loops[l];
    if (loop.size() < 3)
      throw std::invalid_argument("advancing front: loop " + std::to_string(l) + " has " +
                                  std::to_string(loop.size()) + " points, at least 3 are needed");
    for (std::size_t i = 0; i < loop.size(); ++i) {
      if (!is_finite(loop[i]))
        throw std::invalid_argument("advancing front: loop " + std::to_string(l) + " point " +
                                    std::to_string(i) + " is not finite");
      box.add(loop[i]);
      boundary.push_back({loop[i], loop[(i + 1) % loop.size()]});
    }
    loop_offsets_.push_back(std::uint32_t(loop_offsets_.back() + loop.size()));
  }
  boundary_points_ = boundary.size();
  if (boundary.empty()) return;  // nothing to mesh: done() at once

  double cell = params_.cell_size > 0 ? params_.cell_size
                                      : automatic_cell_size(box, boundary, h, boundary_points_);
  grid_ = SpatialGrid(box, cell);
  for (const std::vector<Vec2>& loop : zone.loops)
    for (Vec2 p : loop) grid_.add_point(p);
  // The size a boundary point carries into the front: the mean of its two boundary edges.
  for (const std::vector<Vec2>& loop : zone.loops)
    for (std::size_t i = 0; i < loop.size(); ++i) {
      Vec2 prev = loop[(i + loop.size() - 1) % loop.size()], next = loop[(i + 1) % loop.size()];
      sizes_.push_back(float(0.5 * (dist(prev, loop[i]) + dist(loop[i], next))));
    }
  grid_.set_boundary(std::move(boundary));

  // Step 1: the initial front.
  for (std::size_t l = 0; l + 1 < loop_offsets_.size(); ++l) {
    std::uint32_t begin = loop_offsets_[l], end = loop_offsets_[l + 1];
    for (std::uint32_t i = begin; i < end; ++i) push_edge(i, i + 1 < end ? i + 1 : begin);
  }
  if (boundary_points_ > params_.max_points) limit_reached_ = true;
}

void AdvancingFront::push_edge(std::uint32_t a, std::uint32_t b) {
  const std::vector<Vec2>& p = grid_.points();
  std::uint32_t id = next_edge_id_++;
  if (out_target_.size() < p.size()) out_target_.resize(p.size(), -1), out_id_.resize(p.size(), 0);
  if (out_target_[a] >= 0) throw std::logic_error("advancing front: a point would start two front edges");
  out_target_[a] = std::int32_t(b);
  out_id_[a] = id;
  ++live_edges_;
  heap_.push_back({dist(p[a], p[b]), FrontEdge{a, b, id}});
  std::push_heap(heap_.begin(), heap_.end(), LowerPriority{});
}

void AdvancingFront::remove_edge(std::uint32_t a) {
  out_target_[a] = -1;  // its queue entry is now stale
  --live_edges_;
}

bool AdvancingFront::add_or_cancel(std::uint32_t a, std::uint32_t b) {
  if (in_front(b, a)) {
    remove_edge(b);
    return true;
  }
  push_edge(a, b);
  return false;
}

// Step 5: an existing point near the ideal point that closes the triangle (a, b, q) and shares
// a front edge with a or b, so that closing shrinks the front.
std::int64_t AdvancingFront::find_closing_point(const FrontEdge& e, Vec2 ideal, double radius) const {
  const std::vector<Vec2>& pts = points();
  std::int64_t best = -1;
  double best_distance = 0;
  grid_.for_each_point_within(ideal, radius, [&](std::uint32_t q, double d) {
    if (q == e.a || q == e.b) return;
    // At least one new edge must meet its reverse; then (q, b) is pushed only after (q, a) left.
    if (!in_front(q, e.a) && !in_front(e.b, q)) return;
    if (orient_sign(pts[e.a], pts[e.b], pts[q]) <= 0) return;
    if (best < 0 || d < best_distance || (d == best_distance && q < best)) best = q, best_distance = d;
  });
  return best;
}

double AdvancingFront::progress() const {
  if (done()) return 1.0;
  return double(processed_) / double(processed_ + live_edges_);
}

std::vector<FrontEdge> AdvancingFront::front_edges() const {
  std::vector<FrontEdge> edges;
  edges.reserve(heap_.size());
  for (const QueuedEdge& q : heap_)
    if (is_live(q.edge)) edges.push_back(q.edge);
  std::sort(edges.begin(), edges.end(), [](const FrontEdge& x, const FrontEdge& y) { return x.id < y.id; });
  return edges;
}

// Step 3 for one candidate: inside, clear of the boundary, clear of every point.
FrontCandidate AdvancingFront::judge(Vec2 p, double hp) const {
  FrontCandidate c;
  c.position = p;
  c.h = hp;
  if (!grid_.inside(p)) {
    c.outcome = CandidateOutcome::Outside;
    return c;
  }
  if (GridHit s = grid_.nearest_segment_within(p, params_.beta * hp); s.found()) {
    c.outcome = CandidateOutcome::TooCloseToBoundary;
    c.blocker = s.index, c.blocker_distance = s.distance;
    return c;
  }
  if (GridHit q = grid_.nearest_point_within(p, params_.alpha * hp); q.found()) {
    c.outcome = CandidateOutcome::TooCloseToPoint;
    c.blocker = q.index, c.blocker_distance = q.distance;
    return c;
  }
  c.outcome = points().size() >= params_.max_points ? CandidateOutcome::PointLimit : CandidateOutcome::Accepted;
  return c;
}

void AdvancingFront::step(const DensityFunction& h) {
  if (done()) return;
  // Step 2: the highest-priority edge still in the front, and its ideal point.
  QueuedEdge active{};
  for (;;) {
    std::pop_heap(heap_.begin(), heap_.end(), LowerPriority{});
    active = heap_.back();
    heap_.pop_back();
    if (is_live(active.edge)) {
      remove_edge(active.edge.a);
      break;
    }
  }
  ++processed_;

  FrontStepRecord& rec = last_;
  rec.valid = true;
  rec.edge = active.edge;
  rec.edge_length = active.length;
  rec.candidates.clear();
  rec.accepted = false;
  rec.closing_point = -1;
  rec.cancelled_edges = 0;
  const Vec2 a = points()[active.edge.a], b = points()[active.edge.b];
  const double length = active.length;
  rec.midpoint = 0.5 * (a + b);
  rec.size = 0;
  rec.circle_centre = rec.midpoint;
  rec.circle_radius = 0;

  if (length > 0 && std::isfinite(length)) {
    const Vec2 normal = perp_left(b - a) / length;
    const double s_lo = kMinSizeOverLength * length, s_hi = kMaxSizeOverLength * length;
    const double s_grown = kGrowthPerRow * 0.5 * (double(sizes_[active.edge.a]) + double(sizes_[active.edge.b]));
    const double s_mid = std::clamp(std::min(checked_h(h, rec.midpoint), s_grown), s_lo, s_hi);
    const Vec2 apex = rec.midpoint + (kHalfSqrt3 * s_mid) * normal;
    const double h_apex = checked_h(h, apex);
    const double s = std::clamp(std::min(s_mid, h_apex), s_lo, s_hi);
    rec.size = s;

    // Step 3: the candidates, best first.
    for (double factor : kHeightFactors) {
      Vec2 p = rec.midpoint + (kHalfSqrt3 * s * factor) * normal;
      // Judged by the local size h_p = min(h(p), s).
      double hp = std::min(s, (factor == 1.0 && s == s_mid) ? h_apex : checked_h(h, p));
      FrontCandidate c = judge(p, hp);
      c.height_factor = factor;
      ++outcome_counts_[std::size_t(c.outcome)];
      rec.candidates.push_back(c);
      rec.circle_centre = p;
      rec.circle_radius = params_.alpha * hp;
      if (c.outcome == CandidateOutcome::PointLimit) {
        // Stop with the error flag; the edge stays in the front.
        limit_reached_ = true;
        --processed_;
        out_target_[active.edge.a] = std::int32_t(active.edge.b);
        ++live_edges_;
        heap_.push_back(active);
        std::push_heap(heap_.begin(), heap_.end(), LowerPriority{});
        return;
      }
      if (c.outcome != CandidateOutcome::Accepted) {
        if (factor != 1.0) continue;
        // Step 5: close the edge with an existing front neighbour near the ideal point.
        std::int64_t q = find_closing_point(active.edge, p, params_.alpha * hp);
        if (q < 0) continue;
        rec.closing_point = q;
        auto qi = std::uint32_t(q);
        rec.cancelled_edges = std::uint32_t(add_or_cancel(active.edge.a, qi)) +
                              std::uint32_t(add_or_cancel(qi, active.edge.b));
        ++closed_;
        return;
      }
      // Step 4: the point joins the set; (a, b) becomes (a, p) and (p, b).
      std::uint32_t index = grid_.add_point(p);
      sizes_.push_back(float(hp));
      rec.accepted = true;
      rec.new_point = index;
      push_edge(active.edge.a, index);
      push_edge(index, active.edge.b);
      return;
    }
  }
  ++retired_;  // Step 6: the edge is closed by the points already there.
}

void AdvancingFront::run(const DensityFunction& h) {
  while (!done()) step(h);
}

}  // namespace hymesh
