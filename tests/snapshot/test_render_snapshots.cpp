// Snapshot tests of the renderer, the SVG writer and the headless figure writer on synthetic
// scenes built here (the domain and stage code is tested elsewhere): a square with a circular
// hole sampled by hand, a hybrid mesh of quads and triangles with labels, a 1e-4 zoom near
// (1, 0) that must look exactly like the same shape at unit scale (no float jitter), and circles,
// arrows and every marker on the dark palette.
#include "snapshot_check.hpp"

#include "headless/headless.hpp"
#include "headless/image_compare.hpp"
#include "io/svg.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace hymesh;
using hymesh::snapshot::check_snapshot;

namespace {

constexpr double kPi = 3.14159265358979323846;

Scene square_with_hole() {
  SceneBuilder b;
  b.title("square with a hole: advancing front, step 7");
  const Vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  // A first row of triangles along the bottom side, the front on top of it.
  const int n = 8;
  std::vector<Vec2> bottom, row;
  for (int i = 0; i <= n; ++i) bottom.push_back({-1 + 2.0 * i / n, -1});
  for (int i = 0; i < n; ++i) row.push_back({-1 + 2.0 * (i + 0.5) / n, -1 + 0.22});
  for (int i = 0; i < n; ++i) b.triangle(bottom[i], bottom[i + 1], row[i], Role::Triangle);
  for (int i = 0; i + 1 < n; ++i) b.triangle(row[i], bottom[i + 1], row[i + 1], Role::Triangle);
  b.polyline({corners[0], corners[1], corners[2], corners[3]}, Role::Boundary, true);
  std::vector<Vec2> hole;
  for (int i = 0; i < 24; ++i) {
    const double a = 2 * kPi * i / 24;
    hole.push_back({0.45 * std::cos(a), 0.45 * std::sin(a)});
  }
  b.polyline(hole, Role::Boundary, true);
  b.polyline(row, Role::FrontEdge);
  b.segment(row[3], row[4], Role::ActiveEdge);
  const Vec2 mid = 0.5 * (row[3] + row[4]);
  const Vec2 candidate = mid + Vec2{0, 0.22};
  b.circle(candidate, 0.2, Role::ProximityCircle);
  b.point(candidate, Role::Candidate);
  b.point(candidate + Vec2{0.05, 0.02}, Role::Accepted);
  b.point(row[5] + Vec2{0, 0.1}, Role::Rejected);
  b.arrow(mid, candidate, Role::ActiveEdge);
  for (int side = 0; side < 4; ++side)
    for (int i = 1; i < 8; ++i)
      b.point(corners[side] + (corners[(side + 1) % 4] - corners[side]) * (i / 8.0), Role::Sample);
  for (const Vec2& p : hole) b.point(p, Role::Sample);
  for (const Vec2& c : corners) b.point(c, Role::Corner);
  b.point(row[6], Role::NewPoint);
  return std::move(b).build();
}

Scene mixed_mesh_labels() {
  SceneBuilder b;
  b.title("hybrid mesh: 12 quads, 13 triangles");
  const int cols = 6;
  auto node = [](int i, int j) { return Vec2{0.5 * i, 0.5 * j}; };
  int element = 0;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < cols; ++i) {
      const Vec2 a = node(i, j), c = node(i + 1, j + 1);
      b.quad(a, node(i + 1, j), c, node(i, j + 1), Role::Quad);
      b.label(0.5 * (a + c), std::to_string(++element));
    }
  // A row of triangles on top of the quads, apexes at y = 1.45.
  for (int i = 0; i < cols; ++i) {
    const Vec2 p = node(i, 2), q = node(i + 1, 2), r = {0.5 * i + 0.25, 1.45};
    const Role role = i == 2 ? Role::Cavity : (i == 3 ? Role::NewTriangle : Role::Triangle);
    b.triangle(p, q, r, role);
    b.label((p + q + r) / 3.0, std::to_string(++element));
    if (i + 1 < cols) {
      const Vec2 s = {0.5 * (i + 1) + 0.25, 1.45};
      b.triangle(q, s, r, i == 4 ? Role::Located : Role::Triangle);
      b.label((q + s + r) / 3.0, std::to_string(++element));
    }
  }
  b.triangle(node(0, 2), {0.25, 1.45}, {0.0, 1.45}, Role::Triangle);
  b.triangle(node(cols, 2), {3.0, 1.45}, {0.5 * cols - 0.25, 1.45}, Role::Triangle);
  b.quad(node(5, 0), node(6, 0), node(6, 1), node(5, 1), Role::Highlight);
  b.circle({1.25, 1.2}, 0.32, Role::Circumcircle);
  b.polyline({node(0, 0), node(cols, 0), node(cols, 2), {3.0, 1.45}, {0.0, 1.45}, node(0, 2)},
             Role::Boundary, true);
  // append(), not "n" + std::string: GCC 12 warns falsely (-Wrestrict) about the latter here.
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= cols; i += 3)
      b.label(node(i, j) + Vec2{0.13, 0.07}, std::string("n").append(std::to_string(j * (cols + 1) + i)));
  return std::move(b).build();
}

