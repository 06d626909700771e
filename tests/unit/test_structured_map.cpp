// Tests of the structured-zone mathematics (paper §3.1, eqs. 1-17 as read in docs/paper-notes.md):
// the map H and its boundary identities, the exact inner row, concentric rings, layer
// distributions (first height, tanh), fold detection, loop correspondence, offset loops around a
// sharp trailing edge, and the quad quality metrics.
#include "geometry/polygon.hpp"
#include "mesh/quality.hpp"
#include "structured/layers.hpp"
#include "structured/ring_map.hpp"

#include "geometry/curve.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <numbers>
#include <set>

using namespace hymesh;

namespace {

constexpr double kPi = std::numbers::pi;

std::vector<Vec2> circle(double radius, int n, bool ccw, double phase = 0.0) {
  std::vector<Vec2> pts;
  for (int i = 0; i < n; ++i) {
    const double a = (ccw ? 1.0 : -1.0) * 2.0 * kPi * i / n + phase;
    pts.push_back({radius * std::cos(a), radius * std::sin(a)});
  }
  return pts;
}

// An ellipse sampled at uneven angles, so chord parameters are not uniform.
std::vector<Vec2> uneven_ellipse(double a, double b, int n) {
  std::vector<Vec2> pts;
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / n;
    const double ang = 2.0 * kPi * (s + 0.04 * std::sin(2.0 * kPi * s));
    pts.push_back({a * std::cos(ang), b * std::sin(ang)});
  }
  return pts;
}

// A symmetric NACA-00xx-like teardrop with a closed, sharp trailing edge at P_0 = (1, 0),
// cosine-spaced: from the trailing edge over one side to the nose and back over the other
// (upper side first is CCW).
std::vector<Vec2> teardrop(int half, double thickness, bool ccw) {
  auto y_half = [&](double x) {
    return 5.0 * thickness *
           (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
            0.1036 * x * x * x * x);
  };
  const double side = ccw ? 1.0 : -1.0;
  std::vector<Vec2> pts{{1.0, 0.0}};
  for (int i = 1; i < half; ++i) {
    const double x = 0.5 * (1.0 + std::cos(kPi * i / half));  // towards the nose
    pts.push_back({x, side * y_half(x)});
  }
  pts.push_back({0.0, 0.0});
  for (int i = 1; i < half; ++i) {
    const double x = 0.5 * (1.0 - std::cos(kPi * i / half));  // back to the trailing edge
    pts.push_back({x, -side * y_half(x)});
  }
  return pts;
}

double nearest_distance(const std::vector<Vec2>& loop, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < loop.size(); ++i) {
    const Vec2 a = loop[i], b = loop[(i + 1) % loop.size()];
    const Vec2 ab = b - a;
    const double t = std::clamp(dot2(p - a, ab) / dot2(ab, ab), 0.0, 1.0);
    best = std::min(best, dist(p, a + t * ab));
  }
  return best;
}

bool same_bits(Vec2 a, Vec2 b) { return std::memcmp(&a, &b, sizeof(Vec2)) == 0; }

}  // namespace

TEST_CASE("H(u,0) = r'(u) and H(u,1) = s'(u) exactly (eqs. 15, 16)", "[structured]") {
  for (OuterReading reading : {OuterReading::Interpolate, OuterReading::ControlPoints}) {
    const RingMap map(uneven_ellipse(1.0, 0.5, 37), uneven_ellipse(2.5, 1.7, 23), reading);
    for (int k = -50; k <= 1050; ++k) {
      const double u = k / 1000.0 + 1e-4 * std::sin(k);
      CHECK(same_bits(map.H(u, 0.0), map.r(u)));
      CHECK(same_bits(map.H(u, 1.0), map.s(u)));
      const Vec2 mid = map.H(u, 0.25);
      CHECK(dist(mid, 0.75 * map.r(u) + 0.25 * map.s(u)) < 1e-14);
    }
  }
}

