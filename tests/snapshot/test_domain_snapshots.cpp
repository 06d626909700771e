// Snapshots of pipeline states of the shipped domains (text and pixels, see snapshot_check.hpp):
// the sampled boundary of each domain, a zoom on a leading edge with labels, a structured ring
// being mapped, and a finished ring (the paper's map, and normal columns). A change of what a stage draws fails these.
#include "io/domain_json.hpp"
#include "scene/figure_geometry.hpp"
#include "scene/figure_layout.hpp"
#include "scene/label_layout.hpp"
#include "snapshot_check.hpp"
#include "stages/pipeline.hpp"
#include "stages/step_events.hpp"
#include "scene/camera.hpp"
#include <algorithm>
#include <catch2/catch.hpp>

using namespace hymesh;

static std::shared_ptr<const Domain> shipped(const std::string& name) {
  return std::make_shared<Domain>(read_domain_file(std::string(HYMESH_SOURCE_DIR) + "/lessons/domains/" + name + ".json"));
}

static BBox box(double x0, double y0, double x1, double y1) {
  BBox b;
  b.add({x0, y0});
  b.add({x1, y1});
  return b;
}

TEST_CASE("sampled boundary of every shipped domain", "[snapshot][domain]") {
  for (const char* name : {"square-hole", "annulus", "naca0012", "binaca0012", "e211"}) {
    INFO(name);
    Pipeline p(shipped(name), PipelineOptions{false});
    p.run_to_stage_end("sample");
    snapshot::check_snapshot(std::string("sample-") + name, p.draw(), 640, 480, light_palette());
  }
}

TEST_CASE("leading edge of NACA0012 with labels, and the profile half sampled", "[snapshot][domain]") {
  Pipeline p(shipped("naca0012"), PipelineOptions{false});
  p.run_to_stage_end("sample");
  Pipeline::DrawOptions labels;
  labels.labels = true;
  snapshot::check_snapshot("naca0012-leading-edge-labels", p.draw(labels), 640, 480, light_palette(),
                           box(-0.01, -0.02, 0.03, 0.02));
  // Stepping mode: the last step's events highlight the point just placed (batch mode records none).
  // Step 111: the set-up step, then 110 points.
  Pipeline stepping(shipped("naca0012"));
  stepping.seek(111);
  snapshot::check_snapshot("naca0012-sampling-midway", stepping.draw(), 640, 480, dark_palette(), box(-0.1, -0.4, 1.1, 0.4));
}

TEST_CASE("structured ring being mapped and finished", "[snapshot][structured]") {
  Pipeline p(shipped("naca0012-8-layers"), PipelineOptions{false});
  p.run_to_stage("structured");
  std::uint64_t start = p.step_count();
  p.seek(start + 700);
  snapshot::check_snapshot("ring-mapping", p.draw(), 640, 480, light_palette(), box(-0.15, -0.3, 1.2, 0.3));
  p.run_to_stage_end("structured");
  snapshot::check_snapshot("ring-trailing-edge", p.draw(), 640, 480, light_palette(), box(0.9, -0.08, 1.1, 0.08));
}

TEST_CASE("normal columns round a blunt trailing edge: the columns and fans being mapped, the finished ring", "[snapshot][structured]") {
  Pipeline p(shipped("naca0012-blunt-normal"), PipelineOptions{false});
  p.run_to_stage("structured");
  p.seek(p.step_count() + 1400);
  snapshot::check_snapshot("ring-normal-columns-mapping", p.draw(), 640, 480, light_palette(), box(0.97, -0.03, 1.03, 0.03));
  p.run_to_stage_end("structured");
  snapshot::check_snapshot("ring-normal-columns-blunt-te", p.draw(), 640, 480, light_palette(), box(0.985, -0.015, 1.015, 0.015));
}

