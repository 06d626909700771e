// Lesson files: parsing with errors that name the file and the JSON path, and the resolution of
// each beat's position against a finished pipeline (see lesson.hpp and lessons/README.md). No
// paper equation: this is the teaching layer over the pipeline.
#include "io/lesson.hpp"
#include "sizing/density_field.hpp"
#include "scene/compare_figure.hpp"
#include "scene/histogram_figure.hpp"
#include "stages/assemble.hpp"
#include "io/domain_json.hpp"
#include "io/input_error.hpp"
#include "scene/camera.hpp"
#include <algorithm>
#include <cmath>
#include <filesystem>

namespace hymesh {

using nlohmann::json;

namespace {

// Limits that keep a lesson a lesson (README "Robustness"): each beat with overrides of its own
// is one more pipeline to run, and a beat's text is read on a slide.
constexpr std::size_t kMaxBeats = 200;
constexpr std::size_t kMaxDomainVariants = 16;
constexpr std::size_t kMaxBeatTextBytes = 16384;

class LessonParser {
 public:
  LessonParser(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& why) const {
    throw InputError(file_ + ": " + (path.empty() ? std::string() : path + ": ") + why);
  }

  static std::string kind(const json& j) {
    if (j.is_null()) return "null";
    if (j.is_boolean()) return "a boolean";
    if (j.is_number()) return "a number";
    if (j.is_string()) return "a string";
    if (j.is_array()) return "an array";
    return "an object";
  }

  void only_keys(const json& obj, const std::string& path, std::initializer_list<const char*> allowed) const {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      bool known = false;
      for (const char* a : allowed) known = known || it.key() == a;
      if (known) continue;
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      fail(path.empty() ? it.key() : path + "." + it.key(), "unknown key (expected one of: " + list + ")");
    }
  }

  const json& object(const json& j, const std::string& path) const {
    if (!j.is_object()) fail(path, "expected an object, got " + kind(j));
    return j;
  }

  std::string string(const json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, "expected a string, got " + kind(j));
    return j.get<std::string>();
  }

  bool boolean(const json& j, const std::string& path) const {
    if (!j.is_boolean()) fail(path, "expected true or false, got " + kind(j));
    return j.get<bool>();
  }

  std::uint64_t count(const json& j, const std::string& path) const {
    if (j.is_number_unsigned() || (j.is_number_integer() && j.get<long long>() >= 0))
      return j.get<std::uint64_t>();
    if (j.is_number_float()) {
      double d = j.get<double>();
      if (d >= 0 && d == std::floor(d) && d < 9e15) return std::uint64_t(d);
    }
    fail(path, "expected a whole number >= 0, got " + (j.is_number() ? j.dump() : kind(j)));
  }

  Role layer(const json& j, const std::string& path) const {
    std::string name = string(j, path);
    if (auto r = role_from_name(name)) return *r;
    std::string list;
    for (int k = 0; k < int(Role::Count); ++k) list += (k ? ", " : "") + std::string(role_name(Role(k)));
    fail(path, "unknown layer '" + name + "' (layers: " + list + ")");
  }

  LessonPosition position(const json& j, const std::string& path) const {
    object(j, path);
    only_keys(j, path, {"stage", "step", "end", "sub"});
    LessonPosition at;
    if (j.contains("stage")) {
      std::string name = string(j["stage"], path + ".stage");
      check_stage_name(name, file_ + ": " + path + ".stage");
      at.stage = name;
    }
    bool has_step = j.contains("step");
    if (has_step) at.step = count(j["step"], path + ".step");
    if (j.contains("end")) {
      at.end = boolean(j["end"], path + ".end");
      if (!at.end) fail(path + ".end", "write \"end\": true or leave it out");
    }
    if (has_step && at.end) fail(path, "give either \"step\" or \"end\", not both");
    if (!has_step && !at.end) fail(path, "give \"step\" (a number) or \"end\": true");
    if (j.contains("sub")) {  // K sub-steps into the step (STAGE:N.K)
      at.sub = count(j["sub"], path + ".sub");
      if (!has_step || at.step == 0 || at.sub == 0)
        fail(path + ".sub", "a sub-step (from 1) of a step (from 1): give \"step\" >= 1 and \"sub\" >= 1");
    }
    return at;
  }

