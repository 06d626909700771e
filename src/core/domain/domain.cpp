// Domain validation and orientation (paper §2: the domain lies on the left of every curve).
// Crossing checks run on a fine polyline of every curve with the exact segment predicates, so two
// loops that touch or cross are always reported, with the two curves and a place.
#include "domain/domain.hpp"
#include "domain/loop_clearance.hpp"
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

double loop_signed_area(const Loop& loop, int min_pieces_per_curve) {
  // The shoelace sum curve by curve, without the whole polygon: a loop of 10^5 segments would
  // otherwise be 5·10^7 points at 512 pieces a curve.
  double twice = 0;
  bool have_first = false;
  Vec2 first{}, last{};
  auto add = [&](Vec2 p) {
    if (!have_first) first = p, have_first = true;
    else twice += cross(last, p);
    last = p;
  };
  for (const Curve& c : loop.curves) {
    if (const auto* s = std::get_if<Segment>(&c)) {  // straight: one piece is exact
      add(s->a);
      continue;
    }
    std::vector<Vec2> pts = flatten(c, min_pieces_per_curve);
    for (size_t k = 0; k + 1 < pts.size(); ++k) add(pts[k]);  // the end is the next curve's start
  }
  if (have_first) twice += cross(last, first);
  return 0.5 * twice;
}

double domain_area(const Domain& d) {
  double area = 0;
  for (const Loop& l : d.loops) {
    if (l.kind == LoopKind::Interior) continue;
    area += loop_signed_area(l, 512);  // holes are clockwise: negative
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

// The loops as closed polygons of 16 pieces or more per curve (loop_polygon), with the curve of
// every edge, checked by the one loop-crossing test of geometry/polygon.hpp; the first contact in
// the domain's order is reported, so the message does not depend on the search.
void check_crossings(const Domain& d) {
  std::vector<std::vector<Vec2>> polys;
  std::vector<std::vector<int>> curve_of_edge(d.loops.size());
  for (size_t l = 0; l < d.loops.size(); ++l) {
    std::vector<Vec2> poly;
    for (size_t c = 0; c < d.loops[l].curves.size(); ++c) {
      std::vector<Vec2> pts = flatten(d.loops[l].curves[c], 16);
      poly.insert(poly.end(), pts.begin(), pts.end() - 1);  // the end is the next curve's start
      curve_of_edge[l].insert(curve_of_edge[l].end(), pts.size() - 1, int(c));
    }
    polys.push_back(std::move(poly));
  }
  const auto contact = find_first_contact(polys);
  if (!contact) return;
  const int la = contact->loop_a, lb = contact->loop_b;
  auto point = [&](int l, int e) { return polys[size_t(l)][size_t(e) % polys[size_t(l)].size()]; };
  auto where = [&](int l, int e) { return d.loops[size_t(l)].curve_paths[size_t(curve_of_edge[size_t(l)][size_t(e)])]; };
  const Loop& loop_a = d.loops[size_t(la)];
  if (contact->adjacent) {
    // Consecutive edges: `first` runs into the shared point, `second` out of it.
    const bool wraps = contact->edge_a == 0 && contact->edge_b != 1;
    const int first = wraps ? contact->edge_b : contact->edge_a, second = wraps ? contact->edge_a : contact->edge_b;
    fail(d, loop_a.json_path,
         "loop '" + loop_a.name + "' turns back on itself at " + fmt_point(point(la, second)) + " (" +
             where(la, first) + " / " + where(la, second) + ")");
  }
  const Vec2 at = 0.25 * (point(la, contact->edge_a) + point(la, contact->edge_a + 1) + point(lb, contact->edge_b) +
                          point(lb, contact->edge_b + 1));
  if (la == lb)
    fail(d, loop_a.json_path,
         "loop '" + loop_a.name + "' intersects itself: " + where(la, contact->edge_a) + " meets " +
             where(lb, contact->edge_b) + " near " + fmt_point(at));
  fail(d, loop_a.json_path,
       "loops '" + loop_a.name + "' and '" + d.loops[size_t(lb)].name + "' cross: " + where(la, contact->edge_a) +
           " meets " + where(lb, contact->edge_b) + " near " + fmt_point(at));
}

// The domain's box against the coordinate range (kMaxCoordinate, kMinExtent, kMinRelativeExtent
// of domain.hpp). The reader has checked every number of the file; this catches the points it
// builds from them (a circle of radius 1e30 about 1e30, an airfoil of chord 1e30).
void check_coordinate_range(const Domain& d, const BBox& box) {
  const double largest = std::max({std::abs(box.lo.x), std::abs(box.lo.y), std::abs(box.hi.x), std::abs(box.hi.y)});
  const double extent = box.diagonal();
  char buf[200];
  if (largest > kMaxCoordinate) {
    std::snprintf(buf, sizeof buf, "the domain reaches %.3g: coordinates must be at most %g in magnitude", largest, kMaxCoordinate);
    fail(d, "loops", buf);
  }
  if (extent < kMinExtent) {
    std::snprintf(buf, sizeof buf, "the domain is %.3g across, less than the smallest extent of %g (scale it up)", extent,
                  kMinExtent);
    fail(d, "loops", buf);
  }
  if (extent < kMinRelativeExtent * largest) {
    std::snprintf(buf, sizeof buf,
                  "the domain is %.3g across at %.3g from the origin, less than %g of that distance (move it nearer the origin)",
                  extent, largest, kMinRelativeExtent);
    fail(d, "loops", buf);
  }
}

// Loops that come within `tolerance` (the gap that closes a loop) without their polylines
// meeting, e.g. a circular hole tangent to the outer loop (loop_clearance.hpp).
void check_touching(const Domain& d, double tolerance) {
  const auto touch = find_touching_loops(d.loops, tolerance);
  if (!touch) return;
  const Loop &a = d.loops[size_t(touch->loop_a)], &b = d.loops[size_t(touch->loop_b)];
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", touch->distance);
  fail(d, a.json_path,
       "loops '" + a.name + "' and '" + b.name + "' touch: " + a.curve_paths[size_t(touch->curve_a)] + " comes within " +
           buf + " of " + b.curve_paths[size_t(touch->curve_b)] + " near " + fmt_point(touch->at));
}

void reverse_loop(Loop& loop) {
  std::reverse(loop.curves.begin(), loop.curves.end());
  std::reverse(loop.curve_paths.begin(), loop.curve_paths.end());
  std::reverse(loop.curve_names.begin(), loop.curve_names.end());
  for (Curve& c : loop.curves) c = reversed(c);
}

}  // namespace

void validate_zones(const Domain& d) {
  std::vector<std::vector<Vec2>> polys(d.loops.size());
  for (size_t z = 0; z < d.zones.size(); ++z) {
    const ZoneSpec& zone = d.zones[z];
    const Loop& inner = d.loops[size_t(zone.inner_loop)];
    for (size_t o = 0; o < z; ++o)
      if (d.zones[o].inner_loop == zone.inner_loop)
        fail(d, zone.json_path, "a second ring around '" + inner.name + "' (" + d.zones[o].json_path + " has one)");
    if (zone.outer_loop >= 0 || !(zone.offset_distance > 0)) continue;
    // The ring's outer edge runs about the offset from the hole, so a loop with a point within
    // the offset of the hole is crossed by it (which meshing reports) or lies wholly inside it
    // (which no crossing test sees; the offset of 1e6 round an airfoil enclosed the far field).
    // One point per loop, and only for loops whose point is near the hole's box.
    const double offset = zone.offset_distance;
    if (polys[size_t(zone.inner_loop)].empty()) polys[size_t(zone.inner_loop)] = loop_polygon(inner);
    const std::vector<Vec2>& hole = polys[size_t(zone.inner_loop)];
    BBox box;
    for (Vec2 p : hole) box.add(p);
    const BBox reach = box.inflated(offset);
    for (size_t l = 0; l < d.loops.size(); ++l) {
      if (int(l) == zone.inner_loop) continue;
      const Vec2 p = start_point(d.loops[l].curves.front());
      if (!reach.contains(p)) continue;
      double nearest = INFINITY;
      for (size_t i = 0; i < hole.size(); ++i)
        nearest = std::min(nearest, point_segment_distance(p, hole[i], hole[(i + 1) % hole.size()]));
      if (nearest <= offset) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "the offset %.6g reaches loop '%s' (%s): its point %s is %.3g from '%s'", offset,
                      d.loops[l].name.c_str(), d.loops[l].json_path.c_str(), fmt_point(p).c_str(), nearest,
                      inner.name.c_str());
        fail(d, zone.json_path + ".offset", buf);
      }
    }
  }
}

