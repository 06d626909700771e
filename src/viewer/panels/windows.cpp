// The three fixed windows around the mesh view and the panels each holds, in order (see
// panels.hpp). Their sizes come from ViewerApp's layout. No paper equation: presentation only.
#include "viewer/panels/panels.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>

namespace hymesh::viewer {

namespace {

constexpr ImGuiWindowFlags kFixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                    ImGuiWindowFlags_NoTitleBar;

}  // namespace

void same_line_if_fits(float width) {
  const float x = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x;
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  if (x + width <= right + 0.5f) ImGui::SameLine();
}

float button_width(const char* label) {
  return ImGui::CalcTextSize(label, nullptr, true).x + 2 * ImGui::GetStyle().FramePadding.x;
}

float text_width(const char* text) { return ImGui::CalcTextSize(text, nullptr, true).x; }

void draw_left_window(ViewerApp& app) {
  const UiState& ui = app.ui();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(ui.view.x, ui.win_h));
  ImGui::Begin("hymesh-view", nullptr, kFixed);
  ImGui::TextColored(ImVec4(0.35f, 0.71f, 0.91f, 1), "hymesh-view");
  same_line_if_fits(text_width("hybrid meshes step by step"));
  ImGui::TextDisabled("hybrid meshes step by step");
  draw_domain_panel(app);
  draw_warnings_panel(app);
  draw_layers_panel(app);
  draw_view_panel(app);
  draw_export_panel(app);
  if (!app.session().status().empty()) {
    ImGui::Separator();
    ImGui::TextWrapped("%s", app.session().status().c_str());
  }
  ImGui::End();
}

void draw_bottom_window(ViewerApp& app) {
  const UiState& ui = app.ui();
  ImGui::SetNextWindowPos(ImVec2(ui.view.x, ui.view.h));
  ImGui::SetNextWindowSize(ImVec2(ui.win_w - ui.view.x, ui.win_h - ui.view.h));
  ImGui::Begin("Timeline", nullptr, kFixed);
  if (app.session().loaded()) {
    draw_timeline_panel(app);
    const ImGuiStyle& style = ImGui::GetStyle();
    app.ui().bottom_needed = ImGui::GetCursorPosY() + 4 * ImGui::GetTextLineHeightWithSpacing() + 2 * style.WindowPadding.y +
                             style.WindowPadding.y;
    draw_narration_panel(app);
  } else {
    ImGui::TextDisabled("No domain loaded: pick one on the left or type a path.");
  }
  ImGui::End();
}

void draw_right_window(ViewerApp& app) {
  const UiState& ui = app.ui();
  ImGui::SetNextWindowPos(ImVec2(ui.win_w - ui.right_w, 0));
  ImGui::SetNextWindowSize(ImVec2(ui.right_w, ui.view.h));
  ImGui::Begin("Inspector", nullptr, kFixed);
  if (app.session().in_lesson()) draw_lesson_panel(app);
  if (app.session().loaded()) {
    draw_exercise_panel(app);
    draw_quality_panel(app);
    draw_element_panel(app);
    draw_events_panel(app);
    draw_parameters_panel(app);
  }
  ImGui::End();
}

}  // namespace hymesh::viewer
