// Airfoil placement and density sources given relative to a body (issue 16): a file's
// coordinates kept or normalised to unit chord, the leading and trailing edges found, and the
// point, line, box and wake sources of a `relative_to` term following the body's chord, angle and
// leading edge, so that a trailing-edge refinement stays at the trailing edge of a rotated airfoil.
#include "io/airfoil.hpp"
#include "io/domain_json.hpp"
#include "io/input_error.hpp"
#include "mesh/quality.hpp"
#include "sizing/wall_spacing.hpp"
#include "stages/assemble.hpp"
#include "stages/pipeline.hpp"
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

using namespace hymesh;
using nlohmann::json;

static const std::string kSrc = HYMESH_SOURCE_DIR;

namespace {

// A NACA0012 hole at `angle` degrees with its LE at (2, 1) and chord 2, in a square far field,
// and one density term (plus a coarse constant).
json rotated_airfoil_domain(double angle, const json& term) {
  json doc = {
      {"loops",
       {{{"name", "farfield"},
         {"kind", "outer"},
         {"curves", {{{"type", "circle"}, {"center", {3, 1}}, {"radius", 10}}}}},
        {{"name", "wing"},
         {"kind", "hole"},
         {"airfoil", {{"naca", "0012"}, {"chord", 2}, {"angle", angle}, {"leading_edge", {2, 1}}}}}}},
      {"density", {{"type", "min"}, {"terms", {{{"type", "constant"}, {"h", 1.0}}, term}}}}};
  return doc;
}

Vec2 te_world(double angle_deg) {  // where the trailing edge of rotated_airfoil_domain lands
  const double a = angle_deg * std::numbers::pi / 180;
  return Vec2{2 + 2 * std::cos(a), 1 - 2 * std::sin(a)};
}

}  // namespace

TEST_CASE("leading and trailing edges of a profile; normalising a file to unit chord", "[airfoil][placement]") {
  AirfoilPoints sharp = naca4("0012", 40);
  CHECK(airfoil_trailing_edge(sharp) == Vec2{1, 0});
  CHECK(airfoil_leading_edge(sharp) == Vec2{0, 0});
  AirfoilPoints blunt = naca4("0012", 40, false);
  CHECK(airfoil_trailing_edge(blunt).x == Approx(1));
  CHECK(airfoil_trailing_edge(blunt).y == Approx(0).margin(1e-15));

  // The same profile moved, turned and scaled as a file might store it comes back to unit chord.
  AirfoilPoints moved = sharp;
  place_airfoil(moved, AirfoilPlacement{3.5, 20, Vec2{1.25, -0.5}});
  normalise_airfoil(moved);
  REQUIRE(moved.points.size() == sharp.points.size());
  for (size_t i = 0; i < sharp.points.size(); ++i) {
    CHECK(moved.points[i].x == Approx(sharp.points[i].x).margin(1e-12));
    CHECK(moved.points[i].y == Approx(sharp.points[i].y).margin(1e-12));
  }
}

