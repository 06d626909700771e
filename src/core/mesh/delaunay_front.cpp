// Delaunay advancing-front triangulation (paper §3.2, after Lo 1989): grid set-up, the ring
// search for the Delaunay point of a front edge, the visibility test against the front, and the
// front update (see delaunay_front.hpp for the algorithm and its invariants).
#include "mesh/delaunay_front.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "geometry/predicates.hpp"

namespace hymesh {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Circle through a, b, c in floating point (for drawing and for the search bound).
Circle circle_through(Vec2 a, Vec2 b, Vec2 c, bool* well_conditioned) {
  const Vec2 d = b - a, e = c - a;
  const double dd = dot2(d, d), ee = dot2(e, e);
  const double den = 2 * cross(d, e);
  // Below this angle between the two sides the floating-point centre may be far off.
  *well_conditioned = den > 2e-9 * std::sqrt(dd * ee);
  if (den == 0) return {0.5 * (a + b), kInfinity};
  const Vec2 offset{(e.y * dd - d.y * ee) / den, (d.x * ee - e.x * dd) / den};
  Circle circle{a + offset, norm(offset)};
  if (!is_finite(circle.center) || !std::isfinite(circle.radius)) *well_conditioned = false;
  return circle;
}

}  // namespace

const char* delaunay_front_status_name(DelaunayFrontStatus s) {
  switch (s) {
    case DelaunayFrontStatus::Running: return "running";
    case DelaunayFrontStatus::Done: return "done";
    case DelaunayFrontStatus::NoPointFound: return "no visible point left of a front edge";
    case DelaunayFrontStatus::StepLimit: return "step limit reached";
    case DelaunayFrontStatus::InconsistentFront: return "inconsistent front (overlapping loops)";
  }
  return "?";
}

const char* delaunay_front_outcome_name(DelaunayFrontOutcome o) {
  switch (o) {
    case DelaunayFrontOutcome::Chosen: return "chosen";
    case DelaunayFrontOutcome::NotLeft: return "not left of the edge";
    case DelaunayFrontOutcome::NotVisible: return "not visible";
    case DelaunayFrontOutcome::OutsideCircle: return "outside the circle";
  }
  return "?";
}

