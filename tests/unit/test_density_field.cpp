// The density layer (sizing/density_field.hpp, scene/field.hpp): the field covers the domain and
// nothing else (not the outside of a non-convex outer loop, not a hole), its values are h at its
// vertices, the scale turns logarithmic past a factor of 10, the ticks are round values inside the
// range, to_text summarises it in one stable line, the layer filter drops it, and a lesson beat
// asks for it with "density": true.
#include "domain/domain.hpp"
#include "io/domain_json.hpp"
#include "io/input_error.hpp"
#include "io/lesson.hpp"
#include "io/scene_filter.hpp"
#include "scene/field.hpp"
#include "sizing/density_field.hpp"
#include <catch2/catch.hpp>

using namespace hymesh;

namespace {

Domain test_domain(const std::string& name) {
  return read_domain_file(std::string(HYMESH_SOURCE_DIR) + "/" + name);
}

// The triangles of f that contain p (closed), counted.
int covering(const SceneField& f, Vec2 p) {
  int n = 0;
  for (const auto& t : f.triangles) {
    const Vec2 a = f.points[t[0]], b = f.points[t[1]], c = f.points[t[2]];
    const double d1 = cross(b - a, p - a), d2 = cross(c - b, p - b), d3 = cross(a - c, p - c);
    const bool neg = d1 < 0 || d2 < 0 || d3 < 0, pos = d1 > 0 || d2 > 0 || d3 > 0;
    if (!(neg && pos)) ++n;
  }
  return n;
}

double field_area(const SceneField& f) {
  double a = 0;
  for (const auto& t : f.triangles) a += 0.5 * cross(f.points[t[1]] - f.points[t[0]], f.points[t[2]] - f.points[t[0]]);
  return a;
}

}  // namespace

TEST_CASE("density field: the domain is covered, the outside and the hole are not", "[density_field]") {
  const Domain d = test_domain("tests/data/density-source.json");
  const SceneField f = density_field(d);
  REQUIRE(!f.triangles.empty());
  REQUIRE(f.values.size() == f.points.size());
  // Every triangle counter-clockwise and the total the domain's area (the hole's circle flattened).
  for (const auto& t : f.triangles) CHECK(cross(f.points[t[1]] - f.points[t[0]], f.points[t[2]] - f.points[t[0]]) > 0);
  CHECK(field_area(f) == Approx(domain_area(d)).epsilon(1e-3));
  // Not coloured: the L's missing quarter, just outside the re-entrant corner, the hole (centre and
  // just inside its circle), beyond the outer loop.
  for (Vec2 p : {Vec2{3, 3}, Vec2{2.01, 2.01}, Vec2{2.5, 2.001}, Vec2{1, 1}, Vec2{1.49, 1}, Vec2{1, 0.52},
                 Vec2{-0.01, 2}, Vec2{4.01, 1}, Vec2{3.99, 2.01}}) {
    INFO(p.x << ", " << p.y);
    CHECK(covering(f, p) == 0);
  }
  // Coloured: inside, also right next to the boundary.
  for (Vec2 p : {Vec2{0.5, 3}, Vec2{3, 1}, Vec2{1.99, 1.99}, Vec2{1.51, 1}, Vec2{0.01, 0.01}, Vec2{1.9, 3.9}}) {
    INFO(p.x << ", " << p.y);
    CHECK(covering(f, p) >= 1);
  }
  // The values are h at the vertices; the range and the scale follow.
  for (std::size_t k = 0; k < f.points.size(); k += 97) CHECK(f.values[k] == d.density(f.points[k]));
  CHECK(f.lo == Approx(0.01));
  CHECK(f.hi == Approx(0.5));
  CHECK(f.log_scale);
  CHECK(f.title == "h(x, y)");
  // Finer where h is small: more vertices within 0.1 of the source than within 0.1 of (3.5, 0.5).
  int near_source = 0, far = 0;
  for (Vec2 p : f.points) {
    near_source += dist(p, {2, 2}) < 0.1;
    far += dist(p, {3.5, 0.5}) < 0.1;
  }
  CHECK(near_source > 4 * far);
  // Deterministic.
  Scene once, again;
  once.fields = {f};
  again.fields = {density_field(d)};
  CHECK(to_text(once) == to_text(again));
}

TEST_CASE("density field: holes of a profile are not coloured (naca0012)", "[density_field]") {
  const Domain d = test_domain("lessons/domains/naca0012.json");
  const SceneField f = density_field(d);
  // Inside the profile (thickness 12 % at 30 % chord) and just outside it.
  CHECK(covering(f, {0.3, 0.0}) == 0);
  CHECK(covering(f, {0.05, 0.0}) == 0);
  CHECK(covering(f, {0.3, 0.07}) >= 1);
  CHECK(covering(f, {-0.002, 0.0}) >= 1);
  CHECK(covering(f, {11, 0}) == 0);  // beyond the far field (radius 10 about (0.5, 0))
  CHECK(field_area(f) == Approx(domain_area(d)).epsilon(1e-3));
  CHECK(f.log_scale);
}

