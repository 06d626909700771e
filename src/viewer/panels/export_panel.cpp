// The Export panel: a file stem, then PNG or SVG of the current view and the assembled mesh as
// .msh or .vtu, each named STEM-stepN. No paper equation.
#include "viewer/panels/panels.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>

#include <cstdio>
#include <filesystem>

namespace hymesh::viewer {

void draw_export_panel(ViewerApp& app) {
  UiState& ui = app.ui();
  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (!ImGui::CollapsingHeader("Export")) return;
  if (ui.export_field[0] == 0) std::snprintf(ui.export_field, sizeof ui.export_field, "hymesh-view");
  ImGui::SetNextItemWidth(-1);
  ImGui::InputText("##export", ui.export_field, sizeof ui.export_field);
  const std::string stem = std::filesystem::path(ui.export_field).replace_extension().string();
  const std::string suffix = app.session().loaded() ? "-step" + std::to_string(app.session().step()) : "";
  auto button = [&](const char* label, const char* ext, const char* tooltip) {
    if (ImGui::Button(label)) app.view().export_file(stem + suffix + ext);
    if (tooltip && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tooltip);
  };
  button("PNG of the view", ".png", nullptr);
  same_line_if_fits(button_width("SVG"));
  button("SVG", ".svg", nullptr);
  // "mesh .msh .vtu" stays together.
  same_line_if_fits(text_width("mesh") + button_width(".msh") + button_width(".vtu") + 2 * ImGui::GetStyle().ItemSpacing.x);
  ImGui::TextDisabled("mesh");
  ImGui::SameLine();
  button(".msh", ".msh", "the assembled mesh of this step, Gmsh MSH 4.1 (as hymesh mesh)");
  ImGui::SameLine();
  button(".vtu", ".vtu", "the assembled mesh of this step, VTK XML with zone and quality");
}

}  // namespace hymesh::viewer