DelaunayFront::DelaunayFront(std::vector<Vec2> points, std::size_t boundary_count,
                             std::vector<std::uint32_t> loop_offsets)
    : points_(std::move(points)), boundary_count_(boundary_count), loop_offsets_(std::move(loop_offsets)) {
  const std::size_t n = points_.size();
  if (n >= (std::size_t{1} << 31)) throw std::invalid_argument("delaunay front: too many points");
  if (boundary_count_ > n)
    throw std::invalid_argument("delaunay front: boundary_count exceeds the number of points");
  if (loop_offsets_.empty()) loop_offsets_.push_back(0);
  if (loop_offsets_.front() != 0 || loop_offsets_.back() != boundary_count_)
    throw std::invalid_argument("delaunay front: loop offsets must run from 0 to boundary_count");
  for (std::size_t l = 0; l + 1 < loop_offsets_.size(); ++l)
    if (loop_offsets_[l + 1] < loop_offsets_[l] || loop_offsets_[l + 1] - loop_offsets_[l] < 3)
      throw std::invalid_argument("delaunay front: loop " + std::to_string(l) + " has fewer than 3 points");
  BBox box;
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_finite(points_[i]))
      throw std::invalid_argument("delaunay front: point " + std::to_string(i) + " is not finite");
    box.add(points_[i]);
  }
  const std::size_t loops = loop_offsets_.size() - 1;

  // Bucket grid, about two points a cell.
  if (box.empty()) box.add(Vec2{0, 0});
  origin_ = box.lo;
  const Vec2 size = box.size();
  const double extent = std::max({size.x, size.y, 1e-300});
  const double area = size.x * size.y;
  cell_ = area > 0 ? std::sqrt(2 * area / double(std::max<std::size_t>(n, 1)))
                   : extent / double(std::max<std::size_t>(n, 1));
  const double max_cells = 4.0 * double(n) + 64;
  for (;;) {
    const double cols = std::max(1.0, std::ceil(size.x / cell_));
    const double rows = std::max(1.0, std::ceil(size.y / cell_));
    if (cols * rows <= max_cells) {
      nx_ = int(cols), ny_ = int(rows);
      break;
    }
    cell_ *= 1.25;
  }
  const std::size_t cells = std::size_t(nx_) * std::size_t(ny_);
  cell_begin_.assign(cells + 1, 0);
  for (const Vec2& p : points_) ++cell_begin_[cell_of(p) + 1];
  for (std::size_t k = 0; k < cells; ++k) cell_begin_[k + 1] += cell_begin_[k];
  cell_points_.resize(n);
  {
    std::vector<std::uint32_t> fill(cell_begin_.begin(), cell_begin_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) cell_points_[fill[cell_of(points_[i])]++] = std::uint32_t(i);
  }
  cell_edge_head_.assign(cells, -1);

  front_degree_.assign(n, 0);
  touched_.assign(n, 0);
  for (std::size_t l = 0; l < loops; ++l) {
    const std::uint32_t begin = loop_offsets_[l], end = loop_offsets_[l + 1];
    for (std::uint32_t i = begin; i < end; ++i) add_edge(i, i + 1 < end ? i + 1 : begin);
  }

  // Euler: a triangulation of a zone with `loops` boundary loops (one outer, the rest holes),
  // B boundary and I interior vertices has 2 I + B - 2 + 2 (loops - 1) triangles.
  if (loops > 0) expected_triangles_ = 2 * (n - boundary_count_) + boundary_count_ + 2 * loops - 4;
  max_steps_ = 2 * n + 2 * loops + 4;
  if (live_edges_ == 0) status_ = DelaunayFrontStatus::Done;
}

int DelaunayFront::column_of(double x) const {
  const double c = std::floor((x - origin_.x) / cell_);
  return c <= 0 ? 0 : c >= double(nx_ - 1) ? nx_ - 1 : int(c);
}

int DelaunayFront::row_of(double y) const {
  const double r = std::floor((y - origin_.y) / cell_);
  return r <= 0 ? 0 : r >= double(ny_ - 1) ? ny_ - 1 : int(r);
}

void DelaunayFront::add_edge(std::uint32_t a, std::uint32_t b) {
  const std::uint32_t id = std::uint32_t(edges_.size());
  edges_.push_back({a, b, true});
  edge_stamp_.push_back(0);
  live_by_key_[key(a, b)] = id;
  ++front_degree_[a], ++front_degree_[b];
  touched_[a] = touched_[b] = 1;
  ++live_edges_;
  const Vec2 pa = points_[a], pb = points_[b];
  const int ix0 = column_of(std::min(pa.x, pb.x)), ix1 = column_of(std::max(pa.x, pb.x));
  const int iy0 = row_of(std::min(pa.y, pb.y)), iy1 = row_of(std::max(pa.y, pb.y));
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix) {
      const std::size_t cell = std::size_t(iy) * std::size_t(nx_) + std::size_t(ix);
      entry_edge_.push_back(id);
      entry_next_.push_back(cell_edge_head_[cell]);
      cell_edge_head_[cell] = std::int32_t(entry_edge_.size() - 1);
    }
}

void DelaunayFront::kill_edge(std::uint32_t id) {
  Edge& e = edges_[id];
  e.alive = false;
  live_by_key_.erase(key(e.a, e.b));
  --front_degree_[e.a], --front_degree_[e.b];
  --live_edges_;
}

std::int64_t DelaunayFront::find_live_edge(std::uint32_t a, std::uint32_t b) const {
  auto it = live_by_key_.find(key(a, b));
  return it == live_by_key_.end() ? -1 : std::int64_t(it->second);
}

