// `hymesh render`: the state of the pipeline after N steps, as PNG through OSMesa or as SVG.
#include "cli/commands.hpp"
#include "cli/report.hpp"
#include "headless/headless.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "scene/histogram_figure.hpp"
#include "stages/assemble.hpp"
#include "stages/pipeline.hpp"
#include <cstdio>
#include <filesystem>

namespace hymesh {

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
    int k = int(current_stage(p) - info.data());
    where = current_stage_title(p) + step;
    if (info[size_t(k)].steps == 0) {
      while (k > 0 && info[size_t(k - 1)].steps == 0) --k;  // stages with nothing to do (no rings)
      if (k > 0) where = "end of " + info[size_t(k - 1)].title + step;
    }
  }
  return histogram_figure(measure, h, std::string(measure.title) + ": " + p.state().domain->name, where, width, height);
}

namespace {

struct RenderArgs {
  DomainArgs domain;
  PipelineArgs pipeline;
  FigureArgs figure;
  CaptionArg caption;
  std::string out, at, stage, histogram;
  std::optional<std::uint64_t> step;
  bool quality = false;
};

// --at POS, or its older spelling --stage NAME [--step N] (NAME:N) and --step N alone (N).
std::optional<StagePosition> render_position(const RenderArgs& a) {
  if (!a.at.empty()) {
    if (!a.stage.empty() || a.step) throw UsageError("give --at or --stage/--step, not both");
    return parse_position_arg(a.at, "--at");
  }
  if (a.stage.empty()) {
    if (!a.step) return std::nullopt;
    return StagePosition{std::nullopt, *a.step, false};
  }
  check_stage_arg(a.stage, "--stage");
  if (!a.step) return StagePosition{a.stage, 0, true};
  return StagePosition{a.stage, *a.step, false};
}

}  // namespace

CommandRun setup_render(CLI::App& cmd) {
  cmd.footer("Draws the pipeline state at a position (default: the end). PNG is rendered headless with OSMesa "
                  "(no display needed); SVG comes from the same Scene.");
  auto args = std::make_shared<RenderArgs>();
  add_domain_args(cmd, args->domain);
  args->domain.bytes_per_element = kSteppingBytesPerElement;  // it narrates: stepping mode
  cmd.add_option("-o", args->out, "the figure to write")->type_name("OUT.png|OUT.svg")->required();
  cmd.add_option("--at", args->at, kPositionHelp)->type_name("POS");
  cmd.add_option("--stage", args->stage, "the same as --at NAME, or with --step N as --at NAME:N")->type_name("NAME");
  cmd.add_option("--step", args->step, "with --stage: --at NAME:N; alone: --at N")->type_name("N");
  add_figure_args(cmd, args->figure, "1600x1200", true);
  add_caption_arg(cmd, args->caption, "what is drawn: \"Delaunay insertion: step 6075\"; not with --histogram, "
                                      "whose chart has its own title and caption",
                  "the title at the top-left, as the viewer draws it");
  cmd.add_flag("--quality", args->quality,
               "colour the elements by quality: triangles by their smallest angle (green >= 30, yellow >= 20 degrees, "
               "red below), quads by their scaled Jacobian (0.7, 0.4)");
  cmd.add_option("--histogram", args->histogram,
                 "draw, instead of the mesh, a bar chart filling the image of one quality measure of the mesh at that "
                 "position: min-angle or max-angle of the triangles (degrees), their radius-ratio 2 r_in / r_circ, or "
                 "the scaled jacobian of the quads; with the --quality classes for min-angle and jacobian. Not with "
                 "--view, --labels or --quality")
      ->type_name("NAME");
  add_pipeline_args(cmd, args->pipeline);
  return [args] {
    const std::string& out = args->out;
    std::string ext = std::filesystem::path(out).extension().string();
    if (ext != ".png" && ext != ".svg") throw UsageError("-o must end in .png or .svg, got '" + out + "'");
    const ImageSize size = args->figure.image();
    const Palette palette = parse_palette(args->figure.palette);
    const std::optional<BBox> view = args->figure.view_box();
    const std::optional<StagePosition> at = render_position(*args);
    const CaptionChoice caption = args->caption.choice();
    const QualityMeasureInfo* histogram = nullptr;
    if (!args->histogram.empty()) {
      histogram = &parse_histogram_name(args->histogram);
      const std::pair<const char*, bool> others[] = {
          {"--view", view.has_value()}, {"--labels", args->figure.labels}, {"--quality", args->quality},
          {"--caption", args->caption.given()}};
      for (const auto& [other, given] : others)
        if (given) throw UsageError(std::string(other) + " does not apply to --histogram (the chart fills the image)");
    }

    auto d = load_domain(args->domain);
    check_output_path(out);  // before the run; the writer checks again
    Pipeline p(d, pipeline_options(args->pipeline, true));
    if (at) seek_position(p, *at, args->at.empty() ? (args->stage.empty() ? "--step" : "--stage") : "--at");
    else p.run_to_end();
    print_warnings(p);
    if (histogram) {
      const HistogramFigure f = pipeline_histogram(p, *histogram, size.width, size.height);
      headless::render_scene_to_file(f.scene, out, size.width, size.height, palette, f.view);
    } else {
      Pipeline::DrawOptions draw_options;
      draw_options.labels = args->figure.labels;
      draw_options.quality = args->quality;
      draw_options.stage_start = at && is_stage_start(*at);  // STAGE:0 is drawn by STAGE
      Scene scene = p.draw(draw_options);
      if (args->caption.given()) apply_caption(scene, caption, p.caption(draw_options));
      headless::render_scene_to_file(scene, out, size.width, size.height, palette, view);
    }
    throw_if_failed_internally(p);
    // A pipeline stopped by its input (a fold, say) is drawn as it stopped: the figure is how the
    // user sees why. It is written, but the run is still an error: one line, exit status 2.
    if (failure_is_input_fault(p))
      throw InputError(p.state().error + " (the figure " + out + " shows it at step " +
                       std::to_string(p.step_count()) + ", where the pipeline stopped)");
    if (p.sub_step())
      std::printf("%s: step %llu, sub-step %zu of %zu, %s\n", out.c_str(), static_cast<unsigned long long>(p.shown_step()),
                  p.sub_step(), p.sub_step_count(), current_stage_title(p).c_str());
    else
      std::printf("%s: step %llu, %s\n", out.c_str(), static_cast<unsigned long long>(p.step_count()),
                  current_stage_title(p).c_str());
    return 0;
  };
}

}  // namespace hymesh
