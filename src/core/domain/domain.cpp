// Domain validation and orientation (paper §2: the domain lies on the left of every curve).
// Crossing checks run on a fine polyline of every curve with the exact segment predicates, so two
// loops that touch or cross are always reported, with the two curves and a place.
#include "domain/domain.hpp"
#include "geometry/predicates.hpp"
#include "io/input_error.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hymesh {

const char* loop_kind_name(LoopKind k) {
  switch (k) {
    case LoopKind::Outer: return "outer";
    case LoopKind::Hole: return "hole";
    case LoopKind::Interior: return "interior";
  }
  return "?";
}

int Domain::outer_index() const {
  for (size_t i = 0; i < loops.size(); ++i)
    if (loops[i].kind == LoopKind::Outer) return static_cast<int>(i);
  return -1;
}

BBox Domain::bounds() const {
  BBox b;
  for (const Loop& l : loops)
    for (const Curve& c : l.curves) b.add(bounding_box(c));
  return b;
}

std::vector<Vec2> loop_polygon(const Loop& loop, int min_pieces_per_curve) {
  std::vector<Vec2> poly;
  for (const Curve& c : loop.curves) {
    std::vector<Vec2> pts = flatten(c, min_pieces_per_curve);
    poly.insert(poly.end(), pts.begin(), pts.end() - 1);  // the end is the next curve's start
  }
  return poly;
}

double polygon_signed_area(const std::vector<Vec2>& poly) {
  double a = 0;
  for (size_t i = 0, n = poly.size(); i < n; ++i) a += cross(poly[i], poly[(i + 1) % n]);
  return 0.5 * a;
}

bool point_in_polygon(const std::vector<Vec2>& poly, Vec2 p) {
  bool inside = false;
  for (size_t i = 0, n = poly.size(), j = n - 1; i < n; j = i++) {
    Vec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

double domain_area(const Domain& d) {
  double area = 0;
  for (const Loop& l : d.loops) {
    if (l.kind == LoopKind::Interior) continue;
    area += polygon_signed_area(loop_polygon(l, 512));  // holes are clockwise: negative
  }
  return area;
}

namespace {

std::string fmt_point(Vec2 p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g)", p.x, p.y);
  return buf;
}

[[noreturn]] void fail(const Domain& d, const std::string& path, const std::string& why) {
  throw InputError(d.source_file + ": " + path + ": " + why);
}

void check_curve(const Domain& d, const Curve& c, const std::string& path, double tol) {
  auto finite = [&](Vec2 p) {
    if (!is_finite(p)) fail(d, path, "coordinates must be finite numbers (NaN or infinity found)");
  };
  if (auto* s = std::get_if<Segment>(&c)) {
    finite(s->a), finite(s->b);
    if (dist(s->a, s->b) <= tol) fail(d, path, "segment has zero length (both ends at " + fmt_point(s->a) + ")");
  } else if (auto* a = std::get_if<Arc>(&c)) {
    finite(a->a), finite(a->b), finite(a->center);
    double r0 = dist(a->a, a->center), r1 = dist(a->b, a->center);
    if (r0 <= tol) fail(d, path, "arc has zero radius");
    if (std::abs(r1 - r0) > 1e-6 * r0 + tol) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "arc end %s is %.3g off its circle (radius %.6g about %s)",
                    fmt_point(a->b).c_str(), std::abs(r1 - r0), r0, fmt_point(a->center).c_str());
      fail(d, path, buf);
    }
  } else if (auto* b = std::get_if<BSpline>(&c)) {
    for (size_t i = 0; i < b->ctrl.size(); ++i) {
      finite(b->ctrl[i]);
      if (i > 0 && dist(b->ctrl[i], b->ctrl[i - 1]) <= tol)
        fail(d, path, "control points " + std::to_string(i - 1) + " and " + std::to_string(i) +
                          " coincide at " + fmt_point(b->ctrl[i]));
    }
    for (double k : b->knots)
      if (!std::isfinite(k)) fail(d, path, "knots must be finite numbers");
    if (arc_length(c) <= tol) fail(d, path, "B-spline has zero length");
  }
}

struct Piece {
  Vec2 a, b;
  int loop, curve, index;  // index: position of the piece in its loop's cycle
};

std::string where(const Domain& d, const Piece& p) { return d.loops[p.loop].curve_paths[p.curve]; }

[[noreturn]] void fail_crossing(const Domain& d, const Piece& p, const Piece& q);