std::int64_t DelaunayFront::crossing_front_edge(Vec2 p, Vec2 q) {
  if (++stamp_ == 0) {
    std::fill(edge_stamp_.begin(), edge_stamp_.end(), 0);
    stamp_ = 1;
  }
  const int ix0 = column_of(std::min(p.x, q.x)), ix1 = column_of(std::max(p.x, q.x));
  const int iy0 = row_of(std::min(p.y, q.y)), iy1 = row_of(std::max(p.y, q.y));
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix) {
      const std::size_t cell = std::size_t(iy) * std::size_t(nx_) + std::size_t(ix);
      std::int32_t prev = -1;
      for (std::int32_t k = cell_edge_head_[cell]; k >= 0;) {
        const std::int32_t next = entry_next_[std::size_t(k)];
        const std::uint32_t id = entry_edge_[std::size_t(k)];
        const Edge& e = edges_[id];
        if (!e.alive) {  // unlink: dead edges never come back
          if (prev < 0) cell_edge_head_[cell] = next;
          else entry_next_[std::size_t(prev)] = next;
          k = next;
          continue;
        }
        prev = k;
        k = next;
        if (edge_stamp_[id] == stamp_) continue;
        edge_stamp_[id] = stamp_;
        if (segments_cross_properly(p, q, points_[e.a], points_[e.b])) return id;
      }
    }
  return -1;
}

void DelaunayFront::step() { process_next_edge(true); }

void DelaunayFront::run() {
  while (!done()) process_next_edge(false);
}

