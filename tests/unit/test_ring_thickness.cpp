// Thin offset rings and rings in narrow gaps (issue 16, "thin rings and narrow gaps"): the
// per-point thickness limits on simple shapes (two squares side by side, two circles), offset
// loops with a distance per point, offsets thinner than the boundary spacing round the sharp
// trailing edge of the shipped NACA0012 (which crossed the profile before), and the two-element
// domains of tests/data whose rings share a slot of 0.1 % and 3 % of the chord without touching.
#include "geometry/polygon.hpp"
#include "io/domain_json.hpp"
#include "mesh/hybrid_mesh.hpp"
#include "stages/assemble.hpp"
#include "stages/pipeline.hpp"
#include "stages/sample_boundary.hpp"
#include "stages/structured_zones.hpp"
#include "structured/ring_thickness.hpp"
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <numbers>

using namespace hymesh;
using nlohmann::json;

static const std::string kSrc = HYMESH_SOURCE_DIR;

namespace {

// The square [x0, x0 + 1] x [0, 1], counter-clockwise from (x0, 0), m points per side.
std::vector<Vec2> square(double x0, int m) {
  std::vector<Vec2> p;
  for (int k = 0; k < m; ++k) p.push_back({x0 + double(k) / m, 0});
  for (int k = 0; k < m; ++k) p.push_back({x0 + 1, double(k) / m});
  for (int k = 0; k < m; ++k) p.push_back({x0 + 1 - double(k) / m, 1});
  for (int k = 0; k < m; ++k) p.push_back({x0, 1 - double(k) / m});
  return p;
}

std::vector<Vec2> circle(Vec2 c, double r, int n) {
  std::vector<Vec2> out;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    out.push_back(c + r * Vec2{std::cos(a), std::sin(a)});
  }
  return out;
}

double polyline_distance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double best = INFINITY;
  for (Vec2 p : a)
    for (size_t k = 0; k < b.size(); ++k) best = std::min(best, point_segment_distance(p, b[k], b[(k + 1) % b.size()]));
  for (Vec2 p : b)
    for (size_t k = 0; k < a.size(); ++k) best = std::min(best, point_segment_distance(p, a[k], a[(k + 1) % a.size()]));
  return best;
}

json read_json(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

// Steps p through sampling and the rings; true when a step's narration says a ring was thinned.
bool run_rings_narrating_thickness(Pipeline& p) {
  bool narrated = false;
  while (!p.finished() && (p.current_stage()->name() == "sample" || p.current_stage()->name() == "structured")) {
    p.step();
    if (p.narration().find("thickness limited to") != std::string::npos) narrated = true;
  }
  return narrated;
}
}  // namespace

TEST_CASE("ring thickness limits between two squares side by side", "[structured][ring-thickness]") {
  const int m = 20;
  const auto inner = square(0, m), other = square(1.5, m);  // a gap of 0.5 between x = 1 and x = 1.5
  RingThicknessLimit where;
  // With room (0.4 of the gap is 0.2 > 0.1): the wanted thickness everywhere, bit for bit.
  const auto roomy = ring_thickness_limits(inner, 0.1, {other}, {}, &where);
  REQUIRE(roomy.size() == inner.size());
  for (double t : roomy) CHECK(t == 0.1);
  CHECK_FALSE(where.limited);
  CHECK(where.count == 0);

  // 0.5 asked for: the facing side gets 0.4 * 0.5, the top and bottom grow from it at slope
  // 0.25 (0.45 at the far corners; the raw limit 0.4 (1.5 - x) is above that), the far side
  // 0.45 + 0.25 * (distance to the nearer corner), capped at 0.5.
  const auto t = ring_thickness_limits(inner, 0.5, {other}, {}, &where);
  for (size_t i = 0; i < inner.size(); ++i) {
    const Vec2 p = inner[i];
    INFO("point " << i << " (" << p.x << ", " << p.y << ")");
    double expected;
    if (p.x == 1.0) expected = 0.2;
    else if (p.y == 0.0 || p.y == 1.0) expected = std::min(0.5, 0.2 + 0.25 * (1 - p.x));
    else expected = std::min(0.5, 0.45 + 0.25 * std::min(p.y, 1 - p.y));
    CHECK(t[i] == Approx(expected).margin(1e-12));
  }
  CHECK(where.limited);
  CHECK(where.thickness == Approx(0.2).margin(1e-12));
  CHECK(where.at.x == 1.0);
  CHECK(where.by == 0);
  // All but the far side's points with 0.2 <= y <= 0.8 (13 of them; the two ends of that range
  // may land a rounding either side of the cap).
  CHECK(where.count >= inner.size() - 13);
  CHECK(where.count <= inner.size() - 11);

  // A steeper slope lets the top reach the raw limit 0.4 (1.5 - x) before the cap.
  RingThicknessOptions steep;
  steep.max_slope = 1.0;
  const auto s = ring_thickness_limits(inner, 0.5, {other}, steep);
  for (size_t i = 0; i < inner.size(); ++i)
    if (inner[i].y == 1.0 && inner[i].x < 1.0) CHECK(s[i] == Approx(std::min(0.5, 0.4 * (1.5 - inner[i].x))).margin(1e-12));

  CHECK_THROWS_AS(ring_thickness_limits(inner, 0.0, {other}), std::invalid_argument);
  RingThicknessOptions bad;
  bad.gap_fraction = 1.0;
  CHECK_THROWS_AS(ring_thickness_limits(inner, 0.1, {other}, bad), std::invalid_argument);
}

