// "Run until the next event": steps a Pipeline until the last step's typed events (step_events.hpp)
// hold one of a few kinds a student wants to jump to, a rejected candidate, a recovery flip, a
// folded ring, a refused smoothing move, or until a given stage takes a step. One fixed list of
// names serves the viewer's keys and buttons, the CLI's `--until EVENT` and the timeline's marks.
// Events are recorded only with narration on (PipelineOptions::narrate), so the search refuses a
// batch pipeline rather than silently never finding anything.
#pragma once
#include "stages/pipeline.hpp"
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hymesh {

enum class UntilKind : std::uint8_t {
  Rejection,  // a candidate rejected: CandidateTested not Accepted, DelaunayCandidate not Chosen
  Flip,       // a recovery flip (EdgeFlipped)
  Fold,       // a ring with folded cells (RingChecked folded > 0), or the structured stage's Failed
  Refusal,    // a smoothing move refused (MoveRefused)
  Stage,      // any step of the stage named in UntilTarget::stage
};

struct UntilTarget {
  UntilKind kind = UntilKind::Rejection;
  std::string stage;  // for Stage: a name of Pipeline::stage_names()
  bool operator==(const UntilTarget&) const = default;
};

// The names parse_until_target accepts, in order: rejection, flip, fold, refusal, then the stage
// names (sample, structured, ...), each meaning "the next step of that stage".
const std::vector<std::string>& until_target_names();
// "rejection, flip, fold, refusal, or a stage: sample, structured, ..." for help and errors.
std::string until_target_list();
std::optional<UntilTarget> parse_until_target(const std::string& name);
std::string until_target_name(const UntilTarget& t);
// "rejection" -> "rejected candidate", "refusal" -> "refused move", "smooth" -> "step of Laplacian
// smoothing"-like words for messages ("no flip after step 12").
std::string until_target_noun(const UntilTarget& t);

// Whether the last step of p (its events, the stage that took it) is such an event.
bool last_step_matches(const Pipeline& p, const UntilTarget& t);
// The same test on a step's events and the index of the stage that took it.
bool step_matches(const std::vector<StepEvent>& events, int step_stage, const std::vector<StageInfo>& stages,
                  const UntilTarget& t);

struct RunUntilResult {
  bool found = false;
  std::uint64_t from = 0;  // the step the search started from
  std::uint64_t at = 0;    // the step reached: the matching one, or the end (or max_steps later)
  bool limited = false;    // stopped by max_steps before the end, nothing found
};
// Steps p at least once, until the last step matches t; not found, p is left at its end (or after
// max_steps steps). Throws std::logic_error when p does not record events (narration off), and
// std::invalid_argument for a Stage target naming no stage of p.
RunUntilResult run_until(Pipeline& p, const UntilTarget& t, std::uint64_t max_steps = ~std::uint64_t{0});

}  // namespace hymesh