void DelaunayFront::process_next_edge(bool record) {
  if (done()) return;
  if (triangles_.size() >= max_steps_) {
    status_ = DelaunayFrontStatus::StepLimit;
    return;
  }
  while (!edges_[next_edge_].alive) ++next_edge_;  // live_edges_ > 0, all at ids >= next_edge_
  const std::uint32_t id = std::uint32_t(next_edge_);
  const std::uint32_t a = edges_[id].a, b = edges_[id].b;
  const Vec2 pa = points_[a], pb = points_[b];
  const Vec2 mid = 0.5 * (pa + pb);

  DelaunayFrontStep rec;
  if (record) {
    rec.valid = true;
    rec.edge = {a, b, id};
  }

  std::int64_t best = -1;
  std::size_t best_record = 0;
  double bound = kInfinity;  // every point that could beat `best` is closer than this to mid
  Circle best_circle;
  // Strictly inside the circle through a, b, best; on it, the smaller index wins.
  auto beats_best = [&](std::uint32_t p, Vec2 pp) {
    const double s = incircle(pa, pb, points_[std::size_t(best)], pp);
    return s > 0 || (s == 0 && std::int64_t(p) < best);
  };
  auto examine = [&](std::uint32_t p) {
    if (p == a || p == b || enclosed(p)) return;
    const Vec2 pp = points_[p];
    DelaunayFrontCandidate cand;
    cand.point = p;
    if (orient2d(pa, pb, pp) <= 0) {
      cand.outcome = DelaunayFrontOutcome::NotLeft;
    } else if (best >= 0 && !beats_best(p, pp)) {
      cand.outcome = DelaunayFrontOutcome::OutsideCircle;
    } else {
      std::int64_t blocker = crossing_front_edge(pa, pp);
      if (blocker < 0) blocker = crossing_front_edge(pb, pp);
      if (blocker >= 0) {
        cand.outcome = DelaunayFrontOutcome::NotVisible;
        cand.blocking_edge = blocker;
        cand.blocking_segment = {edges_[std::size_t(blocker)].a, edges_[std::size_t(blocker)].b};
      } else {
        cand.outcome = DelaunayFrontOutcome::Chosen;
        if (record && best >= 0) rec.candidates[best_record].outcome = DelaunayFrontOutcome::OutsideCircle;
        best = p;
        best_record = rec.candidates.size();
        bool well_conditioned = false;
        best_circle = circle_through(pa, pb, pp, &well_conditioned);
        bound = well_conditioned ? (dist(best_circle.center, mid) + best_circle.radius) * (1 + 1e-6)
                                 : kInfinity;
      }
    }
    if (record) rec.candidates.push_back(cand);
  };

  const int cx = column_of(mid.x), cy = row_of(mid.y);
  const int kmax = std::max({cx, nx_ - 1 - cx, cy, ny_ - 1 - cy});
  auto visit_cell = [&](int ix, int iy) {
    const std::size_t cell = std::size_t(iy) * std::size_t(nx_) + std::size_t(ix);
    for (std::uint32_t k = cell_begin_[cell]; k < cell_begin_[cell + 1]; ++k) examine(cell_points_[k]);
  };
  int k = 0;
  double covered = 0;
  for (; k <= kmax; ++k) {
    const int iy0 = std::max(cy - k, 0), iy1 = std::min(cy + k, ny_ - 1);
    for (int iy = iy0; iy <= iy1; ++iy) {
      if (iy == cy - k || iy == cy + k) {
        const int ix0 = std::max(cx - k, 0), ix1 = std::min(cx + k, nx_ - 1);
        for (int ix = ix0; ix <= ix1; ++ix) visit_cell(ix, iy);
      } else {
        if (cx - k >= 0) visit_cell(cx - k, iy);
        if (cx + k < nx_) visit_cell(cx + k, iy);
      }
    }
    // Rings 0..k hold every point within k cells of mid (the margin absorbs the rounding of
    // the cell index computation).
    covered = (double(k) - 1e-3) * cell_;
    if (best >= 0 && covered >= bound) break;
  }
  if (record) {
    rec.rings_searched = std::uint32_t(std::min(k, kmax) + 1);
    rec.search_radius = k > kmax ? kInfinity : std::max(covered, 0.0);
  }

  if (best < 0) {
    status_ = DelaunayFrontStatus::NoPointFound;
    failed_edge_ = {a, b, id};
    if (record) last_ = std::move(rec);
    return;
  }
  const std::uint32_t c = std::uint32_t(best);
  // (a, c) or (c, b) already in the front with the same direction would put the new triangle
  // on the triangulated side: only overlapping or touching input loops can do that.
  if (find_live_edge(a, c) >= 0 || find_live_edge(c, b) >= 0) {
    status_ = DelaunayFrontStatus::InconsistentFront;
    failed_edge_ = {a, b, id};
    if (record) last_ = std::move(rec);
    return;
  }
  kill_edge(id);
  std::uint32_t added = 0, cancelled = 0;
  for (const auto& [u, v] : {std::pair{a, c}, std::pair{c, b}}) {
    const std::int64_t reverse = find_live_edge(v, u);
    if (reverse >= 0) {
      kill_edge(std::uint32_t(reverse));
      ++cancelled;
    } else {
      add_edge(u, v);
      ++added;
    }
  }
  touched_[c] = 1;
  triangles_.push_back({a, b, c});
  if (live_edges_ == 0) status_ = DelaunayFrontStatus::Done;

  if (record) {
    rec.found = true;
    rec.chosen = c;
    rec.circle = best_circle;
    rec.triangle = {a, b, c};
    rec.edges_added = added;
    rec.edges_cancelled = cancelled;
    last_ = std::move(rec);
  }
}

double DelaunayFront::progress() const {
  if (status_ == DelaunayFrontStatus::Done) return 1;
  if (expected_triangles_ == 0) return 0;
  return std::min(1.0, double(triangles_.size()) / double(expected_triangles_));
}

std::vector<DelaunayFrontEdge> DelaunayFront::front_edges() const {
  std::vector<DelaunayFrontEdge> out;
  out.reserve(live_edges_);
  for (std::size_t i = next_edge_; i < edges_.size(); ++i)
    if (edges_[i].alive) out.push_back({edges_[i].a, edges_[i].b, std::uint32_t(i)});
  return out;
}

}  // namespace hymesh