TEST_CASE("structured rings: an exact polar grid, NACA0012 with 2 and 8 layers", "[snapshot][structured]") {
  Pipeline annulus(shipped("annulus-ring"), PipelineOptions{false});
  annulus.run_to_end();
  snapshot::check_snapshot("ring-annulus-polar", annulus.draw(), 640, 480, light_palette());

  auto d = shipped("naca0012-8-layers");
  Pipeline eight(d, PipelineOptions{false});
  eight.run_to_stage_end("structured");
  snapshot::check_snapshot("ring-naca0012-8-layers", eight.draw(), 640, 480, light_palette(), box(-0.15, -0.2, 1.15, 0.2));

  nlohmann::json doc = read_json_file(std::string(HYMESH_SOURCE_DIR) + "/lessons/domains/naca0012-8-layers.json");
  doc["zones"][0]["layers"] = 2;
  doc["zones"][0]["offset"] = 0.03;
  Pipeline two(std::make_shared<Domain>(parse_domain(doc, "naca0012-2-layers.json", ".")), PipelineOptions{false});
  two.run_to_stage_end("structured");
  snapshot::check_snapshot("ring-naca0012-2-layers", two.draw(), 640, 480, light_palette(), box(-0.15, -0.2, 1.15, 0.2));
}

TEST_CASE("unstructured stages: front, Delaunay cavity, recovery, the final hybrid mesh", "[snapshot][unstructured]") {
  auto d = shipped("square-hole");
  Pipeline p(d);
  p.run_to_stage("front");
  p.seek(p.step_count() + 300);
  snapshot::check_snapshot("front-square-hole", p.draw(), 640, 480, light_palette());
  p.run_to_stage("delaunay");
  p.seek(p.step_count() + 200);
  snapshot::check_snapshot("delaunay-square-hole", p.draw(), 640, 480, light_palette());
  p.run_to_stage("recover");
  p.seek(p.step_count() + 3);
  snapshot::check_snapshot("recover-square-hole", p.draw(), 640, 480, light_palette());
  Pipeline hybrid(shipped("naca0012-8-layers"), PipelineOptions{false});
  hybrid.run_to_end();
  snapshot::check_snapshot("hybrid-naca0012-8-layers", hybrid.draw(), 640, 480, light_palette(), box(-0.3, -0.4, 1.4, 0.4));
}

TEST_CASE("Delaunay stage with every boundary point numbered: labels apart, moved with a leader or dropped", "[snapshot][labels]") {
  Pipeline p(shipped("naca0012-8-layers"), PipelineOptions{false});
  p.run_to_stage("delaunay");
  p.seek(p.step_count() + 100);
  Pipeline::DrawOptions labels;
  labels.labels = true;
  const Scene scene = p.draw(labels);
  const BBox view = box(-0.1, -0.3, 1.1, 0.3);
  snapshot::check_snapshot("delaunay-naca0012-labels", scene, 640, 480, light_palette(), view);
  // The renderer reports what the placement pass (the SVG writer's too) moved and dropped.
  for (std::optional<BBox> v : {std::optional<BBox>(view), std::optional<BBox>()}) {
    const Camera cam = headless::figure_camera(scene, 640, 480, v);
    const figure::FigureFrame frame = figure::figure_frame(
        scene, 640, 480, figure::text_height(light_palette().style(Role::Label), figure::image_scale(640, 480)), true);
    const figure::LabelLayout layout = figure::layout_labels(scene.labels, cam, light_palette(), frame.obstacles());
    snapshot::render_figure(scene, 640, 480, light_palette(), v);
    const render::DrawStats& stats = snapshot::test_context().renderer().last_stats();
    CHECK(stats.labels_dropped == layout.dropped);
    CHECK(stats.labels_moved == layout.moved);
    CHECK(stats.labels_dropped > 0);
    CHECK(stats.labels_moved > 0);
  }
}

// The operations a student must see (issue 15): on slot-plate (lesson 8) a missing segment with
// the edges crossing it, a flip with its old diagonal (dashed) and its new one, the triangles
// about to be removed; a smoothing sweep's displacements, refusals and optimised stars; the front
// with a rejected candidate, its proximity circle and the reason, its edges over its points.
static std::size_t count_role(const Scene& s, Role r) {
  std::size_t n = 0;
  for (const auto& t : s.triangles) n += t.role == r;
  for (const auto& g : s.segments) n += g.role == r;
  for (const auto& a : s.arrows) n += a.role == r;
  for (const auto& p : s.points) n += p.role == r;
  for (const auto& l : s.labels) n += l.role == r;
  return n;
}

