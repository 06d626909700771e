// The shared options of the subcommands (see options.hpp).
#include "cli/options.hpp"
#include "io/domain_json.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "sizing/element_estimate.hpp"
#include "sizing/memory_estimate.hpp"
#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <limits>
#include <set>

namespace hymesh {

ResourceCeilings& resource_ceilings() {
  static ResourceCeilings ceilings;
  return ceilings;
}

namespace {

// The element budget a command applies: its --max-elements (0: none), lowered to the ceiling.
double effective_budget(long max_elements) {
  const long ceiling = resource_ceilings().max_elements;
  if (ceiling > 0 && (max_elements <= 0 || max_elements > ceiling)) return double(ceiling);
  return double(max_elements);
}

}  // namespace

void add_budget_arg(CLI::App& cmd, long& max_elements) {
  max_elements = long(kDefaultMaxElements);
  cmd.add_option("--max-elements", max_elements,
                 "refuse, before meshing, a domain whose estimated element count (the integral of 4 / (sqrt(3) h^2) "
                 "over the domain, the boundary points and the ring quads) exceeds N")
      ->type_name("N")
      ->check(CLI::Range(1L, long(std::min<long long>(1000000000000LL, std::numeric_limits<long>::max()))))  // wasm32: 32-bit long
      ->capture_default_str();
}

void add_domain_args(CLI::App& cmd, DomainArgs& args, const char* positional, bool with_budget) {
  cmd.add_option(positional, args.file, "the file to read")->required();
  cmd.add_option("--set", args.overrides,
                 "override a scalar of the domain file by its JSON path, e.g. density.h=0.05 or zones[0].layers=12 "
                 "(repeatable)")
      ->type_name("PATH=VALUE")
      ->allow_extra_args(false);
  if (with_budget) add_budget_arg(cmd, args.max_elements);
}

std::shared_ptr<const Domain> load_domain(const std::string& path, const std::vector<std::string>& overrides,
                                          long max_elements, const BytesPerElement& bytes_per_element) {
  register_input_file(path);
  nlohmann::json doc = read_json_file(path);
  for (const std::string& o : overrides) apply_override(doc, o, path);
  std::string base = std::filesystem::path(path).parent_path().string();
  auto domain = std::make_shared<Domain>(parse_domain(doc, path, base.empty() ? "." : base));
  if (const double budget = effective_budget(max_elements); budget > 0)
    enforce_run_budget(*domain, budget, bytes_per_element);
  return domain;
}

std::shared_ptr<const Domain> load_domain(const DomainArgs& args) {
  return load_domain(args.file, args.overrides, args.max_elements, args.bytes_per_element);
}

void check_lesson_inputs(const Lesson& lesson, long max_elements) {
  register_input_file(lesson.file);
  register_input_file(lesson.domain_file);
  std::set<const Domain*> checked;
  for (const LessonBeat& beat : lesson.beats)
    if (checked.insert(beat.domain.get()).second)
      enforce_run_budget(*beat.domain, effective_budget(max_elements), kSteppingBytesPerElement);
}

void add_pipeline_args(CLI::App& cmd, PipelineArgs& args) {
  cmd.add_option("--triangulator", args.triangulator,
                 "bowyer-watson: Delaunay insertion then boundary recovery (default); delaunay-front: Lo's Delaunay "
                 "advancing front, the paper's own triangulator")
      ->check(CLI::IsMember({"bowyer-watson", "delaunay-front"}));
  cmd.add_option("--smoothing-sweeps", args.smoothing_sweeps, "Laplacian sweeps over the triangles (0 for none)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
}

PipelineOptions pipeline_options(const PipelineArgs& args, bool narrate) {
  PipelineOptions o;
  o.narrate = narrate;
  o.triangulator = args.triangulator == "delaunay-front" ? PipelineOptions::Triangulator::DelaunayFront
                                                         : PipelineOptions::Triangulator::BowyerWatson;
  o.smoothing_sweeps = args.smoothing_sweeps;
  return o;
}

ImageSize parse_size(const std::string& text, bool even) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  const int side = resource_ceilings().max_image_side;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w < 16 || h < 16 ||
      w > side || h > side)
    throw UsageError("--size expects WxH with 16 <= W, H <= " + std::to_string(side) + ", got '" + text + "'");
  if (even && (w % 2 || h % 2)) throw UsageError("--size must be even in both directions for MP4, got '" + text + "'");
  return {w, h};
}

