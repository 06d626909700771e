// The Lesson panel: the lesson's title, the beat's title and text (Markdown-lite paragraphs with
// their subscripts and superscripts, panels/math_text_view.cpp; emphasis and code marks dropped),
// Previous / Next, and Back to the beat once the pipeline has moved away from it. No paper
// equation.
#include "viewer/panels/panels.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>

namespace hymesh::viewer {

void draw_lesson_panel(ViewerApp& app) {
  Session& s = app.session();
  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (!ImGui::CollapsingHeader("Lesson")) return;
  const Lesson& lesson = *s.lesson();
  const int beat = s.beat();
  const LessonBeat& b = lesson.beats[size_t(beat)];
  const ImVec4 disabled = ImGui::GetStyle().Colors[ImGuiCol_TextDisabled], accent(0.35f, 0.71f, 0.91f, 1);
  math_text(lesson.title, false, &disabled);
  math_text(std::to_string(beat + 1) + "/" + std::to_string(lesson.beats.size()) + "  " + b.title, false, &accent);
  // Markdown-lite paragraphs; the emphasis marks are dropped (one font), code spans shown as
  // written without their backquotes.
  for (const std::string& para : markdown_lite_paragraphs(b.text)) {
    std::string plain;
    for (char c : para)
      if (c != '*') plain += c;
    math_text(plain, true);
  }
  // An exercise beat: its question and Reveal here, beside the text (the Exercise panel below
  // has the rest).
  if (const Session::Exercise* e = s.exercise(); e && e->beat == beat + 1) {
    ImGui::PushStyleColor(ImGuiCol_Text, accent);
    if (s.exercise_asking()) ImGui::TextWrapped("%s", exercise_prompt(e->truth.kind));
    else if (e->revealed) ImGui::TextWrapped("score %.2f: %s", e->result.score, e->result.details.c_str());
    ImGui::PopStyleColor();
    if (s.exercise_asking() && ImGui::Button("Reveal the answer")) s.reveal_exercise();
  }
  ImGui::BeginDisabled(beat == 0);
  if (ImGui::Button("< Previous (PgUp)")) s.previous_beat();
  ImGui::EndDisabled();
  same_line_if_fits(button_width("Next (PgDn) >"));
  ImGui::BeginDisabled(beat + 1 >= int(lesson.beats.size()));
  if (ImGui::Button("Next (PgDn) >")) s.next_beat();
  ImGui::EndDisabled();
  const std::uint64_t at = s.beat_step();
  if (s.loaded() && s.step() != at) {
    if (ImGui::Button(("Back to the beat (step " + std::to_string(at) + ")").c_str())) s.go_to_beat(s.beat());
  } else {
    ImGui::TextDisabled("at the beat's step %llu", static_cast<unsigned long long>(at));
  }
}

}  // namespace hymesh::viewer
