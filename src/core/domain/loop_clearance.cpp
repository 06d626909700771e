// Touching loops (see loop_clearance.hpp): curve pieces, a grid of their boxes grown by their
// sagittas, and a shrinking-window search for the nearest points of two candidate pieces.
#include "domain/loop_clearance.hpp"
#include "geometry/predicates.hpp"
#include <algorithm>
#include <cmath>
#include <tuple>

namespace hymesh {

namespace {

struct Piece {
  int loop, curve;
  double t0, t1;
  Vec2 a, b;
  double margin;  // the curve keeps within this of the chord a-b (sagitta, doubled, plus tolerance)
  BBox box;       // the chord's box grown by margin
};

double segment_distance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  // Chords may cross where the curves do not (a chord cuts inside its arc), so crossing chords
  // are at 0 and the refinement decides.
  if (segments_intersect(a, b, c, d)) return 0;
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d), point_segment_distance(c, a, b),
                   point_segment_distance(d, a, b)});
}

int pieces_of(const Curve& c) {
  if (std::holds_alternative<Segment>(c)) return 1;
  if (const auto* arc = std::get_if<Arc>(&c)) return std::max(16, int(std::ceil(std::fabs(arc_sweep(*arc)) / 0.1)));
  const auto& s = std::get<BSpline>(c);
  return std::max(16, 4 * int(s.ctrl.size()));
}

// The least of f over [lo, hi] by golden-section search, for f with one minimum there; returns
// the argument.
template <class F>
double golden_min(double lo, double hi, F&& f) {
  constexpr double g = 0.6180339887498949;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 80 && hi - lo > 1e-16; ++it) {
    if (f1 <= f2) hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = f(x1);
    else lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = f(x2);
  }
  const double x = 0.5 * (lo + hi);
  return f(x) <= std::min(f(lo), f(hi)) ? x : f(lo) <= f(hi) ? lo : hi;
}

// The nearest points of curve p on [p0, p1] and curve q on [q0, q1]: over p's window the
// distance to q's piece, itself the least over q's window. Pieces are a fraction of a turn, where
// both have one minimum. (Alternating projections stall at a tangency, where the two curves
// touch with the same tangent: each step there gains almost nothing.)
std::pair<double, Vec2> nearest(const Curve& p, double p0, double p1, const Curve& q, double q0, double q1) {
  auto to_q = [&](Vec2 x) { return golden_min(q0, q1, [&](double t) { return dist(x, evaluate(q, t)); }); };
  const double s = golden_min(p0, p1, [&](double t) {
    const Vec2 x = evaluate(p, t);
    return dist(x, evaluate(q, to_q(x)));
  });
  const Vec2 x = evaluate(p, s), y = evaluate(q, to_q(x));
  return {dist(x, y), 0.5 * (x + y)};
}

}  // namespace

std::optional<LoopTouch> find_touching_loops(const std::vector<Loop>& loops, double tolerance) {
  if (loops.size() < 2) return std::nullopt;  // touching is between two loops (a comb's teeth would crowd the grid)
  std::vector<Piece> pieces;
  BBox all;
  for (size_t l = 0; l < loops.size(); ++l)
    for (size_t c = 0; c < loops[l].curves.size(); ++c) {
      const Curve& curve = loops[l].curves[c];
      const int n = pieces_of(curve);
      Vec2 a = evaluate(curve, 0.0);
      for (int i = 0; i < n; ++i) {
        const double t0 = double(i) / n, t1 = double(i + 1) / n;
        const Vec2 b = evaluate(curve, t1);
        double sag = 0;
        for (double f : {0.25, 0.5, 0.75}) sag = std::max(sag, point_segment_distance(evaluate(curve, t0 + f * (t1 - t0)), a, b));
        Piece p{int(l), int(c), t0, t1, a, b, 2 * sag + tolerance, {}};
        p.box.add(a), p.box.add(b);
        p.box = p.box.inflated(p.margin);
        all.add(p.box);
        pieces.push_back(p);
        a = b;
      }
    }
  if (pieces.empty() || all.empty()) return std::nullopt;

  // A grid of about one cell per piece; each piece is listed in the cells its box covers, and a
  // pair is looked at only in the first cell (lowest column, then row) their boxes share.
  const Vec2 size = all.size();
  const double cell = std::max({std::sqrt(size.x * size.y / double(pieces.size())), size.x / 4096, size.y / 4096,
                                1e-300});
  const int nx = std::clamp(int(size.x / cell) + 1, 1, 4096), ny = std::clamp(int(size.y / cell) + 1, 1, 4096);
  auto column = [&](double x) { return std::clamp(int((x - all.lo.x) / cell), 0, nx - 1); };
  auto row = [&](double y) { return std::clamp(int((y - all.lo.y) / cell), 0, ny - 1); };
  std::vector<std::vector<int>> cells(size_t(nx) * size_t(ny));
  for (size_t i = 0; i < pieces.size(); ++i)
    for (int cx = column(pieces[i].box.lo.x); cx <= column(pieces[i].box.hi.x); ++cx)
      for (int cy = row(pieces[i].box.lo.y); cy <= row(pieces[i].box.hi.y); ++cy)
        cells[size_t(cx) * size_t(ny) + size_t(cy)].push_back(int(i));

  std::optional<LoopTouch> first;
  for (int cx = 0; cx < nx; ++cx)
    for (int cy = 0; cy < ny; ++cy) {
      const std::vector<int>& list = cells[size_t(cx) * size_t(ny) + size_t(cy)];
      for (size_t u = 0; u < list.size(); ++u)
        for (size_t v = u + 1; v < list.size(); ++v) {
          const Piece *p = &pieces[size_t(list[u])], *q = &pieces[size_t(list[v])];
          if (p->loop == q->loop || !p->box.overlaps(q->box)) continue;
          if (column(std::max(p->box.lo.x, q->box.lo.x)) != cx || row(std::max(p->box.lo.y, q->box.lo.y)) != cy) continue;
          if (std::tie(q->loop, q->curve) < std::tie(p->loop, p->curve)) std::swap(p, q);
          if (first && std::tie(first->loop_a, first->loop_b, first->curve_a, first->curve_b) <
                           std::tie(p->loop, q->loop, p->curve, q->curve))
            continue;
          if (segment_distance(p->a, p->b, q->a, q->b) > p->margin + q->margin) continue;
          const auto [d, at] = nearest(loops[size_t(p->loop)].curves[size_t(p->curve)], p->t0, p->t1,
                                       loops[size_t(q->loop)].curves[size_t(q->curve)], q->t0, q->t1);
          if (d > tolerance) continue;
          const LoopTouch t{p->loop, p->curve, q->loop, q->curve, at, d};
          if (!first || std::tie(t.loop_a, t.loop_b, t.curve_a, t.curve_b) <
                            std::tie(first->loop_a, first->loop_b, first->curve_a, first->curve_b) ||
              (std::tie(t.loop_a, t.loop_b, t.curve_a, t.curve_b) ==
                   std::tie(first->loop_a, first->loop_b, first->curve_a, first->curve_b) &&
               t.distance < first->distance))
            first = t;
        }
    }
  return first;
}

}  // namespace hymesh