TEST_CASE("field scale, colour map and ticks", "[density_field]") {
  SceneField f;
  f.lo = 0.01, f.hi = 0.5, f.log_scale = wants_log_scale(f.lo, f.hi);
  CHECK(f.log_scale);
  CHECK(field_parameter(f, 0.01) == 0);
  CHECK(field_parameter(f, 0.5) == 1);
  CHECK(field_parameter(f, std::sqrt(0.01 * 0.5)) == Approx(0.5));
  CHECK(field_ticks(f) == std::vector<double>{0.01, 0.02, 0.05, 0.1, 0.2, 0.5});
  f.lo = 0.003, f.hi = 2;  // under three decades: 1, 2 and 5 times the powers of ten
  CHECK(field_ticks(f) == std::vector<double>{0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2});
  f.lo = 0.001, f.hi = 2;  // three decades or more: powers of ten only
  CHECK(field_ticks(f) == std::vector<double>{0.001, 0.01, 0.1, 1});
  f.lo = 0.12, f.hi = 0.4, f.log_scale = wants_log_scale(f.lo, f.hi);
  CHECK(!f.log_scale);
  CHECK(field_parameter(f, 0.26) == Approx(0.5));
  const std::vector<double> linear = field_ticks(f);
  REQUIRE(linear.size() >= 3);
  CHECK(linear.front() == Approx(0.15));
  CHECK(linear.back() == Approx(0.4));
  CHECK(tick_text(0.003) == "0.003");
  CHECK(tick_text(0.25) == "0.25");
  CHECK(tick_text(20) == "20");
  const Rgba lo = colour_map_colour("viridis", 0), hi = colour_map_colour("viridis", 1);
  CHECK(lo.r == Approx(68 / 255.0));
  CHECK(hi.g == Approx(231 / 255.0));
  // Monotone in lightness (a perceptual map read in order): green grows along viridis.
  for (int k = 1; k <= 16; ++k) CHECK(colour_map_colour("viridis", k / 16.0).g > colour_map_colour("viridis", (k - 1) / 16.0).g);
  CHECK_THROWS_AS(colour_map_colour("jet", 0.5), std::invalid_argument);
  // Over a field, element fills are transparent.
  const Palette p = palette_over_field(light_palette());
  CHECK(p.style(Role::Triangle).fill.a == 0);
  CHECK(p.style(Role::Quad).fill.a == 0);
  CHECK(p.style(Role::Triangle).stroke.a == light_palette().style(Role::Triangle).stroke.a);
}

TEST_CASE("field in to_text, bounds and the layer filter", "[density_field]") {
  SceneField f;
  f.points = {{0, 0}, {1, 0}, {0, 2}};
  f.values = {0.1, 0.2, 0.30000000000000004};
  f.triangles = {{0, 1, 2}};
  f.lo = 0.1, f.hi = 0.30000000000000004;
  f.title = "h(x, y)";
  Scene s;
  s.fields.push_back(f);
  const std::string text = to_text(s);
  CHECK(text.find("field density \"h(x, y)\" viridis linear range 0.1 0.3 box 0 0 1 2 points 3 triangles 1 min 0.1 "
                  "max 0.3 checksum ") != std::string::npos);
  CHECK(!s.empty());
  CHECK(s.bounds().hi.y == 2);
  // A value change shows in the checksum though not in min/max at 9 digits.
  Scene t = s;
  t.fields[0].values[1] = 0.2000001;
  CHECK(to_text(t) != text);
  CHECK(filter_scene(s, {Role::Density}).fields.empty());
  CHECK(filter_scene(s, {Role::Triangle}).fields.size() == 1);
  CHECK(role_from_name("density") == Role::Density);
}

TEST_CASE("lesson beat: \"density\": true draws the field", "[density_field][lesson]") {
  const std::string base = std::string(HYMESH_SOURCE_DIR) + "/lessons";
  nlohmann::json doc = {{"title", "t"},
                        {"domain", "domains/square-hole.json"},
                        {"beats", {{{"title", "b"}, {"at", {{"stage", "sample"}, {"end", true}}}, {"density", true}},
                                   {{"title", "c"}, {"at", {{"stage", "sample"}, {"end", true}}}}}}};
  const Lesson lesson = parse_lesson(doc, "t.json", base);
  CHECK(lesson.beats[0].density);
  CHECK(!lesson.beats[1].density);
  Pipeline p(lesson.domain, PipelineOptions{false});
  p.run_to_stage_end("sample");
  CHECK(beat_scene(p, lesson.beats[0]).fields.size() == 1);
  CHECK(beat_scene(p, lesson.beats[1]).fields.empty());
  doc["beats"][0]["density"] = "yes";
  CHECK_THROWS_WITH(parse_lesson(doc, "t.json", base), Catch::Contains("beats[0].density"));
}
