// The viewer's Parameters panel model: the editable values of a run, collected generically so the
// panel draws them without knowing what they are. Two sources:
//  - the domain document: each density term's h0/growth/hmin/hmax (paper §3: h is the minimum of
//    constant terms and affine functions of the distance, clamped), each structured zone's layers,
//    distribution, first height, ratio and beta (paper §3.1, the H(u,v) rings); they are changed
//    as "PATH=VALUE" overrides of the JSON document (io/domain_json.hpp apply_override) and the
//    domain re-parsed, so a bad value gets the parser's own message naming its JSON path;
//  - the pipeline options (PipelineOptions): smoothing sweeps, the insertion-order seed, and any
//    option added to the table in parameters.cpp later (e.g. a triangulator choice).
// Presentation only; no paper equation of its own.
#pragma once
#include "domain/domain.hpp"
#include "stages/pipeline_state.hpp"

#include <string>
#include <vector>

namespace hymesh::viewer {

struct Parameter {
  enum class Kind { Real, Integer, Choice };
  enum class Source { Domain, Option };
  Source source = Source::Domain;
  Kind kind = Kind::Real;
  std::string group;  // panel heading: "density.terms[0] (distance)", "zones[0]", "pipeline"
  std::string name;   // the key a script's `set` uses: "density.terms[0].h0", "smoothing_sweeps"
  std::string label;  // short name shown in the panel: "h0"
  std::string help;   // tooltip
  double value = 0;   // Real, Integer
  std::vector<std::string> choices;  // Choice
  int choice = 0;
  // Text of the value as the parameter takes it ("0.02", "8", "geometric").
  std::string value_text() const;
};

// Every editable value of the domain, in file order (density terms, then zones).
std::vector<Parameter> domain_parameters(const Domain& domain);
// Every pipeline option of the table, with its current value.
std::vector<Parameter> option_parameters(const PipelineOptions& options);

// True when name is a pipeline option (not a JSON path of the domain).
bool is_pipeline_option(const std::string& name);
// Sets an option from its text; throws InputError naming the option for an unknown name or a bad
// value (not a number, not whole, out of range, not one of the choices).
void set_pipeline_option(PipelineOptions& options, const std::string& name, const std::string& value);

}  // namespace hymesh::viewer
