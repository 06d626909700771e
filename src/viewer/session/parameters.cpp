// The Parameters panel model (see parameters.hpp): collecting the editable values of a Domain and
// of the PipelineOptions, and setting options from text. No paper equation.
#include "viewer/session/parameters.hpp"

#include "io/input_error.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>

namespace hymesh::viewer {

namespace {

std::string number_text(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// One pipeline option. A Choice option reads and writes the index into choices. To offer a new
// option in the panel (and to scripts), add a row here.
struct OptionField {
  const char* name;
  const char* label;
  const char* help;
  Parameter::Kind kind;
  double lo, hi;
  std::vector<std::string> choices;
  std::function<double(const PipelineOptions&)> get;
  std::function<void(PipelineOptions&, double)> set;
};

const std::vector<OptionField>& option_fields() {
  static const std::vector<OptionField> fields = {
      {"smoothing_sweeps", "smoothing sweeps", "Laplacian smoothing sweeps over the unstructured zone (0: none)",
       Parameter::Kind::Integer, 0, 1000, {},
       [](const PipelineOptions& o) { return double(o.smoothing_sweeps); },
       [](PipelineOptions& o, double v) { o.smoothing_sweeps = int(v); }},
      {"seed", "insertion seed", "seed of the randomised (BRIO) Delaunay insertion order", Parameter::Kind::Integer, 0,
       4294967295.0, {},
       [](const PipelineOptions& o) { return double(o.seed); },
       [](PipelineOptions& o, double v) { o.seed = static_cast<std::uint64_t>(v); }},
      {"triangulator", "triangulator",
       "bowyer-watson: insertion, then boundary recovery; delaunay-front: Lo's Delaunay advancing front (the paper's)",
       Parameter::Kind::Choice, 0, 1, {"bowyer-watson", "delaunay-front"},
       [](const PipelineOptions& o) { return double(o.triangulator == PipelineOptions::Triangulator::DelaunayFront); },
       [](PipelineOptions& o, double v) {
         o.triangulator = v >= 0.5 ? PipelineOptions::Triangulator::DelaunayFront : PipelineOptions::Triangulator::BowyerWatson;
       }},
  };
  return fields;
}

const OptionField* find_option(const std::string& name) {
  for (const OptionField& f : option_fields())
    if (name == f.name) return &f;
  return nullptr;
}

// The parameter named PATH.KEY, shown as KEY under group.
Parameter field(Parameter::Kind kind, const std::string& group, const std::string& path, const char* key, const char* help) {
  Parameter p;
  p.kind = kind;
  p.group = group;
  p.name = path + "." + key;
  p.label = key;
  p.help = help;
  return p;
}

Parameter real(const std::string& group, const std::string& path, const char* key, double v, const char* help) {
  Parameter p = field(Parameter::Kind::Real, group, path, key, help);
  p.value = v;
  return p;
}

}  // namespace

std::string Parameter::value_text() const {
  if (kind == Kind::Choice) return choices.empty() ? std::string() : choices[size_t(choice)];
  if (kind == Kind::Integer) return number_text(std::round(value));
  return number_text(value);
}

std::vector<Parameter> domain_parameters(const Domain& domain) {
  std::vector<Parameter> out;
  for (const DensityTerm& t : domain.density.terms) {
    if (t.kind == DensityTerm::Kind::Constant) {
      out.push_back(real(t.json_path + " (constant)", t.json_path, "h", t.h0, "element size everywhere"));
      continue;
    }
    const std::string g = t.json_path + " (distance)";
    out.push_back(real(g, t.json_path, "h0", t.h0, "h = clamp(h0 + growth * d, hmin, hmax): size at the sources"));
    out.push_back(real(g, t.json_path, "growth", t.growth, "size increase per unit distance from the sources"));
    out.push_back(real(g, t.json_path, "hmin", t.hmin, "lower clamp of h (0: none)"));
    out.push_back(real(g, t.json_path, "hmax", t.hmax, "upper clamp of h (0: none)"));
  }
  for (const ZoneSpec& z : domain.zones) {
    const std::string g = z.json_path + " (ring)";
    Parameter layers = field(Parameter::Kind::Integer, g, z.json_path, "layers", "number k of quadrilateral layers of the ring");
    layers.value = z.layers;
    out.push_back(layers);
    Parameter dist = field(Parameter::Kind::Choice, g, z.json_path, "distribution", "spacing of the layers across the ring");
    dist.choices = {"uniform", "geometric", "tanh"};
    for (size_t i = 0; i < dist.choices.size(); ++i)
      if (dist.choices[i] == z.distribution) dist.choice = int(i);
    out.push_back(dist);
    if (z.distribution == "geometric") {
      out.push_back(real(g, z.json_path, "first_height", z.first_height, "height of the first layer (0: use the ratio)"));
      out.push_back(real(g, z.json_path, "ratio", z.growth_ratio, "growth ratio of successive layer heights"));
    } else if (z.distribution == "tanh") {
      out.push_back(real(g, z.json_path, "beta", z.tanh_beta, "clustering strength of the tanh spacing"));
    }
  }
  return out;
}

std::vector<Parameter> option_parameters(const PipelineOptions& options) {
  std::vector<Parameter> out;
  for (const OptionField& f : option_fields()) {
    Parameter p;
    p.source = Parameter::Source::Option;
    p.kind = f.kind;
    p.group = "pipeline";
    p.name = f.name;
    p.label = f.label;
    p.help = f.help;
    p.value = f.get(options);
    p.choices = f.choices;
    if (f.kind == Parameter::Kind::Choice) p.choice = int(p.value);
    out.push_back(std::move(p));
  }
  return out;
}

bool is_pipeline_option(const std::string& name) { return find_option(name) != nullptr; }

void set_pipeline_option(PipelineOptions& options, const std::string& name, const std::string& value) {
  const OptionField* f = find_option(name);
  if (!f) throw InputError("unknown pipeline option '" + name + "'");
  if (f->kind == Parameter::Kind::Choice) {
    for (size_t i = 0; i < f->choices.size(); ++i)
      if (f->choices[i] == value) {
        f->set(options, double(i));
        return;
      }
    std::string list;
    for (const std::string& c : f->choices) list += (list.empty() ? "" : ", ") + c;
    throw InputError(name + ": expected one of " + list + ", got '" + value + "'");
  }
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || end != value.c_str() + value.size() || !std::isfinite(v))
    throw InputError(name + ": expected a number, got '" + value + "'");
  if (f->kind == Parameter::Kind::Integer && v != std::floor(v))
    throw InputError(name + ": expected a whole number, got '" + value + "'");
  if (v < f->lo || v > f->hi)
    throw InputError(name + ": must be between " + number_text(f->lo) + " and " + number_text(f->hi) + ", got " + value);
  f->set(options, v);
}

}  // namespace hymesh::viewer