TEST_CASE("r' is the closed polyline through the P_i at u_i = t_i/m (eqs. 1-5)", "[structured]") {
  const auto inner = uneven_ellipse(1.0, 0.5, 29);
  const RingMap map(inner, circle(3.0, 17, true));
  const auto& u = map.inner_params();
  REQUIRE(u.size() == inner.size());
  CHECK(u[0] == 0.0);
  double t = 0, m = 0;
  for (size_t i = 0; i < inner.size(); ++i) m += dist(inner[i], inner[(i + 1) % inner.size()]);
  CHECK(map.inner_length() == Approx(m).epsilon(1e-14));
  for (size_t i = 0; i < inner.size(); ++i) {
    CHECK(u[i] == Approx(t / m).margin(1e-15));
    CHECK(same_bits(map.r(u[i]), inner[i]));
    t += dist(inner[i], inner[(i + 1) % inner.size()]);
    // Halfway along edge i the polyline is at the edge's midpoint.
    const double u_next = i + 1 < u.size() ? u[i + 1] : 1.0;
    const Vec2 mid = 0.5 * (inner[i] + inner[(i + 1) % inner.size()]);
    CHECK(dist(map.r(0.5 * (u[i] + u_next)), mid) < 1e-13);
  }
  CHECK(same_bits(map.r(1.0), inner[0]));
  CHECK(dist(map.r(1.3), map.r(0.3)) < 1e-13);
  CHECK(dist(map.r(-0.2), map.r(0.8)) < 1e-13);
}

TEST_CASE("Interpolated outer curve passes through the Q_i at tau_i/M (eq. 12)", "[structured]") {
  const auto outer = uneven_ellipse(2.5, 1.7, 23);
  const RingMap map(circle(1.0, 40, true), outer, OuterReading::Interpolate);
  const auto& tau = map.outer_params();
  REQUIRE(tau.size() == outer.size());
  for (size_t i = 0; i < outer.size(); ++i) CHECK(dist(map.s(tau[i]), outer[i]) < 1e-10);
  CHECK(dist(map.s(1.0), outer[0]) < 1e-10);
  CHECK(dist(map.s(1.0 - 1e-9), map.s(0.0)) < 1e-7);
}

TEST_CASE("Control-point reading: periodic spline, u = 0 at Q_0's Greville point", "[structured]") {
  const auto outer = circle(2.0, 12, true);
  const RingMap map(circle(1.0, 30, true), outer, OuterReading::ControlPoints, 3);
  // Uniform knots (equal chords): the cubic at Q_0's Greville abscissa is (Q_11 + 4 Q_0 + Q_1)/6.
  const Vec2 expected = (outer[11] + 4.0 * outer[0] + outer[1]) / 6.0;
  CHECK(dist(map.s(0.0), expected) < 1e-12);
  CHECK(dist(map.s(1.0), expected) < 1e-12);
  CHECK(dist(map.s(1.0 - 1e-9), map.s(1e-9)) < 1e-7);
  // Not through the control points (eq. 12 does not hold in this reading), but inside them.
  CHECK(dist(map.s(0.0), outer[0]) > 1e-3);
  for (int k = 0; k < 200; ++k) CHECK(norm(map.s(k / 200.0)) < 2.0);
}

TEST_CASE("Inner row of nodes is the inner points, bit for bit", "[structured]") {
  const auto inner = uneven_ellipse(1.0, 0.6, 41);
  const RingMap map(inner, uneven_ellipse(2.0, 1.5, 19));
  LayerSpec spec;
  spec.kind = LayerKind::Tanh;
  spec.layers = 6;
  const auto grid = build_grid(map, layer_params(spec, 1.0));
  REQUIRE(grid.ni == 41);
  REQUIRE(grid.nk == 6);
  REQUIRE(grid.nodes.size() == 7u * 41u);
  for (int i = 0; i < grid.ni; ++i) {
    CHECK(same_bits(grid.node(i, 0), inner[static_cast<size_t>(i)]));
    CHECK(same_bits(grid.node(i, 6), map.s(map.inner_params()[static_cast<size_t>(i)])));
  }
  CHECK(same_bits(grid.node(41, 3), grid.node(0, 3)));
}

TEST_CASE("Concentric circles: nodes on r = 1 + j/k at the inner angles", "[structured]") {
  for (bool ccw : {true, false}) {
    const int n = 48, k = 5;
    const auto inner = circle(1.0, n, ccw);
    const auto outer = circle(2.0, n, ccw);
    const RingMap map(inner, outer, OuterReading::Interpolate);
    CHECK(map.inner_orientation() == (ccw ? 1 : -1));
    LayerSpec spec;
    spec.layers = k;
    const auto grid = build_grid(map, layer_params(spec, 1.0));
    for (int j = 0; j <= k; ++j) {
      for (int i = 0; i < n; ++i) {
        const Vec2 p = grid.node(i, j);
        const double angle = (ccw ? 1.0 : -1.0) * 2.0 * kPi * i / n;
        CHECK(norm(p) == Approx(1.0 + static_cast<double>(j) / k).margin(1e-6));
        CHECK(dist(p / norm(p), Vec2{std::cos(angle), std::sin(angle)}) < 1e-6);
        CHECK(same_bits(map.node(i, j, k), p));
      }
    }
    CHECK(find_folded_cells(grid).empty());
    const auto q = grid_quality(grid);
    CHECK(q.scaled_jacobian.min > 0.99);
    // Ring cells are isosceles trapezoids: angles 90 +- 180/n degrees.
    CHECK(q.skewness.max == Approx(2.0 / n).epsilon(1e-6));
    CHECK(q.growth_ratio.min == Approx(1.0).margin(1e-9));
    CHECK(q.growth_ratio.max == Approx(1.0).margin(1e-9));
    CHECK(q.scaled_jacobian.count == n * k);
  }
}

