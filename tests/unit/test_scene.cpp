// Unit tests of the Scene value, its text form, the palettes, the camera (including the deep-zoom
// precision that the float renderer relies on), and the SVG writer (text layout: test_text.cpp).
#include "io/svg.hpp"
#include "scene/camera.hpp"
#include "scene/figure_layout.hpp"
#include "scene/scene.hpp"

#include <catch2/catch.hpp>

#include <clocale>
#include <set>
#include <string>

using namespace hymesh;

TEST_CASE("every role has a distinct name", "[scene]") {
  std::set<std::string> names;
  for (int i = 0; i < static_cast<int>(Role::Count); ++i)
    names.insert(role_name(static_cast<Role>(i)));
  CHECK(names.size() == static_cast<size_t>(Role::Count));
  CHECK(names.count("unknown") == 0);
}

TEST_CASE("bounds cover every layer, circles by their radius", "[scene]") {
  SceneBuilder b;
  CHECK(b.peek().empty());
  CHECK(b.peek().bounds().empty());
  b.point({1, 2}, Role::Sample);
  CHECK_FALSE(b.peek().empty());
  b.circle({0, 0}, 3, Role::Circumcircle);
  b.label({10, -1}, "far");
  const BBox box = b.peek().bounds();
  CHECK(box.lo.x == -3);
  CHECK(box.lo.y == -3);
  CHECK(box.hi.x == 10);
  CHECK(box.hi.y == 3);
}

TEST_CASE("polyline makes open and closed chains of segments", "[scene]") {
  SceneBuilder b;
  b.polyline({{0, 0}, {1, 0}, {1, 1}}, Role::Boundary);
  CHECK(b.peek().segments.size() == 2);
  b.polyline({{0, 0}, {1, 0}, {1, 1}}, Role::FrontEdge, true);
  const Scene s = std::move(b).build();
  REQUIRE(s.segments.size() == 5);
  CHECK(s.segments[4].a == Vec2{1, 1});
  CHECK(s.segments[4].b == Vec2{0, 0});
  CHECK(s.segments[4].role == Role::FrontEdge);
}

TEST_CASE("to_text is stable, 9 significant digits, in layer order", "[scene]") {
  SceneBuilder b;
  b.title("step 3");
  b.label({0.5, -0.0}, "say \"hi\"\n");
  b.point({1.0 / 3.0, 1e-12}, Role::Candidate);
  b.segment({0, 0}, {1, 2}, Role::ActiveEdge);
  b.triangle({0, 0}, {1, 0}, {0, 1}, Role::Triangle);
  b.circle({2, 2}, 0.25, Role::Circumcircle);
  b.arrow({0, 0}, {123456789.123, -5}, Role::ActiveEdge);
  b.quad({0, 0}, {1, 0}, {1, 1}, {0, 1}, Role::Quad);
  const std::string expected =
      "title \"step 3\"\n"
      "triangle triangle 0 0 1 0 0 1\n"
      "quad quad 0 0 1 0 1 1 0 1\n"
      "circle circumcircle 2 2 0.25\n"
      "segment active_edge 0 0 1 2\n"
      "arrow active_edge 0 0 123456789 -5\n"
      "point candidate 0.333333333 1e-12\n"
      "label label 0.5 0 \"say \\\"hi\\\"\\n\"\n";
  CHECK(to_text(b.peek()) == expected);
  // A decimal-comma locale must not change the bytes.
  if (std::setlocale(LC_ALL, "de_DE.UTF-8") || std::setlocale(LC_ALL, "fr_FR.UTF-8"))
    CHECK(to_text(b.peek()) == expected);
  std::setlocale(LC_ALL, "C");
}

