// `hymesh check` (validate and summarise a domain) and `hymesh steps` (the narration of every
// step: the debugging view of every stage).
#include "cli/commands.hpp"
#include "cli/report.hpp"
#include "stages/pipeline.hpp"
#include "stages/structured_zones.hpp"
#include <algorithm>
#include <cstdio>

namespace hymesh {

CommandRun setup_check(CLI::App& cmd) {
  cmd.footer("Validates the domain (closed loops, no crossings, one outer loop, holes inside it, orientation, "
                  "density positive), builds and checks its structured zones as `mesh` would (a ring that folds or "
                  "crosses a loop is an error here too), and prints a summary. Exit 0 when valid, 2 otherwise.");
  auto args = std::make_shared<DomainArgs>();
  add_domain_args(cmd, *args, "DOMAIN.json", false);
  return [args] {
    auto d = load_domain(*args);
    print_warnings(*d);
    // The rings are cheap next to the triangles (boundary sampling and k layers of quads), and
    // reading the file cannot tell whether H(u,v) folds: build them, so that `check` refuses what
    // `mesh` would refuse.
    std::string zones_checked;
    if (!d->zones.empty()) {
      Pipeline p(d, pipeline_options(PipelineArgs{}, false));
      p.run_to_stage_end("structured");
      throw_if_failed(p);
      double worst = 1.0;
      std::string limited;
      for (const RingZone& r : p.state().get<StructuredState>().rings) {
        worst = std::min(worst, r.quality.scaled_jacobian.min);
        if (r.thickness.limited) limited += "\n    " + d->zones[size_t(r.zone)].json_path + ": " + ring_thickness_note(*d, r);
      }
      char text[96];
      std::snprintf(text, sizeof text, ", built and checked as mesh would: no fold, scaled Jacobian >= %.3g", worst);
      zones_checked = text + limited;
    }
    std::printf("%s: domain '%s' is valid\n", args->file.c_str(), d->name.c_str());
    for (const Loop& l : d->loops) {
      double a = loop_signed_area(l, 64);
      std::printf("  %-10s %-9s %zu curve%s, %s, enclosed area %.6g\n", l.name.c_str(), loop_kind_name(l.kind),
                  l.curves.size(), l.curves.size() == 1 ? "" : "s", a > 0 ? "counter-clockwise" : "clockwise",
                  std::abs(a));
      if (const auto& af = l.airfoil) {
        // Which coordinates the profile kept (README "airfoil"): the one thing a user of a
        // pre-positioned flap must know before trusting chord, angle and leading_edge.
        std::printf("             airfoil %s: %s; chord %.6g, angle %.6g deg; LE (%.6g, %.6g), TE (%.6g, %.6g)\n",
                    af->source.c_str(),
                    !af->from_file    ? "unit-chord formula, placed by chord, angle and leading_edge"
                    : af->normalised  ? "file normalised to unit chord (LE at the origin), then placed"
                                      : "file coordinates kept (chord scales and angle turns about the file's origin)",
                    af->chord, af->angle_deg, af->leading_edge.x, af->leading_edge.y, af->trailing_edge.x,
                    af->trailing_edge.y);
      }
    }
    BBox b = d->bounds();
    std::printf("  domain area %.6g, bounding box [%.6g, %.6g] x [%.6g, %.6g]\n", domain_area(*d), b.lo.x, b.hi.x,
                b.lo.y, b.hi.y);
    std::printf("  density: %zu term%s, h >= %.6g\n", d->density.terms.size(), d->density.terms.size() == 1 ? "" : "s",
                d->density.lower_bound());
    std::printf("  structured zones: %zu%s\n", d->zones.size(), zones_checked.c_str());
    return 0;
  };
}

namespace {

struct StepsArgs {
  DomainArgs domain;
  PipelineArgs pipeline;
  std::string stage, from, until;
  long count = -1;
  bool sub_steps = false;
};

}  // namespace

CommandRun setup_steps(CLI::App& cmd) {
  cmd.footer("Prints the narration of each step, numbered by the global step counter: line N is the step that "
                  "reaches position N.");
  auto args = std::make_shared<StepsArgs>();
  add_domain_args(cmd, args->domain);
  args->domain.bytes_per_element = kSteppingBytesPerElement;  // it narrates: stepping mode
  cmd.add_option("--stage", args->stage, "list the steps of this stage only");
  cmd.add_option("--from", args->from,
                 std::string("start with the step that reaches this position: N (1 = the first step), STAGE:N (1 = the "
                             "stage's first step); ") + kPositionHelp)
      ->type_name("POS");
  cmd.add_option("--count", args->count, "print at most K lines")->type_name("K")->check(CLI::NonNegativeNumber);
  cmd.add_option("--until", args->until,
                 until_help("stop after the first step from --from on (default: the first step) that is such an event "
                            "(its line is the last printed; with --stage, only that stage's lines are printed); an "
                            "error after the last line when the pipeline ends without one"))
      ->type_name("EVENT");
  cmd.add_flag("--sub-steps", args->sub_steps,
               "also print each step's sub-steps before it, numbered N.K (a Bowyer-Watson walk, each in-circle test, "
               "the cavity; each candidate of a front edge); --count counts the steps");
  add_pipeline_args(cmd, args->pipeline);
  return [args] {
    if (!args->stage.empty()) check_stage_arg(args->stage, "--stage");
    const std::optional<UntilTarget> until =
        args->until.empty() ? std::nullopt : std::optional<UntilTarget>(parse_until_arg(args->until));
    const StagePosition from = args->from.empty() ? StagePosition{} : parse_position_arg(args->from, "--from");
    if (from.sub) throw UsageError("--from: give a whole step (N or STAGE:N); --sub-steps lists each step's sub-steps");
    auto d = load_domain(args->domain);
    Pipeline p(d, pipeline_options(args->pipeline, true));
    if (!args->from.empty()) p.seek(std::max<std::uint64_t>(1, resolve_position(p, from, "--from")) - 1);
    const std::uint64_t count = args->count < 0 ? ~std::uint64_t{0} : std::uint64_t(args->count);
    std::uint64_t printed = 0;
    const std::uint64_t start = p.step_count();
    bool reached = false;
    while (printed < count && !p.finished() && !reached) {
      const std::string name = current_stage(p)->name;
      if (args->sub_steps) {  // the step's sub-steps, then (the last sub-step) the step itself
        const std::uint64_t n = p.step_count() + 1;
        while (p.sub_step_forward() && p.sub_step() > 0)
          if (args->stage.empty() || name == args->stage)
            std::printf("%8llu.%-3zu %-10s %s\n", static_cast<unsigned long long>(n), p.sub_step(), name.c_str(),
                        p.sub_step_narration().c_str());
      } else {
        p.step();
      }
      reached = until && last_step_matches(p, *until);
      if (!args->stage.empty() && name != args->stage) continue;
      std::printf(args->sub_steps ? "%8llu     %-10s %s\n" : "%8llu %-10s %s\n",
                  static_cast<unsigned long long>(p.step_count()), name.c_str(), p.narration().c_str());
      ++printed;
    }
    if (until && !reached && printed < count) {
      print_warnings(p);
      throw_if_failed(p);
      throw std::runtime_error("--until " + until_target_name(*until) + ": no " + until_target_noun(*until) +
                               " after step " + std::to_string(start) + " (the pipeline ends at step " +
                               std::to_string(p.step_count()) + ")");
    }
    if (!args->stage.empty() && printed == 0 && p.finished() && !p.failed())
      resolve_position(p, StagePosition{args->stage, 0, true}, "--stage");  // a stage without steps: an error
    print_warnings(p);
    throw_if_failed(p);
    return 0;
  };
}

}  // namespace hymesh
