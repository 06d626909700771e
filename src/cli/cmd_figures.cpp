// `hymesh figures`: regenerates every figure of screenshots/ from the shipped domains: the
// paper's Figs. 2-8 (§4) and the stage figures the README shows (sampling, a ring being mapped,
// the front mid-way, a Bowyer-Watson cavity, before and after smoothing) and the histogram of the
// triangles' minimum angles of Fig. 4's mesh (scene/histogram_figure.hpp). The paper's figures
// carry the paper's own captions (§4) in a band below the picture (--caption).
#include "cli/commands.hpp"
#include "sizing/element_estimate.hpp"
#include "cli/report.hpp"
#include "headless/headless.hpp"
#include "io/lesson.hpp"
#include "scene/histogram_figure.hpp"
#include "stages/pipeline.hpp"
#include <cstdio>
#include <filesystem>
#include <algorithm>
#include <functional>

namespace hymesh {

namespace {

BBox box(double x0, double y0, double x1, double y1) {
  BBox b;
  b.add({x0, y0});
  b.add({x1, y1});
  return b;
}

struct Figure {
  const char* file;
  const char* domain;
  std::vector<std::string> overrides;
  std::function<void(Pipeline&)> place;
  std::optional<BBox> view;
  bool quality = false;  // colour the elements by quality
  const char* histogram = nullptr;  // a quality histogram (render --histogram NAME) instead of the mesh
  const char* paper_caption = nullptr;  // the paper's own caption of the figure it reproduces
};

// The captions of the paper's Figs. 2-8 (§4), as printed (its spelling kept).
const char* const kFig2 = "Fig. 2. Pure structure grid over airfoil profile";
const char* const kFig3 = "Fig. 3. Hybrid mesh over BINACA0012 with two layers of structured grid over both profiles";
const char* const kFig4 = "Fig. 4. Hybrid grid NACA0012 airfoil with 8 layers of quadrilateral structured grid over profiles";
const char* const kFig5 = "Fig. 5. Hybrid grid over BINACA0012 airfoil with appropriately 5 and 2 layers of quadrilateral "
                          "structured grid over profiles";
const char* const kFig6 = "Fig. 6. Hybrid grid over BINACA0012 airfoil with 2 layers of quadrilateral structured grid over "
                          "both profiles";
const char* const kFig7 = "Fig. 7. Hybrid grid over NACA0012 airfoil with another external loop of structured zone";
const char* const kFig8 = "Fig. 8. Hybrid grid over NACA0012 airfoil with another mesh density function";

// Within a stage: the step that is `fraction` of the way through it.
std::function<void(Pipeline&)> part_of(const char* stage, double fraction) {
  return [stage, fraction](Pipeline& p) {
    Pipeline probe(std::shared_ptr<const Domain>(p.state().domain), PipelineOptions{false});
    probe.run_to_stage(stage);
    std::uint64_t first = probe.step_count();
    probe.run_to_stage_end(stage);
    p.seek(first + std::uint64_t(fraction * double(probe.step_count() - first)));
  };
}

int run_figures(const std::filesystem::path& out, const std::filesystem::path& domains, const CaptionChoice& caption) {
  std::filesystem::create_directories(out);

  auto to_end = [](Pipeline& p) { p.run_to_end(); };
  auto end_of = [](const char* stage) { return [stage](Pipeline& p) { p.run_to_stage_end(stage); }; };
  const BBox airfoil = box(-0.35, -0.45, 1.45, 0.45);
  const BBox biplane = box(-0.4, -1.0, 1.9, 1.0);
  const std::vector<Figure> figures = {
      {"fig2-naca0012-structured.png", "naca0012-structured", {}, to_end, box(-1.2, -1.4, 2.2, 1.4), false, nullptr, kFig2},
      {"fig3-binaca0012-2-layers.png", "binaca0012-2-2", {}, to_end, biplane, false, nullptr, kFig3},
      {"fig4-naca0012-8-layers.png", "naca0012-8-layers", {}, to_end, airfoil, false, nullptr, kFig4},
      {"fig5-binaca0012-5-and-2-layers.png", "binaca0012-5-2", {}, to_end, biplane, false, nullptr, kFig5},
      {"fig6-binaca0012-2-and-2-layers.png", "binaca0012-2-2", {}, to_end, box(-0.15, -0.7, 1.25, 0.0), false, nullptr,
       kFig6},
      {"fig7-naca0012-zone-loop.png", "naca0012-zone-loop", {}, to_end, airfoil, false, nullptr, kFig7},
      {"fig8-naca0012-density.png", "naca0012-density", {}, to_end, box(-2.5, -2.0, 3.5, 2.0), false, nullptr, kFig8},
      {"farfield-naca0012-8-layers.png", "naca0012-8-layers", {}, to_end, std::nullopt},
      {"sample-naca0012-airfoil.png", "naca0012", {}, end_of("sample"), airfoil},
      {"sample-naca0012-leading-edge.png", "naca0012", {}, end_of("sample"), box(-0.01, -0.03, 0.05, 0.03)},
      {"sample-square-hole.png", "square-hole", {}, end_of("sample"), std::nullopt},
      {"stage-ring-mapping.png", "naca0012-8-layers", {}, part_of("structured", 0.6), box(-0.1, -0.5, 1.7, 0.35)},
      {"quality-naca0012-8-layers.png", "naca0012-8-layers", {}, to_end, airfoil, true},
      {"quality-histogram.png", "naca0012-8-layers", {}, to_end, std::nullopt, false, "min-angle"},
      {"stage-front-midway.png", "naca0012-8-layers", {}, part_of("front", 0.5), airfoil},
      {"stage-delaunay-cavity.png", "square-hole", {}, part_of("delaunay", 0.7), std::nullopt},
      {"stage-delaunay-cavity-naca0012.png", "naca0012-8-layers", {}, part_of("delaunay", 0.93), airfoil},
      {"stage-before-smoothing.png", "naca0012-8-layers", {}, end_of("recover"), box(0.75, -0.2, 1.35, 0.2)},
      {"stage-after-smoothing.png", "naca0012-8-layers", {}, to_end, box(0.75, -0.2, 1.35, 0.2)},
  };
  Palette light = light_palette();
  for (const Figure& f : figures) {
    auto d = load_domain((domains / (std::string(f.domain) + ".json")).string(), f.overrides, long(kDefaultMaxElements));
    Pipeline p(d);  // narrating: a step records what it did (cavities, circles), so it can be drawn
    f.place(p);
    print_warnings(p);
    throw_if_failed(p);
    std::string path = (out / f.file).string();
    if (f.histogram) {
      const HistogramFigure h = pipeline_histogram(p, parse_histogram_name(f.histogram), 1200, 900);
      headless::render_scene_to_file(h.scene, path, 1200, 900, light, h.view);
    } else {
      Pipeline::DrawOptions options;
      options.quality = f.quality;
      Scene scene = p.draw(options);
      apply_caption(scene, caption, f.paper_caption ? f.paper_caption : p.caption(options));
      headless::render_scene_to_file(scene, path, 1200, 900, light, f.view);
    }
    std::printf("%s\n", path.c_str());
  }
  // One thumbnail per lesson (its second beat, where the lesson's subject first shows).
  std::filesystem::path lessons_dir = domains.parent_path();
  std::vector<std::filesystem::path> lesson_files;
  for (const auto& entry : std::filesystem::directory_iterator(lessons_dir))
    if (entry.path().extension() == ".json") lesson_files.push_back(entry.path());
  std::sort(lesson_files.begin(), lesson_files.end());
  for (const auto& file : lesson_files) {
    Lesson lesson = read_lesson_file(file.string());
    check_lesson_inputs(lesson, long(kDefaultMaxElements));
    std::vector<std::uint64_t> steps = resolve_beat_steps(lesson);
    const size_t k = std::min<size_t>(1, lesson.beats.size() - 1);
    Pipeline p(lesson.beats[k].domain);
    p.seek(steps[k]);
    print_warnings(p);
    std::string path = (out / ("lesson-" + file.stem().string().substr(0, 2) + ".png")).string();
    headless::render_scene_to_file(beat_scene(p, lesson.beats[k]), path, 480, 360, light, lesson.beats[k].view);
    std::printf("%s\n", path.c_str());
  }
  return 0;
}

}  // namespace

CommandRun setup_figures(CLI::App& cmd) {
  cmd.footer("Regenerates the figures of screenshots/ (the paper's figures, the stage figures, one thumbnail per "
                  "lesson). The default folders are relative to the working directory: run it from the repository "
                  "root.");
  auto out_dir = std::make_shared<std::string>("screenshots");
  auto caption = std::make_shared<CaptionArg>();
  auto domains_dir = std::make_shared<std::string>("lessons/domains");
  cmd.add_option("--out", *out_dir, "where to write the figures")->type_name("DIR")->capture_default_str();
  cmd.add_option("--domains", *domains_dir, "the shipped domains (the lessons are in its parent folder)")
      ->type_name("DIR")
      ->capture_default_str();
  add_caption_arg(cmd, *caption,
                  "the paper's own caption for Figs. 2-8, what is drawn for the others; the histogram and the "
                  "lesson thumbnails keep their own text",
                  "auto");
  return [out_dir, domains_dir, caption] { return run_figures(*out_dir, *domains_dir, caption->choice()); };
}

}  // namespace hymesh
