// The Narration panel: the narration of the last steps, newest first; a click on a line goes back
// to that step. No paper equation.
#include "viewer/panels/panels.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>

#include <cstdio>
#include <optional>

namespace hymesh::viewer {

void draw_narration_panel(ViewerApp& app) {
  Session& s = app.session();
  const std::uint64_t step = s.step();
  ImGui::BeginChild("narration", ImVec2(0, 0), true);
  if (s.narration().empty()) ImGui::TextDisabled("Narration of each step appears here (step with Right, play with Space).");
  std::optional<std::uint64_t> target;
  for (const NarrationLine& n : s.narration()) {
    char head[32];
    std::snprintf(head, sizeof head, "%8llu  ", static_cast<unsigned long long>(n.step));
    const std::string label = head + (n.text.empty() ? std::string("(no narration)") : n.text) + "##n" + std::to_string(n.step);
    if (ImGui::Selectable(label.c_str(), n.step == step)) target = n.step;
    if (ImGui::IsItemHovered() && n.text.size() > 80) ImGui::SetTooltip("%s", n.text.c_str());
  }
  ImGui::EndChild();
  if (target) s.seek(*target);  // after the loop: seeking trims the ring
}

}  // namespace hymesh::viewer
