// The subcommands of the hymesh program. Each setup_* function registers its options on a CLI11
// subcommand (cli/options.hpp for the shared ones) and returns the function that runs it once
// the command line has been parsed; main.cpp lists them and maps failures to exit statuses.
#pragma once
#include "cli/options.hpp"
#include <functional>
#include <vector>

namespace hymesh {

using CommandRun = std::function<int()>;
struct CommandSpec {
  const char* name;
  const char* summary;  // one line, for hymesh --help
  CommandRun (*setup)(CLI::App& cmd);
};
const std::vector<CommandSpec>& commands();

CommandRun setup_check(CLI::App& cmd);
CommandRun setup_steps(CLI::App& cmd);
CommandRun setup_render(CLI::App& cmd);
CommandRun setup_mesh(CLI::App& cmd);
CommandRun setup_figures(CLI::App& cmd);
CommandRun setup_lesson(CLI::App& cmd);
CommandRun setup_animate(CLI::App& cmd);
CommandRun setup_wall_spacing(CLI::App& cmd);

// --histogram NAME: the measure, or a UsageError listing the names.
struct QualityMeasureInfo;
const QualityMeasureInfo& parse_histogram_name(const std::string& name);
// The histogram figure (scene/histogram_figure.hpp) of a quality measure of the mesh assembled
// from the pipeline's current state, titled with the domain and the step.
struct HistogramFigure;
HistogramFigure pipeline_histogram(const Pipeline& p, const QualityMeasureInfo& measure, int width, int height);

}  // namespace hymesh