  BBox view(const json& j, const std::string& path) const {
    if (!j.is_array() || j.size() != 4) fail(path, "expected [x0, y0, x1, y1] or \"all\"");
    double v[4];
    for (int k = 0; k < 4; ++k) {
      const json& c = j[size_t(k)];
      if (!c.is_number()) fail(path + "[" + std::to_string(k) + "]", "expected a number, got " + kind(c));
      v[k] = c.get<double>();
      if (!std::isfinite(v[k])) fail(path + "[" + std::to_string(k) + "]", "expected a finite number");
    }
    if (!(v[2] > v[0]) || !(v[3] > v[1])) fail(path, "expected x0 < x1 and y0 < y1");
    BBox b;
    b.add({v[0], v[1]});
    b.add({v[2], v[3]});
    return b;
  }

  // Applies {"PATH": value, ...} to doc as `--set PATH=value` would; returns the assignments.
  std::vector<std::string> overrides(const json& j, const std::string& path, json& doc,
                                     const std::string& domain_file) const {
    object(j, path);
    std::vector<std::string> out;
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string opath = path + "." + it.key();
      if (it->is_structured() || it->is_null()) fail(opath, "expected a number, string or boolean");
      std::string assignment = it.key() + "=" + it->dump();
      try {
        apply_override(doc, assignment, domain_file);
      } catch (const InputError& e) {
        fail(opath, e.what());
      }
      out.push_back(assignment);
    }
    return out;
  }

  LessonBeat beat(const json& j, const std::string& path) const {
    object(j, path);
    only_keys(j, path, {"title", "text", "at", "layers", "view", "labels", "density", "overrides", "figure", "exercise", "compare"});
    LessonBeat b;
    if (!j.contains("title")) fail(path, "missing \"title\"");
    b.title = string(j["title"], path + ".title");
    if (j.contains("text")) b.text = string(j["text"], path + ".text");
    if (b.text.size() > kMaxBeatTextBytes)
      fail(path + ".text", "longer than " + std::to_string(kMaxBeatTextBytes) + " bytes (" + std::to_string(b.text.size()) + ")");
    if (!j.contains("at")) fail(path, "missing \"at\" (the pipeline position of the beat)");
    b.at = position(j["at"], path + ".at");
    if (j.contains("layers")) {
      const std::string lp = path + ".layers";
      const json& l = object(j["layers"], lp);
      only_keys(l, lp, {"show", "hide"});
      if (l.contains("show")) {
        const json& show = l["show"];
        if (!show.is_array()) fail(lp + ".show", "expected an array of layer names, got " + kind(show));
        std::set<Role> shown;
        for (size_t k = 0; k < show.size(); ++k) shown.insert(layer(show[k], lp + ".show[" + std::to_string(k) + "]"));
        for (int r = 0; r < int(Role::Count); ++r)
          if (!shown.count(Role(r))) b.hidden.insert(Role(r));
      }
      if (l.contains("hide")) {
        const json& hide = l["hide"];
        if (!hide.is_array()) fail(lp + ".hide", "expected an array of layer names, got " + kind(hide));
        for (size_t k = 0; k < hide.size(); ++k) b.hidden.insert(layer(hide[k], lp + ".hide[" + std::to_string(k) + "]"));
      }
    }
    if (j.contains("view")) {
      if (j["view"].is_string() && j["view"].get<std::string>() == "all") b.view_all = true;
      else b.view = view(j["view"], path + ".view");
    }
    if (j.contains("labels")) b.labels = boolean(j["labels"], path + ".labels");
    if (j.contains("density")) b.density = boolean(j["density"], path + ".density");
    if (j.contains("figure")) {
      const std::string f = string(j["figure"], path + ".figure");
      const std::string name = f == "histogram" ? "min-angle" : f.rfind("histogram:", 0) == 0 ? f.substr(10) : "";
      if (f != "mesh") {
        b.histogram = find_quality_measure(name);
        if (!b.histogram)
          fail(path + ".figure", "expected \"mesh\", \"histogram\" or \"histogram:NAME\" with NAME one of " +
                                     quality_measure_names() + ", got '" + f + "'");
        b.labels = true;
      }
    }
    if (j.contains("exercise")) {
      const std::string e = string(j["exercise"], path + ".exercise");
      b.exercise = exercise_kind_from_name(e);
      if (!b.exercise) fail(path + ".exercise", "expected one of " + std::string(exercise_kind_names()) + ", got '" + e + "'");
      if (b.histogram) fail(path + ".exercise", "an exercise beat shows the mesh, not a chart (drop \"figure\")");
      if (b.at.end) fail(path + ".exercise", "an exercise asks about the next step: give the beat a \"step\", not \"end\"");
    }
    if (j.contains("compare")) {
      const json& c = j["compare"];
      const std::string cp = path + ".compare";
      if (!c.is_array() || c.empty()) fail(cp, "expected a non-empty array of \"PATH=VALUE\" overrides");
      if (b.histogram) fail(cp, "a compare beat draws the meshes (and their histograms at the end): drop \"figure\"");
      for (size_t k = 0; k < c.size(); ++k) {
        const std::string ep = cp + "[" + std::to_string(k) + "]";
        try {
          b.compare.push_back(parse_compare_override(string(c[k], ep), "compare"));
        } catch (const InputError& e) {
          fail(ep, e.what());
        }
      }
      if (b.exercise) fail(cp, "an exercise beat asks about one pipeline's next step: drop \"compare\" or \"exercise\"");
    }
    return b;
  }

 private:
  std::string file_;
};

}  // namespace

