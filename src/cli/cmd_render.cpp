// `hymesh render`: the state of the pipeline after N steps, as PNG through OSMesa or as SVG.
#include "cli/commands.hpp"
#include "headless/headless.hpp"
#include "scene/histogram_figure.hpp"
#include "stages/assemble.hpp"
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

const QualityMeasureInfo& parse_histogram_name(const std::string& name) {
  if (const QualityMeasureInfo* m = find_quality_measure(name)) return *m;
  throw UsageError("--histogram expects " + quality_measure_names() + ", got '" + name + "'");
}

HistogramFigure pipeline_histogram(const Pipeline& p, const QualityMeasureInfo& measure, int width, int height) {
  // The mesh of the current state, as the viewer's Quality panel sees it: rings as soon as they
  // exist, triangles once the holes are removed.
  const HybridMesh mesh = assemble_mesh(p.state());
  const Histogram h = make_histogram(quality_values(mesh, measure.measure), measure.lo, measure.hi, measure.bins);
  // "final mesh, step 8066", "Delaunay insertion, step 4000", or "end of Sample boundary, step 104"
  // when the current stage has not acted yet (what the figure then shows is the previous stage's).
  const std::string step = ", step " + std::to_string(p.step_count());
  std::string where = "final mesh" + step;
  if (!p.finished()) {
    const auto& info = p.stages();
    int k = p.current_stage_index();
    where = std::string(p.current_stage()->title()) + step;
    if (info[size_t(k)].steps == 0) {
      while (k > 0 && info[size_t(k - 1)].steps == 0) --k;  // stages with nothing to do (no rings)
      if (k > 0) where = "end of " + info[size_t(k - 1)].title + step;
    }
  }
  return histogram_figure(measure, h, std::string(measure.title) + ": " + p.state().domain->name, where, width, height);
}

int cmd_render(const std::vector<std::string>& argv) {
  std::vector<std::string> value_options = {"-o", "--stage", "--step", "--size", "--palette", "--view", "--histogram"};
  value_options.insert(value_options.end(), kPipelineOptionNames.begin(), kPipelineOptionNames.end());
  Args args(argv, value_options, {"--help", "--labels", "--quality"}, {"--set"});
  if (args.flag("--help")) {
    std::puts("usage: hymesh render DOMAIN.json -o OUT.png|OUT.svg [--stage NAME] [--step N]\n"
              "                     [--size WxH] [--palette light|dark] [--view X0,Y0,X1,Y1] [--labels] [--quality]\n"
              "                     [--histogram min-angle|max-angle|radius-ratio|jacobian] [--set PATH=VALUE ...]\n"
              "Draws the pipeline state after N global steps (--step N), after N steps of a stage\n"
              "(--stage NAME --step N), at the end of a stage (--stage NAME), or at the end (default).\n"
              "PNG is rendered headless with OSMesa (no display needed); SVG comes from the same Scene.\n"
              "--view zooms to a world box (default: the whole scene). Default size 1600x1200.\n"
              "--labels numbers the boundary points (their index in their loop).\n"
              "--quality colours the elements by quality: triangles by their smallest angle (green >= 30,\n"
              "yellow >= 20 degrees, red below), quads by their scaled Jacobian (0.7, 0.4).\n"
              "--histogram NAME draws, instead of the mesh, a bar chart filling the image of one quality\n"
              "measure of the mesh at that step: min-angle or max-angle of the triangles (degrees), their\n"
              "radius-ratio 2 r_in / r_circ, or the scaled jacobian of the quads; the count above each bar,\n"
              "min, mean and max, and for min-angle and jacobian the --quality classes (bars in their colours,\n"
              "dashed thresholds, the count of each class). Not with --view, --labels or --quality.");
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
  const QualityMeasureInfo* histogram = nullptr;
  if (auto name = args.value("--histogram")) {
    histogram = &parse_histogram_name(*name);
    for (const char* other : {"--view", "--labels", "--quality"})
      if (args.value(other) || args.flag(other))
        throw UsageError(std::string(other) + " does not apply to --histogram (the chart fills the image)");
  }

  auto d = load_domain(file, args.values("--set"));
  Pipeline p(d, pipeline_options(args, true));
  position(p, stage, step);
  if (histogram) {
    const HistogramFigure f = pipeline_histogram(p, *histogram, w, h);
    headless::render_scene_to_file(f.scene, *out, w, h, palette, f.view);
  } else {
    Pipeline::DrawOptions draw_options;
    draw_options.labels = args.flag("--labels");
    draw_options.quality = args.flag("--quality");
    headless::render_scene_to_file(p.draw(draw_options), *out, w, h, palette, view);
  }
  std::printf("%s: step %llu, %s\n", out->c_str(), static_cast<unsigned long long>(p.step_count()),
              p.finished() ? "pipeline finished" : std::string(p.current_stage()->title()).c_str());
  return 0;
}

}  // namespace hymesh
