// `hymesh lesson`: renders every beat of a lesson (io/lesson.hpp) to DIR/NN-slug.png (+ .svg) and
// writes DIR/index.html with each beat's title and text beside its figure, for a browser or print.
// The lesson folder is written whole or not at all (io/atomic_file.hpp). No paper equation: the
// figures are the stages' own drawings; the lessons' text cites the equations.
#include "cli/commands.hpp"
#include "cli/report.hpp"
#include "headless/headless.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/lesson.hpp"
#include "io/names.hpp"
#include "stages/pipeline.hpp"
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

namespace hymesh {

namespace {

namespace fs = std::filesystem;

// "The H(u,v) map" -> "the-h-u-v-map": lower-case ASCII letters and digits, runs of anything else
// become one dash; at most 40 characters.
std::string slug(const std::string& title) {
  std::string out;
  for (char c : title) {
    unsigned char u = static_cast<unsigned char>(c);
    if (std::isalnum(u) && u < 128) out += char(std::tolower(u));
    else if (!out.empty() && out.back() != '-') out += '-';
  }
  if (out.size() > 40) out.resize(40);
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "beat" : out;
}

// Only a folder `hymesh lesson` could have written is replaced: index.html and NN-*.png|svg.
bool is_lesson_folder(const std::string& dir) {
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    const std::string ext = entry.path().extension().string();
    const bool figure = name.size() > 3 && std::isdigit(static_cast<unsigned char>(name[0])) &&
                        std::isdigit(static_cast<unsigned char>(name[1])) && name[2] == '-' && (ext == ".png" || ext == ".svg");
    if (!entry.is_regular_file() || !(figure || name == "index.html")) return false;
  }
  return true;
}

const char* kIndexStyle =
    "body{font-family:Georgia,serif;max-width:1200px;margin:2em auto;padding:0 1em;color:#222;line-height:1.45}\n"
    "h1{font-weight:normal;border-bottom:1px solid #ccc}\n"
    "section.beat{display:grid;grid-template-columns:minmax(0,3fr) minmax(0,2fr);gap:1.5em;"
    "margin:2em 0;page-break-inside:avoid;break-inside:avoid}\n"
    "figure{margin:0}figure img{width:100%;border:1px solid #ddd}\n"
    "figcaption{font-size:85%;color:#666}\n"
    "code{font-family:monospace;background:#f3f3f3;padding:0 .2em}\n"
    "sub,sup{line-height:0}\n"
    "p.exercise{border-left:4px solid #0072b2;padding-left:.6em}\n"
    "details.answer summary{cursor:pointer;color:#0072b2;font-weight:bold}\n"
    "details.answer figure{margin-top:.6em}\n"
    "@media (max-width:800px){section.beat{grid-template-columns:1fr}}\n";

struct LessonArgs {
  std::string file, out, web_site;
  FigureArgs figure;
  bool svg = false, check = false;
  long max_elements = 0;
};

int run_lesson(const LessonArgs& args) {
  const std::string& file = args.file;
  const bool check_only = args.check;
  if (!check_only && args.out.empty()) throw UsageError("missing --out DIR");
  if (check_only && (!args.out.empty() || args.svg)) throw UsageError("--check writes nothing: drop --out and --svg");
  // --web-site: each beat links to the browser build's page of this lesson at that beat
  // (SITE/lesson-NN.html?beat=K, cmake/web_pages.cmake names the pages by the file's number).
  std::string web_page;
  if (!args.web_site.empty()) {
    const std::string name = fs::path(file).filename().string();
    if (name.size() < 2 || !std::isdigit(static_cast<unsigned char>(name[0])) ||
        !std::isdigit(static_cast<unsigned char>(name[1])))
      throw UsageError("--web-site: the lesson file's name must start with its two-digit number (as " + name +
                       " does not), which names its page on the site");
    web_page = args.web_site + (args.web_site.back() == '/' ? "" : "/") + "lesson-" + name.substr(0, 2) + ".html";
  }
  const ImageSize size = args.figure.image();
  const Palette palette = parse_palette(args.figure.palette);

  const Lesson lesson = read_lesson_file(file);
  check_lesson_inputs(lesson, args.max_elements);
  print_warnings(*lesson.domain);
  std::error_code ec;
  if (!check_only && fs::exists(fs::symlink_status(args.out, ec)) &&
      !(fs::is_directory(fs::symlink_status(args.out, ec)) && is_lesson_folder(args.out)))
    throw UsageError("--out " + args.out + " exists and is not a lesson folder (index.html and NN-*.png|svg only)");
  // One pipeline per domain of the lesson (beats with overrides may show a variant), each run to
  // its end once so that every beat's position can be checked before anything is written.
  std::map<const Domain*, std::unique_ptr<Pipeline>> pipelines;
  std::vector<std::uint64_t> steps;
  for (size_t k = 0; k < lesson.beats.size(); ++k) {
    auto& p = pipelines[lesson.beats[k].domain.get()];
    if (!p) {
      p = std::make_unique<Pipeline>(lesson.beats[k].domain);
      p->run_to_end();
      print_warnings(*p);
    }
    steps.push_back(resolve_position(lesson.beats[k].at, p->stages(), p->step_count(), p->failed(),
                                     lesson.file + ": beats[" + std::to_string(k) + "].at"));
  }
  // Exercise beats: the truth of the step after each one's position (an error when that step is
  // not of the beat's kind), checked before anything is written.
  std::map<size_t, ExerciseBeatFigures> exercises;
  for (size_t k = 0; k < lesson.beats.size(); ++k) {
    if (!lesson.beats[k].exercise) continue;
    Pipeline& p = *pipelines[lesson.beats[k].domain.get()];
    p.seek(steps[k]);
    exercises.emplace(k, exercise_beat_figures(p, lesson, k, size.width, size.height));
  }
  // A compare beat's second pipeline (B), one per such beat, at the beat's position mapped to it.
  std::map<size_t, std::unique_ptr<Pipeline>> compared;
  for (size_t k = 0; k < lesson.beats.size(); ++k) {
    const LessonBeat& beat = lesson.beats[k];
    if (beat.compare.empty()) continue;
    auto b = std::make_unique<Pipeline>(beat.compare_domain, beat_compare_options(beat, PipelineOptions{}));
    b->run_to_end();
    print_warnings(*b);
    b->seek(compare_step(beat.at, *b, lesson.file + ": beats[" + std::to_string(k) + "].compare"));
    compared[k] = std::move(b);
  }
  for (size_t k = 0; k < lesson.beats.size(); ++k)  // a sub-step exists (checked before anything is written)
    if (lesson.beats[k].at.sub)
      seek_resolved(*pipelines[lesson.beats[k].domain.get()], steps[k], lesson.beats[k].at,
                    lesson.file + ": beats[" + std::to_string(k) + "].at");
  if (check_only) {
    std::printf("%s: %zu beats, %zu domain%s: ok\n", file.c_str(), lesson.beats.size(), pipelines.size(),
                pipelines.size() == 1 ? "" : "s");
    return 0;
  }

  const fs::path target(args.out);
  if (!target.parent_path().empty()) fs::create_directories(target.parent_path());
  AtomicDirectory out_dir(args.out, is_lesson_folder);
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                     xml_escaped(lesson.title) + "</title>\n<style>\n" + kIndexStyle + "</style>\n</head>\n<body>\n<h1>" +
                     xml_escaped(lesson.title) + "</h1>\n";
  try {
    for (size_t k = 0; k < lesson.beats.size(); ++k) {
      const LessonBeat& beat = lesson.beats[k];
      Pipeline& p = *pipelines[beat.domain.get()];
      seek_resolved(p, steps[k], beat.at, lesson.file + ": beats[" + std::to_string(k) + "].at");
      const auto exercise = exercises.find(k);
      const Scene scene = exercise != exercises.end() ? exercise->second.question
                          : beat.compare.empty()      ? beat_scene(p, beat, size.width, size.height)
                                                      : beat_compare_scene(p, *compared[k], beat, size.width, size.height);
      char number[24];
      std::snprintf(number, sizeof number, "%02zu", k + 1);
      const std::string stem = std::string(number) + "-" + slug(beat.title);
      const std::string png = stem + ".png";
      const std::optional<BBox> view = beat_view(beat, scene, size.width, size.height);
      headless::render_scene_to_file(scene, out_dir.file(png), size.width, size.height, palette, view);
      if (args.svg)
        headless::render_scene_to_file(scene, out_dir.file(stem + ".svg"), size.width, size.height, palette, view);
      Pipeline::DrawOptions caption_options;
      caption_options.stage_start = is_stage_start(beat.at);  // as beat_scene draws it
      std::string caption = p.caption(caption_options);
      for (const std::string& o : beat.overrides) caption += " · " + o;
      // An exercise beat: the question's figure, then the revealed step behind "Show the answer"
      // (a <details> element: static HTML, no script), framed as the question.
      std::string answer;
      if (exercise != exercises.end()) {
        const ExerciseBeatFigures& f = exercise->second;
        const std::string answer_png = stem + "-answer.png";
        headless::render_scene_to_file(f.answer, out_dir.file(answer_png), size.width, size.height, palette, view);
        if (args.svg)
          headless::render_scene_to_file(f.answer, out_dir.file(stem + "-answer.svg"), size.width, size.height, palette, view);
        answer = "<p class=\"exercise\"><strong>Exercise (" + std::string(exercise_kind_name(f.truth.kind)) + "):</strong> " +
                 xml_escaped(exercise_prompt(f.truth.kind)) + "</p>\n<details class=\"answer\">\n<summary>Show the answer</summary>\n"
                 "<figure><img src=\"" + answer_png + "\" alt=\"" + xml_escaped(beat.title) + ": the answer\"><figcaption>" +
                 xml_escaped("step " + std::to_string(f.truth.question_step + 1)) + "</figcaption></figure>\n<p>" +
                 xml_escaped(describe_truth(f.truth)) + "</p>\n</details>\n";
      }
      if (!beat.compare.empty())
        caption = "A: " + beat.compare_label_a + ", " + caption + " | B: " + beat.compare_label_b + ", " +
                  compared[k]->caption(caption_options);
      html += "<section class=\"beat\" id=\"beat-" + std::to_string(k + 1) + "\">\n<figure><img src=\"" + png +
              "\" alt=\"" + xml_escaped(beat.title) + "\"><figcaption>" + xml_escaped(caption) +
              "</figcaption></figure>\n<div class=\"text\">\n<h2>" + std::to_string(k + 1) + ". " +
              xml_escaped(beat.title) + "</h2>\n" + markdown_lite_to_html(beat.text) + answer +
              (web_page.empty() ? std::string()
                                : "<p class=\"web\"><a href=\"" + xml_escaped(web_page + "?beat=" + std::to_string(k + 1)) +
                                      "\">Step through it in the browser</a></p>\n") +
              "</div>\n</section>\n";
      std::printf("%s: %s\n", (target / png).string().c_str(), caption.c_str());
    }
    html += "</body>\n</html>\n";
    write_file_atomically(out_dir.file("index.html"), html);
  } catch (const OutputError& e) {
    throw OutputError(out_dir.with_target_path(e.what()));
  }
  out_dir.commit();
  std::printf("%s: %zu beats\n", (target / "index.html").string().c_str(), lesson.beats.size());
  return 0;
}

}  // namespace

CommandRun setup_lesson(CLI::App& cmd) {
  cmd.footer("Renders every beat of a lesson to DIR/NN-SLUG.png (and .svg with --svg) and writes DIR/index.html, "
                  "the beats' text beside their figures; DIR is written whole or not at all. --check only validates "
                  "the lesson: its structure, its domain, and that every beat's position exists. The lesson format "
                  "is described in lessons/README.md.");
  auto args = std::make_shared<LessonArgs>();
  cmd.add_option("LESSON.json", args->file, "the lesson file")->required();
  cmd.add_option("--out", args->out, "the folder to write (replaced if it is an earlier lesson folder)")->type_name("DIR");
  cmd.add_flag("--svg", args->svg, "write each figure as SVG too");
  cmd.add_option("--web-site", args->web_site,
                 "link each beat to the browser build's page of the lesson at that beat: URL/lesson-NN.html?beat=K "
                 "(URL absolute or relative to DIR; NN from the lesson file's name)")
      ->type_name("URL");
  cmd.add_flag("--check", args->check, "validate only; write nothing");
  add_budget_arg(cmd, args->max_elements);
  add_figure_args(cmd, args->figure, "1200x900", false);
  return [args] { return run_lesson(*args); };
}

}  // namespace hymesh