BBox parse_view(const std::string& text) {
  double v[4];
  char extra = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &v[3], &extra) != 4 || !(v[2] > v[0]) ||
      !(v[3] > v[1]))
    throw UsageError("--view expects XMIN,YMIN,XMAX,YMAX with XMIN < XMAX and YMIN < YMAX, got '" + text + "'");
  BBox b;
  b.add({v[0], v[1]});
  b.add({v[2], v[3]});
  return b;
}

Palette parse_palette(const std::string& text) {
  try {
    return palette_by_name(text);
  } catch (const std::invalid_argument&) {
    throw UsageError("--palette expects light or dark, got '" + text + "'");
  }
}

std::optional<BBox> FigureArgs::view_box() const {
  if (view.empty()) return std::nullopt;
  return parse_view(view);
}

void add_figure_args(CLI::App& cmd, FigureArgs& args, const char* default_size, bool with_view) {
  args.size = default_size;
  cmd.add_option("--size", args.size, "image size in pixels, 16 to " + std::to_string(kMaxImageSide) + " each way")
      ->type_name("WxH")
      ->capture_default_str();
  cmd.add_option("--palette", args.palette, "the colours")->type_name("light|dark")->capture_default_str();
  if (!with_view) return;
  cmd.add_option("--view", args.view, "zoom to a world box (default: the whole scene)")->type_name("X0,Y0,X1,Y1");
  cmd.add_flag("--labels", args.labels, "number the boundary points (their index in their loop)");
}

CaptionChoice CaptionArg::choice() const {
  CaptionChoice c;
  if (value == "auto") return c;
  if (value == "none") {
    c.mode = CaptionChoice::Mode::None;
    return c;
  }
  if (value.find_first_not_of(" \t\r\n") == std::string::npos)
    throw UsageError("--caption expects TEXT, auto or none, got an empty text");
  c.mode = CaptionChoice::Mode::Text;
  c.text = value;
  return c;
}

void add_caption_arg(CLI::App& cmd, CaptionArg& arg, const char* auto_means, const char* without) {
  arg.option = cmd.add_option("--caption", arg.value,
                              std::string("a caption centred in a band below the picture, wrapped to its width, instead "
                                          "of the title at the top-left: auto (") +
                                  auto_means + "), none (no title and no caption) or the TEXT itself; without it, " +
                                  without)
                   ->type_name("TEXT|auto|none");
}

void apply_caption(Scene& scene, const CaptionChoice& choice, const std::string& auto_text) {
  scene.title.clear();
  switch (choice.mode) {
    case CaptionChoice::Mode::Auto: scene.caption = auto_text; break;
    case CaptionChoice::Mode::None: scene.caption.clear(); break;
    case CaptionChoice::Mode::Text: scene.caption = choice.text; break;
  }
}

const char* const kPositionHelp =
    "a position: STAGE (its end), STAGE:N (after N steps of it, 0 its start), N (after N global steps) or end, "
    "and STAGE:N.K or N.K for K sub-steps into step N; "
    "stages: sample, structured, front, delaunay, recover, smooth";

StagePosition parse_position_arg(const std::string& text, const std::string& what) {
  try {
    return parse_stage_position(text, what);
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
}

void check_stage_arg(const std::string& name, const std::string& what) {
  try {
    check_stage_name(name, what);
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
}

std::string until_help(const char* what_it_does) {
  return std::string(what_it_does) + "; EVENT: " + until_target_list();
}

UntilTarget parse_until_arg(const std::string& text) {
  if (auto t = parse_until_target(text)) return *t;
  throw UsageError("--until expects " + until_target_list() + "; got '" + text + "'");
}

std::uint64_t run_until_or_throw(Pipeline& p, const UntilTarget& target) {
  const RunUntilResult r = run_until(p, target);
  if (!r.found)
    throw std::runtime_error("--until " + until_target_name(target) + ": no " + until_target_noun(target) +
                             " after step " + std::to_string(r.from) + " (the pipeline ends at step " +
                             std::to_string(r.at) + (p.failed() ? ", where it stopped" : "") + ")");
  return r.at;
}

}  // namespace hymesh
