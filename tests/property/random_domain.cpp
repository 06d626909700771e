// Random domain documents (see random_domain.hpp).
#include "random_domain.hpp"
#include <algorithm>
#include <cmath>
#include <numbers>

namespace hymesh::testing {

using nlohmann::json;

double RandomSource::uniform() { return double(next() >> 11) * 0x1.0p-53; }
double RandomSource::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
int RandomSource::below(int n) { return n <= 1 ? 0 : int(next() % std::uint64_t(n)); }

std::uint64_t SeededSource::next() {
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t ByteSource::next() {
  std::uint64_t v = 0;
  for (int k = 0; k < 8; ++k) v = (v << 8) | (pos_ < size_ ? data_[pos_++] : 0);
  return v;
}

namespace {

struct Frame {
  double scale;
  double dx, dy;
  json point(double x, double y) const { return json::array({dx + scale * x, dy + scale * y}); }
};

json segment(const Frame& f, double ax, double ay, double bx, double by) {
  return {{"type", "segment"}, {"from", f.point(ax, ay)}, {"to", f.point(bx, by)}};
}

// An edge a -> b of a counter-clockwise outer loop: a segment, an arc bulging outwards (to the
// right of a -> b) or a cubic B-spline pushed outwards or inwards a little.
json outer_edge(RandomSource& r, const Frame& f, double ax, double ay, double bx, double by) {
  double mx = 0.5 * (ax + bx), my = 0.5 * (ay + by);
  double ex = bx - ax, ey = by - ay, len = std::hypot(ex, ey);
  double nx = ey / len, ny = -ex / len;  // right of a -> b: outwards for a ccw loop
  int kind = r.below(10);
  if (kind < 6 || len == 0) return segment(f, ax, ay, bx, by);
  if (kind < 8) {
    // Centre on the inner (left) side of the chord: the short counter-clockwise arc from a to b
    // bulges outwards.
    double back = len * r.uniform(0.3, 2.0);
    return {{"type", "arc"}, {"from", f.point(ax, ay)}, {"to", f.point(bx, by)},
            {"center", f.point(mx - back * nx, my - back * ny)}, {"ccw", true}};
  }
  double push = len * r.uniform(-0.25, 0.35);
  return {{"type", "bspline"},
          {"control", json::array({f.point(ax, ay), f.point(ax + ex / 3 + push * nx, ay + ey / 3 + push * ny),
                                   f.point(ax + 2 * ex / 3 + push * nx, ay + 2 * ey / 3 + push * ny),
                                   f.point(bx, by)})}};
}

json polygon_loop(const Frame& f, const std::vector<std::pair<double, double>>& pts) {
  json curves = json::array();
  for (size_t i = 0; i < pts.size(); ++i) {
    auto [ax, ay] = pts[i];
    auto [bx, by] = pts[(i + 1) % pts.size()];
    curves.push_back(segment(f, ax, ay, bx, by));
  }
  return curves;
}

}  // namespace

json random_domain(RandomSource& r, const RandomDomainOptions& options) {
  const double pi = std::numbers::pi;
  // Scale 10^[-3, 3], moved by up to 100 of its sizes.
  Frame f{std::pow(10.0, r.uniform(-3, 3)), 0, 0};
  f.dx = f.scale * r.uniform(-100, 100);
  f.dy = f.scale * r.uniform(-100, 100);
  json doc = {{"name", "random"}};
  json loops = json::array();

  int outer_kind = r.below(10);
  json outer = {{"name", "outer"}, {"kind", "outer"}};
  double outer_area = pi;
  if (outer_kind < 6) {
    int n = 3 + r.below(9);
    std::vector<double> angles(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) angles[size_t(i)] = 2 * pi * (i + r.uniform(-0.3, 0.3)) / n;
    std::vector<std::pair<double, double>> pts;
    for (double a : angles) {
      double rad = r.uniform(0.6, 1.0);
      pts.emplace_back(rad * std::cos(a), rad * std::sin(a));
    }
    json curves = json::array();
    for (size_t i = 0; i < pts.size(); ++i) {
      auto [ax, ay] = pts[i];
      auto [bx, by] = pts[(i + 1) % pts.size()];
      curves.push_back(outer_edge(r, f, ax, ay, bx, by));
    }
    outer["curves"] = curves;
    outer_area = 0.5 * n * std::sin(2 * pi / n) * 0.64;
  } else if (outer_kind < 9) {
    outer["curves"] = json::array({{{"type", "circle"}, {"center", f.point(0, 0)}, {"radius", f.scale}}});
  } else {
    std::vector<std::pair<double, double>> pts;
    int n = 3 + r.below(6);
    for (int i = 0; i < n; ++i) pts.emplace_back(r.uniform(-1, 1), r.uniform(-1, 1));
    outer["curves"] = polygon_loop(f, pts);
    outer_area = 1;
  }
  loops.push_back(outer);

  struct Hole {
    double x, y, radius;
    bool circle;
  };
  std::vector<Hole> holes;
  int hole_count = r.below(4);
  for (int k = 0; k < hole_count; ++k) {
    double a = r.uniform(0, 2 * pi), dist = r.chance(0.05) ? r.uniform(1.2, 2.0) : r.uniform(0, 0.5);
    Hole h{dist * std::cos(a), dist * std::sin(a), r.uniform(0.04, 0.2), r.chance(0.6)};
    // Mostly apart from the holes already placed (with room for a ring); sometimes not, so that
    // crossing holes are tested too.
    bool apart = true;
    for (const Hole& o : holes) apart = apart && std::hypot(o.x - h.x, o.y - h.y) > 2 * (o.radius + h.radius);
    if (!apart && r.chance(0.85)) continue;
    json loop = {{"name", "hole" + std::to_string(holes.size())}, {"kind", "hole"}};
    if (h.circle) {
      loop["curves"] = json::array(
          {{{"type", "circle"}, {"center", f.point(h.x, h.y)}, {"radius", f.scale * h.radius}, {"ccw", r.chance(0.3)}}});
    } else {
      int n = 3 + r.below(4);
      std::vector<std::pair<double, double>> pts;
      double turn = r.chance(0.5) ? 1 : -1, phase = r.uniform(0, 2 * pi);
      for (int i = 0; i < n; ++i) {
        double b = phase + turn * 2 * pi * i / n;
        pts.emplace_back(h.x + h.radius * std::cos(b), h.y + h.radius * std::sin(b));
      }
      loop["curves"] = polygon_loop(f, pts);
    }
    holes.push_back(h);
    loops.push_back(loop);
  }
  doc["loops"] = loops;

  // Density: chosen so that the element count stays near options.max_elements or below.
  const double h_floor = std::sqrt(4 / std::sqrt(3.0) * outer_area / options.max_elements);
  double h = h_floor * r.uniform(1.0, 2.5);
  if (holes.empty() || r.chance(0.5)) {
    doc["density"] = {{"type", "constant"}, {"h", f.scale * h}};
  } else {
    json term = {{"type", "distance"}, {"h0", f.scale * h * r.uniform(0.4, 1.0)}, {"growth", r.uniform(0.1, 0.8)},
                 {"hmax", f.scale * h * r.uniform(1.5, 3.0)}};
    if (r.chance(0.5)) term["loops"] = json::array({"hole" + std::to_string(r.below(int(holes.size())))});
    else term["points"] = json::array({f.point(holes[0].x, holes[0].y)});
    doc["density"] = r.chance(0.5) ? json{{"type", "min"}, {"terms", json::array({term, {{"type", "constant"}, {"h", f.scale * h * 2}}})}}
                                   : term;
  }

  if (options.allow_rings) {
    json zones = json::array();
    for (size_t k = 0; k < holes.size(); ++k) {
      if (!holes[k].circle || !r.chance(0.4)) continue;
      static const char* kDistributions[] = {"uniform", "geometric", "tanh"};
      json z = {{"type", "ring"},
                {"inner", "hole" + std::to_string(k)},
                {"offset", f.scale * holes[k].radius * r.uniform(0.1, 0.8)},
                {"layers", 1 + r.below(4)},
                {"distribution", kDistributions[r.below(3)]}};
      zones.push_back(z);
    }
    if (!zones.empty()) doc["zones"] = zones;
  }
  return doc;
}

}  // namespace hymesh::testing