void validate_and_orient(Domain& d) {
  if (d.loops.empty()) fail(d, "loops", "the domain has no loops");
  int outers = 0;
  for (const Loop& l : d.loops) outers += l.kind == LoopKind::Outer;
  if (outers != 1)
    fail(d, "loops", "exactly one loop must be the outer loop, found " + std::to_string(outers));

  BBox box = d.bounds();
  if (box.empty() || !std::isfinite(box.diagonal()))
    fail(d, "loops", "coordinates must be finite numbers");
  check_coordinate_range(d, box);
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
  check_touching(d, gap_tol);

  // Nesting: holes and interior loops inside the outer loop; no hole inside another hole.
  std::vector<std::vector<Vec2>> polys;
  for (const Loop& l : d.loops) polys.push_back(loop_polygon(l));
  // The loops are simple and apart, so a loop's first point tells where all of it lies; the
  // polygons it is inside of come from one index over all edges (PolygonSet), not a scan of
  // every loop for every loop.
  int outer = d.outer_index();
  const PolygonSet index(polys);
  for (size_t i = 0; i < d.loops.size(); ++i) {
    if (int(i) == outer) continue;
    const std::vector<int> inside = index.containing(polys[i][0]);
    if (!std::binary_search(inside.begin(), inside.end(), outer))
      fail(d, d.loops[i].json_path,
           std::string(d.loops[i].kind == LoopKind::Hole ? "hole" : "interior loop") + " '" +
               d.loops[i].name + "' lies outside the outer loop '" + d.loops[outer].name + "'");
    for (int j : inside) {
      if (j == int(i) || j == outer || d.loops[size_t(j)].kind != LoopKind::Hole) continue;
      fail(d, d.loops[i].json_path,
           "loop '" + d.loops[i].name + "' lies inside the hole '" + d.loops[size_t(j)].name + "'");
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