TEST_CASE("palettes give every role a visible style", "[scene]") {
  for (const Palette& p : {light_palette(), dark_palette()}) {
    INFO(p.name);
    for (int i = 0; i < static_cast<int>(Role::Count); ++i) {
      const RoleStyle& s = p.styles[static_cast<size_t>(i)];
      INFO(role_name(static_cast<Role>(i)));
      const bool strokes = s.stroke.a > 0 && (s.line_px > 0 || i == static_cast<int>(Role::Label));
      const bool fills = s.fill.a > 0;
      CHECK((strokes || fills));
    }
    // Candidate, accepted and rejected differ in shape, not only in colour.
    CHECK(p.style(Role::Candidate).marker != p.style(Role::Accepted).marker);
    CHECK(p.style(Role::Rejected).marker != p.style(Role::Accepted).marker);
    CHECK(p.style(Role::Rejected).marker != p.style(Role::Candidate).marker);
    CHECK(p.style(Role::ActiveEdge).line_px > p.style(Role::FrontEdge).line_px);
    CHECK(p.style(Role::Cavity).fill.a < 1);
  }
  CHECK(light_palette().background.r == 1);
  CHECK(dark_palette().background.r < 0.2f);
  CHECK(palette_by_name("dark").name == "dark");
  CHECK_THROWS_AS(palette_by_name("sepia"), std::invalid_argument);
}

TEST_CASE("camera fit, pixel mapping, zoom and pan", "[camera]") {
  BBox box;
  box.add({0, 0});
  box.add({2, 1});
  const Camera cam = Camera::fit(box, 400, 400, 0.05);
  CHECK(cam.pixels_per_unit == Approx(180.0));  // width limits: 360 px for 2 units
  CHECK(cam.to_pixel({1, 0.5}).x == Approx(200));
  CHECK(cam.to_pixel({1, 0.5}).y == Approx(200));
  CHECK(cam.to_pixel({0, 1}).y < cam.to_pixel({0, 0}).y);  // y up in the world, down in pixels
  const Vec2 w = cam.to_world(cam.to_pixel({0.3, 0.7}));
  CHECK(w.x == Approx(0.3));
  CHECK(w.y == Approx(0.7));

  Camera z = cam;
  const Vec2 anchor = z.to_world({50, 330});
  z.zoom_about({50, 330}, 7.5);
  CHECK(z.pixels_per_unit == Approx(1350));
  CHECK(z.to_pixel(anchor).x == Approx(50));
  CHECK(z.to_pixel(anchor).y == Approx(330));

  Camera p = cam;
  const Vec2 before = p.to_pixel({1, 1});
  p.pan_pixels({10, -4});
  CHECK(p.to_pixel({1, 1}).x == Approx(before.x + 10));
  CHECK(p.to_pixel({1, 1}).y == Approx(before.y - 4));

  const BBox vis = cam.visible_world();
  CHECK(vis.lo.x == Approx(1 - 200 / 180.0));
  CHECK(vis.hi.y == Approx(0.5 + 200 / 180.0));
  // Degenerate boxes still give a usable camera.
  BBox line;
  line.add({0, 0});
  line.add({4, 0});
  CHECK(Camera::fit(line, 100, 100, 0).pixels_per_unit == Approx(25));
  CHECK(Camera::fit(BBox{}, 100, 100).pixels_per_unit > 0);
}

TEST_CASE("deep zoom keeps sub-pixel precision", "[camera]") {
  BBox box;
  box.add({1 - 5e-5, -5e-5});
  box.add({1 + 5e-5, 5e-5});
  const Camera cam = Camera::fit(box, 1000, 1000, 0);
  CHECK(cam.pixels_per_unit == Approx(1e7));
  // 1e-9 world units is 0.01 px here: resolved exactly, while a float near 1 would round it away.
  const Vec2 a = cam.to_pixel({1 + 1e-9, 0});
  const Vec2 b = cam.to_pixel({1, 0});
  CHECK(a.x - b.x == Approx(0.01).epsilon(1e-4));
  CHECK(static_cast<float>(1 + 1e-9) == 1.0f);
}

