// Presentation mode's caption (Tab): along the bottom of the view, which is then the whole
// window, the step's caption (Pipeline::caption: the stage whose work is drawn) in large type,
// then in a lesson the beat's title, else the narration of the step, wrapped at the view's width
// instead of cut, subscripts and superscripts drawn as such (math_text_view.cpp). No paper
// equation.
#include "viewer/panels/panels.hpp"
#include "viewer/ui_fonts.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>

namespace hymesh::viewer {

void draw_presentation_caption(ViewerApp& app) {
  Session& s = app.session();
  const UiState& ui = app.ui();
  ImFont* large = ui_fonts().large != ui_fonts().body ? ui_fonts().large : nullptr;
  const float margin = 16.0f * ui.scale;
  const float w = ui.view.w - 2 * margin;
  ImGui::SetNextWindowPos(ImVec2(ui.view.x + margin, ui.view.y + ui.view.h - margin), 0, ImVec2(0, 1));
  ImGui::SetNextWindowSizeConstraints(ImVec2(w, 0), ImVec2(w, ui.view.h - 2 * margin));
  ImGui::SetNextWindowBgAlpha(0.75f);
  ImGui::Begin("Caption", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings |
                                       ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  if (large) ImGui::PushFont(large);
  else ImGui::SetWindowFontScale(2.0f);
  math_text(s.loaded() ? s.pipeline()->caption() : "no domain loaded");
  if (s.in_lesson()) {
    const Lesson& l = *s.lesson();
    const ImVec4 accent(0.35f, 0.71f, 0.91f, 1);
    math_text(std::to_string(s.beat() + 1) + "/" + std::to_string(l.beats.size()) + "  " + l.beats[size_t(s.beat())].title, false,
              &accent);
  }
  if (large) ImGui::PopFont();
  else ImGui::SetWindowFontScale(1.0f);
  if (const std::string sub = s.sub_step_text(); !sub.empty()) math_text(sub);
  else if (s.loaded() && !s.narration().empty() && s.narration().front().step == s.step()) math_text(s.narration().front().text);
  ImGui::TextDisabled("Tab: panels   F1: keys");
  ImGui::End();
}

}  // namespace hymesh::viewer