Lesson parse_lesson(const json& doc, const std::string& file_name, const std::string& base_dir) {
  LessonParser p(file_name);
  p.object(doc, "");
  p.only_keys(doc, "", {"title", "domain", "overrides", "beats"});
  Lesson lesson;
  lesson.file = file_name;
  if (!doc.contains("title")) p.fail("", "missing \"title\"");
  lesson.title = p.string(doc["title"], "title");

  if (!doc.contains("domain")) p.fail("", "missing \"domain\" (the domain file, relative to the lesson)");
  std::string domain = p.string(doc["domain"], "domain");
  std::filesystem::path dpath(domain);
  if (dpath.is_relative()) dpath = std::filesystem::path(base_dir) / dpath;
  lesson.domain_file = dpath.lexically_normal().string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(lesson.domain_file, ec))
    p.fail("domain", "no such domain file '" + lesson.domain_file + "'");

  json domain_doc = read_json_file(lesson.domain_file);
  std::string domain_base = dpath.parent_path().string();
  if (domain_base.empty()) domain_base = ".";
  if (doc.contains("overrides"))
    lesson.overrides = p.overrides(doc["overrides"], "overrides", domain_doc, lesson.domain_file);
  lesson.domain = std::make_shared<Domain>(parse_domain(domain_doc, lesson.domain_file, domain_base));

  if (!doc.contains("beats")) p.fail("", "missing \"beats\"");
  const json& beats = doc["beats"];
  if (!beats.is_array() || beats.empty()) p.fail("beats", "expected a non-empty array of beats");
  if (beats.size() > kMaxBeats)
    p.fail("beats", std::to_string(beats.size()) + " beats; a lesson has at most " + std::to_string(kMaxBeats));
  std::vector<std::pair<std::vector<std::string>, std::shared_ptr<const Domain>>> variants;
  for (size_t k = 0; k < beats.size(); ++k) {
    const std::string path = "beats[" + std::to_string(k) + "]";
    LessonBeat beat = p.beat(beats[k], path);
    beat.domain = lesson.domain;
    if (beats[k].contains("overrides")) {
      json variant_doc = domain_doc;
      beat.overrides = p.overrides(beats[k]["overrides"], path + ".overrides", variant_doc, lesson.domain_file);
      auto same = std::find_if(variants.begin(), variants.end(), [&](const auto& v) { return v.first == beat.overrides; });
      if (same != variants.end()) {
        beat.domain = same->second;
      } else {
        if (variants.size() == kMaxDomainVariants)
          p.fail(path + ".overrides", "more than " + std::to_string(kMaxDomainVariants) +
                                          " different sets of beat overrides (each is a pipeline of its own)");
        beat.domain = std::make_shared<Domain>(parse_domain(variant_doc, lesson.domain_file, domain_base));
        variants.emplace_back(beat.overrides, beat.domain);
      }
    }
    if (!beat.compare.empty()) {
      json compare_doc = domain_doc;
      for (const std::string& o : beat.overrides) apply_override(compare_doc, o, lesson.domain_file);
      PipelineOptions defaults;
      beat.compare_label_a = compare_label_a(compare_doc, defaults, beat.compare);
      beat.compare_label_b = compare_label_b(beat.compare);
      const std::vector<std::string> sets = compare_domain_sets(beat.compare);
      if (sets.empty()) {
        beat.compare_domain = beat.domain;
      } else {
        if (variants.size() == kMaxDomainVariants)
          p.fail(path + ".compare", "more than " + std::to_string(kMaxDomainVariants) +
                                        " different sets of beat overrides (each is a pipeline of its own)");
        for (size_t i = 0; i < sets.size(); ++i) {
          try {
            apply_override(compare_doc, sets[i], lesson.domain_file);
          } catch (const InputError& e) {
            p.fail(path + ".compare", e.what());
          }
        }
        beat.compare_domain = std::make_shared<Domain>(parse_domain(compare_doc, lesson.domain_file, domain_base));
        variants.emplace_back(std::vector<std::string>{"<compare>"}, beat.compare_domain);  // counted, never shared
      }
    }
    lesson.beats.push_back(std::move(beat));
  }
  return lesson;
}