TEST_CASE("rings round two circles facing each other never touch", "[structured][ring-thickness]") {
  const int n = 256;
  const auto a = circle({0, 0}, 1, n), b = circle({2.5, 0}, 1, n);  // the gap is 0.5 at (1, 0)..(1.5, 0)
  RingThicknessLimit wa, wb;
  const auto ta = ring_thickness_limits(a, 0.5, {b}, {}, &wa);
  const auto tb = ring_thickness_limits(b, 0.5, {a}, {}, &wb);
  CHECK(ta[0] == Approx(0.4 * 0.5).margin(1e-9));  // the point (1, 0) faces the gap
  CHECK(wa.point == 0);
  CHECK(wa.thickness == Approx(0.2).margin(1e-9));
  CHECK(wb.point == size_t(n / 2));
  for (size_t i = 0; i < a.size(); ++i) {
    const double gap = norm(a[i] - Vec2{2.5, 0}) - 1;  // to the true circle; the polygon is within 1e-4
    CHECK(ta[i] <= 0.5);
    CHECK(ta[i] <= 0.4 * gap + 1e-4);
    const double edge = norm(a[(i + 1) % n] - a[i]);
    CHECK(std::abs(ta[(i + 1) % n] - ta[i]) <= 0.25 * edge * (1 + 1e-12));
  }
  CHECK(ta[size_t(n / 2)] == 0.5);  // the far side keeps what was asked for
  const auto oa = offset_loop(a, ta, 8), ob = offset_loop(b, tb, 8);
  REQUIRE(oa.ok());
  REQUIRE(ob.ok());
  for (size_t i = 0; i < a.size(); ++i) CHECK(norm(oa.points[i] - a[i]) == Approx(ta[i]).epsilon(1e-12));
  CHECK_FALSE(find_loop_crossing(oa.points, ob.points));
  // (1 - 2 * 0.4) of the gap is left between them.
  CHECK(polyline_distance(oa.points, ob.points) >= 0.2 * 0.5 * 0.99);
}

TEST_CASE("offset_loop with a distance per point: constant distances give the scalar offset bit for bit",
          "[structured][ring-thickness]") {
  const auto inner = circle({0, 0}, 1, 40);
  const auto scalar = offset_loop(inner, 0.3, 8);
  const auto vec = offset_loop(inner, std::vector<double>(inner.size(), 0.3), 8);
  REQUIRE(scalar.points.size() == vec.points.size());
  for (size_t i = 0; i < inner.size(); ++i) CHECK((scalar.points[i].x == vec.points[i].x && scalar.points[i].y == vec.points[i].y));
  CHECK_THROWS_AS(offset_loop(inner, std::vector<double>(3, 0.3), 8), std::invalid_argument);
  std::vector<double> with_zero(inner.size(), 0.3);
  with_zero[5] = 0;
  CHECK_THROWS_AS(offset_loop(inner, with_zero, 8), std::invalid_argument);
}

// The shipped NACA0012 (lessons/domains/naca0012-8-layers.json) samples its trailing edge about
// 0.004 apart: the smoothing passes on positions pulled the TE point of an offset thinner than
// that back through the profile ("crosses the inner loop ... use a smaller offset", whatever the
// offset below 0.005).
TEST_CASE("thin offset rings round the sharp trailing edge of the shipped NACA0012", "[structured][ring-thickness]") {
  {
    for (double offset : {0.0005, 0.001, 0.002, 0.005}) {
      INFO("offset " << offset);
      json doc = read_json(kSrc + "/lessons/domains/naca0012-8-layers.json");
      doc["zones"][0]["offset"] = offset;
      doc["zones"][0].erase("first_height");
      doc["zones"][0]["ratio"] = 1.2;
      auto d = std::make_shared<Domain>(parse_domain(doc, "naca0012-8-layers.json", kSrc + "/lessons/domains"));
      Pipeline p(d, PipelineOptions{false});
      p.run_to_stage_end("structured");
      INFO(p.state().error);
      REQUIRE_FALSE(p.failed());
      const RingZone& ring = p.state().get<StructuredState>().rings.at(0);
      CHECK(ring.folded.empty());
      CHECK(ring.quality.scaled_jacobian.min > 0);
      CHECK_FALSE(ring.thickness.limited);
      const auto& profile = p.state().get<SampleState>().loops[1].points;
      std::vector<Vec2> outer_row(ring.grid.nodes.end() - ring.grid.ni, ring.grid.nodes.end());
      // The TE node of the outer row lies downstream of the TE, not inside the profile.
      CHECK(outer_row[0].x > profile[0].x);
      CHECK_FALSE(find_loop_crossing(outer_row, profile));
    }
  }
}

