// The subcommands of the hymesh program and the small argument parser they share.
#pragma once
#include "domain/domain.hpp"
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace hymesh {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Command {
  const char* name;
  int (*run)(const std::vector<std::string>& args);
};
const std::vector<Command>& commands();

// Options of the form --name VALUE or --flag, plus positional arguments.
class Args {
 public:
  Args(const std::vector<std::string>& args, std::vector<std::string> value_options,
       std::vector<std::string> flags, std::vector<std::string> repeatable = {});
  bool flag(const std::string& name) const;
  std::optional<std::string> value(const std::string& name) const;
  std::vector<std::string> values(const std::string& name) const;
  long integer(const std::string& name, long dflt, long lo, long hi) const;
  const std::vector<std::string>& positional() const { return positional_; }
  std::string one_positional(const char* what) const;

 private:
  std::vector<std::pair<std::string, std::string>> values_;
  std::vector<std::string> flags_, positional_;
};

// Pipeline options from --triangulator bowyer-watson|delaunay-front and --smoothing-sweeps N.
struct PipelineOptions;
PipelineOptions pipeline_options(const Args& args, bool narrate);
// The option names pipeline_options reads, for Args' list of value options.
inline const std::vector<std::string> kPipelineOptionNames = {"--triangulator", "--smoothing-sweeps"};
inline const char* kPipelineOptionsHelp =
    "  --triangulator bowyer-watson|delaunay-front   Delaunay insertion then boundary recovery (default), or\n"
    "                   Lo's Delaunay advancing front, the paper's own triangulator\n"
    "  --smoothing-sweeps N   Laplacian sweeps over the triangles (default 5, 0 for none)\n";

// Reads a domain file, applying --set overrides; prints warnings to stderr.
std::shared_ptr<const Domain> load_domain(const std::string& path, const std::vector<std::string>& overrides);

// --histogram NAME: the measure, or a UsageError listing the names.
struct QualityMeasureInfo;
const QualityMeasureInfo& parse_histogram_name(const std::string& name);
// The histogram figure (scene/histogram_figure.hpp) of a quality measure of the mesh assembled
// from the pipeline's current state, titled with the domain and the step.
class Pipeline;
struct HistogramFigure;
HistogramFigure pipeline_histogram(const Pipeline& p, const QualityMeasureInfo& measure, int width, int height);

int cmd_check(const std::vector<std::string>& args);
int cmd_steps(const std::vector<std::string>& args);
int cmd_render(const std::vector<std::string>& args);
int cmd_figures(const std::vector<std::string>& args);
int cmd_mesh(const std::vector<std::string>& args);
int cmd_lesson(const std::vector<std::string>& args);
int cmd_animate(const std::vector<std::string>& args);

}  // namespace hymesh