TEST_CASE("an airfoil file keeps its coordinates unless normalise asks for unit chord", "[airfoil][placement]") {
  // tests/data/flap_positioned.dat: a NACA0012 of chord 0.3 stored behind a main element, at its
  // LE (1.05, -0.06) and turned 20 degrees nose down: a flap file as a designer saves it.
  auto load = [](bool normalise) {
    json doc = {{"loops",
                 {{{"name", "farfield"}, {"kind", "outer"}, {"curves", {{{"type", "circle"}, {"center", {1, 0}}, {"radius", 5}}}}},
                  {{"name", "flap"}, {"kind", "hole"}, {"airfoil", {{"file", "flap_positioned.dat"}}}}}},
                {"density", {{"h", 0.5}}}};
    if (normalise) doc["loops"][1]["airfoil"]["normalise"] = true;
    return parse_domain(doc, "flap.json", kSrc + "/tests/data");
  };
  const Domain kept = load(false);
  REQUIRE(kept.loops[1].airfoil);
  CHECK_FALSE(kept.loops[1].airfoil->normalised);
  CHECK(kept.loops[1].airfoil->leading_edge.x == Approx(1.05).margin(1e-6));
  CHECK(kept.loops[1].airfoil->leading_edge.y == Approx(-0.06).margin(1e-6));
  const Domain unit = load(true);
  CHECK(unit.loops[1].airfoil->normalised);
  CHECK(unit.loops[1].airfoil->leading_edge.x == Approx(0).margin(1e-12));
  CHECK(unit.loops[1].airfoil->trailing_edge.x == Approx(1).margin(1e-9));
  CHECK(unit.loops[1].airfoil->trailing_edge.y == Approx(0).margin(1e-9));

  json naca = rotated_airfoil_domain(0, {{"type", "constant"}, {"h", 0.5}});
  naca["loops"][1]["airfoil"]["normalise"] = true;
  CHECK_THROWS_WITH(parse_domain(naca, "d.json", "."), Catch::Contains("loops[1].airfoil.normalise: applies to a 'file' only"));
}

TEST_CASE("a trailing-edge source given relative to a body follows its angle and position", "[density][placement]") {
  const json term = {{"type", "distance"}, {"h0", 0.01}, {"growth", 0.2}, {"relative_to", "wing"}, {"points", {"te"}}};
  for (double angle : {0.0, 10.0, -35.0}) {
    INFO("angle " << angle);
    const Domain d = parse_domain(rotated_airfoil_domain(angle, term), "d.json", ".");
    const Vec2 te = te_world(angle);
    CHECK(d.density(te) == Approx(0.01));
    // The world point the unrotated TE would be at is 2*(1-cos) away: h grows there.
    if (angle != 0) CHECK(d.density(Vec2{4, 1}) > 0.01 + 0.2 * 0.9 * dist(te, Vec2{4, 1}));
    REQUIRE(d.loops[1].airfoil);
    CHECK(d.loops[1].airfoil->trailing_edge.x == Approx(te.x));
    CHECK(d.loops[1].airfoil->trailing_edge.y == Approx(te.y));
  }
  // Given in world coordinates (no relative_to), the same numbers are the point (1, 0).
  json world = term;
  world.erase("relative_to");
  world["points"] = {{1, 0}};
  CHECK(parse_domain(rotated_airfoil_domain(10, world), "d.json", ".").density(Vec2{1, 0}) == Approx(0.01));
}