TEST_CASE("recovery on slot-plate: the missing segment, the crossing edges, each flip, the removal marks",
          "[snapshot][recover]") {
  Pipeline p(shipped("slot-plate"));
  p.run_to_stage("recover");
  const std::uint64_t start = p.step_count();
  p.seek(start + 76);  // segment 65 missing, two edges cross it (lesson 8 beat 2)
  Scene missing = p.draw();
  CHECK(count_role(missing, Role::Highlight) == 2);
  CHECK(count_role(missing, Role::Annotation) == 1);
  snapshot::check_snapshot("recover-slot-missing", missing, 640, 480, light_palette(), follow_view(missing.focus, missing.bounds()));
  p.seek(start + 77);  // the first flip: the segment still crossed once
  Scene flip = p.draw();
  CHECK(count_role(flip, Role::FlipRemoved) == 5);  // the old diagonal's dashes
  CHECK(count_role(flip, Role::FlipAdded) == 1);
  snapshot::check_snapshot("recover-slot-flip", flip, 640, 480, light_palette(), follow_view(flip.focus, flip.bounds()));
  // The segment is drawn over the boundary's line: segments come after the curves in every
  // consumer, and this stage draws the boundary before its operation.
  p.seek(start + 93);  // Lawson done: the next step removes the outside
  Scene marks = p.draw();
  CHECK(count_role(marks, Role::Removed) > 0);
  snapshot::check_snapshot("recover-slot-removal-marks", marks, 640, 480, light_palette(), box(0.5, 0.6, 4.7, 2.4));
  p.run_to_stage_end("recover");
  CHECK(count_role(p.draw(), Role::Removed) == 0);  // removed now: beats 5 and 6 differ
}

TEST_CASE("smoothing sweep: displacement arrows, refused moves with their reason, optimised stars", "[snapshot][smooth]") {
  Pipeline p(shipped("naca0012"));
  p.run_to_stage("smooth");
  p.seek(p.step_count() + 2);  // the set-up, then the first sweep (lesson 9 beat 2)
  const Scene sweep = p.draw();
  CHECK(count_role(sweep, Role::Displacement) > 0);
  CHECK(count_role(sweep, Role::Refused) > 0);
  CHECK(count_role(sweep, Role::Annotation) == count_events<event::MoveRefused>(p.events()));
  CHECK(count_role(sweep, Role::Star) > 0);
  snapshot::check_snapshot("smooth-naca0012-sweep", sweep, 640, 480, light_palette(), box(0.3, 0.0, 0.75, 0.25));
  // The finished pipeline's picture is the final mesh, with no sweep drawn over it.
  p.run_to_end();
  const Scene final_mesh = p.draw();
  CHECK(count_role(final_mesh, Role::Displacement) + count_role(final_mesh, Role::Refused) +
            count_role(final_mesh, Role::Star) + count_role(final_mesh, Role::Annotation) ==
        0);
}

TEST_CASE("front: a rejected candidate with its proximity circle and reason; markers follow the zoom",
          "[snapshot][front]") {
  Pipeline p(shipped("square-hole"));
  p.run_to_stage("front");
  const std::uint64_t start = p.step_count();
  // The first step from the start of the front whose candidates include a rejection.
  std::uint64_t n = 1;
  for (;; ++n) {
    p.seek(start + n);
    const auto& ev = p.events();
    if (std::any_of(ev.begin(), ev.end(), [](const StepEvent& e) {
          const auto* c = std::get_if<event::CandidateTested>(&e);
          return c && c->outcome != CandidateOutcome::Accepted;
        }))
      break;
  }
  const Scene s = p.draw();
  CHECK(s.point_spacing > 0);
  CHECK(count_role(s, Role::Annotation) >= 1);
  snapshot::check_snapshot("front-rejection", s, 640, 480, light_palette(), follow_view(s.focus, s.bounds()));
  snapshot::check_snapshot("front-fit-view-markers", s, 640, 480, light_palette());
}