TEST_CASE("Geometric layers: ratio formula and requested first height", "[structured]") {
  LayerSpec spec;
  spec.kind = LayerKind::Geometric;
  spec.layers = 6;
  spec.ratio = 1.3;
  const auto v = layer_params(spec, 1.0);
  REQUIRE(v.size() == 7);
  CHECK(v.front() == 0.0);
  CHECK(v.back() == 1.0);
  for (int j = 1; j < 6; ++j)
    CHECK(v[static_cast<size_t>(j)] == Approx((std::pow(1.3, j) - 1) / (std::pow(1.3, 6) - 1)));
  for (int j = 1; j + 1 < 7; ++j)
    CHECK((v[static_cast<size_t>(j) + 1] - v[static_cast<size_t>(j)]) /
              (v[static_cast<size_t>(j)] - v[static_cast<size_t>(j) - 1]) == Approx(1.3));

  // First height on a single width; also a shrinking distribution (h1 > width / k).
  for (double h1 : {0.002, 0.05, 0.4}) {
    LayerSpec fh;
    fh.kind = LayerKind::Geometric;
    fh.layers = 8;
    fh.first_height = h1;
    const auto w = layer_params(fh, 1.5);
    CHECK(w[1] * 1.5 == Approx(h1).epsilon(0.01));
    const double r = geometric_ratio_for_first_layer(h1 / 1.5, 8);
    CHECK((r > 1.0) == (h1 < 1.5 / 8));
  }

  // Per column on a ring whose width varies with u: the first cell is h1 long everywhere.
  const RingMap map(uneven_ellipse(1.0, 0.4, 60), uneven_ellipse(2.4, 1.2, 60));
  LayerSpec col;
  col.kind = LayerKind::Geometric;
  col.layers = 10;
  col.first_height = 0.01;
  const auto per_column = column_layer_params(map, col);
  const auto grid = build_grid(map, per_column);
  double wmin = 1e9, wmax = 0;
  for (int i = 0; i < grid.ni; ++i) {
    CHECK(dist(grid.node(i, 1), grid.node(i, 0)) == Approx(0.01).epsilon(0.01));
    wmin = std::min(wmin, map.column_width(i));
    wmax = std::max(wmax, map.column_width(i));
  }
  CHECK(wmax > 1.5 * wmin);  // the widths really differ, so the per-column ratios matter
  CHECK(find_folded_cells(grid).empty());
  const auto q = grid_quality(grid);
  CHECK(q.growth_ratio.min > 1.0);

  LayerSpec bad = col;
  bad.first_height = 5.0;
  CHECK_THROWS_AS(layer_params(bad, 1.0), std::invalid_argument);
  bad.first_height = 0.1;
  bad.layers = 1;
  CHECK_THROWS_AS(layer_params(bad, 1.0), std::invalid_argument);
}

TEST_CASE("Tanh layers cluster at both loops symmetrically", "[structured]") {
  LayerSpec spec;
  spec.kind = LayerKind::Tanh;
  spec.layers = 10;
  spec.tanh_beta = 4.0;
  const auto v = layer_params(spec, 1.0);
  REQUIRE(v.size() == 11);
  CHECK(v[0] == 0.0);
  CHECK(v[10] == 1.0);
  for (int j = 0; j <= 10; ++j)
    CHECK(v[static_cast<size_t>(j)] + v[static_cast<size_t>(10 - j)] == Approx(1.0));
  CHECK(v[1] < 0.1 / 2);
  CHECK(v[6] - v[5] > 0.1);
  CHECK(v[5] == Approx(0.5));
}

