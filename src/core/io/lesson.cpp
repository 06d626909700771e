// Lesson files: parsing with errors that name the file and the JSON path, resolution of each
// beat's position against a finished pipeline, and the layer filter (see lesson.hpp and
// lessons/README.md). No paper equation: this is the teaching layer over the pipeline.
#include "io/lesson.hpp"
#include "io/domain_json.hpp"
#include "io/input_error.hpp"
#include <algorithm>
#include <cmath>
#include <filesystem>

namespace hymesh {

using nlohmann::json;

namespace {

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
    only_keys(j, path, {"stage", "step", "end"});
    LessonPosition at;
    if (j.contains("stage")) {
      std::string name = string(j["stage"], path + ".stage");
      const auto& names = Pipeline::stage_names();
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
        fail(path + ".stage", "unknown stage '" + name + "' (stages: " + list + ")");
      }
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
    return at;
  }

  BBox view(const json& j, const std::string& path) const {
    if (!j.is_array() || j.size() != 4) fail(path, "expected [x0, y0, x1, y1]");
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
    only_keys(j, path, {"title", "text", "at", "layers", "view", "labels", "overrides"});
    LessonBeat b;
    if (!j.contains("title")) fail(path, "missing \"title\"");
    b.title = string(j["title"], path + ".title");
    if (j.contains("text")) b.text = string(j["text"], path + ".text");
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
    if (j.contains("view")) b.view = view(j["view"], path + ".view");
    if (j.contains("labels")) b.labels = boolean(j["labels"], path + ".labels");
    return b;
  }

 private:
  std::string file_;
};

}  // namespace

std::optional<Role> role_from_name(const std::string& name) {
  for (int k = 0; k < int(Role::Count); ++k)
    if (name == role_name(Role(k))) return Role(k);
  return std::nullopt;
}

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
        beat.domain = std::make_shared<Domain>(parse_domain(variant_doc, lesson.domain_file, domain_base));
        variants.emplace_back(beat.overrides, beat.domain);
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

std::uint64_t resolve_position(const LessonPosition& at, const std::vector<StageInfo>& stages,
                               std::uint64_t total_steps, bool failed, const std::string& where) {
  const std::string stopped =
      failed ? " (the pipeline stopped with an error at step " + std::to_string(total_steps) + ")" : "";
  if (!at.stage) {
    if (at.end) {
      if (failed) throw InputError(where + ".end: the pipeline does not reach its end" + stopped);
      return total_steps;
    }
    if (at.step > total_steps)
      throw InputError(where + ".step: step " + std::to_string(at.step) + " is beyond the end of the pipeline (" +
                       std::to_string(total_steps) + " steps)" + stopped);
    return at.step;
  }
  auto it = std::find_if(stages.begin(), stages.end(), [&](const StageInfo& s) { return s.name == *at.stage; });
  if (it == stages.end()) throw InputError(where + ".stage: unknown stage '" + *at.stage + "'");
  if (!it->started) throw InputError(where + ".stage: the pipeline never reaches stage '" + *at.stage + "'" + stopped);
  if (at.end) {
    if (!it->finished) throw InputError(where + ".end: stage '" + *at.stage + "' never finishes" + stopped);
    return it->first_step + it->steps;
  }
  if (at.step > it->steps)
    throw InputError(where + ".step: step " + std::to_string(at.step) + " is beyond the end of stage '" + *at.stage +
                     "' (" + std::to_string(it->steps) + " steps)" + stopped);
  return it->first_step + at.step;
}