TEST_CASE("line, box and wake sources, in the world and relative to a body", "[density][placement]") {
  SECTION("a line source is a segment") {
    const json term = {{"type", "distance"}, {"h0", 0.05}, {"growth", 1}, {"lines", {{{0, -3}, {0, 3}}}}};
    const Domain d = parse_domain(rotated_airfoil_domain(0, term), "d.json", ".");
    CHECK(d.density(Vec2{0, 2}) == Approx(0.05));
    CHECK(d.density(Vec2{0.5, 2}) == Approx(0.55));
    CHECK(d.density(Vec2{0, 4}) == Approx(1.0));  // 1 past the end: the constant 1 wins
  }
  SECTION("a box source: h0 inside, growing with the distance to its nearest side") {
    const json term = {{"type", "distance"}, {"h0", 0.05}, {"growth", 1}, {"boxes", {{{-1, -1}, {1, 0.5}}}}};
    const Domain d = parse_domain(rotated_airfoil_domain(0, term), "d.json", ".");
    CHECK(d.density(Vec2{0.2, 0.1}) == Approx(0.05));
    CHECK(d.density(Vec2{1.25, 0}) == Approx(0.3));
    CHECK(d.density(Vec2{1.3, 0.9}) == Approx(0.05 + 0.5));  // (0.3, 0.4) from the corner
  }
  SECTION("a box relative to a rotated body turns and scales with it") {
    // The box [0.9, 1.1] x [-0.05, 0.05] round the TE in chords: 0.4 x 0.2 in the world.
    const json term = {{"type", "distance"}, {"h0", 0.02}, {"growth", 1}, {"relative_to", "wing"},
                       {"boxes", {{{0.9, -0.05}, {1.1, 0.05}}}}};
    const double angle = 30;
    const Domain d = parse_domain(rotated_airfoil_domain(angle, term), "d.json", ".");
    const double a = angle * std::numbers::pi / 180;
    const Vec2 along{std::cos(a), -std::sin(a)}, across{std::sin(a), std::cos(a)};
    const Vec2 te = te_world(angle);
    CHECK(d.density(te + 0.19 * along + 0.09 * across) == Approx(0.02));     // inside
    CHECK(d.density(te + 0.2 * along + 0.3 * across) == Approx(0.02 + 0.2));  // 0.2 beside its long side
  }
  SECTION("a wake runs from the trailing edge along the free stream or the chord") {
    json term = {{"type", "distance"}, {"h0", 0.02}, {"growth", 1}, {"relative_to", "wing"}, {"wake", {{"length", 1.5}}}};
    const double angle = 10;
    const Vec2 te = te_world(angle);
    const Domain fs = parse_domain(rotated_airfoil_domain(angle, term), "d.json", ".");
    CHECK(fs.density(te + Vec2{3, 0}) == Approx(0.02));     // 1.5 chords of 2 downstream
    CHECK(fs.density(te + Vec2{3.5, 0}) == Approx(0.52));
    term["wake"]["direction"] = "chord";
    const Domain ch = parse_domain(rotated_airfoil_domain(angle, term), "d.json", ".");
    const double a = angle * std::numbers::pi / 180;
    CHECK(ch.density(te + 3.0 * Vec2{std::cos(a), -std::sin(a)}) == Approx(0.02).margin(1e-12));
  }
}