TEST_CASE("SVG output uses the camera and the palette, deterministically", "[svg]") {
  SceneBuilder b;
  b.title("a < b");
  b.triangle({0, 0}, {1, 0}, {0, 1}, Role::Triangle);
  b.segment({0, 0}, {1, 1}, Role::Boundary);
  b.point({0.5, 0.5}, Role::Rejected);
  b.circle({0.5, 0.5}, 0.25, Role::Circumcircle);
  b.arrow({0, 0}, {0.5, 0}, Role::ActiveEdge);
  b.label({0.2, 0.2}, "7");
  BBox box;
  box.add({0, 0});
  box.add({1, 1});
  const Camera cam = Camera::fit(box, 200, 100, 0);
  const Palette pal = light_palette();
  const std::string svg = scene_to_svg(b.peek(), cam, pal);
  CHECK(svg == scene_to_svg(b.peek(), cam, pal));
  CHECK(svg.find("viewBox=\"0 0 200 100\"") != std::string::npos);
  CHECK(svg.find("<title>a &lt; b</title>") != std::string::npos);
  // The triangle (0,0),(1,0),(0,1) at 100 px per unit centred in 200x100.
  CHECK(svg.find("points=\"50,100 150,100 50,0\"") != std::string::npos);
  CHECK(svg.find("<circle cx=\"100\" cy=\"50\" r=\"25\"/>") != std::string::npos);
  CHECK(svg.find("class=\"boundary\" fill=\"none\" stroke=\"#191919\" stroke-width=\"2.5\"") !=
        std::string::npos);
  CHECK(svg.find("<title>7</title>") != std::string::npos);
  CHECK(svg.rfind("</svg>\n") == svg.size() - 7);
}

TEST_CASE("wrap_text keeps every line within the width and loses no word", "[scene][layout]") {
  const std::string text = "the unit square: H(u,v) = r'(u)(1-v) + s'(u)v";
  for (double width : {60.0, 120.0, 200.0, 5000.0}) {
    INFO(width);
    const auto lines = figure::wrap_text(text, 14, width);
    REQUIRE_FALSE(lines.empty());
    std::string joined;
    for (const std::string& l : lines) {
      CHECK(layout_text(l, 14).width <= width);
      if (!joined.empty()) joined += ' ';
      joined += l;
    }
    if (width >= 120) CHECK(joined == text);  // no word is wider than 120 px
  }
  CHECK(figure::wrap_text(text, 14, 5000).size() == 1);
  // A word wider than the line is cut between characters; '\n' always breaks; nothing from nothing.
  const auto cut = figure::wrap_text("abcdefghijklmnopqrstuvwxyz", 14, 50);
  CHECK(cut.size() > 1);
  std::string all;
  for (const std::string& l : cut) {
    CHECK(layout_text(l, 14).width <= 50);
    all += l;
  }
  CHECK(all == "abcdefghijklmnopqrstuvwxyz");
  CHECK(figure::wrap_text("one\ntwo", 14, 5000) == std::vector<std::string>{"one", "two"});
  CHECK(figure::wrap_text("", 14, 100).empty());
}

