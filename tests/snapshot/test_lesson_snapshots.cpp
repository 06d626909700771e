// Lessons' beats as snapshots (text and pixels): every beat of lesson 6, the advancing front, and the
// H-mapping beats of lesson 4 with their unit-square inset. A change to a
// stage's drawing or to the lesson's positions, layers or camera boxes fails here.
#include "io/lesson.hpp"
#include "scene/figure_geometry.hpp"
#include "scene/figure_layout.hpp"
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

TEST_CASE("lesson 4 (the H mapping): the unit square in its corner panel, its caption inside the image", "[snapshot][lesson]") {
  Lesson lesson = read_lesson_file(std::string(HYMESH_SOURCE_DIR) + "/lessons/04-the-h-mapping.json");
  std::vector<std::uint64_t> steps = resolve_beat_steps(lesson);
  const int w = 640, h = 480;
  for (size_t k : {size_t(1), size_t(2)}) {  // beats 2 and 3: a third and more of the ring mapped
    const LessonBeat& beat = lesson.beats[k];
    INFO(beat.title);
    Pipeline p(beat.domain);
    p.seek(steps[k]);
    const Scene scene = beat_scene(p, beat);
    REQUIRE(scene.insets.size() == 1);
    snapshot::check_snapshot("lesson04-beat" + std::to_string(k + 1), scene, w, h, light_palette(),
                             beat_view(beat, scene));
    // Every text of the panel (the caption's lines and the axis names) lies inside the image,
    // and is drawn: its box has ink in the rendered pixels.
    const Palette palette = light_palette();
    const figure::InsetFrame frame = figure::inset_frame(scene.insets[0], {0, 0, double(w), double(h)}, w, h,
                                                         figure::text_height(palette.style(Role::Label), figure::image_scale(w, h)));
    const std::vector<std::uint8_t> rgba = snapshot::render_figure(scene, w, h, palette, beat_view(beat, scene));
    auto dark = [&](int x, int y) { return rgba[(size_t(y) * size_t(w) + size_t(x)) * 4] < 100; };
    REQUIRE(frame.texts.size() >= 3);
    for (const figure::PlacedText& t : frame.texts) {
      INFO(t.text);
      REQUIRE(figure::PixelBox{0, 0, double(w), double(h)}.contains(t.box()));
      int ink = 0;
      for (int y = int(t.y); y < int(t.y + t.height); ++y)
        for (int x = int(t.x); x < int(t.x + t.width); ++x) ink += dark(x, y);
      CHECK(ink > 0);
    }
    // The panel is framed: the middle of its left edge is ink.
    CHECK(dark(int(frame.panel.x0), int(0.5 * (frame.panel.y0 + frame.panel.y1))));
  }
}
