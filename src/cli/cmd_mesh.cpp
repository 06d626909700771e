// `hymesh mesh`: runs the whole pipeline in batch mode (no narration) and writes the hybrid mesh
// (.msh, ASCII or --binary, .vtu, .su2 or .svg), with optional statistics as JSON (--stats FILE or
// - for stdout); --extrude DZ writes the .msh as a one-cell-thick 3-D MSH 2.2 mesh instead
// (io/extruded_msh.hpp).
#include "cli/commands.hpp"
#include "cli/report.hpp"
#include "io/atomic_file.hpp"
#include "io/extruded_msh.hpp"
#include "io/input_error.hpp"
#include "io/mesh_writers.hpp"
#include "sizing/element_estimate.hpp"
#include "stages/assemble.hpp"
#include "stages/pipeline.hpp"
#include "stages/structured_zones.hpp"
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <unistd.h>

namespace hymesh {

namespace {

struct MeshArgs {
  DomainArgs domain;
  PipelineArgs pipeline;
  std::string out, stats;
  std::optional<double> extrude;  // --extrude DZ
  bool binary = false;
};

int run_mesh(const MeshArgs& args) {
  const std::string& out = args.out;
  std::string ext = std::filesystem::path(out).extension().string();
  if (ext != ".msh" && ext != ".vtu" && ext != ".su2" && ext != ".svg")
    throw UsageError("-o must end in .msh, .vtu, .su2 or .svg, got '" + out + "'");
  if (args.extrude && ext != ".msh") throw UsageError("--extrude writes a .msh file, got '" + out + "'");
  if (args.extrude && !(std::isfinite(*args.extrude) && *args.extrude > 0))
    throw UsageError("--extrude: the thickness must be positive and finite");
  if (args.binary && ext != ".msh") throw UsageError("--binary writes MSH 4.1 only: -o must end in .msh, got '" + out + "'");
  if (args.binary && args.extrude) throw UsageError("--binary and --extrude: the extruded mesh is ASCII MSH 2.2 only");
  auto d = load_domain(args.domain);
  check_output_path(out);  // before the run, which may be long; the writers check again
  if (!args.stats.empty() && args.stats != "-") check_output_path(args.stats);

  auto pipeline = std::make_unique<Pipeline>(d, pipeline_options(args.pipeline, false));
  Pipeline& p = *pipeline;
  nlohmann::json stages = nlohmann::json::array();
  const bool show_progress = ::isatty(2);
  for (const std::string& name : Pipeline::stage_names()) {
    auto t0 = std::chrono::steady_clock::now();
    std::uint64_t s0 = p.step_count();
    p.run_to_stage_end(name);
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stages.push_back({{"name", name}, {"steps", p.step_count() - s0}, {"seconds", secs}});
    if (show_progress) std::fprintf(message_stream(), "hymesh: %-12s %10llu steps %8.3f s\n", name.c_str(),
                                    static_cast<unsigned long long>(p.step_count() - s0), secs);
    if (p.failed()) break;
  }
  print_warnings(p);
  throw_if_failed(p);
  auto mesh = std::make_unique<HybridMesh>(assemble_mesh(p.state()));
  const HybridMesh& m = *mesh;
  // The figures of --stats only when asked for; the validity check always.
  MeshStats s;
  if (!args.stats.empty()) s = mesh_stats(m);
  else s.problem = check_mesh(m), s.conforming = s.problem.empty();
  if (!s.conforming) throw InternalError("the assembled mesh is not valid: " + s.problem);
  if (const std::string clash = args.extrude ? extrusion_name_clash(m) : ""; !clash.empty())
    throw InputError(args.domain.file + ": the boundary name '" + clash + "' is the --extrude " + clash +
                     " patch's: rename that boundary");
  // The statistics are written (not yet renamed) before the mesh, so that a failure of either
  // leaves neither: all outputs of the command, or none.
  std::optional<AtomicOutput> stats_file;
  std::string stats_text;
  if (!args.stats.empty()) {
    // Smallest angles apart: the unstructured zone's triangles (the paper's 30° target) and each
    // ring's fan triangles (normal columns: a fan's first-layer cells at the corner and the
    // triangles where its sectors halve).
    auto min_angle_of = [&](const std::string& zone) {
      for (size_t z = 0; z < m.zone_names.size(); ++z)
        if (m.zone_names[z] == zone && s.zone_min_angle_deg[z] < 180.0) return s.zone_min_angle_deg[z];
      return 0.0;
    };
    nlohmann::json zones = nlohmann::json::array();
    for (const RingZone& r : p.state().get<StructuredState>().rings) {
      const GridQuality& q = r.quality;
      const int fan_triangles = r.grid.cell_counts().triangles;  // normal columns: a fan's cells
      zones.push_back({{"name", "ring" + std::to_string(r.zone)},
                       {"quads", r.grid.cell_counts().quads},
                       {"fan_triangles", fan_triangles},
                       {"fan_min_angle_deg", fan_triangles ? min_angle_of("ring" + std::to_string(r.zone)) : 0.0},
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
                        {"unstructured_min_angle_deg", min_angle_of("unstructured")},
                        {"max_angle_deg", s.max_angle_deg},
                        {"min_angle_histogram", s.min_angle_histogram},
                        {"mean_radius_ratio", s.mean_radius_ratio},
                        {"conforming", s.conforming},
                        {"area", mesh_area(m)},
                        {"zones", zones},
                        {"stages", stages}};
    stats_text = j.dump(2) + "\n";
    if (args.stats != "-") {
      stats_file.emplace(args.stats);
      stats_file->write(stats_text);
    }
  }
  if (args.extrude) write_extruded_msh_file(m, *args.extrude, out);
  else write_mesh_file(m, out, {.binary = args.binary});
  if (stats_file) stats_file->commit();
  else if (!args.stats.empty()) std::fputs(stats_text.c_str(), stdout);
  keep_until_exit(std::move(mesh));  // the outputs are closed and renamed: nothing left to write
  keep_until_exit(std::move(pipeline));
  return 0;
}

}  // namespace

CommandRun setup_mesh(CLI::App& cmd) {
  cmd.footer("Runs the pipeline in batch mode and writes the hybrid mesh: Gmsh MSH 4.1 with one physical group "
                  "per loop and per zone, VTK .vtu with cell data zone and quality, SU2 native with one marker per loop, or SVG.");
  auto args = std::make_shared<MeshArgs>();
  add_domain_args(cmd, args->domain);
  cmd.add_option("-o", args->out, "the mesh to write")->type_name("OUT.msh|OUT.vtu|OUT.su2|OUT.svg")->required();
  cmd.add_option("--stats", args->stats,
                 "write JSON statistics (- for stdout): nodes, quads, triangles, min_scaled_jacobian, "
                 "max_aspect_ratio, max_skewness, min_angle_deg, max_angle_deg, mean_radius_ratio, "
                 "min_angle_histogram (10-degree bins), conforming, area, the quality of each structured zone, and "
                 "per stage its steps and seconds")
      ->type_name("FILE|-");
  cmd.add_option("--extrude", args->extrude,
                 "write the .msh extruded by one cell of thickness DZ along z, as 3-D MSH 2.2 for OpenFOAM's "
                 "gmshToFoam: hexahedra and prisms in volume 'fluid', surfaces 'front', 'back' and one per boundary name")
      ->type_name("DZ");
  cmd.add_flag("--binary", args->binary,
               "write the .msh as binary MSH 4.1 (the same sections and physical groups as the ASCII file; "
               "gmsh and meshio read it), several times faster to write and read than ASCII");
  add_pipeline_args(cmd, args->pipeline);
  return [args] { return run_mesh(*args); };
}

}  // namespace hymesh
