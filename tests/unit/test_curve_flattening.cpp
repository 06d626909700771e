// Screen-space flattening of the domain curves (scene/curve_flattening.hpp): at any zoom the
// drawn polyline stays within a quarter pixel of the true curve where it is visible, its piece
// count stays small at fit view and when zoomed deep, and the Scene carries the exact curves
// (their text form, bounds, filtering and SVG path).
#include "geometry/curve.hpp"
#include "io/domain_json.hpp"
#include "io/scene_filter.hpp"
#include "io/svg.hpp"
#include "scene/camera.hpp"
#include "scene/curve_flattening.hpp"
#include "scene/scene.hpp"
#include "stages/pipeline.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <utility>

using namespace hymesh;

namespace {

const std::string kSrc = HYMESH_SOURCE_DIR;

std::shared_ptr<const Domain> shipped(const std::string& name) {
  return std::make_shared<Domain>(read_domain_file(kSrc + "/lessons/domains/" + name + ".json"));
}

bool in_view(Vec2 p, const Camera& cam) { return p.x >= 0 && p.y >= 0 && p.x <= cam.width && p.y <= cam.height; }

struct Deviation {
  double max_px = 0;   // largest distance (pixels) of a visible polyline point from the curve
  int visible = 0;     // pieces with a sampled point inside the viewport
};

// Samples every piece of the pixel polyline px; distance(world point) is the distance of a world
// point from the true curve, in world units.
template <class Distance>
Deviation deviation(const std::vector<Vec2>& px, const Camera& cam, Distance distance) {
  Deviation d;
  for (size_t i = 1; i < px.size(); ++i) {
    bool seen = false;
    for (int k = 0; k <= 32; ++k) {
      const Vec2 q = px[i - 1] + (k / 32.0) * (px[i] - px[i - 1]);
      if (!in_view(q, cam)) continue;
      seen = true;
      d.max_px = std::max(d.max_px, distance(cam.to_world(q)) * cam.pixels_per_unit);
    }
    d.visible += seen;
  }
  return d;
}

Camera fit_camera(const Scene& s) { return Camera::fit(s.bounds(), 800, 600); }

}  // namespace

TEST_CASE("the hole's arc stays within 0.25 px of the circle at 1000x zoom", "[scene][curves]") {
  Pipeline p(shipped("square-hole"));
  p.step();
  const Scene scene = p.draw();
  const SceneCurve* hole = nullptr;
  for (const SceneCurve& c : scene.curves)
    if (std::holds_alternative<Arc>(c.curve)) hole = &c;
  REQUIRE(hole != nullptr);
  CHECK(hole->role == Role::Boundary);
  const Arc& arc = std::get<Arc>(hole->curve);
  const auto off_circle = [&](Vec2 w) { return std::abs(dist(w, arc.center) - arc_radius(arc)); };

  Camera cam = fit_camera(scene);
  const std::vector<Vec2> fit = flatten_for_camera(hole->curve, cam);
  CHECK(fit.size() - 1 <= 128);  // about 200 px radius: 64 pieces
  CHECK(deviation(fit, cam, off_circle).max_px <= 0.25);

  // Zoom into the middle of a chord of the fixed polyline drawn before (flatten(c, 32): 126
  // equal pieces for a full circle, a vertex at its start, so a chord's middle is pi/126 from
  // it): 30x shows the curvature over many pieces, 1000x and 1e6x a nearly straight arc.
  const std::vector<Vec2> old_world = flatten(hole->curve, 32);
  const double r = arc_radius(arc), theta = std::numbers::pi / double(old_world.size() - 1);
  const double start = std::atan2(arc.a.y - arc.center.y, arc.a.x - arc.center.x);
  const Vec2 on_arc = arc.center + r * Vec2{std::cos(start + theta), std::sin(start + theta)};
  for (auto [zoom, min_visible] : {std::pair{30.0, 8}, std::pair{1e3, 2}, std::pair{1e6, 1}}) {
    Camera deep = cam;
    deep.zoom_about(cam.to_pixel(on_arc), zoom);
    deep.center = on_arc;
    const std::vector<Vec2> px = flatten_for_camera(hole->curve, deep);
    const Deviation d = deviation(px, deep, off_circle);
    INFO("zoom " << zoom << ": " << px.size() - 1 << " pieces, " << d.visible << " visible, " << d.max_px << " px");
    CHECK(d.visible >= min_visible);
    CHECK(d.max_px <= 0.25);
    CHECK(px.size() - 1 <= 400);  // only what is seen is refined
    // The old polyline missed the middle of the view by its sagitta, r (1 - cos theta).
    double old_miss = 1e300;
    for (size_t i = 1; i < old_world.size(); ++i)
      old_miss = std::min(old_miss, point_segment_distance(on_arc, old_world[i - 1], old_world[i]));
    CHECK(old_miss * deep.pixels_per_unit > 0.9 * r * (1 - std::cos(theta)) * deep.pixels_per_unit);
    CHECK(old_miss * deep.pixels_per_unit > 1);  // a visible facet
  }
}

