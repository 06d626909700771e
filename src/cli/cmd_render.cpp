// `hymesh render`: the state of the pipeline after N steps, as PNG through OSMesa or as SVG.
#include "cli/commands.hpp"
#include "headless/headless.hpp"
#include "stages/pipeline.hpp"
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace hymesh {

namespace {

std::pair<int, int> parse_size(const std::string& s) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w < 16 ||
      h < 16 || w > 16384 || h > 16384)
    throw UsageError("--size expects WxH with 16 <= W, H <= 16384, got '" + s + "'");
  return {w, h};
}

BBox parse_view(const std::string& s) {
  double v[4];
  char extra = 0;
  if (std::sscanf(s.c_str(), "%lf,%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &v[3], &extra) != 4 || !(v[2] > v[0]) ||
      !(v[3] > v[1]))
    throw UsageError("--view expects XMIN,YMIN,XMAX,YMAX with XMIN < XMAX and YMIN < YMAX, got '" + s + "'");
  BBox b;
  b.add({v[0], v[1]});
  b.add({v[2], v[3]});
  return b;
}

void check_stage_name(const std::string& name) {
  for (const auto& n : Pipeline::stage_names())
    if (n == name) return;
  std::string list;
  for (const auto& n : Pipeline::stage_names()) list += (list.empty() ? "" : ", ") + n;
  throw UsageError("unknown stage '" + name + "' (stages: " + list + ")");
}

// Moves p to the requested position: global step N, step N within a stage, or a stage's end.
void position(Pipeline& p, const std::optional<std::string>& stage, std::optional<long> step) {
  if (!stage) {
    if (step) p.seek(std::uint64_t(*step));
    else p.run_to_end();
    return;
  }
  check_stage_name(*stage);
  if (step) {
    p.run_to_stage(*stage);
    for (long k = 0; k < *step && p.current_stage() && p.current_stage()->name() == *stage; ++k) p.step();
  } else {
    p.run_to_stage_end(*stage);
  }
}

}  // namespace

int cmd_render(const std::vector<std::string>& argv) {
  std::vector<std::string> value_options = {"-o", "--stage", "--step", "--size", "--palette", "--view"};
  value_options.insert(value_options.end(), kPipelineOptionNames.begin(), kPipelineOptionNames.end());
  Args args(argv, value_options, {"--help", "--labels", "--quality"}, {"--set"});
  if (args.flag("--help")) {
    std::puts("usage: hymesh render DOMAIN.json -o OUT.png|OUT.svg [--stage NAME] [--step N]\n"
              "                     [--size WxH] [--palette light|dark] [--view X0,Y0,X1,Y1] [--labels] [--quality]\n"
              "                     [--set PATH=VALUE ...]\n"
              "Draws the pipeline state after N global steps (--step N), after N steps of a stage\n"
              "(--stage NAME --step N), at the end of a stage (--stage NAME), or at the end (default).\n"
              "PNG is rendered headless with OSMesa (no display needed); SVG comes from the same Scene.\n"
              "--view zooms to a world box (default: the whole scene). Default size 1600x1200.\n"
              "--labels numbers the boundary points (their index in their loop).\n"
              "--quality colours the elements by quality: triangles by their smallest angle (green >= 30,\n"
              "yellow >= 20 degrees, red below), quads by their scaled Jacobian (0.7, 0.4).");
    std::fputs(kPipelineOptionsHelp, stdout);
    return 0;
  }
  std::string file = args.one_positional("DOMAIN.json");
  auto out = args.value("-o");
  if (!out) throw UsageError("missing -o OUT.png|OUT.svg");
  std::string ext = std::filesystem::path(*out).extension().string();
  if (ext != ".png" && ext != ".svg") throw UsageError("-o must end in .png or .svg, got '" + *out + "'");
  auto [w, h] = parse_size(args.value("--size").value_or("1600x1200"));
  Palette palette;
  try {
    palette = palette_by_name(args.value("--palette").value_or("light"));
  } catch (const std::invalid_argument&) {
    throw UsageError("--palette expects light or dark");
  }
  std::optional<BBox> view;
  if (auto v = args.value("--view")) view = parse_view(*v);
  std::optional<long> step;
  if (args.value("--step")) step = args.integer("--step", 0, 0, 1L << 60);
  auto stage = args.value("--stage");
  if (stage) check_stage_name(*stage);

  auto d = load_domain(file, args.values("--set"));
  Pipeline p(d, pipeline_options(args, true));
  position(p, stage, step);
  Pipeline::DrawOptions draw_options;
  draw_options.labels = args.flag("--labels");
  draw_options.quality = args.flag("--quality");
  headless::render_scene_to_file(p.draw(draw_options), *out, w, h, palette, view);
  std::printf("%s: step %llu, %s\n", out->c_str(), static_cast<unsigned long long>(p.step_count()),
              p.finished() ? "pipeline finished" : std::string(p.current_stage()->title()).c_str());
  return 0;
}

}  // namespace hymesh
