// The options the subcommands share, registered on a CLI11 subcommand in one place each with one
// help text and one set of limits: the domain file and --set, the pipeline options
// (--triangulator, --smoothing-sweeps), the figure options (--size, --palette, --view, --labels)
// and stage positions. The registered values are text; the parse_* functions turn them into
// values after CLI11 has read the command line, throwing UsageError with one clear line.
#pragma once
#include "domain/domain.hpp"
#include "io/lesson.hpp"
#include "io/stage_position.hpp"
#include "sizing/memory_estimate.hpp"
#include "scene/camera.hpp"
#include "stages/pipeline.hpp"
#include "stages/run_until.hpp"
#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace hymesh {

// A command line that cannot be run: printed as "hymesh CMD: MESSAGE (see hymesh CMD --help)".
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// DOMAIN.json (or LESSON.json), --set PATH=VALUE ... and (with_budget) --max-elements N.
struct DomainArgs {
  std::string file;
  std::vector<std::string> overrides;
  long max_elements = 0;  // 0: no element budget (check)
  // The memory a run costs per estimated element: batch (mesh) or stepping (the commands that
  // narrate); checked with the element budget.
  BytesPerElement bytes_per_element = kBatchBytesPerElement;
};
void add_domain_args(CLI::App& cmd, DomainArgs& args, const char* positional = "DOMAIN.json", bool with_budget = true);
// --max-elements N (default kDefaultMaxElements): the element budget of every command that meshes.
void add_budget_arg(CLI::App& cmd, long& max_elements);
// Reads the domain file with the --set overrides applied, records it as an input (no output may
// replace it) and refuses a density whose estimated element count exceeds max_elements (0: no
// limit), or whose elements at bytes_per_element exceed the memory available (OutOfMemoryError),
// before anything runs. Its warnings are printed by print_warnings (cli/report.hpp) once
// the pipeline has run.
std::shared_ptr<const Domain> load_domain(const DomainArgs& args);
std::shared_ptr<const Domain> load_domain(const std::string& path, const std::vector<std::string>& overrides,
                                          long max_elements, const BytesPerElement& bytes_per_element = kSteppingBytesPerElement);
// The lesson file and its domain file as inputs, and every beat's domain within the element and
// memory budgets (stepping mode).
void check_lesson_inputs(const Lesson& lesson, long max_elements);

// --triangulator bowyer-watson|delaunay-front and --smoothing-sweeps N.
struct PipelineArgs {
  std::string triangulator = "bowyer-watson";
  int smoothing_sweeps = PipelineOptions{}.smoothing_sweeps;
};
void add_pipeline_args(CLI::App& cmd, PipelineArgs& args);
PipelineOptions pipeline_options(const PipelineArgs& args, bool narrate);

// The largest image side any command renders, and the most frames an animation has.
inline constexpr int kMaxImageSide = 16384;
inline constexpr std::size_t kMaxAnimationFrames = 10000;

// Upper bounds every command applies whatever its options say: the largest image side, the most
// animation frames and (when non-zero) an element budget below --max-elements, which then also
// applies to `check`. The defaults are the documented limits; the command-line fuzz target
// (tests/fuzz/fuzz_command_line.cpp) lowers them so that each of its runs stays small.
struct ResourceCeilings {
  int max_image_side = kMaxImageSide;
  std::size_t max_frames = kMaxAnimationFrames;
  long max_elements = 0;
};
ResourceCeilings& resource_ceilings();
struct ImageSize {
  int width = 0, height = 0;
};
// --size WxH with 16 <= W, H <= the largest image side (even when `even`, for MP4).
ImageSize parse_size(const std::string& text, bool even = false);
// --view XMIN,YMIN,XMAX,YMAX.
BBox parse_view(const std::string& text);
Palette parse_palette(const std::string& text);

// --size, --palette and (with_view) --view, --labels: the figure options of render and animate
// (lesson: size and palette).
struct FigureArgs {
  std::string size, palette = "light", view;
  bool labels = false;
  ImageSize image(bool even = false) const { return parse_size(size, even); }
  std::optional<BBox> view_box() const;
};
void add_figure_args(CLI::App& cmd, FigureArgs& args, const char* default_size, bool with_view);

// --caption TEXT|auto|none: what a figure's caption band says (scene.hpp Scene::caption). auto:
// the command's own caption (Pipeline::caption for `render`, the paper's for `figures`); none: no
// title and no caption; TEXT: that text. Either way the debug title overlay is not drawn.
struct CaptionChoice {
  enum class Mode { Auto, None, Text } mode = Mode::Auto;
  std::string text;
};
// Adds --caption; given() says whether the command line named it (value is then "auto" if not).
struct CaptionArg {
  std::string value = "auto";
  CLI::Option* option = nullptr;
  bool given() const { return option && option->count() > 0; }
  CaptionChoice choice() const;  // UsageError for an empty or blank text
};
void add_caption_arg(CLI::App& cmd, CaptionArg& arg, const char* auto_means, const char* without);
// The scene as a figure with that caption: no title overlay; caption auto_text for auto.
void apply_caption(Scene& scene, const CaptionChoice& choice, const std::string& auto_text);

// The help text of a stage position, for the options that take one.
extern const char* const kPositionHelp;
// parse_stage_position, with a malformed position reported as a UsageError.
StagePosition parse_position_arg(const std::string& text, const std::string& what);
// A stage name (not a position), or a UsageError naming the stages.
void check_stage_arg(const std::string& name, const std::string& what);

// --until EVENT (render, steps, animate): the help text, the name checked against the fixed list
// (a UsageError naming them all), and the search: from where p stands to the first step that is
// such an event, or a one-line error (exit 1) when the pipeline ends without one.
std::string until_help(const char* what_it_does);
UntilTarget parse_until_arg(const std::string& text);
std::uint64_t run_until_or_throw(Pipeline& p, const UntilTarget& target);

}  // namespace hymesh
