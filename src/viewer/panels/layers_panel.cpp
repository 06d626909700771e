// The Layers panel: a switch per layer group with its colour swatch in the current palette.
// No paper equation.
#include "viewer/panels/panels.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>

#include <string>

namespace hymesh::viewer {

void draw_layers_panel(ViewerApp& app) {
  ViewTarget& view = app.view();
  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (!ImGui::CollapsingHeader("Layers")) return;
  const auto& groups = layer_groups();
  for (int i = 0; i < int(groups.size()); ++i) {
    bool on = view.layers().on(i);
    const RoleStyle& st = view.palette().style(groups[size_t(i)].roles.front());
    const Rgba swatch = st.stroke.a > 0 ? st.stroke : st.fill;
    ImGui::ColorButton(("##c" + std::to_string(i)).c_str(), ImVec4(swatch.r, swatch.g, swatch.b, 1),
                       ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoPicker,
                       ImVec2(ImGui::GetFrameHeight() * 0.6f, ImGui::GetFrameHeight()));
    ImGui::SameLine();
    if (ImGui::Checkbox(groups[size_t(i)].label, &on)) view.set_layer(i, on);
  }
}

}  // namespace hymesh::viewer
