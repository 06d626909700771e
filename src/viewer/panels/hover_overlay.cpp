// The hover readout in the view's bottom-right corner: the cursor's world coordinates, the
// element under it and the nearest drawn point. No paper equation.
#include "viewer/panels/panels.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>

namespace hymesh::viewer {

void draw_hover_overlay(ViewerApp& app) {
  const UiState& ui = app.ui();
  if (!ui.hover_world && ui.hover_item.empty() && ui.hover_element.empty()) return;
  const float pad = 8.0f * ui.scale;
  ImGui::SetNextWindowPos(ImVec2(ui.view.x + ui.view.w - pad, ui.view.y + ui.view.h - pad), 0, ImVec2(1, 1));
  ImGui::SetNextWindowBgAlpha(0.7f);
  ImGui::Begin("##hover", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings |
                                       ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  if (ui.hover_world) ImGui::Text("(%.6g, %.6g)", ui.hover_world->x, ui.hover_world->y);
  if (!ui.hover_element.empty()) ImGui::TextUnformatted(ui.hover_element.c_str());
  if (!ui.hover_item.empty()) ImGui::TextUnformatted(ui.hover_item.c_str());
  ImGui::End();
}

}  // namespace hymesh::viewer
