// The Exercise panel ("predict the next step", stages/exercise.hpp): buttons that ask the next
// front point, the next cavity or the next flip; while asking, the question and the guess so far
// (the clicks in the view make it) and Reveal; after the reveal, the score; the session's scores
// and their CSV export (STEM-scores.csv, STEM from the Export panel). No paper equation.
#include "viewer/panels/panels.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>

#include <cstdio>
#include <filesystem>

namespace hymesh::viewer {

void draw_exercise_panel(ViewerApp& app) {
  Session& s = app.session();
  const Session::Exercise* e = s.exercise();
  ImGui::SetNextItemOpen(e != nullptr, e ? ImGuiCond_Always : ImGuiCond_Once);
  if (!ImGui::CollapsingHeader("Predict the next step")) return;
  if (e && s.exercise_asking()) {
    ImGui::TextWrapped("%s", exercise_prompt(e->truth.kind));
    const ExerciseGuess& g = e->guess;
    if (g.point) ImGui::Text("your guess: (%.4g, %.4g)", g.point->x, g.point->y);
    else if (!g.triangles.empty()) ImGui::Text("your guess: %zu triangle%s", g.triangles.size(), g.triangles.size() == 1 ? "" : "s");
    else if (g.edge) ImGui::Text("your guess: edge %d-%d", g.edge->v[0], g.edge->v[1]);
    else ImGui::TextDisabled("no guess yet: click in the view");
    if (ImGui::Button("Reveal the answer")) s.reveal_exercise();
  } else if (e && e->revealed) {
    ImGui::Text("score %.2f (%s)", e->result.score, exercise_kind_name(e->truth.kind));
    ImGui::TextWrapped("%s", e->result.details.c_str());
    ImGui::TextWrapped("%s", describe_truth(e->truth).c_str());
  }
  ImGui::TextDisabled("ask:");
  for (ExerciseKind k : {ExerciseKind::NextPoint, ExerciseKind::Cavity, ExerciseKind::Flip}) {
    same_line_if_fits(button_width(exercise_kind_name(k)));
    if (ImGui::Button(exercise_kind_name(k))) s.start_exercise(k);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", exercise_prompt(k));
  }
  const std::size_t n = s.exercise_scores().size();
  double total = 0;
  for (const ExerciseRecord& r : s.exercise_scores()) total += r.score;
  if (n) ImGui::Text("%zu scored, mean %.2f", n, total / double(n));
  else ImGui::TextDisabled("no scores yet");
  const std::string stem = std::filesystem::path(app.ui().export_field[0] ? app.ui().export_field : "hymesh-view")
                               .replace_extension()
                               .string();
  same_line_if_fits(button_width("Scores CSV"));
  if (ImGui::Button("Scores CSV")) s.export_scores(stem + "-scores.csv");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("writes %s-scores.csv: lesson, beat, kind, step, score, details", stem.c_str());
}

}  // namespace hymesh::viewer