LessonPosition parse_position(const std::string& text, const std::string& what) {
  auto whole_number = [&](const std::string& s) -> std::optional<std::uint64_t> {
    if (s.empty() || s.size() > 18 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return std::nullopt;
    return std::stoull(s);
  };
  LessonPosition at;
  if (text == "end") {
    at.end = true;
    return at;
  }
  if (auto n = whole_number(text)) {
    at.step = *n;
    return at;
  }
  auto colon = text.find(':');
  std::string stage = text.substr(0, colon);
  const auto& names = Pipeline::stage_names();
  if (std::find(names.begin(), names.end(), stage) == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw InputError(what + ": unknown stage '" + stage + "' (stages: " + list + ")");
  }
  at.stage = stage;
  if (colon == std::string::npos) return at;
  std::string rest = text.substr(colon + 1);
  if (rest == "end") at.end = true;
  else if (auto n = whole_number(rest)) at.step = *n;
  else throw InputError(what + ": expected STAGE:N or STAGE:end, got '" + text + "'");
  return at;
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

Scene filter_scene(const Scene& scene, const std::set<Role>& hidden) {
  Scene out;
  out.title = scene.title;
  auto keep = [&](const auto& from, auto& to) {
    for (const auto& item : from)
      if (!hidden.count(item.role)) to.push_back(item);
  };
  keep(scene.triangles, out.triangles);
  keep(scene.quads, out.quads);
  keep(scene.circles, out.circles);
  keep(scene.segments, out.segments);
  keep(scene.arrows, out.arrows);
  keep(scene.points, out.points);
  keep(scene.labels, out.labels);
  return out;
}

Scene beat_scene(const Pipeline& pipeline, const LessonBeat& beat) {
  Pipeline::DrawOptions options;
  options.labels = beat.labels;
  return filter_scene(pipeline.draw(options), beat.hidden);
}

namespace {

bool is_blank(const std::string& line) {
  return std::all_of(line.begin(), line.end(), [](char c) { return c == ' ' || c == '\t' || c == '\r'; });
}

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

bool is_list_paragraph(const std::string& paragraph) {
  size_t start = 0;
  while (start <= paragraph.size()) {
    size_t end = paragraph.find('\n', start);
    std::string line = paragraph.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (line.rfind("- ", 0) != 0) return false;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return true;
}

void append_escaped(std::string& out, char c) {
  switch (c) {
    case '&': out += "&amp;"; break;
    case '<': out += "&lt;"; break;
    case '>': out += "&gt;"; break;
    case '"': out += "&quot;"; break;
    default: out += c;
  }
}

// A run of n stars opens emphasis when followed by a non-space and closed later by the same run
// preceded by a non-space; otherwise the stars are literal (so "a * b" stays as written).
size_t closing_stars(const std::string& s, size_t open, size_t n) {
  if (open + n >= s.size() || s[open + n] == ' ') return std::string::npos;
  for (size_t k = open + n + 1; k + n <= s.size(); ++k) {
    if (s.compare(k, n, std::string(n, '*')) != 0 || s[k - 1] == ' ') continue;
    if (n == 1 && k + 1 < s.size() && s[k + 1] == '*') { ++k; continue; }
    return k;
  }
  return std::string::npos;
}

std::string inline_html(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    char c = s[i];
    if (c == '`') {
      size_t close = s.find('`', i + 1);
      if (close != std::string::npos) {
        out += "<code>";
        for (size_t k = i + 1; k < close; ++k) append_escaped(out, s[k]);
        out += "</code>";
        i = close;
        continue;
      }
    }
    if (c == '*') {
      size_t n = (i + 1 < s.size() && s[i + 1] == '*') ? 2 : 1;
      size_t close = closing_stars(s, i, n);
      if (close != std::string::npos) {
        const char* tag = n == 2 ? "strong" : "em";
        out += std::string("<") + tag + ">" + inline_html(s.substr(i + n, close - i - n)) + "</" + tag + ">";
        i = close + n - 1;
        continue;
      }
    }
    append_escaped(out, c);
  }
  return out;
}

}  // namespace

std::vector<std::string> markdown_lite_paragraphs(const std::string& text) {
  std::vector<std::string> out;
  std::vector<std::string> lines;
  auto flush = [&] {
    if (lines.empty()) return;
    bool list = std::all_of(lines.begin(), lines.end(), [](const std::string& l) { return l.rfind("- ", 0) == 0; });
    std::string p;
    for (const std::string& l : lines) p += (p.empty() ? "" : (list ? "\n" : " ")) + l;
    out.push_back(p);
    lines.clear();
  };
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    std::string line = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (is_blank(line)) flush();
    else lines.push_back(trim(line));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  flush();
  return out;
}

std::string markdown_lite_to_html(const std::string& text) {
  std::string html;
  for (const std::string& p : markdown_lite_paragraphs(text)) {
    if (is_list_paragraph(p)) {
      html += "<ul>\n";
      size_t start = 0;
      while (start < p.size()) {
        size_t end = p.find('\n', start);
        std::string item = p.substr(start + 2, end == std::string::npos ? std::string::npos : end - start - 2);
        html += "<li>" + inline_html(item) + "</li>\n";
        if (end == std::string::npos) break;
        start = end + 1;
      }
      html += "</ul>\n";
    } else {
      html += "<p>" + inline_html(p) + "</p>\n";
    }
  }
  return html;
}

}  // namespace hymesh