TEST_CASE("an inset sits in its corner panel with its own camera, its texts inside the figure", "[scene][layout]") {
  SceneInset inset{"the unit square: H(u,v) = r'(u)(1-v) + s'(u)v", "u", "v", InsetCorner::BottomRight, {}, std::nullopt, BBox{}};
  SceneBuilder content;
  content.polyline({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, Role::Boundary, true);
  inset.content = std::move(content).build();
  for (auto [w, h] : {std::pair{480, 360}, {640, 480}, {1200, 900}, {1600, 600}}) {
    INFO(w << "x" << h);
    const figure::PixelBox figure_box{0, 0, double(w), double(h)};
    for (InsetCorner corner : {InsetCorner::BottomRight, InsetCorner::TopLeft}) {
      inset.corner = corner;
      const figure::InsetFrame f = figure::inset_frame(inset, figure_box, w, h, 14);
      CHECK(figure_box.contains(f.panel));
      CHECK(f.panel.contains(f.plot));
      CHECK(f.plot.width() == std::round(0.3 * std::min(w, h)));
      CHECK(f.plot.height() == f.plot.width());
      REQUIRE(f.texts.size() >= 3);
      for (const figure::PlacedText& t : f.texts) {
        INFO(t.text);
        CHECK(f.panel.contains(t.box()));
        CHECK_FALSE(t.box().overlaps(f.plot));
      }
      // The content's box is fitted into the plot box, centred, whatever the main camera does.
      CHECK(f.camera.width == w);
      CHECK(f.camera.height == h);
      const Vec2 lo = f.camera.to_pixel({0, 0}), hi = f.camera.to_pixel({1, 1});
      CHECK(std::abs(0.5 * (lo.x + hi.x) - 0.5 * (f.plot.x0 + f.plot.x1)) < 1e-9);
      CHECK(std::abs(0.5 * (lo.y + hi.y) - 0.5 * (f.plot.y0 + f.plot.y1)) < 1e-9);
      CHECK(lo.x > f.plot.x0);
      CHECK(hi.x < f.plot.x1);
      CHECK(hi.y > f.plot.y0);  // y down: v = 1 at the top
      CHECK(lo.y < f.plot.y1);
      if (corner == InsetCorner::BottomRight) {
        CHECK(f.panel.x1 == w - figure::kInsetMarginPx);
        CHECK(f.panel.y1 == h - figure::kInsetMarginPx);
      } else {
        CHECK(f.panel.x0 == figure::kInsetMarginPx);
        CHECK(f.panel.y0 == figure::kInsetMarginPx);
      }
    }
  }
}

TEST_CASE("a caption is a band below the picture, centred, wrapped; the picture is fitted above it", "[scene][layout]") {
  SceneBuilder b;
  b.title("debug title");
  b.segment({0, 0}, {4, 3}, Role::Boundary);
  Scene scene = std::move(b).build();
  const figure::FigureFrame plain = figure::figure_frame(scene, 800, 600, 14, true);
  CHECK(plain.caption.empty());
  CHECK(plain.band.height() == 0);
  CHECK(plain.picture.y1 == 600);
  REQUIRE(plain.title.size() == 1);
  CHECK(figure::figure_frame(scene, 800, 600, 14, false).title.empty());
  scene.caption = "Fig. 5. Hybrid grid over BINACA0012 airfoil with appropriately 5 and 2 layers of quadrilateral "
                  "structured grid over profiles";
  for (int w : {400, 800, 1200}) {
    INFO(w);
    const figure::FigureFrame f = figure::figure_frame(scene, w, 300, 14, false);
    REQUIRE_FALSE(f.caption.empty());
    CHECK(f.band.y1 == 300);
    CHECK(f.picture.y1 == f.band.y0);
    CHECK(f.band.height() > 0);
    for (const figure::PlacedText& t : f.caption) {
      CHECK(f.band.contains(t.box()));
      CHECK(std::abs(t.x + 0.5 * t.width - 0.5 * w) <= 1);  // centred
    }
    CHECK(figure::picture_area(scene, w, 300).y1 == f.band.y0);
    // The figure camera's view fills the picture, not the band.
    const Camera cam = figure::fit_into(scene.bounds(), f.picture, w, 300, 0.05);
    CHECK(cam.to_pixel({0, 0}).y < f.band.y0);
    CHECK(std::abs(0.5 * (cam.to_pixel({0, 0}).y + cam.to_pixel({4, 3}).y) - 0.5 * f.picture.y1) < 1e-9);
  }
  // A caption that cannot fit in half the figure ends in "..." at the band's last line.
  scene.caption = std::string(2000, 'x');
  const figure::FigureFrame tiny = figure::figure_frame(scene, 200, 100, 14, false);
  CHECK(tiny.band.height() <= 50);
  REQUIRE_FALSE(tiny.caption.empty());
  CHECK(tiny.caption.back().text.substr(tiny.caption.back().text.size() - 3) == "...");
  // The SVG draws the band and the caption text, not the title, when the title is cleared.
  scene.title.clear();
  scene.caption = "Fig. 5.";
  const std::string svg = scene_to_svg(scene, figure::fit_into(scene.bounds(), figure::picture_area(scene, 400, 300), 400, 300, 0.05),
                                       light_palette());
  CHECK(svg.find("<g class=\"caption\">") != std::string::npos);
  CHECK(svg.find("<title>Fig. 5.</title>") != std::string::npos);
  CHECK(to_text(scene).find("\ncaption \"Fig. 5.\"\n") != std::string::npos);
}