// A curvy closed line (size about scale) around origin, with samples, a circle, an arrow and a
// label: the same figure at any scale and offset once the view is scaled with it.
Scene detail_shape(Vec2 origin, double scale) {
  SceneBuilder b;
  b.title("detail");
  std::vector<Vec2> curve;
  for (int i = 0; i < 240; ++i) {
    const double t = 2 * kPi * i / 240;
    const double r = 0.30 + 0.08 * std::cos(5 * t) + 0.03 * std::sin(11 * t);
    curve.push_back(origin + scale * Vec2{r * std::cos(t), 0.8 * r * std::sin(t)});
  }
  b.polyline(curve, Role::Boundary, true);
  for (int i = 0; i < 240; i += 12) b.point(curve[static_cast<size_t>(i)], Role::Sample);
  b.segment(origin + scale * Vec2{-0.45, -0.41}, origin + scale * Vec2{0.47, 0.33}, Role::FrontEdge);
  b.circle(origin + scale * Vec2{0.1, 0.05}, 0.123456 * scale, Role::Circumcircle);
  b.arrow(origin + scale * Vec2{-0.4, 0.35}, origin + scale * Vec2{-0.1, 0.12}, Role::ActiveEdge);
  b.point(origin + scale * Vec2{0.0123, -0.0456}, Role::NewPoint);
  b.label(origin + scale * Vec2{0.0, -0.38}, "x");
  return std::move(b).build();
}

BBox box_around(Vec2 c, double half) {
  BBox box;
  box.add(c - Vec2{half, half});
  box.add(c + Vec2{half, half});
  return box;
}

Scene shapes_dark() {
  SceneBuilder b;
  b.title("roles on the dark palette");
  const Role markers[] = {Role::Sample, Role::Corner, Role::NewPoint, Role::Candidate,
                          Role::Accepted, Role::Rejected, Role::Highlight, Role::ControlPolygon,
                          Role::Knot};
  for (int i = 0; i < 9; ++i) {  // labels alternate below and above so they do not overlap
    b.point({1.0 * i, 0}, markers[i]);
    b.label({1.0 * i, i % 2 == 0 ? -0.35 : 0.35}, role_name(markers[i]));
  }
  const Role lines[] = {Role::Boundary, Role::ControlPolygon, Role::OuterCurve,
                        Role::FrontEdge, Role::ActiveEdge};
  double y = 1.0;
  for (Role r : lines) {
    b.segment({0, y}, {2.5, y + 0.25}, r);
    b.arrow({3.2, y}, {4.4, y + 0.35}, r);
    b.label({5.2, y + 0.15}, role_name(r));
    y += 0.6;
  }
  b.circle({1.0, -1.6}, 0.8, Role::ProximityCircle);
  b.circle({3.0, -1.6}, 0.8, Role::Circumcircle);
  b.circle({5.0, -1.6}, 0.8, Role::Highlight);
  b.triangle({0.2, -3.6}, {1.6, -3.6}, {0.9, -2.7}, Role::Cavity);
  b.triangle({2.2, -3.6}, {3.6, -3.6}, {2.9, -2.7}, Role::NewTriangle);
  b.quad({4.2, -3.6}, {5.8, -3.6}, {5.6, -2.7}, {4.4, -2.8}, Role::Quad);
  b.arrow({6.5, -3.5}, {6.0, 3.5}, Role::Boundary);
  return std::move(b).build();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Exact text golden (used for SVG output).
void check_text_golden(const std::string& file_name, const std::string& text) {
  const std::string path = snapshot::golden_path(file_name);
  if (snapshot::update_requested()) {
    std::ofstream(path, std::ios::binary) << text;
    return;
  }
  INFO("golden " << path << " (HYMESH_UPDATE_SNAPSHOTS=1 rewrites it)");
  REQUIRE(std::filesystem::exists(path));
  if (slurp(path) != text) {
    std::ofstream(snapshot::failure_path(file_name), std::ios::binary) << text;
    FAIL_CHECK("differs; actual in " << snapshot::failure_path(file_name));
  }
}

}  // namespace

TEST_CASE("square with a circular hole, light palette", "[snapshot]") {
  check_snapshot("square_with_hole", square_with_hole(), 640, 640, light_palette());
}

TEST_CASE("hybrid mesh of quads and triangles with labels", "[snapshot]") {
  const Scene scene = mixed_mesh_labels();
  check_snapshot("mixed_mesh_labels", scene, 720, 400, light_palette());
  check_text_golden("mixed_mesh_labels.svg",
                    scene_to_svg(scene, headless::figure_camera(scene, 720, 400, std::nullopt),
                                 light_palette()));
}

