// The View panel: the palette, Fit, "follow the current operation" (O), the UI scale of the
// panels and the canvas (as --ui-scale), the view's size and scale, the cursor's and the pinned
// point's world coordinates. No paper equation.
#include "viewer/panels/panels.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace hymesh::viewer {

void draw_view_panel(ViewerApp& app) {
  ViewTarget& view = app.view();
  UiState& ui = app.ui();
  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (!ImGui::CollapsingHeader("View")) return;
  int pal = view.dark() ? 0 : 1;
  ImGui::TextUnformatted("Palette");
  ImGui::SameLine();
  if (ImGui::RadioButton("dark", &pal, 0)) view.set_palette(true);
  ImGui::SameLine();
  if (ImGui::RadioButton("light (P)", &pal, 1)) view.set_palette(false);
  if (ImGui::Button("Fit (F)")) view.fit();
  same_line_if_fits(ImGui::GetFrameHeight() + text_width("follow operation (O)") + ImGui::GetStyle().ItemInnerSpacing.x);
  bool follow = view.follow();
  if (ImGui::Checkbox("follow operation (O)", &follow)) view.set_follow(follow);
  // Granularity: what Step and Back (and their keys) move by (Session::set_sub_steps).
  Session& session = app.session();
  int sub = session.sub_steps() ? 1 : 0;
  ImGui::TextUnformatted("Step by");
  const float radio = ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x;
  same_line_if_fits(radio + text_width("operation"));  // wraps in a narrow panel (--check-layout)
  if (ImGui::RadioButton("operation", &sub, 0)) session.set_sub_steps(false);
  same_line_if_fits(radio + text_width("sub-step"));
  if (ImGui::RadioButton("sub-step", &sub, 1)) session.set_sub_steps(true);
  // Applied when the slider is let go: the fonts are rebuilt at the new size between frames.
  ImGui::SetNextItemWidth(std::max(ImGui::GetContentRegionAvail().x - text_width("UI scale") - ImGui::GetStyle().ItemInnerSpacing.x,
                                   60.0f * ui.scale));
  ImGui::SliderFloat("UI scale", &ui.scale_field, kMinUiScale, kMaxUiScale, "%.2f");
  if (ImGui::IsItemDeactivatedAfterEdit()) ui.user_scale = ui.scale_field;
  else if (!ImGui::IsItemActive()) ui.scale_field = ui.user_scale;
  const Camera& c = view.camera();
  char size[96];
  std::snprintf(size, sizeof size, "%d x %d px, %.4g px/unit", c.width, c.height, c.pixels_per_unit);
  same_line_if_fits(text_width(size));
  ImGui::TextUnformatted(size);
  if (ui.hover_world) ImGui::Text("cursor  (%.6g, %.6g)", ui.hover_world->x, ui.hover_world->y);
  else ImGui::TextDisabled("cursor  outside the view");
  if (const auto& pinned = app.session().pinned()) {
    ImGui::Text("pinned  (%.6g, %.6g)", pinned->x, pinned->y);
    ImGui::SameLine();
    if (ImGui::SmallButton("unpin")) app.session().pin(std::nullopt);
  }
}

}  // namespace hymesh::viewer
