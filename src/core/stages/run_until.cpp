// Run until the next event of a kind (see run_until.hpp).
#include "stages/run_until.hpp"
#include <algorithm>
#include <stdexcept>

namespace hymesh {

namespace {
constexpr const char* kEventNames[] = {"rejection", "flip", "fold", "refusal"};
}

const std::vector<std::string>& until_target_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n(std::begin(kEventNames), std::end(kEventNames));
    for (const std::string& s : Pipeline::stage_names()) n.push_back(s);
    return n;
  }();
  return names;
}

std::string until_target_list() {
  std::string out;
  for (const char* n : kEventNames) out += std::string(out.empty() ? "" : ", ") + n;
  out += ", or a stage (its next step):";
  bool first = true;
  for (const std::string& s : Pipeline::stage_names()) out += (first ? " " : ", ") + s, first = false;
  return out;
}

std::optional<UntilTarget> parse_until_target(const std::string& name) {
  for (int k = 0; k < 4; ++k)
    if (name == kEventNames[k]) return UntilTarget{UntilKind(k), {}};
  for (const std::string& s : Pipeline::stage_names())
    if (name == s) return UntilTarget{UntilKind::Stage, s};
  return std::nullopt;
}

std::string until_target_name(const UntilTarget& t) {
  return t.kind == UntilKind::Stage ? t.stage : kEventNames[int(t.kind)];
}

std::string until_target_noun(const UntilTarget& t) {
  switch (t.kind) {
    case UntilKind::Rejection: return "rejected candidate";
    case UntilKind::Flip: return "recovery flip";
    case UntilKind::Fold: return "folded ring";
    case UntilKind::Refusal: return "refused smoothing move";
    case UntilKind::Stage: break;
  }
  return "step of stage '" + t.stage + "'";
}

bool step_matches(const std::vector<StepEvent>& events, int step_stage, const std::vector<StageInfo>& stages,
                  const UntilTarget& t) {
  auto stage_is = [&](const char* name) {
    return step_stage >= 0 && std::size_t(step_stage) < stages.size() && stages[std::size_t(step_stage)].name == name;
  };
  switch (t.kind) {
    case UntilKind::Rejection:
      return std::any_of(events.begin(), events.end(), [](const StepEvent& e) {
        if (const auto* c = std::get_if<event::CandidateTested>(&e)) return c->outcome != CandidateOutcome::Accepted;
        if (const auto* c = std::get_if<event::DelaunayCandidate>(&e)) return c->outcome != DelaunayFrontOutcome::Chosen;
        return false;
      });
    case UntilKind::Flip: return find_event<event::EdgeFlipped>(events) != nullptr;
    case UntilKind::Fold:
      return std::any_of(events.begin(), events.end(), [&](const StepEvent& e) {
        if (const auto* c = std::get_if<event::RingChecked>(&e)) return c->folded > 0;
        return std::holds_alternative<event::Failed>(e) && stage_is("structured");
      });
    case UntilKind::Refusal: return find_event<event::MoveRefused>(events) != nullptr;
    case UntilKind::Stage:
      return step_stage >= 0 && std::size_t(step_stage) < stages.size() && stages[std::size_t(step_stage)].name == t.stage;
  }
  return false;
}

bool last_step_matches(const Pipeline& p, const UntilTarget& t) {
  return step_matches(p.events(), p.state().last_step_stage, p.stages(), t);
}

RunUntilResult run_until(Pipeline& p, const UntilTarget& t, std::uint64_t max_steps) {
  if (!p.state().options.narrate)
    throw std::logic_error("run until an event needs a pipeline that records events (narration on)");
  if (t.kind == UntilKind::Stage &&
      std::none_of(p.stages().begin(), p.stages().end(), [&](const StageInfo& s) { return s.name == t.stage; }))
    throw std::invalid_argument("unknown stage '" + t.stage + "'");
  RunUntilResult r;
  r.from = p.step_count();
  for (std::uint64_t taken = 0; taken < max_steps; ++taken) {
    if (!p.step()) break;
    if (last_step_matches(p, t)) {
      r.found = true;
      r.at = p.step_count();
      return r;
    }
  }
  r.at = p.step_count();
  r.limited = !p.finished();
  return r;
}

}  // namespace hymesh
