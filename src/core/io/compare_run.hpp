// The second pipeline of a comparison (`hymesh render --compare`, the viewer's compare mode, a
// lesson beat's "compare"): its overrides, its labels and where it stands at a position.
// An override is PATH=VALUE: a pipeline option (triangulator=bowyer-watson|delaunay-front, also
// spelt lo or bw; smoothing_sweeps=N, also smoothing-sweeps; seed=N) or else a scalar of the
// domain file by its JSON path, as --set takes it (zones[0].distribution=uniform).
// A position maps to each pipeline by its own stage table: STAGE:N is N steps into that stage in
// each pipeline, clamped to the stage's end in the one where the stage is shorter (so the two
// panels show the same stage, each as far as it gets); STAGE is each one's end of that stage; a
// global step N is clamped to each pipeline's end; end is each one's end. No paper equation.
#pragma once
#include "io/stage_position.hpp"
#include "stages/pipeline.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace hymesh {

struct CompareOverride {
  std::string path, value;  // value as given (an option's spelling normalised: "lo" -> "delaunay-front")
  bool option = false;      // a pipeline option, not a JSON path
  std::string text() const { return path + "=" + value; }
};

// Parses "PATH=VALUE"; throws InputError "WHAT: ..." for a missing '=', an empty path or value, or
// a bad value of an option.
CompareOverride parse_compare_override(const std::string& text, const std::string& what);
// The options of pipeline B: a's with B's option overrides applied.
PipelineOptions compare_options(PipelineOptions a, const std::vector<CompareOverride>& overrides);
// B's domain overrides, as apply_override takes them.
std::vector<std::string> compare_domain_sets(const std::vector<CompareOverride>& overrides);
// What differs, in A ("zones[0].distribution=geometric", each overridden path with A's value: the
// document's or "default" when it has none; A's option value) and in B (the overrides).
std::string compare_label_a(const nlohmann::json& doc, const PipelineOptions& a,
                            const std::vector<CompareOverride>& overrides);
std::string compare_label_b(const std::vector<CompareOverride>& overrides);

// The global step of `at` in p, which has run to its end (see above); throws InputError "WHAT: ..."
// for a stage that p never reaches.
std::uint64_t compare_step(const StagePosition& at, const Pipeline& p, const std::string& what);
// The same from a pipeline's stage table and step count at its end (kept when it has moved since).
std::uint64_t compare_step(const StagePosition& at, const std::vector<StageInfo>& stages, std::uint64_t total,
                           const std::string& what);

}  // namespace hymesh
