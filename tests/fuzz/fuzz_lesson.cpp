// libFuzzer target: the lesson reader (io/lesson.hpp) on arbitrary text, read from a real file
// (so the depth limit and the file checks of read_json_file are on the path) beside a small
// domain file "d.json" of its own. Every lesson must be read or refused with a one-line
// InputError; a lesson that is read is then taken as far as `hymesh lesson` takes it: its
// domains within an element budget (2000 here, so a run stays small), every beat resolved
// against the finished pipeline, its Scene drawn, and its title and text turned into HTML that
// must be well-formed (xml_check.hpp) whatever the text holds. Any other exception, a crash, a
// leak, a hang or undefined behaviour is a finding.
#include "fixture_domain.hpp"
#include "xml_check.hpp"
#include "io/input_error.hpp"
#include "io/lesson.hpp"
#include "io/markdown_lite.hpp"
#include "io/names.hpp"
#include "sizing/element_estimate.hpp"
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <set>
#include <string>
#include <unistd.h>

namespace {

bool one_line(const std::exception& e) { return std::string(e.what()).find('\n') == std::string::npos; }

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  char dir[] = "/tmp/hymesh-fuzz-lesson-XXXXXX";
  if (!::mkdtemp(dir) || ::chdir(dir) != 0) std::abort();
  std::ofstream("d.json", std::ios::binary) << hymesh::fuzz::kFixtureDomain;
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hymesh;
  std::ofstream("l.json", std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  Lesson lesson;
  std::vector<std::uint64_t> steps;
  try {
    lesson = read_lesson_file("l.json");
    std::set<const Domain*> checked;
    for (const LessonBeat& beat : lesson.beats)
      if (checked.insert(beat.domain.get()).second) enforce_element_budget(*beat.domain, 2000);
    steps = resolve_beat_steps(lesson);
  } catch (const InputError& e) {
    if (!one_line(e)) std::abort();
    return 0;
  }
  std::string html = "<div><h1>" + xml_escaped(lesson.title) + "</h1>";
  PipelineOptions options;
  options.narrate = true;
  for (std::size_t k = 0; k < lesson.beats.size(); ++k) {
    const LessonBeat& beat = lesson.beats[k];
    Pipeline p(beat.domain, options);
    p.seek(steps[k]);
    if (p.step_count() != steps[k]) std::abort();
    (void)beat_scene(p, beat);
    html += "<h2>" + xml_escaped(beat.title) + "</h2>" + markdown_lite_to_html(beat.text);
  }
  html += "</div>";
  if (!fuzz::well_formed_xml(html)) std::abort();
  return 0;
}
