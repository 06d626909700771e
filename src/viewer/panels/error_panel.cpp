// The Error panel over the view: a bad file, lesson or parameter value (the last good state
// stays shown, with a hint on what to do and a Dismiss button), or a stage that stopped.
// No paper equation.
#include "viewer/panels/panels.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>

namespace hymesh::viewer {

void draw_error_panel(ViewerApp& app) {
  Session& s = app.session();
  const UiState& ui = app.ui();
  std::string message = s.error();
  if (message.empty() && !s.stage_error().empty()) message = "stage stopped: " + s.stage_error();
  if (message.empty()) return;
  const float margin = 12.0f * ui.scale;
  ImGui::SetNextWindowPos(ImVec2(ui.view.x + margin, ui.view.y + margin + 2.0f * ImGui::GetTextLineHeight()));
  ImGui::SetNextWindowSize(ImVec2(ui.view.w - 2 * margin, 0));
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.35f, 0.08f, 0.08f, 0.95f));
  ImGui::PushStyleColor(ImGuiCol_Border, ImVec4(0.9f, 0.3f, 0.3f, 1));
  ImGui::Begin("Error", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::PushTextWrapPos(0);
  ImGui::TextUnformatted(message.c_str());
  ImGui::PopTextWrapPos();
  if (!s.error().empty()) {
    ImGui::TextDisabled(s.error_is_parameter() ? "The last good state is still shown; change the value or reset the parameters."
                        : s.loaded()           ? "The last good state is still shown; fix the file (it is reloaded on save) or open another."
                                               : "Nothing loaded yet; fix the file (it is reloaded on save) or open another.");
    if (ImGui::Button("Dismiss (Esc)")) s.dismiss_error();
  }
  ImGui::End();
  ImGui::PopStyleColor(2);
}

}  // namespace hymesh::viewer
