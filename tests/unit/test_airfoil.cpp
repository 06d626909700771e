// Tests for the airfoil loop sources (io/airfoil.hpp): the NACA 4-digit formulas (thickness,
// camber, trailing edge closure, spacing), the Selig and Lednicer readers (order, orientation,
// duplicate trailing edge), placement in the world, and the InputError messages for broken files.
#include "geometry/polygon.hpp"
#include "io/airfoil.hpp"
#include "io/input_error.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

using namespace hymesh;

namespace {

std::string data_path(const std::string& name) { return std::string(HYMESH_SOURCE_DIR) + "/tests/data/" + name; }

std::size_t leading_edge_index(const std::vector<Vec2>& loop) {
  return static_cast<std::size_t>(
      std::min_element(loop.begin(), loop.end(), [](Vec2 a, Vec2 b) { return a.x < b.x; }) - loop.begin());
}

// The message of the InputError thrown by reading `file`, or "" when nothing is thrown.
std::string error_of_file(const std::string& file) {
  try {
    read_airfoil_file(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string error_of_text(const std::string& text) {
  try {
    parse_airfoil(text, "mem.dat");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A plausible coarse Selig profile used to build broken variants in memory.
const char* const kSeligSmall =
    "SMALL\n"
    "1.0 0.0\n"
    "0.7 0.05\n"
    "0.3 0.07\n"
    "0.0 0.0\n"
    "0.3 -0.04\n"
    "0.7 -0.02\n"
    "1.0 0.0\n";

}  // namespace

TEST_CASE("naca4 0012: thickness 12% at 30% chord, symmetric, closed trailing edge", "[airfoil]") {
  const int n = 201;
  AirfoilPoints a = naca4("0012", n, true, false);
  REQUIRE(a.name == "NACA 0012");
  REQUIRE_FALSE(a.blunt_trailing_edge);
  REQUIRE(a.points.size() == static_cast<std::size_t>(2 * n - 2));
  CHECK(a.points.front() == Vec2{1.0, 0.0});
  // Upper station i is points[n-1-i], lower station i (i >= 1) is points[n-1+i].
  double max_thickness = 0.0, x_at_max = -1.0;
  for (int i = 1; i < n - 1; ++i) {
    Vec2 up = a.points[n - 1 - i], lo = a.points[n - 1 + i];
    CHECK(up.x == Approx(lo.x).margin(1e-15));
    CHECK(up.y == Approx(-lo.y).margin(1e-15));
    CHECK(up.y > 0.0);
    if (up.y - lo.y > max_thickness) { max_thickness = up.y - lo.y; x_at_max = up.x; }
  }
  CHECK(max_thickness == Approx(0.12).epsilon(0.01));
  CHECK(x_at_max == Approx(0.30).margin(0.01));
  CHECK(a.points[n - 1] == Vec2{0.0, 0.0});
  CHECK(polygon_signed_area(a.points) > 0.0);  // counter-clockwise
}

TEST_CASE("naca4 open trailing edge is blunt with the -0.1015 coefficient", "[airfoil]") {
  const int n = 30;
  AirfoilPoints a = naca4("0012", n, false, true);
  REQUIRE(a.blunt_trailing_edge);
  REQUIRE(a.points.size() == static_cast<std::size_t>(2 * n - 1));
  // y_t(1) = 5 t (0.2969 - 0.1260 - 0.3516 + 0.2843 - 0.1015) = 0.6 * 0.0021.
  CHECK(a.points.front().x == Approx(1.0));
  CHECK(a.points.front().y == Approx(0.6 * 0.0021).epsilon(1e-9));
  CHECK(a.points.back().y == Approx(-0.6 * 0.0021).epsilon(1e-9));
  CHECK(polygon_signed_area(a.points) > 0.0);
}

TEST_CASE("naca4 2412: 2% camber at 40% chord", "[airfoil]") {
  const int n = 101;  // uniform stations hit x = 0.4 exactly
  AirfoilPoints a = naca4("2412", n, true, false);
  double max_camber = 0.0, x_at_max = -1.0;
  for (int i = 1; i < n - 1; ++i) {
    Vec2 mid = 0.5 * (a.points[n - 1 - i] + a.points[n - 1 + i]);
    if (mid.y > max_camber) { max_camber = mid.y; x_at_max = mid.x; }
  }
  CHECK(max_camber == Approx(0.02).epsilon(0.01));
  CHECK(x_at_max == Approx(0.4).margin(0.011));
  // The upper surface is thicker above the mean line than the symmetric section's.
  AirfoilPoints sym = naca4("0012", n, true, false);
  CHECK(a.points[n - 1 - 40].y > sym.points[n - 1 - 40].y);
  CHECK(polygon_signed_area(a.points) > 0.0);
}

TEST_CASE("naca4 cosine spacing clusters points at the leading edge", "[airfoil]") {
  const int n = 40;
  AirfoilPoints cosine = naca4("0012", n, true, true);
  AirfoilPoints uniform = naca4("0012", n, true, false);
  const std::size_t le = static_cast<std::size_t>(n - 1);
  REQUIRE(leading_edge_index(cosine.points) == le);
  double first_gap_cosine = dist(cosine.points[le], cosine.points[le - 1]);
  double first_gap_uniform = dist(uniform.points[le], uniform.points[le - 1]);
  double mid_gap_cosine = dist(cosine.points[le / 2], cosine.points[le / 2 + 1]);
  CHECK(first_gap_cosine < 0.5 * first_gap_uniform);
  CHECK(first_gap_cosine < 0.25 * mid_gap_cosine);
}

TEST_CASE("naca4 rejects malformed designations", "[airfoil]") {
  CHECK_THROWS_AS(naca4("012", 10), std::invalid_argument);
  CHECK_THROWS_AS(naca4("00a2", 10), std::invalid_argument);
  CHECK_THROWS_AS(naca4("0000", 10), std::invalid_argument);
  CHECK_THROWS_AS(naca4("2012", 10), std::invalid_argument);
  CHECK_THROWS_AS(naca4("0012", 2), std::invalid_argument);
}

TEST_CASE("place_airfoil scales, pitches nose up and moves the leading edge", "[airfoil]") {
  AirfoilPoints a = naca4("0012", 20);
  const std::vector<Vec2> unit = a.points;
  place_airfoil(a, 2.0, 10.0, Vec2{5.0, -1.0});
  const double angle = 10.0 * std::acos(-1.0) / 180.0;
  // Leading edge at the requested place, trailing edge one chord away and below it.
  CHECK(a.points[19].x == Approx(5.0));
  CHECK(a.points[19].y == Approx(-1.0));
  CHECK(a.points[0].x == Approx(5.0 + 2.0 * std::cos(angle)));
  CHECK(a.points[0].y == Approx(-1.0 - 2.0 * std::sin(angle)));
  for (std::size_t i = 0; i < unit.size(); ++i)
    CHECK(dist(a.points[i], a.points[19]) == Approx(2.0 * norm(unit[i])).margin(1e-12));
  CHECK(polygon_signed_area(a.points) == Approx(4.0 * polygon_signed_area(unit)));
  CHECK_THROWS_AS(place_airfoil(a, 0.0, 0.0, Vec2{0, 0}), std::invalid_argument);
}

TEST_CASE("e211.dat (Selig, no name line) reads as a counter-clockwise loop from the TE", "[airfoil]") {
  AirfoilPoints a = read_airfoil_file(data_path("e211.dat"));
  CHECK(a.name == "e211");
  REQUIRE(a.points.size() == 60);  // 61 lines, the closing trailing edge point dropped
  CHECK_FALSE(a.blunt_trailing_edge);
  CHECK(a.points.front() == Vec2{1.0, 0.0});
  CHECK(a.points.back() == Vec2{0.99646, 0.00044});
  const std::size_t le = leading_edge_index(a.points);
  CHECK(norm(a.points[le]) < 5e-3);
  CHECK(polygon_signed_area(a.points) > 0.0);
  // Upper surface first: the points before the leading edge lie above those after it.
  double max_y = -1.0, min_y = 1.0;
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    if (i < le) CHECK(a.points[i].y >= 0.0);
    max_y = std::max(max_y, a.points[i].y);
    min_y = std::min(min_y, a.points[i].y);
  }
  CHECK(max_y - min_y > 0.08);
  CHECK(max_y - min_y < 0.14);
}

TEST_CASE("Lednicer sample converts to Selig order and matches naca4 0012", "[airfoil]") {
  AirfoilPoints file = read_airfoil_file(data_path("lednicer_sample.dat"));
  AirfoilPoints formula = naca4("0012", 20, true, true);
  CHECK(file.name.rfind("NACA 0012", 0) == 0);
  CHECK_FALSE(file.blunt_trailing_edge);
  REQUIRE(file.points.size() == formula.points.size());
  for (std::size_t i = 0; i < file.points.size(); ++i) {
    CHECK(file.points[i].x == Approx(formula.points[i].x).margin(1e-6));
    CHECK(file.points[i].y == Approx(formula.points[i].y).margin(1e-6));
  }
  CHECK(polygon_signed_area(file.points) > 0.0);
}

TEST_CASE("a file written lower surface first is reversed to Selig order", "[airfoil]") {
  AirfoilPoints forward = parse_airfoil(kSeligSmall, "small.dat");
  AirfoilPoints backward = parse_airfoil(
      "1.0 0.0\n0.7 -0.02\n0.3 -0.04\n0.0 0.0\n0.3 0.07\n0.7 0.05\n1.0 0.0\n", "backward.dat");
  CHECK(forward.name == "SMALL");
  CHECK(backward.name == "backward");
  CHECK(backward.points == forward.points);
  // Blunt: first is the upper trailing edge point, last the lower one, whatever the file order.
  AirfoilPoints blunt = parse_airfoil(
      "1.0 -0.002\n0.7 -0.02\n0.3 -0.04\n0.0 0.0\n0.3 0.07\n0.7 0.05\n1.0 0.002\n", "blunt.dat");
  CHECK(blunt.blunt_trailing_edge);
  REQUIRE(blunt.points.size() == 7);
  CHECK(blunt.points.front() == Vec2{1.0, 0.002});
  CHECK(blunt.points.back() == Vec2{1.0, -0.002});
  CHECK(polygon_signed_area(blunt.points) > 0.0);
}

TEST_CASE("parsing is deterministic and tolerant of commas, tabs and CRLF", "[airfoil]") {
  AirfoilPoints plain = parse_airfoil(kSeligSmall, "a.dat");
  AirfoilPoints messy = parse_airfoil(
      "  SMALL\r\n\r\n1.0,0.0\r\n0.7\t0.05\r\n+0.3 0.07\r\n0.0 0.0\r\n0.3 -4e-2\r\n0.7 -0.02\r\n1.0 0.0\r\n\r\n",
      "a.dat");
  CHECK(messy.name == "SMALL");
  CHECK(messy.points == plain.points);
  // A name that from_chars alone would take for a number.
  std::string text = kSeligSmall;
  text.replace(0, 5, "NAN-1 AIRFOIL");
  AirfoilPoints nan_named = parse_airfoil(text, "a.dat");
  CHECK(nan_named.name == "NAN-1 AIRFOIL");
  CHECK(nan_named.points == plain.points);
}

TEST_CASE("broken airfoil files give one-line InputErrors with file and line", "[airfoil]") {
  struct Case { const char* file; const char* fragments[2]; };
  const Case cases[] = {
      {"bad/airfoil_text.dat", {":4: ", "non-numeric text 'O.05457'"}},
      {"bad/airfoil_single_point.dat", {":2: ", "only 1 point"}},
      {"bad/airfoil_crossed.dat", {":11: ", "crosses itself"}},
      {"bad/airfoil_nan.dat", {":6: ", "not a finite number"}},
      {"bad/airfoil_empty.dat", {":1: ", "empty file"}},
      {"bad/airfoil_one_number.dat", {":5: ", "found only one"}},
      {"bad/airfoil_duplicate.dat", {":7: ", "repeats the previous point (line 6)"}},
  };
  for (const Case& c : cases) {
    INFO(c.file);
    const std::string path = data_path(c.file);
    const std::string message = error_of_file(path);
    REQUIRE_FALSE(message.empty());
    CHECK(message.rfind(path + ":", 0) == 0);
    CHECK(message.find('\n') == std::string::npos);
    for (const char* fragment : c.fragments) CHECK(message.find(fragment) != std::string::npos);
  }
  CHECK(error_of_file(data_path("bad/airfoil_crossed.dat")).find("lines 4-5") != std::string::npos);
  CHECK(error_of_file(data_path("bad/no_such_airfoil.dat")).find("cannot open") != std::string::npos);
}

TEST_CASE("in-memory errors: counts, too few points, folds, inf", "[airfoil]") {
  CHECK(error_of_text("NAME ONLY\n\n").find("mem.dat:1: no coordinates") == 0);
  CHECK(error_of_text("1 0\n0.5 0.1\n0 0\n0.5 -0.1\n1 0\n").find("mem.dat:4: only 4 points") == 0);
  CHECK(error_of_text("1 0\n0.5 0.1\n0 0\n0.5 -0.1\n0.7 inf\n1 0\n").find("mem.dat:5: coordinate 'inf'") == 0);
  CHECK(error_of_text("1 0 0\n0.5 0.1\n0 0\n").find("mem.dat:1: expected two numbers (x y), found 3") == 0);
  CHECK(error_of_text("X\n2. 2.5\n0 0\n1 0\n0 0\n1 0\n").find("mem.dat:2: Lednicer counts line must hold") == 0);
  CHECK(error_of_text("X\n3. 3.\n\n0 0\n0.5 0.1\n1 0\n\n0 0\n0.5 -0.1\n")
            .find("mem.dat:2: Lednicer counts line announces 3 upper + 3 lower points, but 5 follow") == 0);
  // The upper surface runs back over itself along y = 0.
  CHECK(error_of_text("1 0\n0.5 0\n0.8 0\n0 0\n0.5 -0.1\n1 -0.05\n").find("mem.dat:2: the outline folds back") == 0);
  // The lower surface comes up to touch a vertex of the upper one.
  CHECK(error_of_text("1 0\n0.5 0.1\n0 0\n0.4 -0.05\n0.5 0.1\n0.8 -0.1\n").find("crosses itself") != std::string::npos);
}

TEST_CASE("a UTF-8 byte order mark before a Selig file without a name line is not a name", "[airfoil]") {
  const std::string selig = "1 0\n0.6 0.05\n0.3 0.06\n0 0\n0.3 -0.06\n0.6 -0.05\n1 0\n";
  const AirfoilPoints plain = parse_airfoil(selig, "plain.dat");
  const AirfoilPoints bom = parse_airfoil("\xef\xbb\xbf" + selig, "bom.dat");
  REQUIRE(bom.points.size() == plain.points.size());
  CHECK(bom.points.front().x == plain.points.front().x);
  CHECK(bom.name == "bom");
}

// UIUC files in the Lednicer layout often come without the counts line; read as one Selig run they
// "cross themselves" (the old message). Both with and without the blank line between the surfaces.
TEST_CASE("Lednicer files without the counts line read as the same loop as with it", "[airfoil]") {
  const std::string upper = "0.0 0.0\n0.3 0.07\n0.7 0.05\n1.0 0.0\n";
  const std::string lower = "0.0 0.0\n0.3 -0.04\n0.7 -0.02\n1.0 0.0\n";
  AirfoilPoints counted = parse_airfoil("SMALL\n4. 4.\n\n" + upper + "\n" + lower, "c.dat");
  AirfoilPoints blank_between = parse_airfoil("SMALL\n\n" + upper + "\n" + lower, "b.dat");
  AirfoilPoints run_on = parse_airfoil(upper + lower, "r.dat");
  AirfoilPoints crlf_tabs = parse_airfoil("SMALL\r\n0.0\t0.0\r\n0.3\t0.07\r\n0.7\t0.05\r\n1.0\t0.0\r\n\r\n"
                                          "0.0\t0.0\r\n0.3\t-0.04\r\n0.7\t-0.02\r\n1.0\t0.0\r\n", "t.dat");
  AirfoilPoints selig = parse_airfoil(kSeligSmall, "s.dat");
  CHECK(counted.points == selig.points);
  CHECK(blank_between.points == selig.points);
  CHECK(run_on.points == selig.points);
  CHECK(crlf_tabs.points == selig.points);
  CHECK_FALSE(run_on.blunt_trailing_edge);
  // A lower surface without its own leading edge point: its first point follows the shared one.
  AirfoilPoints no_duplicate = parse_airfoil(upper + "0.02 -0.01\n0.3 -0.04\n0.7 -0.02\n1.0 0.0\n", "n.dat");
  CHECK(no_duplicate.points.size() == selig.points.size() + 1);
  CHECK(no_duplicate.points[4] == Vec2{0.02, -0.01});
}

TEST_CASE("a blunt Lednicer file without counts keeps both trailing edge points", "[airfoil]") {
  AirfoilPoints file = read_airfoil_file(data_path("naca0012_blunt_lednicer_nocounts.dat"));
  AirfoilPoints formula = naca4("0012", 26, false, true);
  CHECK(file.blunt_trailing_edge);
  REQUIRE(file.points.size() == formula.points.size());
  for (std::size_t i = 0; i < file.points.size(); ++i) {
    CHECK(file.points[i].x == Approx(formula.points[i].x).margin(1e-6));
    CHECK(file.points[i].y == Approx(formula.points[i].y).margin(1e-6));
  }
  CHECK(polygon_signed_area(file.points) > 0.0);
}

TEST_CASE("a surface that really crosses is still refused, not taken for Lednicer", "[airfoil]") {
  // Starts at the leading edge but jumps back twice: no layout makes it a simple loop.
  CHECK(error_of_text("0 0\n0.5 0.05\n1 0\n0 0\n0.5 -0.05\n1 0\n0 0\n0.5 0.1\n1 0.01\n")
            .find("mem.dat:") == 0);
}

TEST_CASE("naca5 23012: the tabulated mean line, 1.84% camber near 15% chord; reflexed and malformed", "[airfoil]") {
  const AirfoilPoints a = naca5("23012", 201);
  CHECK(a.name == "NACA 23012");
  REQUIRE_FALSE(a.blunt_trailing_edge);
  CHECK(a.points.front() == Vec2{1, 0});
  // Upper surface from the TE to the LE, then the lower back: mean line = (upper + lower) / 2 at
  // the same station (the thickness is laid off perpendicular to it: x differs slightly).
  const std::size_t n = 201;
  double max_camber = 0, at = 0, max_thickness = 0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec2 up = a.points[n - 1 - i], lo = a.points[n - 1 + i];
    const Vec2 mid = 0.5 * (up + lo);
    if (mid.y > max_camber) max_camber = mid.y, at = mid.x;
    max_thickness = std::max(max_thickness, dist(up, lo));
  }
  CHECK(max_camber == Approx(0.0184).margin(0.0003));
  CHECK(at == Approx(0.15).margin(0.02));
  CHECK(max_thickness == Approx(0.12).margin(0.002));
  // A reflexed line (23112) closes at the trailing edge too, and its camber goes negative near it
  // less than a normal one's stays positive: the aft camber is lifted back.
  const AirfoilPoints r = naca5("23112", 101, false);
  CHECK(r.blunt_trailing_edge);
  CHECK(0.5 * (r.points.front().y + r.points.back().y) == Approx(0).margin(1e-12));
  CHECK_THROWS_WITH(naca5("2301", 50), Catch::Contains("not a 5-digit"));
  CHECK_THROWS_WITH(naca5("03012", 50), Catch::Contains("no design lift"));
  CHECK_THROWS_WITH(naca5("23212", 50), Catch::Contains("third digit is 0 (normal) or 1"));
  CHECK_THROWS_WITH(naca5("21112", 50), Catch::Contains("no tabulated mean line 211"));
  CHECK_THROWS_WITH(naca5("26012", 50), Catch::Contains("no tabulated mean line 260"));
}