TEST_CASE("Folds: a ring whose u = 0 faces the wrong side", "[structured]") {
  const int n = 32, k = 4;
  const auto inner = circle(1.0, n, true);
  // Outer start half a turn away: columns run through the centre (H = (1 - 3v) e^{i theta}).
  const auto outer = circle(2.0, n, true, kPi);
  const RingMap map(inner, outer);
  LayerSpec spec;
  spec.layers = k;
  const auto grid = build_grid(map, layer_params(spec, 1.0));
  const auto folded = find_folded_cells(grid);
  // Layer 0 (radius 1 -> 0.25) is inverted, layer 1 (0.25 -> -0.5) crosses the centre;
  // layers 2 and 3 (radius 0.5 -> 1.25 -> 2, half a turn round) are again valid.
  REQUIRE(folded.size() == static_cast<size_t>(2 * n));
  for (size_t c = 0; c < folded.size(); ++c) {
    CHECK(folded[c].j == static_cast<int>(c) / n);
    CHECK(folded[c].i == static_cast<int>(c) % n);
    CHECK(folded[c].worst_corner <= 0.0);
  }
  // The correspondence repairs it.
  const auto fixed = match_outer_to_inner(inner, outer);
  CHECK(fixed.start_index == n / 2);
  CHECK(find_folded_cells(build_grid(RingMap(inner, fixed.outer), layer_params(spec, 1.0))).empty());
}

TEST_CASE("Folds: one outer point pulled inside the inner loop", "[structured]") {
  const int n = 40;
  const auto inner = circle(1.0, n, false);
  auto outer = circle(2.0, n, false);
  outer[10] *= 0.3;
  const RingMap map(inner, outer);
  LayerSpec spec;
  spec.layers = 5;
  const auto grid = build_grid(map, layer_params(spec, 1.0));
  const auto folded = find_folded_cells(grid);
  REQUIRE(!folded.empty());
  std::set<int> cols;
  for (const auto& f : folded) {
    cols.insert(f.i);
    CHECK(f.i >= 6);
    CHECK(f.i <= 13);
  }
  CHECK((cols.count(9) || cols.count(10)));
}

TEST_CASE("Correspondence: rotation to the nearest point and reversal", "[structured]") {
  const int n = 20;
  const auto inner = circle(1.0, 30, true);  // P_0 = (1, 0)
  auto outer = circle(2.0, n, false, 2.0 * kPi * 7 / n);  // CW, starting away from P_0
  const auto c = match_outer_to_inner(inner, outer);
  CHECK(c.reversed);
  CHECK(!c.explicit_start);
  CHECK(dist(c.outer[0], Vec2{2.0, 0.0}) < 1e-12);
  CHECK(c.start_distance == Approx(1.0));
  CHECK(same_bits(c.outer[0], outer[static_cast<size_t>(c.start_index)]));
  CHECK(polygon_signed_area(c.outer) > 0);
  REQUIRE(c.outer.size() == outer.size());
  for (int k = 0; k < n; ++k)
    CHECK(same_bits(c.outer[static_cast<size_t>(k)],
                    outer[static_cast<size_t>((c.start_index - k + n) % n)]));

  // Used as they come, the opposite loops fold the ring; matched, they do not.
  LayerSpec spec;
  spec.layers = 3;
  const auto v = layer_params(spec, 1.0);
  CHECK(!find_folded_cells(build_grid(RingMap(inner, outer), v)).empty());
  CHECK(find_folded_cells(build_grid(RingMap(inner, c.outer), v)).empty());

  const auto same_way = match_outer_to_inner(inner, circle(2.0, n, true, 0.4));
  CHECK(!same_way.reversed);
  CHECK(same_way.start_index == 19);  // angle 0.4 + 19 * 2pi/20 is closest to 0

  const auto explicit_start = match_outer_to_inner(inner, outer, 3);
  CHECK(explicit_start.explicit_start);
  CHECK(explicit_start.start_index == 3);
  CHECK(same_bits(explicit_start.outer[0], outer[3]));
  CHECK_THROWS_AS(match_outer_to_inner(inner, outer, n), std::invalid_argument);
}

