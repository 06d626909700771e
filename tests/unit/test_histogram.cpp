// The quality histogram: the binning of mesh/hybrid_mesh.hpp (counts sum to the element count,
// exact bin edges, the --quality thresholds on bar edges, out-of-range values in the end bars),
// the measure names of `render --histogram`, and the figure of scene/histogram_figure.hpp: its
// Scene holds one bar quad per non-empty bin in the right role, the counts, the caption, the
// axes and the dashed thresholds, and its view box maps the chart onto the image one to one.
#include "io/domain_json.hpp"
#include "mesh/hybrid_mesh.hpp"
#include "scene/camera.hpp"
#include "scene/histogram_figure.hpp"
#include "stages/assemble.hpp"
#include "stages/pipeline.hpp"
#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>
#include <sstream>

using namespace hymesh;

static const std::string kSrc = HYMESH_SOURCE_DIR;

static std::size_t sum(const std::vector<std::size_t>& v) { return std::accumulate(v.begin(), v.end(), std::size_t(0)); }

static std::size_t count_lines(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.rfind(prefix, 0) == 0;
  return n;
}

TEST_CASE("histogram bins: edges, end bins, counts sum to the values", "[histogram]") {
  const Histogram h = make_histogram({-0.5, 0, 0.05, 0.1, 0.39999, 0.4, 0.69999, 0.7, 0.95, 1, 1.5}, 0, 1, 10);
  REQUIRE(h.bins() == 10);
  CHECK(h.total == 11);
  CHECK(sum(h.counts) == h.total);
  CHECK(h.edge(0) == 0);
  CHECK(h.edge(10) == 1);
  // The edges are the correctly rounded decimals: the --quality thresholds 0.4 and 0.7 are edges.
  CHECK(h.edge(4) == 0.4);
  CHECK(h.edge(7) == 0.7);
  for (int k = 0; k < 10; ++k) CHECK(h.edge(k) < h.edge(k + 1));
  // A value on an edge belongs to the bar above it; outside [lo, hi] to the end bars.
  CHECK(h.bin_of(0.4) == 4);
  CHECK(h.bin_of(0.7) == 7);
  CHECK(h.bin_of(0.39999) == 3);
  CHECK(h.bin_of(-0.5) == 0);
  CHECK(h.bin_of(1) == 9);
  CHECK(h.bin_of(1.5) == 9);
  CHECK(h.bin_of(std::nan("")) == 0);
  const std::vector<std::size_t> expected = {3, 1, 0, 1, 1, 0, 1, 1, 0, 3};
  CHECK(h.counts == expected);
  CHECK(h.min == -0.5);
  CHECK(h.max == 1.5);
  CHECK(h.mean == Approx((-0.5 + 0 + 0.05 + 0.1 + 0.39999 + 0.4 + 0.69999 + 0.7 + 0.95 + 1 + 1.5) / 11));

  // Degrees: 5-degree bars over [0, 60]; 60 (equilateral) is in the last bar, 20 and 30 start bars.
  const Histogram a = make_histogram({20, 30, 60, 19.999999}, 0, 60, 12);
  CHECK(a.edge(4) == 20);
  CHECK(a.edge(6) == 30);
  CHECK(a.bin_of(20) == 4);
  CHECK(a.bin_of(30) == 6);
  CHECK(a.bin_of(60) == 11);
  CHECK(a.bin_of(19.999999) == 3);

  const Histogram empty = make_histogram({}, 0, 60, 12);
  CHECK(empty.total == 0);
  CHECK(sum(empty.counts) == 0);
  CHECK(empty.counts.size() == 12);
}

