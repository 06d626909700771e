// The drawing of a B-spline's construction (issue 15, "B-splines"): the sampling stage draws, for
// every B-spline boundary curve, its control polygon with its control points and a mark at each
// knot; the structured stage draws the ring's outer curve s'(u) as its own role with the same
// construction. Checked on the Scene text, item by item.
#include "io/domain_json.hpp"
#include "scene/curve_flattening.hpp"
#include "scene/scene.hpp"
#include "stages/pipeline.hpp"
#include "stages/structured_zones.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

using namespace hymesh;

namespace {

std::shared_ptr<const Domain> shipped(const std::string& name) {
  return std::make_shared<Domain>(read_domain_file(std::string(HYMESH_SOURCE_DIR) + "/lessons/domains/" + name + ".json"));
}

// The lines of the text of the scene `expected` (title apart) that are missing from `actual`.
std::vector<std::string> missing_lines(const Scene& expected, const std::string& actual) {
  std::vector<std::string> missing;
  std::istringstream in(to_text(expected));
  std::string line;
  std::getline(in, line);  // the title
  while (std::getline(in, line))
    if (actual.find(line + "\n") == std::string::npos) missing.push_back(line);
  return missing;
}

// What the construction of s must add: the control polygon (closed when periodic) through the
// distinct control points, a point at each, and a knot point at each distinct domain knot.
Scene expected_construction(const BSpline& s) {
  SceneBuilder b;
  const size_t unique = s.periodic ? s.ctrl.size() - size_t(s.degree) : s.ctrl.size();
  for (size_t i = 0; i + 1 < unique; ++i) b.segment(s.ctrl[i], s.ctrl[i + 1], Role::ControlPolygon);
  if (s.periodic) b.segment(s.ctrl[unique - 1], s.ctrl[0], Role::ControlPolygon);
  for (size_t i = 0; i < unique; ++i) b.point(s.ctrl[i], Role::ControlPolygon);
  const Curve c = s;
  double last = -1;
  for (double t : s.knots)
    if (t > last && t >= 0 && (s.periodic ? t < 1 : t <= 1)) b.point(evaluate(c, last = t), Role::Knot);
  return std::move(b).build();
}

size_t count_role(const Scene& s, Role r) {
  size_t n = 0;
  for (const auto& g : s.segments) n += g.role == r;
  for (const auto& p : s.points) n += p.role == r;
  return n;
}

}  // namespace

TEST_CASE("the sampling step draws each B-spline's control polygon and knots", "[scene][bspline]") {
  const auto domain = shipped("naca0012");
  Pipeline p(domain);
  p.step();
  p.step();
  const Scene scene = p.draw();
  const std::string text = to_text(scene);
  size_t splines = 0, segments = 0, points = 0;
  for (const Loop& l : domain->loops)
    for (const Curve& c : l.curves) {
      const auto* s = std::get_if<BSpline>(&c);
      if (!s) continue;
      ++splines;
      const Scene expected = expected_construction(*s);
      const auto missing = missing_lines(expected, text);
      INFO((missing.empty() ? std::string() : missing.front()));
      CHECK(missing.empty());
      segments += expected.segments.size();
      points += expected.points.size();
      // Knot marks lie on the curve at the knot parameters: the distinct knots of [0, 1].
      CHECK(std::count_if(expected.points.begin(), expected.points.end(),
                          [](const ScenePoint& q) { return q.role == Role::Knot; }) ==
            std::ptrdiff_t(bspline_domain_knots(*s).size()));
      CHECK(bspline_domain_knots(*s).front() == 0);
      CHECK(bspline_domain_knots(*s).back() == 1);
    }
  REQUIRE(splines >= 1);
  // Nothing else is drawn in those roles.
  size_t drawn_segments = 0;
  for (const auto& g : scene.segments) drawn_segments += g.role == Role::ControlPolygon;
  CHECK(drawn_segments == segments);
  CHECK(count_role(scene, Role::ControlPolygon) + count_role(scene, Role::Knot) == segments + points);
}

TEST_CASE("the structured stage draws s'(u) with its control polygon and knots", "[scene][bspline]") {
  Pipeline p(shipped("naca0012-8-layers"));
  p.run_to_stage_end("sample");
  p.step();
  const auto& rings = p.state().get<StructuredState>().rings;
  REQUIRE(!rings.empty());
  const BSpline& s = rings[0].map.outer_curve();
  REQUIRE(s.periodic);
  const Scene scene = p.draw();
  const std::string text = to_text(scene);
  SceneBuilder curve;
  curve.curve(s, Role::OuterCurve);
  CHECK(missing_lines(std::move(curve).build(), text).empty());
  const Scene expected = expected_construction(s);
  const auto missing = missing_lines(expected, text);
  INFO((missing.empty() ? std::string() : missing.front()));
  CHECK(missing.empty());
  CHECK(count_role(scene, Role::ControlPolygon) + count_role(scene, Role::Knot) ==
        expected.segments.size() + expected.points.size());
  // The ring's outer curve is not a control polygon any more.
  for (const SceneCurve& c : scene.curves) CHECK(c.role != Role::ControlPolygon);
}
