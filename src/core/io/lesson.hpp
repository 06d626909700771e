// Lessons: guided walkthroughs of the pipeline (format documented in lessons/README.md). A lesson
// file names a domain file (with overrides, as `--set`) and a list of beats; each beat has a title,
// Markdown-lite text, a pipeline position (a step within a stage, the end of a stage, or a global
// step), the layers to hide, and an optional camera box. The text cites the paper's equations; the
// code here follows no equation, it only positions the Pipeline and filters its Scene. The
// positions, the scene filter and the Markdown-lite reader have files of their own, included here.
// Every error is an InputError naming the file and the JSON path, e.g.
//   "lessons/04-mapping.json: beats[2].at.step: step 900 is beyond the end of stage 'structured' (640 steps)".
#pragma once
#include "domain/domain.hpp"
#include "geometry/vec.hpp"
#include "scene/scene.hpp"
#include "io/compare_run.hpp"
#include "io/markdown_lite.hpp"
#include "io/scene_filter.hpp"
#include "io/stage_position.hpp"
#include "mesh/hybrid_mesh.hpp"
#include "stages/pipeline.hpp"
#include "stages/exercise.hpp"
#include <nlohmann/json.hpp>
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace hymesh {

// Where a beat puts the pipeline (io/stage_position.hpp).
using LessonPosition = StagePosition;

struct LessonBeat {
  std::string title;
  std::string text;            // Markdown-lite: *emphasis*, `code`, paragraphs split by blank lines
  LessonPosition at;
  std::set<Role> hidden;       // roles not drawn at this beat
  std::optional<BBox> view;    // camera box in world coordinates (default: see beat_view)
  bool view_all = false;       // "view": "all": the whole scene whatever the step
  bool labels = false;         // number the boundary points
  bool density = false;        // "density": true: the density h(x, y) as a colour map with a legend
  // What the beat's figure is: the mesh (the pipeline's drawing, the default) or, for "figure":
  // "histogram" (or "histogram:NAME", NAME as `render --histogram`; min-angle by default), the
  // quality histogram of the mesh at the beat's step (scene/histogram_figure.hpp). A histogram
  // beat has its labels on: the chart's text is labels.
  const QualityMeasureInfo* histogram = nullptr;
  // Overrides of this beat on top of the lesson's (e.g. another layer count, for a comparison),
  // and the domain the beat shows: the lesson's own unless the beat has overrides. Beats with
  // the same overrides share one Domain object, so a player can keep one Pipeline per domain.
  std::vector<std::string> overrides;
  std::shared_ptr<const Domain> domain;
  // "exercise": "next-point" | "cavity" | "flip": the beat asks the student to predict the step
  // after its position (stages/exercise.hpp); its figure is the question, the answer is hidden.
  std::optional<ExerciseKind> exercise;
  // "compare": ["PATH=VALUE", ...]: the beat's figure is the side-by-side figure
  // (scene/compare_figure.hpp) of its pipeline (A) and a second one (B) with these overrides on top
  // of the beat's (io/compare_run.hpp: options or JSON paths), at the beat's position mapped to
  // each; compare_domain is B's domain, the labels say what differs.
  std::vector<CompareOverride> compare;
  std::shared_ptr<const Domain> compare_domain;
  std::string compare_label_a, compare_label_b;
};

struct Lesson {
  std::string file;                          // the lesson file as given
  std::string title;
  std::string domain_file;                   // resolved against the lesson file's directory
  std::vector<std::string> overrides;        // "PATH=VALUE", applied to the domain document
  std::shared_ptr<const Domain> domain;      // parsed with the overrides applied
  std::vector<LessonBeat> beats;
};

// Reads and parses a lesson file and loads its domain. Checks the structure (unknown stage,
// unknown layer, missing domain, bad view box, ...) but not whether the steps exist: see
// resolve_beat_steps.
Lesson read_lesson_file(const std::string& path);
Lesson parse_lesson(const nlohmann::json& doc, const std::string& file_name, const std::string& base_dir);

// Runs the pipeline of each of the lesson's domains once to its end (no narration) and resolves
// every beat; this is the full validation of a lesson. Seek a Pipeline of the beat's domain to
// its step to show it.
std::vector<std::uint64_t> resolve_beat_steps(const Lesson& lesson);

// The size of image a histogram beat's chart is laid out for when none is given: the viewer's
// (it fits the chart into its view, text at its pixel size, so a layout near the view's common
// size keeps the text apart). The lesson pages give their --size.
inline constexpr int kLessonFigureWidth = 720, kLessonFigureHeight = 480;

// The scene of a beat: the pipeline's drawing (labels as the beat asks) filtered by its layers;
// for a histogram beat its chart, laid out for a width x height image.
Scene beat_scene(const Pipeline& pipeline, const LessonBeat& beat, int width = kLessonFigureWidth,
                 int height = kLessonFigureHeight);
// A compare beat's figure: a (the beat's pipeline) and b (made with beat_compare_options on
// beat.compare_domain, seeked with compare_step) side by side, each panel filtered by the beat's
// layers, the histograms overlaid at the end, laid out for a width x height image.
Scene beat_compare_scene(const Pipeline& a, const Pipeline& b, const LessonBeat& beat, int width = kLessonFigureWidth,
                         int height = kLessonFigureHeight);
PipelineOptions beat_compare_options(const LessonBeat& beat, const PipelineOptions& a);

// The camera box of a beat (nullopt: the whole scene). Its own "view" if it gives one; the whole
// scene for "view": "all" and at a stage's end ("end": true, where the figure shows a result);
// otherwise the current operation and its neighbourhood (scene/camera.hpp follow_view), so the
// cavity, column or segment the text speaks of is in the picture and large enough to see.
// A histogram or compare beat's view is its chart's (the width x height image it is laid out for).
std::optional<BBox> beat_view(const LessonBeat& beat, const Scene& scene, int width = kLessonFigureWidth,
                              int height = kLessonFigureHeight);

// An exercise beat's question and answer. pipeline: of the beat's domain, recording events, at
// the beat's step (it is stepped once and sought back). The truth is the next step's; throws
// InputError naming "FILE: beats[K].exercise" when that step is not of the beat's kind (and
// which later step would be). The answer is drawn without a guess and framed as the question.
struct ExerciseBeatFigures {
  ExerciseTruth truth;
  Scene question, answer;
};
ExerciseBeatFigures exercise_beat_figures(Pipeline& pipeline, const Lesson& lesson, std::size_t beat,
                                          int width = kLessonFigureWidth, int height = kLessonFigureHeight);

}  // namespace hymesh
