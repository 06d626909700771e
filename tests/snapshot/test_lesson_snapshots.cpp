// One lesson's beats as snapshots (text and pixels): lesson 6, the advancing front. A change to a
// stage's drawing or to the lesson's positions, layers or camera boxes fails here.
#include "io/lesson.hpp"
#include "snapshot_check.hpp"
#include "stages/pipeline.hpp"
#include <catch2/catch.hpp>

using namespace hymesh;

TEST_CASE("every beat of lesson 6 (advancing front) as a snapshot", "[snapshot][lesson]") {
  Lesson lesson = read_lesson_file(std::string(HYMESH_SOURCE_DIR) + "/lessons/06-advancing-front.json");
  std::vector<std::uint64_t> steps = resolve_beat_steps(lesson);
  REQUIRE(steps.size() == lesson.beats.size());
  for (size_t k = 0; k < lesson.beats.size(); ++k) {
    const LessonBeat& beat = lesson.beats[k];
    INFO(beat.title);
    Pipeline p(beat.domain);
    p.seek(steps[k]);
    REQUIRE(p.step_count() == steps[k]);
    const Scene scene = beat_scene(p, beat);
    snapshot::check_snapshot("lesson06-beat" + std::to_string(k + 1), scene, 480, 360, light_palette(),
                             beat_view(beat, scene));
  }
}