// tests/data/two-element-slot-{0.1,3}.json: a flap under the main element's trailing edge, both
// with offset rings thicker than the slot allows. Each ring is thinned to 0.4 of the gap, its
// columns run point for point (the paper's correspondence sheared them into a fold in the 0.1 %
// slot), and the two outer rows keep at least a fifth of the gap between them.
TEST_CASE("rings round both elements of a two-element airfoil share a narrow slot", "[structured][ring-thickness]") {
  for (const char* name : {"two-element-slot-0.1", "two-element-slot-3"}) {
    INFO(name);
    const double slot = std::string(name) == "two-element-slot-0.1" ? 0.001 : 0.03;
    Pipeline p(std::make_shared<Domain>(read_domain_file(kSrc + "/tests/data/" + name + ".json")), PipelineOptions{true});
    const bool narrated = run_rings_narrating_thickness(p);
    INFO(p.state().error);
    REQUIRE_FALSE(p.failed());
    CHECK(narrated);
    const auto& rings = p.state().get<StructuredState>().rings;
    REQUIRE(rings.size() == 2);
    std::vector<std::vector<Vec2>> rows;
    for (const RingZone& ring : rings) {
      CHECK(ring.folded.empty());
      CHECK(ring.quality.scaled_jacobian.min > 0.05);
      CHECK(ring.thickness.limited);
      CHECK(ring.thickness.by == (ring.zone == 0 ? 2 : 1));  // main by the flap, the flap by main
      CHECK(ring.thickness.thickness == Approx(0.4 * slot).epsilon(0.1));
      CHECK(ring.map.reading() == OuterReading::PointForPoint);
      rows.emplace_back(ring.grid.nodes.end() - ring.grid.ni, ring.grid.nodes.end());
    }
    CHECK_FALSE(find_loop_crossing(rows[0], rows[1]));
    const double apart = polyline_distance(rows[0], rows[1]);
    CHECK(apart > 0.2 * slot * 0.9);
    WARN(name << ": the two rings' outer rows are " << apart << " apart");
    p.run_to_end();
    REQUIRE_FALSE(p.failed());
    const HybridMesh m = assemble_mesh(p.state());
    CHECK(check_mesh(m) == "");
    const MeshStats st = mesh_stats(m);
    CHECK(st.conforming);
    CHECK(st.min_scaled_jacobian > 0);
    WARN(name << ": min triangle angle " << st.min_angle_deg);
  }
}

// The same slots with wall-normal columns (zones[i].columns = normal, 8 geometric layers, first
// height 2e-4): in the 0.1 % slot the gap limit caps each column's thickness too, so the two rings, 1.6e-3 thick
// where there is room, fit the 0.1 % slot without touching, keep their quads at a scaled Jacobian
// of 0.5 or more and the first height where there is room (before the wiring they crossed).
TEST_CASE("normal-column rings round both elements share a narrow slot", "[structured][ring-thickness][normal-columns]") {
  for (const char* name : {"two-element-slot-0.1-normal", "two-element-slot-3-normal"}) {
    INFO(name);
    const bool narrow = std::string(name) == "two-element-slot-0.1-normal";  // 3 %: room for 3.3e-3 thick rings
    Pipeline p(std::make_shared<Domain>(read_domain_file(kSrc + "/tests/data/" + name + ".json")), PipelineOptions{true});
    const bool narrated = run_rings_narrating_thickness(p);
    INFO(p.state().error);
    REQUIRE_FALSE(p.failed());
    CHECK(narrated == narrow);
    const auto& rings = p.state().get<StructuredState>().rings;
    REQUIRE(rings.size() == 2);
    std::vector<std::vector<Vec2>> rows;
    for (const RingZone& ring : rings) {
      REQUIRE(ring.normal_columns());
      CHECK(ring.folded.empty());
      CHECK(ring.quality.scaled_jacobian.min >= 0.5);
      CHECK(ring.thickness.limited == narrow);
      CHECK(ring.thickness.by == (!narrow ? -1 : ring.zone == 0 ? 2 : 1));
      CHECK((std::count(ring.normal.capped.begin(), ring.normal.capped.end(), true) > 0) == narrow);
      CHECK(std::count(ring.normal.capped.begin(), ring.normal.capped.end(), false) > 0);
      for (size_t i = 0; i < ring.normal.capped.size(); ++i)
        if (!ring.normal.capped[i]) CHECK(ring.normal.heights[i][1] == Approx(2e-4).epsilon(1e-9));
      rows.emplace_back(ring.grid.nodes.end() - ring.grid.ni, ring.grid.nodes.end());
    }
    CHECK_FALSE(find_loop_crossing(rows[0], rows[1]));
    CHECK(polyline_distance(rows[0], rows[1]) > 0);
    p.run_to_end();
    REQUIRE_FALSE(p.failed());
    const HybridMesh m = assemble_mesh(p.state());
    CHECK(check_mesh(m) == "");
    CHECK(mesh_stats(m).conforming);
  }
}
