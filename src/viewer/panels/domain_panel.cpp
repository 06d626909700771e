// The Domain panel: the open domain's name and file, the shipped domains to pick from, a path
// field to open any file, Reload and the reload-on-change switch. No paper equation.
#include "viewer/panels/panels.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>

#include <filesystem>

namespace hymesh::viewer {

void draw_domain_panel(ViewerApp& app) {
  Session& s = app.session();
  UiState& ui = app.ui();
  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (!ImGui::CollapsingHeader("Domain")) return;
  if (!s.domain_name().empty()) ImGui::TextWrapped("%s", s.domain_name().c_str());
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
  ImGui::TextWrapped("%s", s.path().empty() ? "no file" : s.path().c_str());
  ImGui::PopStyleColor();
  const float rows = ui.win_h < 900 * ui.scale ? 4.2f : 7.2f;  // the left window fits 768 pixels
  ImGui::BeginChild("domains", ImVec2(0, rows * ImGui::GetTextLineHeightWithSpacing()), true);
  std::string chosen;
  for (const std::string& d : s.domain_list()) {
    const std::string name = std::filesystem::path(d).filename().string();
    bool current = false;
    std::error_code ec;
    if (!s.path().empty()) current = std::filesystem::equivalent(d, s.path(), ec);
    if (ImGui::Selectable((name + "##" + d).c_str(), current)) chosen = d;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", d.c_str());
  }
  if (s.domain_list().empty()) ImGui::TextDisabled("no lessons/domains/*.json found");
  ImGui::EndChild();
  if (!chosen.empty()) s.open(chosen);  // after the loop: opening refreshes the list
  ImGui::SetNextItemWidth(-60.0f * ui.scale);
  const bool enter = ImGui::InputText("##path", ui.open_field, sizeof ui.open_field, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if (ImGui::Button("Open") || enter) s.open(ui.open_field);
  if (ImGui::Button("Reload (R)")) s.reload();
  same_line_if_fits(ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + text_width("reload on change"));
  ImGui::Checkbox("reload on change", &s.watch_file);
}

}  // namespace hymesh::viewer
