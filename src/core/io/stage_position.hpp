// Pipeline positions, the one syntax of every command, the lessons and the viewer: a position is
// a stage's end (`STAGE`), N steps into a stage (`STAGE:N`, 0 being its start) or global step N
// (`N`); `STAGE:end` and `end` (the end of the whole pipeline) are accepted too. A sub-step is
// addressed by a suffix `.K` on a step (`delaunay:120.3`, `5000.3`): step 120 of the stage taken
// K sub-steps in (Pipeline::seek_sub_step; K from 1 to the step's sub-step count less one). A position is
// resolved to a global step through the Pipeline's public API only (stages(), step_count(),
// failed(), run_to_*(), seek()). A step beyond its stage's or the pipeline's end, a stage the
// domain has no step in (no structured zone), or a position the pipeline never reaches because it
// failed is an InputError naming the place, e.g.
//   "--to: step 999999 is beyond the end of stage 'sample' (104 steps)".
#pragma once
#include "stages/pipeline.hpp"
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hymesh {

// Exactly one of the forms:
//   stage + step   after `step` steps of that stage (0: the stage's start)
//   stage + end    when that stage has finished
//   step           after `step` global steps;  end alone: the end of the whole pipeline
struct StagePosition {
  std::optional<std::string> stage;
  std::uint64_t step = 0;
  bool end = false;
  std::uint64_t sub = 0;  // N.K: K sub-steps into step N (0: the whole step); only with a step N >= 1
};

// STAGE:0, a stage's start: drawn by that stage (Pipeline::DrawOptions::stage_start), while the
// same global step as a plain number or as the previous stage's end is drawn by the previous stage.
inline bool is_stage_start(const StagePosition& at) { return at.stage && !at.end && at.step == 0; }

// Parses "STAGE", "STAGE:N", "N", "STAGE:end" or "end", and "STAGE:N.K" or "N.K" (N, K >= 1). Throws InputError "WHAT: ..." for an
// unknown stage or a malformed position; what names the option, e.g. "--from".
StagePosition parse_stage_position(const std::string& text, const std::string& what);
// The text form parse_stage_position reads back: "front:40", "front", "123", "end", "delaunay:12.3".
std::string stage_position_text(const StagePosition& at);
// The stage names joined for messages: "sample, structured, front, delaunay, recover, smooth".
std::string stage_name_list();
// Throws InputError "WHAT: unknown stage 'NAME' (stages: ...)" unless name is a stage's name.
void check_stage_name(const std::string& name, const std::string& what);

// The global step a position names, from the stage table of a pipeline that has run to its end
// (stages(), step_count() and failed() after run_to_end()). Throws InputError "WHERE.step: ...",
// "WHERE.stage: ..." or "WHERE.end: ..."; where is the place to name, e.g. "lesson.json: beats[2].at".
std::uint64_t resolve_position(const StagePosition& at, const std::vector<StageInfo>& stages,
                               std::uint64_t total_steps, bool failed, const std::string& where);
// The same on a pipeline that need not have run to its end: runs it only as far as the position
// needs (the end of the position's stage, or the global step), then resolves. The pipeline is
// left somewhere at or after the position; seek() it there. Errors name `what` without the
// ".step" suffixes: "--stage: step 999999 is beyond the end of stage 'sample' (104 steps)".
std::uint64_t resolve_position(Pipeline& p, const StagePosition& at, const std::string& what);
// resolve_position(p, at, what), then p.seek() to it (seek_resolved for its sub-step).
void seek_position(Pipeline& p, const StagePosition& at, const std::string& what);
// p.seek(step), or with at.sub, p.seek_sub_step(step, at.sub); throws InputError "WHAT: step N has
// no sub-step K (...)" when step N has fewer sub-steps (then p is left at step N).
void seek_resolved(Pipeline& p, std::uint64_t step, const StagePosition& at, const std::string& what);

}  // namespace hymesh