TEST_CASE("a B-spline leading edge stays within 0.25 px at 1000x zoom", "[scene][curves]") {
  Pipeline p(shipped("naca0012"));
  p.step();
  const Scene scene = p.draw();
  const SceneCurve* profile = nullptr;
  for (const SceneCurve& c : scene.curves)
    if (std::holds_alternative<BSpline>(c.curve)) profile = &c;
  REQUIRE(profile != nullptr);
  const auto off_curve = [&](Vec2 w) { return closest_point(profile->curve, w).distance; };
  Camera cam = fit_camera(scene);
  const std::vector<Vec2> fit = flatten_for_camera(profile->curve, cam);
  CHECK(fit.size() - 1 <= 2000);
  // The leading edge: the point of the profile with the smallest x.
  Vec2 lead = evaluate(profile->curve, 0);
  for (int k = 0; k <= 2000; ++k) {
    const Vec2 q = evaluate(profile->curve, k / 2000.0);
    if (q.x < lead.x) lead = q;
  }
  Camera deep = cam;
  deep.zoom_about(cam.to_pixel(lead), 1000);
  const std::vector<Vec2> px = flatten_for_camera(profile->curve, deep);
  const Deviation d = deviation(px, deep, off_curve);
  INFO(px.size() - 1 << " pieces, " << d.visible << " visible, " << d.max_px << " px");
  CHECK(d.visible >= 4);
  CHECK(d.max_px <= 0.25);
  CHECK(px.size() - 1 <= 3000);
}

TEST_CASE("a curve is a Scene item: text, bounds, filter and SVG", "[scene][curves]") {
  SceneBuilder b;
  b.curve(Segment{{0, 0}, {1, 0}}, Role::Boundary);
  b.curve(Arc{{2, 0}, {0, 2}, {0, 0}, true}, Role::Boundary);
  b.curve(make_clamped_bspline({{0, 0}, {1, 1}, {2, 0}}, 2), Role::ControlPolygon);
  const Scene s = std::move(b).build();
  CHECK(to_text(s) ==
        "title \"\"\n"
        "curve boundary segment 0 0 1 0\n"
        "curve boundary arc 2 0 0 2 0 0 ccw\n"
        "curve control_polygon bspline degree 2 open ctrl 3 0 0 1 1 2 0 knots 6 0 0 0 1 1 1\n");
  const BBox box = s.bounds();
  CHECK(box.lo.x == 0);
  CHECK(box.lo.y == 0);
  CHECK(box.hi.x == Approx(2));
  CHECK(box.hi.y == Approx(2));
  CHECK(filter_scene(s, {Role::Boundary}).curves.size() == 1);
  const Camera cam = Camera::fit(box, 400, 400);
  const std::string svg = scene_to_svg(s, cam, light_palette());
  CHECK(svg.find("<g class=\"boundary\"") != std::string::npos);
  // The quarter circle of radius ~180 px needs more than a handful of pieces.
  const size_t arc_path = svg.find("<path d=\"M", svg.find("<path d=\"M") + 1);
  REQUIRE(arc_path != std::string::npos);
  const std::string arc_d = svg.substr(arc_path, svg.find('"', arc_path + 9) - arc_path);
  CHECK(std::count(arc_d.begin(), arc_d.end(), 'L') >= 16);
}
