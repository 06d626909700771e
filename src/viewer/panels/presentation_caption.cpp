// Presentation mode's caption (Tab): along the bottom of the view, which is then the whole
// window, the step's caption (Pipeline::caption: the stage whose work is drawn) in large type,
// then in a lesson the beat's title, else the narration of the step, wrapped at the view's width
// instead of cut. No paper equation.
#include "viewer/panels/panels.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>

namespace hymesh::viewer {

void draw_presentation_caption(ViewerApp& app) {
  Session& s = app.session();
  const UiState& ui = app.ui();
  ImGuiIO& io = ImGui::GetIO();
  ImFont* large = io.Fonts->Fonts.Size > 1 ? io.Fonts->Fonts[1] : nullptr;
  const float margin = 16.0f * ui.scale;
  const float w = ui.view.w - 2 * margin;
  ImGui::SetNextWindowPos(ImVec2(ui.view.x + margin, ui.view.y + ui.view.h - margin), 0, ImVec2(0, 1));
  ImGui::SetNextWindowSizeConstraints(ImVec2(w, 0), ImVec2(w, ui.view.h - 2 * margin));
  ImGui::SetNextWindowBgAlpha(0.75f);
  ImGui::Begin("Caption", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings |
                                       ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  ImGui::PushTextWrapPos(0);
  if (large) ImGui::PushFont(large);
  else ImGui::SetWindowFontScale(2.0f);
  ImGui::TextUnformatted(s.loaded() ? s.pipeline()->caption().c_str() : "no domain loaded");
  if (s.in_lesson()) {
    const Lesson& l = *s.lesson();
    ImGui::TextColored(ImVec4(0.35f, 0.71f, 0.91f, 1), "%d/%zu  %s", s.beat() + 1, l.beats.size(), l.beats[size_t(s.beat())].title.c_str());
  }
  if (large) ImGui::PopFont();
  else ImGui::SetWindowFontScale(1.0f);
  if (s.loaded() && !s.narration().empty() && s.narration().front().step == s.step())
    ImGui::TextUnformatted(s.narration().front().text.c_str());
  ImGui::TextDisabled("Tab: panels   F1: keys");
  ImGui::PopTextWrapPos();
  ImGui::End();
}

}  // namespace hymesh::viewer
