// The Element panel: the element of the assembled mesh under the cursor and the pinned one, and
// the in-progress state of the current step (the point, front edge, candidates, triangle it works
// on, with the narration's indices), whose items a click pins as well. No paper equation.
#include "viewer/panels/panels.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>

#include <algorithm>

namespace hymesh::viewer {

void draw_element_panel(ViewerApp& app) {
  Session& s = app.session();
  const UiState& ui = app.ui();
  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (!ImGui::CollapsingHeader("Element")) return;
  ImGui::PushTextWrapPos(0);
  if (!ui.hover_element.empty()) ImGui::Text("hover: %s", ui.hover_element.c_str());
  else ImGui::TextDisabled("hover an element of the assembled mesh");
  const std::optional<StepItem> item = s.pinned_step_item();
  if (item) ImGui::Text("pinned: %s (current step)", item->label.c_str());
  if (auto e = s.pinned_element()) ImGui::Text("pinned: %s", s.inspector().describe(*e).c_str());
  else if (s.pinned() && !item) ImGui::TextDisabled("the pinned point is in no element yet, nor on an item of the current step");
  else if (!s.pinned()) ImGui::TextDisabled("click to pin the element, or the current step's point, edge or triangle, under the cursor");
  const std::vector<StepItem> items = s.step_items();
  if (!items.empty()) {
    ImGui::TextDisabled("current step:");
    constexpr std::size_t kShown = 12;
    for (std::size_t i = 0; i < std::min(items.size(), kShown); ++i) {
      ImGui::Bullet();  // BulletText would not wrap
      ImGui::SameLine();
      ImGui::TextUnformatted(items[i].label.c_str());
    }
    if (items.size() > kShown) ImGui::TextDisabled("... and %zu more", items.size() - kShown);
  }
  ImGui::PopTextWrapPos();
}

}  // namespace hymesh::viewer