TEST_CASE("Offset loop around a sharp trailing edge stays simple", "[structured]") {
  for (bool cw : {true, false}) {
    const auto inner = teardrop(60, 0.12, !cw);
    REQUIRE(find_self_intersection(inner) == std::nullopt);
    REQUIRE(inner[0] == Vec2(1.0, 0.0));
    CHECK((polygon_signed_area(inner) < 0) == cw);
    for (double d : {0.02, 0.1, 0.3}) {
      for (int passes : {0, 5}) {
        const auto off = offset_loop(inner, d, passes);
        REQUIRE(off.points.size() == inner.size());
        CHECK(off.ok());
        CHECK((polygon_signed_area(off.points) < 0) == cw);
        CHECK(std::abs(polygon_signed_area(off.points)) > std::abs(polygon_signed_area(inner)));
        for (size_t i = 0; i < inner.size(); ++i) {
          CHECK(dist(off.points[i], inner[i]) == Approx(d).epsilon(1e-12));
          const double e = nearest_distance(inner, off.points[i]);
          CHECK(e > 0.5 * d);
          CHECK(e <= d * (1 + 1e-12));
        }
        CHECK(off.points[0].x > 1.0);  // the trailing-edge point moves downstream
      }
    }
    // The offset serves as the outer loop of a ring without folds.
    const auto off = offset_loop(inner, 0.1, 5);
    // Point for point, the offset corresponds to the inner loop: start explicitly at 0 (round a
    // trailing edge the smoothed cap puts several offset points at about the same distance
    // from P_0, so "nearest" is not the rule to use here).
    const auto c = match_outer_to_inner(inner, off.points, 0);
    CHECK(!c.reversed);
    LayerSpec spec;
    spec.kind = LayerKind::Geometric;
    spec.layers = 8;
    spec.first_height = 0.002;
    const RingMap map(inner, c.outer);
    const auto grid = build_grid(map, column_layer_params(map, spec));
    CHECK(find_folded_cells(grid).empty());
    CHECK(grid_quality(grid).scaled_jacobian.min > 0.0);
  }
}

TEST_CASE("Self-intersection and loop-crossing checks", "[structured]") {
  const std::vector<Vec2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  CHECK(find_self_intersection(square) == std::nullopt);
  const std::vector<Vec2> bow_tie{{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  const auto x = find_self_intersection(bow_tie);
  REQUIRE(x.has_value());
  CHECK(x->segment_a == 1);  // (1,0)-(0,1) crosses (1,1)-(0,0)
  CHECK(x->segment_b == 3);
  const std::vector<Vec2> spike{{0, 0}, {2, 0}, {1, 0}, {1, 1}};  // edge 1 runs back over edge 0
  REQUIRE(find_self_intersection(spike).has_value());
  CHECK(find_self_intersection(spike)->segment_a == 0);
  CHECK(find_self_intersection(spike)->segment_b == 1);
  const std::vector<Vec2> big{{-1, -1}, {2, -1}, {2, 2}, {-1, 2}};
  CHECK(find_loop_crossing(square, big) == std::nullopt);
  const std::vector<Vec2> shifted{{0.5, 0.5}, {1.5, 0.5}, {1.5, 1.5}, {0.5, 1.5}};
  CHECK(find_loop_crossing(square, shifted).has_value());
}

TEST_CASE("Quality of a perfect square grid is 1 / 1 / 0", "[structured]") {
  StructuredGrid g;
  g.ni = 6;
  g.nk = 4;
  g.periodic = false;
  g.inner_orientation = -1;  // row 0 along +x with the "hole" below: cells run CCW
  for (int j = 0; j <= g.nk; ++j)
    for (int i = 0; i < g.ni; ++i) g.nodes.push_back({0.5 * i, 0.5 * j});
  CHECK(find_folded_cells(g).empty());
  const auto q = grid_quality(g);
  CHECK(q.scaled_jacobian.count == 5 * 4);
  CHECK(q.scaled_jacobian.min == 1.0);
  CHECK(q.scaled_jacobian.max == 1.0);
  CHECK(q.edge_ratio.min == 1.0);
  CHECK(q.edge_ratio.max == 1.0);
  CHECK(q.skewness.max == Approx(0.0).margin(1e-15));
  CHECK(q.growth_ratio.count == 6 * 3);
  CHECK(q.growth_ratio.mean == 1.0);

  // Flipped orientation: every cell folds.
  g.inner_orientation = 1;
  CHECK(find_folded_cells(g).size() == 20u);

  // A 60-degree rhombus and a 2:1 rectangle.
  const Vec2 a{0, 0}, b{1, 0}, c{1.5, std::sqrt(3.0) / 2}, d{0.5, std::sqrt(3.0) / 2};
  const auto rh = quad_quality(a, b, c, d, 1);
  CHECK(rh.scaled_jacobian == Approx(std::sqrt(3.0) / 2));
  CHECK(rh.skewness == Approx(1.0 / 3.0));
  CHECK(rh.edge_ratio == Approx(1.0));
  const auto rect = quad_quality({0, 0}, {2, 0}, {2, 1}, {0, 1}, 1);
  CHECK(rect.edge_ratio == Approx(2.0));
  CHECK(rect.scaled_jacobian == Approx(1.0));
  // A dart (reflex corner): negative scaled Jacobian, skewness above 1.
  const auto dart = quad_quality({0, 0}, {2, 1}, {0, 2}, {0.5, 1}, 1);
  CHECK(dart.scaled_jacobian < 0);
  CHECK(dart.skewness > 1.0);
}
