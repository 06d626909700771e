// `hymesh check` (validate and summarise a domain) and `hymesh steps` (the narration of every
// step: the debugging view of every stage).
#include "cli/commands.hpp"
#include "stages/pipeline.hpp"
#include <cstdio>

namespace hymesh {

int cmd_check(const std::vector<std::string>& argv) {
  Args args(argv, {}, {"--help"}, {"--set"});
  if (args.flag("--help")) {
    std::puts("usage: hymesh check DOMAIN.json [--set PATH=VALUE ...]\n"
              "Validates the domain (closed loops, no crossings, one outer loop, holes inside it,\n"
              "orientation, density positive) and prints a summary. Exit 0 when valid, 2 otherwise.");
    return 0;
  }
  std::string file = args.one_positional("DOMAIN.json");
  auto d = load_domain(file, args.values("--set"));
  std::printf("%s: domain '%s' is valid\n", file.c_str(), d->name.c_str());
  for (const Loop& l : d->loops) {
    std::vector<Vec2> poly = loop_polygon(l, 64);
    double a = polygon_signed_area(poly);
    std::printf("  %-10s %-9s %zu curve%s, %s, enclosed area %.6g\n", l.name.c_str(), loop_kind_name(l.kind),
                l.curves.size(), l.curves.size() == 1 ? "" : "s", a > 0 ? "counter-clockwise" : "clockwise",
                std::abs(a));
  }
  BBox b = d->bounds();
  std::printf("  domain area %.6g, bounding box [%.6g, %.6g] x [%.6g, %.6g]\n", domain_area(*d), b.lo.x, b.hi.x,
              b.lo.y, b.hi.y);
  std::printf("  density: %zu term%s, h >= %.6g\n", d->density.terms.size(), d->density.terms.size() == 1 ? "" : "s",
              d->density.lower_bound());
  std::printf("  structured zones: %zu\n", d->zones.size());
  return 0;
}

int cmd_steps(const std::vector<std::string>& argv) {
  std::vector<std::string> value_options = {"--stage", "--from", "--count"};
  value_options.insert(value_options.end(), kPipelineOptionNames.begin(), kPipelineOptionNames.end());
  Args args(argv, value_options, {"--help"}, {"--set"});
  if (args.flag("--help")) {
    std::puts("usage: hymesh steps DOMAIN.json [--stage NAME] [--from N] [--count K] [--set PATH=VALUE ...]\n"
              "Prints the narration of each step, numbered by the global step counter.\n"
              "--stage limits the listing to one stage; --from starts at global step N (1 = first);\n"
              "--count prints at most K lines.");
    std::fputs(kPipelineOptionsHelp, stdout);
    return 0;
  }
  std::string file = args.one_positional("DOMAIN.json");
  auto d = load_domain(file, args.values("--set"));
  auto stage = args.value("--stage");
  if (stage) {
    bool known = false;
    for (const auto& n : Pipeline::stage_names()) known |= n == *stage;
    if (!known) {
      std::string list;
      for (const auto& n : Pipeline::stage_names()) list += (list.empty() ? "" : ", ") + n;
      throw UsageError("unknown stage '" + *stage + "' (stages: " + list + ")");
    }
  }
  long from = args.integer("--from", 1, 1, 1L << 60);
  long count = args.integer("--count", 1L << 60, 0, 1L << 60);
  Pipeline p(d, pipeline_options(args, true));
  long printed = 0;
  while (printed < count && !p.finished()) {
    std::string name(p.current_stage()->name());
    p.step();
    if (long(p.step_count()) < from || (stage && name != *stage)) continue;
    std::printf("%8llu %-10s %s\n", static_cast<unsigned long long>(p.step_count()), name.c_str(),
                p.narration().c_str());
    ++printed;
  }
  return 0;
}

}  // namespace hymesh
