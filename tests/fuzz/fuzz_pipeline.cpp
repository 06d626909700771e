// libFuzzer target: the whole pipeline (sample -> structured -> front -> delaunay -> recover ->
// smooth) on a small domain decoded from the fuzz bytes by the random-domain generator of the
// property tests (tests/property/random_domain.hpp: the bytes stand for its random numbers).
// The domain is read from its JSON text, held to a small element budget, and run in batch mode
// with a step limit. The result must be an InputError, a stage error, or a mesh that passes
// check_mesh; anything else (a crash, a hang past the step limit, UB) is a finding.
#include "io/domain_json.hpp"
#include "io/input_error.hpp"
#include "mesh/hybrid_mesh.hpp"
#include "random_domain.hpp"
#include "sizing/element_estimate.hpp"
#include "stages/assemble.hpp"
#include "stages/pipeline.hpp"
#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hymesh;
  testing::ByteSource source(data, size);
  testing::RandomDomainOptions options;
  options.max_elements = 400;
  nlohmann::json doc = testing::random_domain(source, options);
  std::shared_ptr<Domain> d;
  try {
    d = std::make_shared<Domain>(parse_domain(doc, "fuzz.json", "."));
    enforce_element_budget(*d, 20000);
  } catch (const InputError&) {
    return 0;
  }
  Pipeline p(d, PipelineOptions{false});
  while (!p.finished() && p.step_count() < 1000000) p.step();
  if (!p.finished()) {
    std::fprintf(stderr, "pipeline did not finish in 1e6 steps on:\n%s\n", doc.dump().c_str());
    std::abort();
  }
  if (p.failed()) return 0;
  std::string problem = check_mesh(assemble_mesh(p.state()));
  if (!problem.empty()) {
    std::fprintf(stderr, "invalid mesh (%s) on:\n%s\n", problem.c_str(), doc.dump().c_str());
    std::abort();
  }
  return 0;
}
