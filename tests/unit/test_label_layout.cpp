// The label placement pass (scene/label_layout.hpp): on a dense Delaunay-stage scene with the
// boundary points numbered, no two drawn label boxes overlap, nor the title's; the labels that
// found no place are counted; a moved label's leader runs from its anchor to its box; a sparse
// scene keeps every label at its anchor; the same input gives the same placement.
#include "io/domain_json.hpp"
#include "io/svg.hpp"
#include "scene/camera.hpp"
#include "scene/figure_geometry.hpp"
#include "scene/label_layout.hpp"
#include "scene/histogram_figure.hpp"
#include "stages/assemble.hpp"
#include "stages/pipeline.hpp"

#include <catch2/catch.hpp>

using namespace hymesh;

namespace {

Scene delaunay_scene_with_labels() {
  auto d = std::make_shared<Domain>(read_domain_file(std::string(HYMESH_SOURCE_DIR) + "/lessons/domains/naca0012-8-layers.json"));
  Pipeline p(d, PipelineOptions{false});
  p.run_to_stage("delaunay");
  p.seek(p.step_count() + 100);
  Pipeline::DrawOptions o;
  o.labels = true;
  return p.draw(o);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("dense labels: no two drawn boxes overlap, the dropped ones are counted", "[scene][labels]") {
  const Scene scene = delaunay_scene_with_labels();
  REQUIRE(scene.labels.size() > 150);
  const Camera cam = Camera::fit(scene.bounds(), 800, 600, 0.05);
  const Palette palette = light_palette();
  const figure::FigureFrame frame = figure::figure_frame(scene, 800, 600, 14, true);
  const figure::LabelLayout layout = figure::layout_labels(scene.labels, cam, palette, frame.obstacles());
  CHECK(layout.placed.size() + layout.dropped + layout.culled == scene.labels.size());
  CHECK(layout.dropped > 50);  // the airfoil's 130 numbers in a few dozen pixels
  CHECK(layout.moved > 0);
  CHECK(layout.placed.size() > 40);  // the far field's numbers, and some of the airfoil's
  for (std::size_t a = 0; a < layout.placed.size(); ++a) {
    const figure::PlacedLabel& p = layout.placed[a];
    INFO(scene.labels[p.index].text);
    for (const figure::PixelBox& o : frame.obstacles()) CHECK_FALSE(o.overlaps(p.box()));
    for (std::size_t b = a + 1; b < layout.placed.size(); ++b) {
      const bool overlap = p.box().overlaps(layout.placed[b].box());
      if (overlap) FAIL_CHECK(scene.labels[p.index].text << " overlaps " << scene.labels[layout.placed[b].index].text);
    }
    if (a > 0) CHECK(layout.placed[a - 1].index < p.index);  // in the scene's order
    if (p.moved) {
      // The leader ends on the box, at its point nearest the anchor, inside the view.
      CHECK(p.leader_end.x >= p.x);
      CHECK(p.leader_end.x <= p.x + p.width);
      CHECK(p.leader_end.y >= p.y);
      CHECK(p.leader_end.y <= p.y + p.height);
      CHECK(dist(p.anchor, p.leader_end) <= figure::kLeaderGapsPx[1] * 1.5);
      CHECK(figure::PixelBox{0, 0, 800, 600}.contains(p.box()));
    }
  }
  // Deterministic: the same scene gives the same placement.
  const figure::LabelLayout again = figure::layout_labels(scene.labels, cam, palette, frame.obstacles());
  REQUIRE(again.placed.size() == layout.placed.size());
  for (std::size_t k = 0; k < layout.placed.size(); ++k) {
    CHECK(again.placed[k].index == layout.placed[k].index);
    CHECK(again.placed[k].x == layout.placed[k].x);
    CHECK(again.placed[k].y == layout.placed[k].y);
  }
  // The SVG draws exactly the placed labels (one text group each, plus the title) and their leaders.
  const std::string svg = scene_to_svg(scene, cam, palette);
  CHECK(count(svg, "<g><title>") == layout.placed.size() + 1);
  CHECK(count(svg, "class=\"leader\"") == layout.moved);
}

TEST_CASE("sparse labels stay at their anchors, centred", "[scene][labels]") {
  SceneBuilder b;
  b.segment({0, 0}, {10, 10}, Role::Boundary);
  for (int k = 0; k <= 10; k += 2) b.label({double(k), double(k)}, std::to_string(100 * k));
  const Scene scene = std::move(b).build();
  const Camera cam = Camera::fit(scene.bounds(), 800, 600, 0.05);
  const figure::LabelLayout layout = figure::layout_labels(scene.labels, cam, light_palette(), {});
  CHECK(layout.dropped == 0);
  CHECK(layout.moved == 0);
  REQUIRE(layout.placed.size() == scene.labels.size());
  for (const figure::PlacedLabel& p : layout.placed) {
    const SceneLabel& l = scene.labels[p.index];
    const TextLayout t = layout_text(l.text, figure::text_height(light_palette().style(Role::Label), figure::image_scale(800, 600)));
    const Vec2 a = cam.to_pixel(l.p);
    CHECK_FALSE(p.moved);
    CHECK(p.x == std::round(a.x - 0.5 * t.width));
    CHECK(p.y == std::round(a.y - 0.5 * t.height));
  }
  // A label whose box lies wholly outside the view is culled, not dropped.
  SceneBuilder far;
  far.label({0, 0}, "here");
  far.label({1e6, 0}, "far away");
  const Scene two = std::move(far).build();
  const figure::LabelLayout l2 = figure::layout_labels(two.labels, Camera::fit(BBox{{-1, -1}, {1, 1}}, 200, 200), light_palette(), {});
  CHECK(l2.placed.size() == 1);
  CHECK(l2.culled == 1);
  CHECK(l2.dropped == 0);
}

TEST_CASE("two labels on one anchor: the second is moved beside the first with a leader", "[scene][labels]") {
  SceneBuilder b;
  b.label({0, 0}, "56");
  b.label({0, 0}, "0");
  const Scene scene = std::move(b).build();
  const Camera cam = Camera::fit(BBox{{-1, -1}, {1, 1}}, 400, 400);
  const figure::LabelLayout layout = figure::layout_labels(scene.labels, cam, light_palette(), {});
  REQUIRE(layout.placed.size() == 2);
  CHECK(layout.moved == 1);
  CHECK_FALSE(layout.placed[0].box().overlaps(layout.placed[1].box()));
  CHECK(layout.placed[0].moved != layout.placed[1].moved);
}

TEST_CASE("the quality histogram's hand-placed labels all stay where the chart puts them", "[scene][labels]") {
  auto d = std::make_shared<Domain>(read_domain_file(std::string(HYMESH_SOURCE_DIR) + "/lessons/domains/naca0012-8-layers.json"));
  Pipeline p(d, PipelineOptions{false});
  p.run_to_end();
  const HybridMesh mesh = assemble_mesh(p.state());
  for (const char* name : {"min-angle", "max-angle", "radius-ratio", "jacobian"}) {
    const QualityMeasureInfo& m = *find_quality_measure(name);
    const Histogram h = make_histogram(quality_values(mesh, m.measure), m.lo, m.hi, m.bins);
    for (auto [w, hgt] : {std::pair{1200, 900}, {800, 600}}) {
      INFO(name << " " << w << "x" << hgt);
      const HistogramFigure f = histogram_figure(m, h, std::string(m.title) + ": test", "final mesh", w, hgt);
      const Camera cam = Camera::fit(f.view, w, hgt, 0.05);
      const figure::FigureFrame frame = figure::figure_frame(f.scene, w, hgt, 14, true);
      const figure::LabelLayout layout = figure::layout_labels(f.scene.labels, cam, light_palette(), frame.obstacles());
      CHECK(layout.moved == 0);
      CHECK(layout.dropped == 0);
      CHECK(layout.placed.size() == f.scene.labels.size());
    }
  }
}
