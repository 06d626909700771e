// The Element panel: the element of the assembled mesh under the cursor and the pinned one.
// No paper equation.
#include "viewer/panels/panels.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>

namespace hymesh::viewer {

void draw_element_panel(ViewerApp& app) {
  Session& s = app.session();
  const UiState& ui = app.ui();
  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (!ImGui::CollapsingHeader("Element")) return;
  ImGui::PushTextWrapPos(0);
  if (!ui.hover_element.empty()) ImGui::Text("hover: %s", ui.hover_element.c_str());
  else ImGui::TextDisabled("hover an element of the assembled mesh");
  if (auto e = s.pinned_element()) ImGui::Text("pinned: %s", s.inspector().describe(*e).c_str());
  else if (s.pinned()) ImGui::TextDisabled("the pinned point is in no element yet");
  else ImGui::TextDisabled("click to pin the element under the cursor");
  ImGui::PopTextWrapPos();
}

}  // namespace hymesh::viewer
