// The stage interface (see README "Architecture: stages"). A stage is a resumable state machine:
// step() performs one atomic, explainable operation on the shared PipelineState (one point placed,
// one grid node mapped, one point inserted, ...), narration() says in one line what the last step
// decided and why, draw() shows the current state. Stages are copyable through clone(), which is
// how the Pipeline keeps checkpoints for seek and back.
#pragma once
#include "scene/scene.hpp"
#include "stages/pipeline_state.hpp"
#include <memory>
#include <string>
#include <string_view>

namespace hymesh {

class Stage {
 public:
  virtual ~Stage() = default;
  virtual std::string_view name() const = 0;  // short id: "sample", "structured", ...
  virtual std::string_view title() const = 0; // "Sample boundary", ...
  virtual void step(PipelineState& state) = 0;  // precondition: !done()
  virtual bool done() const = 0;
  virtual double progress() const = 0;  // 0..1
  virtual const std::string& narration() const = 0;  // of the last step ("" in batch mode)
  virtual void draw(const PipelineState& state, SceneBuilder& out) const = 0;
  virtual std::unique_ptr<Stage> clone() const = 0;
};

}  // namespace hymesh