Lesson read_lesson_file(const std::string& path) {
  json doc = read_json_file(path);
  std::string base = std::filesystem::path(path).parent_path().string();
  return parse_lesson(doc, path, base.empty() ? "." : base);
}

std::vector<std::uint64_t> resolve_beat_steps(const Lesson& lesson) {
  PipelineOptions options;
  options.narrate = false;
  std::vector<std::uint64_t> steps(lesson.beats.size());
  std::vector<bool> done(lesson.beats.size(), false);
  for (std::size_t first = 0; first < lesson.beats.size(); ++first) {
    if (done[first]) continue;
    const auto& domain = lesson.beats[first].domain;
    Pipeline p(domain, options);
    p.run_to_end();
    for (std::size_t k = first; k < lesson.beats.size(); ++k) {
      if (lesson.beats[k].domain != domain) continue;
      steps[k] = resolve_position(lesson.beats[k].at, p.stages(), p.step_count(), p.failed(),
                                  lesson.file + ": beats[" + std::to_string(k) + "].at");
      done[k] = true;
    }
  }
  return steps;
}

namespace {

// The chart's box at one world unit a pixel (histogram_figure.hpp: the image less 5 % a side).
BBox chart_view(int width, int height) {
  BBox b;
  b.add({0.05 * width, 0.05 * height});
  b.add({0.95 * width, 0.95 * height});
  return b;
}

}  // namespace

std::optional<BBox> beat_view(const LessonBeat& beat, const Scene& scene, int width, int height) {
  if (beat.histogram || !beat.compare.empty()) return chart_view(width, height);
  if (beat.view) return beat.view;
  if (beat.view_all || beat.at.end) return std::nullopt;
  return follow_view(scene.focus, scene.bounds());
}

