// `hymesh mesh`: runs the whole pipeline in batch mode (no narration) and writes the hybrid mesh
// (.msh, .vtu or .svg), with optional statistics as JSON (--stats FILE or - for stdout).
#include "cli/commands.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/mesh_writers.hpp"
#include "sizing/element_estimate.hpp"
#include "stages/assemble.hpp"
#include "stages/pipeline.hpp"
#include "stages/structured_zones.hpp"
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <unistd.h>

namespace hymesh {

int cmd_mesh(const std::vector<std::string>& argv) {
  std::vector<std::string> value_options = {"-o", "--stats", "--max-elements"};
  value_options.insert(value_options.end(), kPipelineOptionNames.begin(), kPipelineOptionNames.end());
  Args args(argv, value_options, {"--help"}, {"--set"});
  if (args.flag("--help")) {
    std::puts("usage: hymesh mesh DOMAIN.json -o OUT.msh|OUT.vtu|OUT.svg [--stats FILE|-] [--set PATH=VALUE ...]\n"
              "                   [--max-elements N]\n"
              "Runs the pipeline in batch mode and writes the hybrid mesh: Gmsh MSH 4.1 with one physical\n"
              "group per loop and per zone, VTK .vtu with cell data zone and quality, or SVG.\n"
              "--stats writes JSON: nodes, quads, triangles, min_scaled_jacobian, max_aspect_ratio,\n"
              "max_skewness, min_angle_deg, max_angle_deg, mean_radius_ratio, min_angle_histogram (triangles\n"
              "by smallest angle in bins of 10 degrees), conforming, area, the quality of each structured\n"
              "zone, and per stage its steps and seconds.\n"
              "--max-elements N (default 20000000): refuse, before meshing, a density whose estimated\n"
              "element count (the integral of 4 / (sqrt(3) h^2) over the domain) exceeds N.");
    std::fputs(kPipelineOptionsHelp, stdout);
    return 0;
  }
  std::string file = args.one_positional("DOMAIN.json");
  auto out = args.value("-o");
  if (!out) throw UsageError("missing -o OUT.msh|OUT.vtu|OUT.svg");
  std::string ext = std::filesystem::path(*out).extension().string();
  if (ext != ".msh" && ext != ".vtu" && ext != ".svg") throw UsageError("-o must end in .msh, .vtu or .svg, got '" + *out + "'");
  const long max_elements = args.integer("--max-elements", 20000000, 1, 1000000000000L);
  auto d = load_domain(file, args.values("--set"));
  enforce_element_budget(*d, double(max_elements));

  Pipeline p(d, pipeline_options(args, false));
  nlohmann::json stages = nlohmann::json::array();
  const bool show_progress = ::isatty(2);
  for (const std::string& name : Pipeline::stage_names()) {
    auto t0 = std::chrono::steady_clock::now();
    std::uint64_t s0 = p.step_count();
    p.run_to_stage_end(name);
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stages.push_back({{"name", name}, {"steps", p.step_count() - s0}, {"seconds", secs}});
    if (show_progress) std::fprintf(stderr, "hymesh: %-12s %10llu steps %8.3f s\n", name.c_str(),
                                    static_cast<unsigned long long>(p.step_count() - s0), secs);
    if (p.failed()) break;
  }
  for (const std::string& w : p.state().warnings) std::fprintf(stderr, "hymesh: warning: %s\n", w.c_str());
  if (p.failed()) throw InputError(p.state().error);
  HybridMesh m = assemble_mesh(p.state());
  MeshStats s = mesh_stats(m);
  if (!s.conforming) throw std::runtime_error("internal error: the assembled mesh is not valid: " + s.problem);
  write_mesh_file(m, *out);
  if (auto st = args.value("--stats")) {
    nlohmann::json zones = nlohmann::json::array();
    for (const RingZone& r : p.state().get<StructuredState>().rings) {
      const GridQuality& q = r.quality;
      zones.push_back({{"name", "ring" + std::to_string(r.zone)},
                       {"quads", r.grid.cell_count()},
                       {"layers", r.grid.nk},
                       {"min_scaled_jacobian", q.scaled_jacobian.min},
                       {"mean_scaled_jacobian", q.scaled_jacobian.mean},
                       {"max_edge_ratio", q.edge_ratio.max},
                       {"max_skewness", q.skewness.max},
                       {"min_growth_ratio", q.growth_ratio.min},
                       {"max_growth_ratio", q.growth_ratio.max}});
    }
    nlohmann::json j = {{"nodes", s.nodes},
                        {"quads", s.quads},
                        {"triangles", s.triangles},
                        {"min_scaled_jacobian", s.min_scaled_jacobian},
                        {"max_aspect_ratio", s.max_aspect_ratio},
                        {"max_skewness", s.max_skewness},
                        {"min_angle_deg", s.triangles ? s.min_angle_deg : 0.0},
                        {"max_angle_deg", s.max_angle_deg},
                        {"min_angle_histogram", s.min_angle_histogram},
                        {"mean_radius_ratio", s.mean_radius_ratio},
                        {"conforming", s.conforming},
                        {"area", mesh_area(m)},
                        {"zones", zones},
                        {"stages", stages}};
    std::string text = j.dump(2) + "\n";
    if (*st == "-") std::fputs(text.c_str(), stdout);
    else write_file_atomically(*st, text);
  }
  return 0;
}

}  // namespace hymesh
