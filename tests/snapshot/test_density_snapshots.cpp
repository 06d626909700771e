// Snapshots of the density layer (sizing/density_field.hpp): h(x, y) as a colour map with its
// legend, over a sampled boundary, on a domain with a strong point source (light palette, the
// whole domain: the L's missing quarter and the hole stay background) and at the leading edge of
// NACA0012 over the finished mesh (dark palette, zoomed: the element fills are left out so the
// colours show between the edges).
#include "io/domain_json.hpp"
#include "sizing/density_field.hpp"
#include "snapshot_check.hpp"
#include "stages/pipeline.hpp"
#include <catch2/catch.hpp>

using namespace hymesh;

TEST_CASE("density layer: a strong source, and NACA0012's leading edge over the mesh", "[snapshot][density_field]") {
  auto source = std::make_shared<Domain>(read_domain_file(std::string(HYMESH_SOURCE_DIR) + "/tests/data/density-source.json"));
  Pipeline p(source, PipelineOptions{false});
  p.run_to_stage_end("sample");
  Scene scene = p.draw();
  scene.fields.push_back(density_field(*source));
  snapshot::check_snapshot("density-source", scene, 640, 480, light_palette());

  auto naca = std::make_shared<Domain>(read_domain_file(std::string(HYMESH_SOURCE_DIR) + "/lessons/domains/naca0012.json"));
  Pipeline q(naca, PipelineOptions{false});
  q.run_to_end();
  Scene mesh = q.draw();
  mesh.fields.push_back(density_field(*naca));
  BBox view;
  view.add({-0.03, -0.04});
  view.add({0.09, 0.04});
  snapshot::check_snapshot("density-naca0012-leading-edge", mesh, 640, 480, dark_palette(), view);
}
