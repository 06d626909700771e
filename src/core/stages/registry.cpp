// The stage registry: the pipeline's stages, in order, each made from the options by one line.
// Adding a stage is one class, one state struct and one line here (README "Adding a stage").
#include "stages/pipeline.hpp"
#include "stages/sample_boundary.hpp"
#include "stages/structured_zones.hpp"
#include "stages/unstructured.hpp"

namespace hymesh {

const std::vector<StageFactory>& default_stage_registry() {
  static const std::vector<StageFactory> registry = {
      [](const PipelineOptions&) -> std::unique_ptr<Stage> { return std::make_unique<SampleBoundaryStage>(); },
      [](const PipelineOptions&) -> std::unique_ptr<Stage> { return std::make_unique<StructuredZonesStage>(); },
      [](const PipelineOptions&) -> std::unique_ptr<Stage> { return std::make_unique<FrontStage>(); },
      [](const PipelineOptions& o) -> std::unique_ptr<Stage> { return std::make_unique<DelaunayStage>(o.triangulator); },
      [](const PipelineOptions&) -> std::unique_ptr<Stage> { return std::make_unique<RecoveryStage>(); },
      [](const PipelineOptions&) -> std::unique_ptr<Stage> { return std::make_unique<SmoothStage>(); },
  };
  return registry;
}

}  // namespace hymesh