Scene beat_scene(const Pipeline& pipeline, const LessonBeat& beat, int width, int height) {
  Pipeline::DrawOptions options;
  options.labels = beat.labels;
  options.stage_start = is_stage_start(beat.at);
  if (beat.histogram) {
    // The mesh as the viewer's Quality panel and `render --histogram` see it.
    const QualityMeasureInfo& m = *beat.histogram;
    const HybridMesh mesh = assemble_mesh(pipeline.state());
    const Histogram h = make_histogram(quality_values(mesh, m.measure), m.lo, m.hi, m.bins);
    HistogramFigure f = histogram_figure(m, h, std::string(m.title) + ": " + pipeline.state().domain->name,
                                         pipeline.caption(options), width, height);
    return filter_scene(f.scene, beat.hidden);
  }
  Scene scene = pipeline.draw(options);
  if (beat.density) scene.fields.push_back(density_field(*pipeline.state().domain));
  return filter_scene(scene, beat.hidden);
}

ExerciseBeatFigures exercise_beat_figures(Pipeline& pipeline, const Lesson& lesson, std::size_t k, int width, int height) {
  const LessonBeat& beat = lesson.beats[k];
  const std::string where = lesson.file + ": beats[" + std::to_string(k) + "].exercise";
  if (!beat.exercise) throw InputError(where + ": the beat is not an exercise");
  const ExerciseKind kind = *beat.exercise;
  std::optional<ExerciseTruth> truth = next_step_truth(pipeline, kind);
  if (!truth) {
    const char* what = kind == ExerciseKind::NextPoint ? "accepts no point"
                       : kind == ExerciseKind::Cavity  ? "inserts no point"
                                                       : "flips no edge";
    std::string why = where + ": the step after this position (step " + std::to_string(pipeline.step_count() + 1) + ") " + what;
    if (std::optional<std::uint64_t> next = find_next_question(pipeline, kind))
      why += "; the next one that does is step " + std::to_string(*next + 1) + " (the position " +
             std::to_string(*next - pipeline.step_count()) + (*next - pipeline.step_count() == 1 ? " step" : " steps") + " later)";
    throw InputError(why);
  }
  ExerciseBeatFigures f;
  f.truth = *truth;
  f.question = exercise_question_scene(beat_scene(pipeline, beat, width, height), f.truth, nullptr);
  pipeline.step();
  f.answer = exercise_answer_scene(beat_scene(pipeline, beat, width, height), f.truth, nullptr, nullptr);
  f.answer.focus = f.question.focus;
  pipeline.seek(f.truth.question_step);
  return f;
}

PipelineOptions beat_compare_options(const LessonBeat& beat, const PipelineOptions& a) {
  return compare_options(a, beat.compare);
}

Scene beat_compare_scene(const Pipeline& a, const Pipeline& b, const LessonBeat& beat, int width, int height) {
  Pipeline::DrawOptions options;
  options.labels = beat.labels;
  options.stage_start = is_stage_start(beat.at);
  CompareFigureInput in;
  in.a = {filter_scene(a.draw(options), beat.hidden), beat.compare_label_a, a.caption(options), std::nullopt};
  in.b = {filter_scene(b.draw(options), beat.hidden), beat.compare_label_b, b.caption(options), std::nullopt};
  in.view = beat.view;
  if (!beat.at.stage && beat.at.end && a.finished() && b.finished() && !a.failed() && !b.failed()) {
    in.measure = find_quality_measure("min-angle");
    const Pipeline* ps[2] = {&a, &b};
    for (int k = 0; k < 2; ++k) {
      const HybridMesh mesh = assemble_mesh(ps[k]->state());
      (k ? in.b : in.a).histogram =
          make_histogram(quality_values(mesh, in.measure->measure), in.measure->lo, in.measure->hi, in.measure->bins);
    }
  }
  in.title = a.state().domain->name + ": A vs B";
  return compare_figure(std::move(in), width, height).scene;
}

}  // namespace hymesh