TEST_CASE("body-relative sources: each misuse gives a one-line error naming its place", "[density][placement]") {
  auto error_of = [](const json& term) {
    try {
      parse_domain(rotated_airfoil_domain(0, term), "d.json", ".");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const json base = {{"type", "distance"}, {"h0", 0.02}, {"growth", 1}};
  json t = base;
  t["points"] = {"te"};
  CHECK_THAT(error_of(t), Catch::Contains("density.terms[1].points[0]: 'te' names an edge of a body: give 'relative_to'"));
  t["relative_to"] = "farfield";
  CHECK_THAT(error_of(t), Catch::Contains("density.terms[1].relative_to: loop 'farfield' is not an airfoil"));
  t["relative_to"] = "nowhere";
  CHECK_THAT(error_of(t), Catch::Contains("density.terms[1].relative_to: no loop named 'nowhere'"));
  t = base;
  t["wake"] = {{"length", 2}};
  CHECK_THAT(error_of(t), Catch::Contains("density.terms[1].wake: a wake starts at a body's trailing edge"));
  t["relative_to"] = "wing";
  t["wake"] = {{"length", -1}};
  CHECK_THAT(error_of(t), Catch::Contains("density.terms[1].wake.length: must be positive"));
  t["wake"] = {{"length", 1}, {"direction", "up"}};
  CHECK_THAT(error_of(t), Catch::Contains("density.terms[1].wake.direction: expected freestream or chord"));
  t = base;
  t["boxes"] = {{{1, 1}, {0, 2}}};
  CHECK_THAT(error_of(t), Catch::Contains("density.terms[1].boxes[0]: expected [[xmin, ymin], [xmax, ymax]] with xmin < xmax"));
  t = base;
  t["relative_to"] = "wing";
  t["points"] = {"mid"};
  CHECK_THAT(error_of(t), Catch::Contains("density.terms[1].points[0]: unknown point 'mid'"));
}

TEST_CASE("a rotated airfoil meshed with body-relative sources keeps 30 degrees and is finest at its own edges",
          "[density][placement][mesh]") {
  // tests/data/rotated-wing-sources.json: NACA0012 at 12 degrees, LE at (0.25, 0.1), with LE/TE
  // points, an LE box and a wake given relative_to the wing.
  auto d = std::make_shared<Domain>(read_domain_file(kSrc + "/tests/data/rotated-wing-sources.json"));
  Pipeline p(d);
  p.run_to_end();
  REQUIRE_FALSE(p.failed());
  const HybridMesh m = assemble_mesh(p.state());
  double min_angle = 180;
  std::size_t smallest = 0;
  double smallest_area = 1e300;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& v = m.triangles[t];
    const Vec2 a = m.nodes[size_t(v[0])], b = m.nodes[size_t(v[1])], c = m.nodes[size_t(v[2])];
    min_angle = std::min(min_angle, triangle_quality(a, b, c).min_angle_deg);
    const double area = 0.5 * std::abs(cross(b - a, c - a));
    if (area < smallest_area) smallest_area = area, smallest = t;
  }
  CHECK(min_angle >= 30.0);
  // The smallest triangle sits at the rotated body's leading or trailing edge, not at (1, 0).
  const auto& v = m.triangles[smallest];
  const Vec2 centroid = (m.nodes[size_t(v[0])] + m.nodes[size_t(v[1])] + m.nodes[size_t(v[2])]) / 3.0;
  const Vec2 le = d->loops[1].airfoil->leading_edge, te = d->loops[1].airfoil->trailing_edge;
  CHECK(std::min(dist(centroid, le), dist(centroid, te)) < 0.02);
  CHECK(dist(centroid, Vec2{1, 0}) > 0.2);
}

TEST_CASE("first-cell height from a target y+: the flat-plate estimate, in the CLI and in a ring", "[wall-spacing]") {
  // Re 1e6, y+ 1, unit chord: Cf = 0.026 / 1e6^(1/7) = 0.0036127, y = 1 / (1e6 sqrt(Cf / 2)).
  const WallSpacing w = wall_spacing(1, 1e6, 1);
  CHECK(w.skin_friction == Approx(0.0036127).epsilon(1e-4));
  CHECK(w.first_height == Approx(2.35288e-5).epsilon(1e-5));
  CHECK(wall_spacing(30, 1e6, 2).first_height == Approx(60 * w.first_height));  // linear in y+ and chord
  CHECK_THROWS_WITH(wall_spacing(1, 5000, 1), Catch::Contains("at least 1e4"));
  CHECK_THROWS_WITH(wall_spacing(0, 1e6, 1), Catch::Contains("y+ must be positive"));

  // In a ring: the chord defaults to the inner airfoil's (2 here), and what it gives is the ring's
  // first_height.
  json doc = rotated_airfoil_domain(5, {{"type", "distance"}, {"h0", 0.01}, {"growth", 0.2}, {"loops", {"wing"}}});
  doc["zones"] = {{{"inner", "wing"}, {"offset", 0.05}, {"layers", 6}, {"distribution", "geometric"},
                   {"first_height", {{"yplus", 1}, {"reynolds", 1e6}}}}};
  const Domain d = parse_domain(doc, "d.json", ".");
  CHECK(d.zones[0].first_height == Approx(wall_spacing(1, 1e6, 2).first_height));
  doc["zones"][0]["first_height"]["reynolds"] = 10;
  CHECK_THROWS_WITH(parse_domain(doc, "d.json", "."), Catch::Contains("zones[0].first_height: the Reynolds number must be at least 1e4"));
  doc["zones"][0]["first_height"] = {{"yplus", 1}, {"reynold", 1e6}};
  CHECK_THROWS_WITH(parse_domain(doc, "d.json", "."), Catch::Contains("zones[0].first_height.reynold: unknown key"));
}