void check_crossings(const Domain& d) {
  std::vector<Piece> pieces;
  std::vector<int> pieces_in_loop(d.loops.size(), 0);
  for (size_t l = 0; l < d.loops.size(); ++l) {
    int idx = 0;
    for (size_t c = 0; c < d.loops[l].curves.size(); ++c) {
      std::vector<Vec2> pts = flatten(d.loops[l].curves[c], 16);
      for (size_t k = 0; k + 1 < pts.size(); ++k)
        pieces.push_back({pts[k], pts[k + 1], int(l), int(c), idx++});
    }
    pieces_in_loop[l] = idx;
  }
  // Sweep along x: only pieces whose x-ranges overlap are compared.
  std::vector<int> order(pieces.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  auto xmin = [&](int i) { return std::min(pieces[i].a.x, pieces[i].b.x); };
  auto xmax = [&](int i) { return std::max(pieces[i].a.x, pieces[i].b.x); };
  std::sort(order.begin(), order.end(), [&](int i, int j) {
    return xmin(i) < xmin(j) || (xmin(i) == xmin(j) && i < j);
  });
  for (size_t oi = 0; oi < order.size(); ++oi) {
    const Piece& p = pieces[order[oi]];
    for (size_t oj = oi + 1; oj < order.size() && xmin(order[oj]) <= xmax(order[oi]); ++oj) {
      const Piece& q = pieces[order[oj]];
      if (std::max(p.a.y, p.b.y) < std::min(q.a.y, q.b.y) || std::max(q.a.y, q.b.y) < std::min(p.a.y, p.b.y))
        continue;
      if (p.loop == q.loop) {
        int n = pieces_in_loop[p.loop];
        bool p_then_q = (p.index + 1) % n == q.index, q_then_p = (q.index + 1) % n == p.index;
        if (p_then_q || q_then_p) {
          // Neighbours share an end; they are wrong only when the path turns straight back.
          const Piece& first = p_then_q ? p : q;
          const Piece& second = p_then_q ? q : p;
          if (n > 2 && orient_sign(first.a, first.b, second.b) == 0 &&
              dot2(first.b - first.a, second.b - second.a) < 0)
            fail(d, d.loops[p.loop].json_path,
                 "loop '" + d.loops[p.loop].name + "' turns back on itself at " + fmt_point(first.b) +
                     " (" + where(d, first) + " / " + where(d, second) + ")");
          continue;
        }
      }
      if (!segments_intersect(p.a, p.b, q.a, q.b)) continue;
      if (p.loop > q.loop || (p.loop == q.loop && p.index > q.index)) fail_crossing(d, q, p);
      fail_crossing(d, p, q);
    }
  }
}

// p comes first in the domain's order, so the message does not depend on the sweep.
[[noreturn]] void fail_crossing(const Domain& d, const Piece& p, const Piece& q) {
  Vec2 at = 0.25 * (p.a + p.b + q.a + q.b);
  if (p.loop == q.loop)
    fail(d, d.loops[p.loop].json_path,
         "loop '" + d.loops[p.loop].name + "' intersects itself: " + where(d, p) + " meets " + where(d, q) +
             " near " + fmt_point(at));
  fail(d, d.loops[p.loop].json_path,
       "loops '" + d.loops[p.loop].name + "' and '" + d.loops[q.loop].name + "' cross: " + where(d, p) +
           " meets " + where(d, q) + " near " + fmt_point(at));
}

void reverse_loop(Loop& loop) {
  std::reverse(loop.curves.begin(), loop.curves.end());
  std::reverse(loop.curve_paths.begin(), loop.curve_paths.end());
  for (Curve& c : loop.curves) c = reversed(c);
}

}  // namespace

void validate_and_orient(Domain& d) {
  if (d.loops.empty()) fail(d, "loops", "the domain has no loops");
  int outers = 0;
  for (const Loop& l : d.loops) outers += l.kind == LoopKind::Outer;
  if (outers != 1)
    fail(d, "loops", "exactly one loop must be the outer loop, found " + std::to_string(outers));

  BBox box = d.bounds();
  if (box.empty() || !std::isfinite(box.diagonal()))
    fail(d, "loops", "coordinates must be finite numbers");
  const double tol = 1e-9 * box.diagonal();
  const double gap_tol = 1e-6 * box.diagonal();

  for (const Loop& l : d.loops) {
    if (l.curves.empty()) fail(d, l.json_path, "loop '" + l.name + "' has no curves");
    for (size_t c = 0; c < l.curves.size(); ++c) check_curve(d, l.curves[c], l.curve_paths[c], tol);
    for (size_t c = 0; c < l.curves.size(); ++c) {
      size_t next = (c + 1) % l.curves.size();
      double gap = dist(end_point(l.curves[c]), start_point(l.curves[next]));
      if (gap > gap_tol) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "%.3g", gap);
        fail(d, l.json_path,
             "loop '" + l.name + "' is open: " + l.curve_paths[c] + " ends at " +
                 fmt_point(end_point(l.curves[c])) + " but " + l.curve_paths[next] + " starts at " +
                 fmt_point(start_point(l.curves[next])) + " (gap " + buf + ")");
      }
    }
  }
  check_crossings(d);

  // Nesting: holes and interior loops inside the outer loop; no hole inside another hole.
  std::vector<std::vector<Vec2>> polys;
  for (const Loop& l : d.loops) polys.push_back(loop_polygon(l));
  int outer = d.outer_index();
  for (size_t i = 0; i < d.loops.size(); ++i) {
    if (int(i) == outer) continue;
    if (!point_in_polygon(polys[outer], polys[i][0]))
      fail(d, d.loops[i].json_path,
           std::string(d.loops[i].kind == LoopKind::Hole ? "hole" : "interior loop") + " '" +
               d.loops[i].name + "' lies outside the outer loop '" + d.loops[outer].name + "'");
    for (size_t j = 0; j < d.loops.size(); ++j) {
      if (j == i || int(j) == outer || d.loops[j].kind != LoopKind::Hole) continue;
      if (point_in_polygon(polys[j], polys[i][0]))
        fail(d, d.loops[i].json_path,
             "loop '" + d.loops[i].name + "' lies inside the hole '" + d.loops[j].name + "'");
    }
  }

  // Orientation: the domain on the left of every curve.
  for (size_t i = 0; i < d.loops.size(); ++i) {
    Loop& l = d.loops[i];
    double area = polygon_signed_area(polys[i]);
    bool want_ccw = l.kind == LoopKind::Outer;
    if ((area > 0) != want_ccw) {
      reverse_loop(l);
      d.warnings.push_back(d.source_file + ": " + l.json_path + ": " + loop_kind_name(l.kind) +
                           " loop '" + l.name + "' ran " + (want_ccw ? "clockwise" : "counter-clockwise") +
                           "; reversed so that the domain lies on its left");
    }
  }
}

}  // namespace hymesh
