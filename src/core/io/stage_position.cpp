// Pipeline positions: parsing the text form and resolving a position to a global step (see
// stage_position.hpp). Only the Pipeline's public API is used.
#include "io/stage_position.hpp"
#include "io/input_error.hpp"
#include <algorithm>

namespace hymesh {

namespace {

std::optional<std::uint64_t> whole_number(const std::string& s) {
  if (s.empty() || s.size() > 18 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  return std::stoull(s);
}

// keyed: name the failing key as a JSON path does ("WHERE.step: ..."), for lesson files;
// otherwise "WHERE: ...", for command-line options.
std::uint64_t resolve(const StagePosition& at, const std::vector<StageInfo>& stages, std::uint64_t total_steps,
                      bool failed, const std::string& where, bool keyed) {
  auto place = [&](const char* key) { return keyed ? where + "." + key + ": " : where + ": "; };
  const std::string stopped =
      failed ? " (the pipeline stopped with an error at step " + std::to_string(total_steps) + ")" : "";
  if (!at.stage) {
    if (at.end) {
      if (failed) throw InputError(place("end") + "the pipeline does not reach its end" + stopped);
      return total_steps;
    }
    if (at.step > total_steps)
      throw InputError(place("step") + "step " + std::to_string(at.step) + " is beyond the end of the pipeline (" +
                       std::to_string(total_steps) + " steps)" + stopped);
    return at.step;
  }
  auto it = std::find_if(stages.begin(), stages.end(), [&](const StageInfo& s) { return s.name == *at.stage; });
  if (it == stages.end()) throw InputError(place("stage") + "unknown stage '" + *at.stage + "' (stages: " + stage_name_list() + ")");
  if (!it->started) throw InputError(place("stage") + "the pipeline never reaches stage '" + *at.stage + "'" + stopped);
  if (it->finished && it->steps == 0)
    throw InputError(place("stage") + "stage '" + *at.stage + "' has no step on this domain (nothing to do: " +
                     (*at.stage == "structured" ? "no structured zone" : "skipped") + ")");
  if (at.end) {
    if (!it->finished) throw InputError(place("end") + "stage '" + *at.stage + "' never finishes" + stopped);
    return it->first_step + it->steps;
  }
  if (at.step > it->steps)
    throw InputError(place("step") + "step " + std::to_string(at.step) + " is beyond the end of stage '" + *at.stage +
                     "' (" + std::to_string(it->steps) + " steps)" + stopped);
  return it->first_step + at.step;
}

}  // namespace

std::string stage_name_list() {
  std::string list;
  for (const auto& n : Pipeline::stage_names()) list += (list.empty() ? "" : ", ") + n;
  return list;
}

void check_stage_name(const std::string& name, const std::string& what) {
  const auto& names = Pipeline::stage_names();
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw InputError(what + ": unknown stage '" + name + "' (stages: " + stage_name_list() + ")");
}

StagePosition parse_stage_position(const std::string& text_in, const std::string& what) {
  StagePosition at;
  std::string text = text_in;
  if (const auto dot = text.rfind('.'); dot != std::string::npos) {
    const auto k = whole_number(text.substr(dot + 1));
    const auto colon = text.find(':');
    const auto n = whole_number(colon != std::string::npos && colon < dot ? text.substr(colon + 1, dot - colon - 1)
                                                                          : text.substr(0, dot));
    if (!k || !n || *k == 0 || *n == 0)
      throw InputError(what + ": a sub-step is N.K with N and K >= 1 (STAGE:N.K or N.K), got '" + text_in + "'");
    at.sub = *k;
    text.erase(dot);
  }
  if (text == "end") {
    at.end = true;
    return at;
  }
  if (auto n = whole_number(text)) {
    at.step = *n;
    return at;
  }
  const auto colon = text.find(':');
  const std::string stage = text.substr(0, colon);
  check_stage_name(stage, what);
  at.stage = stage;
  if (colon == std::string::npos) {
    at.end = true;
    return at;
  }
  const std::string rest = text.substr(colon + 1);
  if (rest == "end") at.end = true;
  else if (auto n = whole_number(rest)) at.step = *n;
  else throw InputError(what + ": expected STAGE, STAGE:N or N, got '" + text + "'");
  return at;
}

std::string stage_position_text(const StagePosition& at) {
  std::string sub;  // appended, not "." + to_string(): GCC 12's -Wrestrict misfires on that
  if (at.sub) sub.append(".").append(std::to_string(at.sub));
  if (!at.stage) return at.end ? "end" : std::to_string(at.step) + sub;
  return at.end ? *at.stage : *at.stage + ":" + std::to_string(at.step) + sub;
}

std::uint64_t resolve_position(const StagePosition& at, const std::vector<StageInfo>& stages,
                               std::uint64_t total_steps, bool failed, const std::string& where) {
  return resolve(at, stages, total_steps, failed, where, true);
}

std::uint64_t resolve_position(Pipeline& p, const StagePosition& at, const std::string& what) {
  if (at.stage) {
    check_stage_name(*at.stage, what);
    p.run_to_stage_end(*at.stage);  // the stage's step count is then final (or the pipeline failed in it)
  } else if (at.end) {
    p.run_to_end();
  } else {
    p.seek(at.step);  // stops at the end when the step is past it: step_count() is then the total
  }
  return resolve(at, p.stages(), p.step_count(), p.failed(), what, false);
}

void seek_position(Pipeline& p, const StagePosition& at, const std::string& what) {
  seek_resolved(p, resolve_position(p, at, what), at, what);
}

void seek_resolved(Pipeline& p, std::uint64_t step, const StagePosition& at, const std::string& what) {
  if (!at.sub) return p.seek(step);
  const std::size_t count = p.seek_sub_step(step, at.sub);
  if (at.sub < count) return;
  const std::string has = count <= 1 ? "no sub-steps" : "sub-steps 1 to " + std::to_string(count - 1) + " (" +
                                                             std::to_string(count) + " is the whole step)";
  throw InputError(what + ": step " + std::to_string(step) + " has no sub-step " + std::to_string(at.sub) + " (it has " +
                   has + (p.state().options.narrate ? "" : "; batch mode records none") + ")");
}

}  // namespace hymesh