TEST_CASE("quality measures by name", "[histogram]") {
  for (const char* name : {"min-angle", "max-angle", "radius-ratio", "jacobian"}) {
    const QualityMeasureInfo* m = find_quality_measure(name);
    REQUIRE(m != nullptr);
    CHECK(std::string(m->name) == name);
    CHECK(m->lo < m->hi);
    if (!std::isnan(m->poor)) {
      // The thresholds are bar edges, so every bar is in one --quality class.
      const Histogram h = make_histogram({}, m->lo, m->hi, m->bins);
      bool poor_edge = false, good_edge = false;
      for (int k = 0; k <= h.bins(); ++k) poor_edge |= h.edge(k) == m->poor, good_edge |= h.edge(k) == m->good;
      CHECK(poor_edge);
      CHECK(good_edge);
    }
  }
  CHECK(find_quality_measure("scaled-jacobian") == nullptr);
  CHECK(find_quality_measure("") == nullptr);
  CHECK(quality_measure_names() == "min-angle, max-angle, radius-ratio or jacobian");
}

TEST_CASE("the quality histograms of a mesh count every element once", "[histogram]") {
  auto d = std::make_shared<Domain>(read_domain_file(kSrc + "/lessons/domains/naca0012-8-layers.json"));
  Pipeline p(d, PipelineOptions{false});
  p.run_to_end();
  REQUIRE_FALSE(p.failed());
  const HybridMesh m = assemble_mesh(p.state());
  const MeshStats s = mesh_stats(m);
  for (const QualityMeasureInfo& q : quality_measures()) {
    INFO(q.name);
    const Histogram h = make_histogram(quality_values(m, q.measure), q.lo, q.hi, q.bins);
    const std::size_t elements = q.measure == QualityMeasure::Jacobian ? m.quads.size() : m.triangles.size();
    CHECK(h.total == elements);
    CHECK(sum(h.counts) == elements);
    if (q.measure == QualityMeasure::MinAngle) {
      CHECK(h.min == s.min_angle_deg);
      // The 5-degree bars add up to the 10-degree bins of `mesh --stats`.
      for (size_t k = 0; k < 6; ++k) CHECK(h.counts[2 * k] + h.counts[2 * k + 1] == s.min_angle_histogram[k]);
    }
    if (q.measure == QualityMeasure::MaxAngle) CHECK(h.max == s.max_angle_deg);
    if (q.measure == QualityMeasure::RadiusRatio) CHECK(h.mean == Approx(s.mean_radius_ratio));
    if (q.measure == QualityMeasure::Jacobian) CHECK(h.min == s.min_scaled_jacobian);
  }
}