TEST_CASE("circles, arrows and markers on the dark palette", "[snapshot]") {
  const Scene scene = shapes_dark();
  check_snapshot("shapes_dark", scene, 800, 560, dark_palette());
  check_text_golden("shapes_dark.svg",
                    scene_to_svg(scene, headless::figure_camera(scene, 800, 560, std::nullopt),
                                 dark_palette()));
}

TEST_CASE("a 1e-4 zoom near (1, 0) looks like the same shape at unit scale", "[snapshot]") {
  const double scale = 1e-4;
  const Scene zoomed = detail_shape({1.0, 0.0}, scale);
  const Scene reference = detail_shape({0.0, 0.0}, 1.0);
  const BBox zoom_view = box_around({1.0, 0.0}, 0.5 * scale);
  check_snapshot("zoom_1e-4_near_1_0", zoomed, 480, 480, light_palette(), zoom_view);
  check_snapshot("zoom_reference", reference, 480, 480, light_palette(), box_around({0, 0}, 0.5));
  // In float the zoomed coordinates would be quantised to ~1 pixel: the images would differ.
  const auto a = snapshot::render_figure(zoomed, 480, 480, light_palette(), zoom_view);
  const auto b = snapshot::render_figure(reference, 480, 480, light_palette(), box_around({0, 0}, 0.5));
  const headless::ImageDiff diff = headless::compare_rgba(b, 480, 480, a, 480, 480);
  INFO(diff.differing << " pixels differ, max delta " << diff.max_delta);
  CHECK(headless::images_match(diff));
  CHECK(diff.max_delta <= 8);
}

TEST_CASE("a hole's arc zoomed 1000x is drawn smooth, with no facets", "[snapshot]") {
  SceneBuilder b;
  b.title("circle of radius 1 zoomed 1000x at (3, 2)");
  b.curve(Arc{{3, 2}, {3, 2}, {2, 2}, false}, Role::Boundary);
  b.point({3, 2}, Role::Corner);
  const Scene scene = std::move(b).build();
  // A box 0.004 wide around the arc's start: the 32-piece polyline of old was 0.0048 off here.
  check_snapshot("arc_zoom_1000", scene, 480, 360, light_palette(), box_around({2.999, 2.0}, 0.002));
}

TEST_CASE("rendering is deterministic and one draw call per layer", "[snapshot]") {
  const Scene scene = mixed_mesh_labels();
  const auto first = snapshot::render_figure(scene, 320, 200, light_palette(), std::nullopt);
  const auto second = snapshot::render_figure(scene, 320, 200, light_palette(), std::nullopt);
  CHECK(first == second);
  const render::DrawStats& stats = snapshot::test_context().renderer().last_stats();
  CHECK(stats.draw_calls == 5);  // triangles, quads, circles, segments, labels
  CHECK(stats.triangles == 12 * 2 + 11 + 2 + 1 * 2);
}

TEST_CASE("render_scene_to_file writes PNG and SVG atomically", "[snapshot]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(HYMESH_BINARY_DIR) / "render_to_file_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Scene scene = square_with_hole();
  const Palette palette = light_palette();

  const std::string png = (dir / "figure.png").string();
  headless::render_scene_to_file(scene, png, 300, 200, palette);
  int w = 0, h = 0;
  const auto pixels = headless::read_png(png, w, h);
  CHECK(w == 300);
  CHECK(h == 200);
  CHECK(pixels == snapshot::render_figure(scene, 300, 200, palette, std::nullopt));

  const std::string svg = (dir / "figure.SVG").string();
  headless::render_scene_to_file(scene, svg, 300, 200, palette);
  CHECK(slurp(svg) == scene_to_svg(scene, headless::figure_camera(scene, 300, 200, std::nullopt),
                                   palette));

  CHECK_THROWS_AS(headless::render_scene_to_file(scene, (dir / "figure.bmp").string(), 300, 200,
                                                 palette),
                  std::invalid_argument);
  CHECK_THROWS(headless::render_scene_to_file(scene, (dir / "missing" / "f.png").string(), 300,
                                              200, palette));
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"figure.SVG", "figure.png"});
}

TEST_CASE("the image comparison counts pixels over the threshold", "[snapshot]") {
  std::vector<std::uint8_t> a(10 * 10 * 4, 100), b = a;
  CHECK(headless::compare_rgba(a, 10, 10, b, 10, 10).differing == 0);
  b[0] = 108;  // within 8 levels
  CHECK(headless::compare_rgba(a, 10, 10, b, 10, 10).differing == 0);
  b[1] = 109;
  const headless::ImageDiff one = headless::compare_rgba(a, 10, 10, b, 10, 10);
  CHECK(one.differing == 1);
  CHECK(one.max_delta == 9);
  CHECK_FALSE(headless::images_match(one));  // 1 % > 0.1 %
  CHECK_FALSE(headless::images_match(headless::compare_rgba(a, 10, 10, a, 5, 20)));
}
