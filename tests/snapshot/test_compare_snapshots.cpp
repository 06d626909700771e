// Snapshot of the compare figure (scene/compare_figure.hpp; text and pixels, see
// snapshot_check.hpp): the square with a hole meshed at two densities, finished, side by side
// with the elements of one mesh only highlighted and the two min-angle histograms overlaid; and
// the same two pipelines at front:40 (no histogram panel). A change of the panels' layout, of the
// difference view or of the overlaid chart fails it.
#include "io/compare_run.hpp"
#include "io/domain_json.hpp"
#include "scene/compare_figure.hpp"
#include "snapshot_check.hpp"
#include "stages/assemble.hpp"
#include "stages/pipeline.hpp"

#include <catch2/catch.hpp>

using namespace hymesh;

namespace {

std::shared_ptr<const Domain> square_hole(const std::vector<std::string>& sets) {
  const std::string path = std::string(HYMESH_SOURCE_DIR) + "/lessons/domains/square-hole.json";
  nlohmann::json doc = read_json_file(path);
  for (const std::string& s : sets) apply_override(doc, s, path);
  return std::make_shared<Domain>(parse_domain(doc, path, std::string(HYMESH_SOURCE_DIR) + "/lessons/domains"));
}

CompareFigureInput two_densities(const StagePosition& at) {
  Pipeline a(square_hole({"density.h0=0.3"}), PipelineOptions{false});
  Pipeline b(square_hole({"density.h0=0.5"}), PipelineOptions{false});
  CompareFigureInput in;
  const QualityMeasureInfo* m = find_quality_measure("min-angle");
  Pipeline* ps[2] = {&a, &b};
  CompareSide* sides[2] = {&in.a, &in.b};
  for (int k = 0; k < 2; ++k) {
    ps[k]->run_to_end();
    ps[k]->seek(compare_step(at, *ps[k], "at"));
    sides[k]->scene = ps[k]->draw();
    sides[k]->label = k ? "density.h0=0.5" : "density.h0=0.3";
    sides[k]->where = ps[k]->caption();
    if (at.end) {
      const HybridMesh mesh = assemble_mesh(ps[k]->state());
      sides[k]->histogram = make_histogram(quality_values(mesh, m->measure), m->lo, m->hi, m->bins);
    }
  }
  in.measure = m;
  in.title = "square with a hole: A vs B at " + stage_position_text(at);
  return in;
}

}  // namespace

TEST_CASE("compare figure: two densities side by side, difference and histograms", "[snapshot][compare]") {
  const CompareFigure end = compare_figure(two_densities(StagePosition{std::nullopt, 0, true}), 960, 720);
  snapshot::check_snapshot("compare-square-hole-end", end.scene, 960, 720, light_palette(), end.view);
  const CompareFigure front = compare_figure(two_densities(StagePosition{std::string("front"), 40, false}), 960, 540);
  CHECK(front.scene.insets.size() == 2);
  snapshot::check_snapshot("compare-square-hole-front40", front.scene, 960, 540, light_palette(), front.view);
}
