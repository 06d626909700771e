// Argument parsing shared by the subcommands, and the domain loading they all start with.
#include "cli/commands.hpp"
#include "io/domain_json.hpp"
#include "stages/pipeline_state.hpp"
#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace hymesh {

const std::vector<Command>& commands() {
  static const std::vector<Command> list = {
      {"check", cmd_check}, {"steps", cmd_steps}, {"render", cmd_render}, {"mesh", cmd_mesh}, {"figures", cmd_figures},
      {"lesson", cmd_lesson}, {"animate", cmd_animate}};
  return list;
}

Args::Args(const std::vector<std::string>& args, std::vector<std::string> value_options,
           std::vector<std::string> flags, std::vector<std::string> repeatable) {
  auto has = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() > 1 && a[0] == '-' && !(a.size() > 1 && (std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.'))) {
      if (has(flags, a)) { flags_.push_back(a); continue; }
      if (has(value_options, a) || has(repeatable, a)) {
        if (i + 1 >= args.size()) throw UsageError("option " + a + " needs a value");
        if (!has(repeatable, a))
          for (const auto& [k, v] : values_)
            if (k == a) throw UsageError("option " + a + " given twice");
        values_.emplace_back(a, args[++i]);
        continue;
      }
      throw UsageError("unknown option " + a);
    }
    positional_.push_back(a);
  }
}

bool Args::flag(const std::string& name) const {
  return std::find(flags_.begin(), flags_.end(), name) != flags_.end();
}

std::optional<std::string> Args::value(const std::string& name) const {
  for (const auto& [k, v] : values_)
    if (k == name) return v;
  return std::nullopt;
}

std::vector<std::string> Args::values(const std::string& name) const {
  std::vector<std::string> out;
  for (const auto& [k, v] : values_)
    if (k == name) out.push_back(v);
  return out;
}

long Args::integer(const std::string& name, long dflt, long lo, long hi) const {
  auto v = value(name);
  if (!v) return dflt;
  size_t used = 0;
  long x = 0;
  try { x = std::stol(*v, &used); } catch (...) { used = 0; }
  if (used != v->size()) throw UsageError(name + " expects a whole number, got '" + *v + "'");
  if (x < lo || x > hi) throw UsageError(name + " must be between " + std::to_string(lo) + " and " + std::to_string(hi));
  return x;
}

std::string Args::one_positional(const char* what) const {
  if (positional_.empty()) throw UsageError(std::string("missing ") + what);
  if (positional_.size() > 1) throw UsageError("unexpected argument '" + positional_[1] + "'");
  return positional_[0];
}

PipelineOptions pipeline_options(const Args& args, bool narrate) {
  PipelineOptions o;
  o.narrate = narrate;
  if (auto t = args.value("--triangulator")) {
    if (*t == "bowyer-watson") o.triangulator = PipelineOptions::Triangulator::BowyerWatson;
    else if (*t == "delaunay-front") o.triangulator = PipelineOptions::Triangulator::DelaunayFront;
    else throw UsageError("--triangulator expects bowyer-watson or delaunay-front, got '" + *t + "'");
  }
  o.smoothing_sweeps = int(args.integer("--smoothing-sweeps", o.smoothing_sweeps, 0, 1000));
  return o;
}

std::shared_ptr<const Domain> load_domain(const std::string& path, const std::vector<std::string>& overrides) {
  nlohmann::json doc = read_json_file(path);
  for (const std::string& o : overrides) apply_override(doc, o, path);
  std::string base = std::filesystem::path(path).parent_path().string();
  auto d = std::make_shared<Domain>(parse_domain(doc, path, base.empty() ? "." : base));
  for (const std::string& w : d->warnings) std::fprintf(stderr, "hymesh: warning: %s\n", w.c_str());
  return d;
}

}  // namespace hymesh
