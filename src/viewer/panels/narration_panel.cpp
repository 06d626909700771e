// The Narration panel: the narration of the last steps, newest first, each wrapped at the panel's
// right edge after its step number, with its subscripts and superscripts (math_text_view.cpp); a
// click on a line goes back to that step. No paper equation.
#include "viewer/panels/panels.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <optional>

namespace hymesh::viewer {

void draw_narration_panel(ViewerApp& app) {
  Session& s = app.session();
  const std::uint64_t step = s.shown_step();  // at a sub-step no recorded line is the current one
  ImGui::BeginChild("narration", ImVec2(0, 0), true);
  if (const std::string sub = s.sub_step_text(); !sub.empty()) {  // at a sub-step: what it shows
    ImGui::TextWrapped("%s", sub.c_str());
    ImGui::Separator();
  }
  if (s.narration().empty()) ImGui::TextDisabled("Narration of each step appears here (step with Right, play with Space).");
  std::optional<std::uint64_t> target;
  const float head_w = ImGui::CalcTextSize("00000000  ").x;
  const float wrap_w = std::max(4 * head_w, ImGui::GetContentRegionAvail().x - head_w);
  const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text);
  for (const NarrationLine& n : s.narration()) {
    char head[32];
    std::snprintf(head, sizeof head, "%8llu", static_cast<unsigned long long>(n.step));
    const char* body = n.text.empty() ? "(no narration)" : n.text.c_str();
    const MathTextLayout layout = layout_math_text(body, wrap_w);
    const ImVec2 at = ImGui::GetCursorScreenPos();
    if (ImGui::Selectable(("##n" + std::to_string(n.step)).c_str(), n.step == step, 0, ImVec2(0, layout.height))) target = n.step;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddText(at, text, head);
    draw_math_layout(dl, ImVec2(at.x + head_w, at.y), layout, text);
  }
  ImGui::EndChild();
  if (target) s.seek(*target);  // after the loop: seeking trims the ring
}

}  // namespace hymesh::viewer