TEST_CASE("the histogram figure: bars, counts, caption, axes, thresholds", "[histogram][scene]") {
  const QualityMeasureInfo& q = *find_quality_measure("min-angle");
  // 2 poor (one bar, 10-15), 4 fair (one bar, 25-30), 4 good (two bars of 2).
  const Histogram h = make_histogram({12, 13, 26, 27, 28, 29, 45, 46, 59, 60}, q.lo, q.hi, q.bins);
  const HistogramFigure f = histogram_figure(q, h, "Triangle minimum angle: test", "final mesh, step 8", 1200, 900);
  const std::string text = to_text(f.scene);
  INFO(text);
  CHECK(text.rfind("title \"Triangle minimum angle: test\"\n", 0) == 0);
  // One bar a non-empty bin, coloured by the --quality classes, plus one legend swatch each.
  CHECK(count_lines(text, "quad quality_poor ") == 1 + 1);
  CHECK(count_lines(text, "quad quality_fair ") == 1 + 1);
  CHECK(count_lines(text, "quad quality_good ") == 2 + 1);
  CHECK(count_lines(text, "quad bar ") == 0);
  CHECK(text.find("\"10 triangles (final mesh, step 8): min 12.0\u00b0, mean 34.5\u00b0, max 60.0\u00b0\"") != std::string::npos);
  CHECK(text.find("\"30\u00b0 or more: 4 (40.0%)\"") != std::string::npos);
  CHECK(text.find("\"20\u00b0 to 30\u00b0: 4 (40.0%)\"") != std::string::npos);
  CHECK(text.find("\"under 20\u00b0: 2 (20.0%)\"") != std::string::npos);
  CHECK(text.find("label label") != std::string::npos);
  CHECK(count_lines(text, "segment axis ") > 12);
  CHECK(count_lines(text, "segment threshold ") > 10);
  CHECK(text.find("\"smallest angle of each triangle\"") != std::string::npos);
  // The bars stand on one baseline, and the tallest (4: the fair bar) is the highest.
  double base = 0, top_fair = 0, top_good = 0;
  for (const SceneQuad& b : f.scene.quads) {
    if (b.v[1].x - b.v[0].x < 20) continue;  // legend swatches are 14 px wide
    base = b.v[0].y;
    if (b.role == Role::QualityFair) top_fair = b.v[2].y;
    if (b.role == Role::QualityGood) top_good = std::max(top_good, b.v[2].y);
  }
  CHECK(top_fair > top_good);
  for (const SceneQuad& b : f.scene.quads)
    if (b.v[1].x - b.v[0].x >= 20) CHECK(b.v[0].y == base);
  // Deterministic, and the chart stays in the image, which the view maps one pixel a unit.
  CHECK(to_text(histogram_figure(q, h, "Triangle minimum angle: test", "final mesh, step 8", 1200, 900).scene) == text);
  const BBox box = f.scene.bounds();
  CHECK(box.lo.x >= 0);
  CHECK(box.lo.y >= 0);
  CHECK(box.hi.x <= 1200);
  CHECK(box.hi.y <= 900);
  const Camera cam = Camera::fit(f.view, 1200, 900, 0.05);
  CHECK(cam.pixels_per_unit == Approx(1.0).epsilon(1e-12));
  CHECK(cam.to_pixel({0, 900}).x == Approx(0).margin(1e-9));
  CHECK(cam.to_pixel({0, 900}).y == Approx(0).margin(1e-9));
  CHECK(cam.to_pixel({1200, 0}).y == Approx(900).margin(1e-9));
}

TEST_CASE("the histogram figure of a measure without thresholds, and of no elements", "[histogram][scene]") {
  const QualityMeasureInfo& q = *find_quality_measure("radius-ratio");
  const Histogram h = make_histogram({0.5, 0.97, 0.98, 0.99}, q.lo, q.hi, q.bins);
  const std::string text = to_text(histogram_figure(q, h, "t", "", 1600, 1200).scene);
  CHECK(count_lines(text, "quad bar ") == 2);
  CHECK(count_lines(text, "quad quality_") == 0);
  CHECK(count_lines(text, "segment threshold ") == 0);
  CHECK(text.find("\"4 triangles: min 0.500, mean 0.860, max 0.990\"") != std::string::npos);
  CHECK(text.find("\"0.05\"") != std::string::npos);  // 20 bars, 1600 px: every edge is labelled
  const std::string narrow = to_text(histogram_figure(q, h, "t", "", 640, 480).scene);
  CHECK(narrow.find("\"0.05\"") == std::string::npos);  // 640 px: every other edge
  CHECK(narrow.find("\"0.10\"") != std::string::npos);
  CHECK(narrow.find("\"1.00\"") != std::string::npos);

  const QualityMeasureInfo& j = *find_quality_measure("jacobian");
  const std::string none = to_text(histogram_figure(j, make_histogram({}, j.lo, j.hi, j.bins), "t", "", 800, 600).scene);
  CHECK(none.find("\"no quads yet\"") != std::string::npos);
  CHECK(count_lines(none, "quad quality_") == 3);  // the legend only
  // A folded quad is counted in the first bar, and the caption says so.
  const std::string folded = to_text(histogram_figure(j, make_histogram({-0.2, 0.9}, j.lo, j.hi, j.bins), "t", "", 1600, 1200).scene);
  CHECK(folded.find("those under 0.0 are in the first bar") != std::string::npos);
}

