// The second pipeline of a comparison (see compare_run.hpp): overrides, labels, positions.
#include "io/compare_run.hpp"

#include "io/input_error.hpp"

#include <algorithm>
#include <charconv>

namespace hymesh {

namespace {

const char* triangulator_name(PipelineOptions::Triangulator t) {
  return t == PipelineOptions::Triangulator::DelaunayFront ? "delaunay-front" : "bowyer-watson";
}

std::uint64_t whole(const std::string& value, const std::string& where, std::uint64_t hi) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (value.empty() || ec != std::errc() || end != value.data() + value.size() || v > hi)
    throw InputError(where + ": expected a whole number from 0 to " + std::to_string(hi) + ", got '" + value + "'");
  return v;
}

// A's value at a JSON path of the domain document (the same path syntax as apply_override), or
// "default" where the document has none.
std::string document_value(const nlohmann::json& doc, const std::string& path) {
  const nlohmann::json* node = &doc;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '.') {
      ++i;
      continue;
    }
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos) return "default";
      std::size_t k = 0;
      const std::string idx = path.substr(i + 1, close - i - 1);
      const auto [end, ec] = std::from_chars(idx.data(), idx.data() + idx.size(), k);
      if (ec != std::errc() || end != idx.data() + idx.size() || !node->is_array() || k >= node->size()) return "default";
      node = &(*node)[k];
      i = close + 1;
      continue;
    }
    const std::size_t end = path.find_first_of(".[", i);
    const std::string key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (!node->is_object() || !node->contains(key)) return "default";
    node = &(*node)[key];
    i = end == std::string::npos ? path.size() : end;
  }
  if (node->is_string()) return node->get<std::string>();
  return node->dump();
}

}  // namespace

CompareOverride parse_compare_override(const std::string& text, const std::string& what) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError(what + " " + text + ": expected PATH=VALUE, e.g. zones[0].distribution=uniform or triangulator=lo");
  CompareOverride o{text.substr(0, eq), text.substr(eq + 1), false};
  const std::string where = what + " " + o.path;
  if (o.path == "triangulator") {
    o.option = true;
    if (o.value == "lo" || o.value == "delaunay-front") o.value = "delaunay-front";
    else if (o.value == "bw" || o.value == "bowyer-watson") o.value = "bowyer-watson";
    else throw InputError(where + ": expected bowyer-watson (bw) or delaunay-front (lo), got '" + o.value + "'");
  } else if (o.path == "smoothing_sweeps" || o.path == "smoothing-sweeps") {
    o.option = true;
    o.path = "smoothing_sweeps";
    whole(o.value, where, 1000);
  } else if (o.path == "seed") {
    o.option = true;
    whole(o.value, where, 4294967295ull);
  }
  return o;
}

PipelineOptions compare_options(PipelineOptions o, const std::vector<CompareOverride>& overrides) {
  for (const CompareOverride& c : overrides) {
    if (!c.option) continue;
    if (c.path == "triangulator")
      o.triangulator = c.value == "delaunay-front" ? PipelineOptions::Triangulator::DelaunayFront
                                                   : PipelineOptions::Triangulator::BowyerWatson;
    else if (c.path == "smoothing_sweeps")
      o.smoothing_sweeps = int(whole(c.value, c.path, 1000));
    else if (c.path == "seed")
      o.seed = whole(c.value, c.path, 4294967295ull);
  }
  return o;
}

std::vector<std::string> compare_domain_sets(const std::vector<CompareOverride>& overrides) {
  std::vector<std::string> out;
  for (const CompareOverride& c : overrides)
    if (!c.option) out.push_back(c.text());
  return out;
}

std::string compare_label_a(const nlohmann::json& doc, const PipelineOptions& a,
                            const std::vector<CompareOverride>& overrides) {
  std::string out;
  for (const CompareOverride& c : overrides) {
    std::string value;
    if (c.path == "triangulator") value = triangulator_name(a.triangulator);
    else if (c.path == "smoothing_sweeps") value = std::to_string(a.smoothing_sweeps);
    else if (c.path == "seed") value = std::to_string(a.seed);
    else value = document_value(doc, c.path);
    out += (out.empty() ? "" : ", ") + c.path + "=" + value;
  }
  return out;
}

std::string compare_label_b(const std::vector<CompareOverride>& overrides) {
  std::string out;
  for (const CompareOverride& c : overrides) out += (out.empty() ? "" : ", ") + c.text();
  return out;
}

std::uint64_t compare_step(const StagePosition& at, const Pipeline& p, const std::string& what) {
  return compare_step(at, p.stages(), p.step_count(), what);
}

std::uint64_t compare_step(const StagePosition& at, const std::vector<StageInfo>& stages, std::uint64_t total,
                           const std::string& what) {
  if (!at.stage) return at.end ? total : std::min(at.step, total);
  const auto it = std::find_if(stages.begin(), stages.end(), [&](const StageInfo& s) { return s.name == *at.stage; });
  if (it == stages.end()) throw InputError(what + ": unknown stage '" + *at.stage + "' (stages: " + stage_name_list() + ")");
  if (!it->started) throw InputError(what + ": the pipeline never reaches stage '" + *at.stage + "'");
  if (at.end) return it->first_step + it->steps;
  return it->first_step + std::min(at.step, it->steps);
}

}  // namespace hymesh
