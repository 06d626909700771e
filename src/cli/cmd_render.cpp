// `hymesh render`: the state of the pipeline after N steps, as PNG through OSMesa or as SVG.
#include "cli/commands.hpp"
#include "cli/report.hpp"
#include "headless/headless.hpp"
#include "io/atomic_file.hpp"
#include "io/compare_run.hpp"
#include "io/domain_json.hpp"
#include "io/input_error.hpp"
#include "scene/compare_figure.hpp"
#include "scene/histogram_figure.hpp"
#include "stages/assemble.hpp"
#include "sizing/density_field.hpp"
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
  std::string out, at, stage, histogram, until;
  std::vector<std::string> layers;
  std::optional<std::uint64_t> step;
  bool quality = false;
  std::vector<std::string> compare;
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

// `render --compare`: pipeline A (the file with its --set) and B (A with the compare overrides)
// at the same position (io/compare_run.hpp maps it to each), side by side in one figure
// (scene/compare_figure.hpp); at the end, with their quality histograms overlaid.
void render_compare(const RenderArgs& a, const std::optional<StagePosition>& at, const QualityMeasureInfo* histogram,
                    const ImageSize& size, const Palette& palette, const std::optional<BBox>& view) {
  std::vector<CompareOverride> overrides;
  for (const std::string& text : a.compare) {
    try {
      overrides.push_back(parse_compare_override(text, "--compare"));
    } catch (const InputError& e) {
      throw UsageError(e.what());
    }
  }
  const std::shared_ptr<const Domain> da = load_domain(a.domain);
  std::vector<std::string> sets_b = a.domain.overrides;
  for (std::string& s : compare_domain_sets(overrides)) sets_b.push_back(std::move(s));
  const std::shared_ptr<const Domain> db =
      load_domain(a.domain.file, sets_b, a.domain.max_elements, a.domain.bytes_per_element);
  nlohmann::json doc = read_json_file(a.domain.file);
  for (const std::string& o : a.domain.overrides) apply_override(doc, o, a.domain.file);
  check_output_path(a.out);

  const PipelineOptions oa = pipeline_options(a.pipeline, true), ob = compare_options(oa, overrides);
  Pipeline pa(da, oa), pb(db, ob);
  const StagePosition pos = at ? *at : StagePosition{std::nullopt, 0, true};
  const std::string what = a.at.empty() ? (a.stage.empty() ? (a.step ? "--step" : "--at") : "--stage") : "--at";
  const bool at_end = !pos.stage && pos.end;
  std::uint64_t steps[2];
  Pipeline* ps[2] = {&pa, &pb};
  for (int k = 0; k < 2; ++k) {
    ps[k]->run_to_end();
    steps[k] = compare_step(pos, *ps[k], what + " (pipeline " + (k ? "B" : "A") + ")");
    ps[k]->seek(steps[k]);
    print_warnings(*ps[k]);
  }
  Pipeline::DrawOptions draw_options;
  draw_options.labels = a.figure.labels;
  draw_options.quality = a.quality;
  draw_options.stage_start = at && is_stage_start(*at);
  CompareFigureInput in;
  in.a = {pa.draw(draw_options), compare_label_a(doc, oa, overrides), pa.caption(draw_options), std::nullopt};
  in.b = {pb.draw(draw_options), compare_label_b(overrides), pb.caption(draw_options), std::nullopt};
  in.view = view;
  const bool ends = at_end && pa.finished() && pb.finished() && !pa.failed() && !pb.failed();
  if (ends) {
    in.measure = histogram ? histogram : find_quality_measure("min-angle");
    for (int k = 0; k < 2; ++k) {
      const HybridMesh mesh = assemble_mesh(ps[k]->state());
      (k ? in.b : in.a).histogram =
          make_histogram(quality_values(mesh, in.measure->measure), in.measure->lo, in.measure->hi, in.measure->bins);
    }
  }
  const CaptionChoice caption = a.caption.choice();
  const std::string title = da->name + ": A vs B at " + (at ? stage_position_text(*at) : std::string("end"));
  in.title = a.caption.given() ? "" : title;
  CompareFigure f = compare_figure(std::move(in), size.width, size.height);
  if (a.caption.given()) apply_caption(f.scene, caption, title);
  headless::render_scene_to_file(f.scene, a.out, size.width, size.height, palette, f.view);
  for (Pipeline* p : ps) {
    throw_if_failed_internally(*p);
    if (failure_is_input_fault(*p))
      throw InputError(p->state().error + " (the figure " + a.out + " shows it at step " +
                       std::to_string(p->step_count()) + ", where pipeline " + (p == &pa ? "A" : "B") + " stopped)");
  }
  std::printf("%s: A at step %llu, %s; B at step %llu, %s; %zu elements in A only, %zu in B only\n", a.out.c_str(),
              static_cast<unsigned long long>(pa.step_count()), current_stage_title(pa).c_str(),
              static_cast<unsigned long long>(pb.step_count()), current_stage_title(pb).c_str(),
              f.difference.only_a(), f.difference.only_b());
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
  cmd.add_option("--until", args->until,
                 until_help("draw the first step after the position (--at, --stage/--step; default: step 0) that is "
                            "such an event; an error when the pipeline ends without one"))
      ->type_name("EVENT");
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
  cmd.add_option("--layer", args->layers,
                 "draw an extra layer (repeatable): density, the density function h(x, y) as a colour map under the "
                 "figure (inside the domain only; element fills left out so it shows between the edges), with a "
                 "legend in the top-right corner")
      ->type_name("NAME");
  add_pipeline_args(cmd, args->pipeline);
  cmd.add_option("--compare", args->compare,
                 "draw side by side, at the same position and with one camera, this pipeline (A) and a second one (B) "
                 "with PATH=VALUE changed: a pipeline option (triangulator=bowyer-watson|delaunay-front or lo, "
                 "smoothing_sweeps=N, seed=N) or a scalar of the domain file as --set takes it "
                 "(zones[0].distribution=uniform); repeatable. The elements in one only are highlighted; at the end "
                 "the two --histogram (default min-angle) charts are overlaid below. STAGE:N is N steps into that "
                 "stage in each pipeline, clamped to its end in the shorter one; a global N is clamped to each end")
      ->type_name("PATH=VALUE")
      ->allow_extra_args(false);
  return [args] {
    bool density = false;
    for (const std::string& layer : args->layers) {
      if (layer != "density") throw UsageError("--layer expects density, got '" + layer + "'");
      density = true;
    }
    const std::string& out = args->out;
    std::string ext = std::filesystem::path(out).extension().string();
    if (ext != ".png" && ext != ".svg") throw UsageError("-o must end in .png or .svg, got '" + out + "'");
    const ImageSize size = args->figure.image();
    const Palette palette = parse_palette(args->figure.palette);
    const std::optional<BBox> view = args->figure.view_box();
    const std::optional<StagePosition> at = render_position(*args);
    const CaptionChoice caption = args->caption.choice();
    const std::optional<UntilTarget> until =
        args->until.empty() ? std::nullopt : std::optional<UntilTarget>(parse_until_arg(args->until));
    const QualityMeasureInfo* histogram = nullptr;
    if (!args->compare.empty()) {
      if (!args->histogram.empty()) histogram = &parse_histogram_name(args->histogram);
      render_compare(*args, at, histogram, size, palette, view);
      return 0;
    }
    if (!args->histogram.empty()) {
      histogram = &parse_histogram_name(args->histogram);
      const std::pair<const char*, bool> others[] = {
          {"--view", view.has_value()}, {"--labels", args->figure.labels}, {"--quality", args->quality},
          {"--caption", args->caption.given()}, {"--layer", density}};
      for (const auto& [other, given] : others)
        if (given) throw UsageError(std::string(other) + " does not apply to --histogram (the chart fills the image)");
    }

    auto d = load_domain(args->domain);
    check_output_path(out);  // before the run; the writer checks again
    Pipeline p(d, pipeline_options(args->pipeline, true));
    if (at) seek_position(p, *at, args->at.empty() ? (args->stage.empty() ? "--step" : "--stage") : "--at");
    else if (!until) p.run_to_end();
    if (until) run_until_or_throw(p, *until);
    print_warnings(p);
    if (histogram) {
      const HistogramFigure f = pipeline_histogram(p, *histogram, size.width, size.height);
      headless::render_scene_to_file(f.scene, out, size.width, size.height, palette, f.view);
    } else {
      Pipeline::DrawOptions draw_options;
      draw_options.labels = args->figure.labels;
      draw_options.quality = args->quality;
      draw_options.stage_start = at && !until && is_stage_start(*at);  // STAGE:0 is drawn by STAGE
      Scene scene = p.draw(draw_options);
      if (density) scene.fields.push_back(density_field(*p.state().domain));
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
