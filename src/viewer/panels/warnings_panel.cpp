// The Warnings panel: what the domain reader fixed (e.g. a loop reversed) and what the pipeline
// found so far (e.g. an interior loop left out of the mesh), as `hymesh mesh` prints them. Drawn
// only when there is a warning. No paper equation.
#include "viewer/panels/panels.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>

namespace hymesh::viewer {

void draw_warnings_panel(ViewerApp& app) {
  const std::vector<std::string> warnings = app.session().warnings();
  if (warnings.empty()) return;
  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  const std::string header = "Warnings (" + std::to_string(warnings.size()) + ")###warnings";
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.95f, 0.8f, 0.35f, 1));
  const bool open = ImGui::CollapsingHeader(header.c_str());
  ImGui::PopStyleColor();
  if (!open) return;
  ImGui::PushTextWrapPos(0);
  for (const std::string& w : warnings) ImGui::TextUnformatted(w.c_str());
  ImGui::PopTextWrapPos();
}

}  // namespace hymesh::viewer
