// The Quality panel: the assembled mesh's size and the histograms of the triangle minimum angle
// and the quad scaled Jacobian; a click on a bar highlights its elements (again: clears). Where
// each bar was drawn is kept for the script's click-bar. No paper equation.
#include "viewer/panels/panels.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>

#include <algorithm>
#include <optional>

namespace hymesh::viewer {

namespace {

void draw_histogram(ViewerApp& app, int which) {
  Session& s = app.session();
  std::vector<Rect>& rects = app.ui().bar_rects[size_t(which)];
  const QualityHistogram& h = s.inspector().histogram(which);
  rects.clear();
  ImGui::TextUnformatted(h.title.c_str());
  if (h.total == 0) {
    ImGui::TextDisabled(which == 0 ? "no triangles in the mesh yet" : "no quadrilaterals in the mesh yet");
    return;
  }
  ImGui::PushTextWrapPos(0);
  ImGui::TextDisabled("%zu elements, min %.3g, max %.3g", h.total, h.min, h.max);
  ImGui::PopTextWrapPos();
  const int bins = int(h.counts.size());
  const float w = ImGui::GetContentRegionAvail().x, bar_h = 70.0f * app.ui().scale;
  const float bar_w = w / float(bins);
  const std::size_t peak = std::max<std::size_t>(1, *std::max_element(h.counts.begin(), h.counts.end()));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  std::optional<int> clicked;
  for (int b = 0; b < bins; ++b) {
    const ImVec2 a(origin.x + float(b) * bar_w, origin.y);
    const bool selected = s.selected_histogram() == which && s.selected_bin() == b;
    const float fill = h.counts[size_t(b)] > 0 ? std::max(2.0f, bar_h * float(h.counts[size_t(b)]) / float(peak)) : 0.0f;
    dl->AddRectFilled(a, ImVec2(a.x + bar_w - 1, a.y + bar_h), IM_COL32(40, 43, 50, 255));
    dl->AddRectFilled(ImVec2(a.x, a.y + bar_h - fill), ImVec2(a.x + bar_w - 1, a.y + bar_h),
                      selected ? IM_COL32(204, 121, 167, 255) : IM_COL32(86, 180, 233, 255));
    ImGui::SetCursorScreenPos(a);
    if (ImGui::InvisibleButton(("bin" + std::to_string(b)).c_str(), ImVec2(std::max(1.0f, bar_w - 1), bar_h))) clicked = b;
    rects.push_back({a.x, a.y, bar_w - 1, bar_h});
    if (ImGui::IsItemHovered()) {
      const double lo = h.edge(b), hi = h.edge(b + 1);
      ImGui::SetTooltip("%s%.3g to %.3g: %zu elements\nclick: highlight them", b == 0 ? "below " : "", b == 0 ? hi : lo, hi,
                        h.counts[size_t(b)]);
    }
  }
  ImGui::SetCursorScreenPos(ImVec2(origin.x, origin.y + bar_h + 2));
  ImGui::TextDisabled("%.3g", h.lo);
  ImGui::SameLine(w - ImGui::CalcTextSize("0000").x);
  ImGui::TextDisabled("%.3g", h.hi);
  if (clicked) {
    if (s.selected_histogram() == which && s.selected_bin() == *clicked) s.select_histogram_bin(-1, -1);
    else s.select_histogram_bin(which, *clicked);
  }
}

}  // namespace

void draw_quality_panel(ViewerApp& app) {
  Session& s = app.session();
  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (!ImGui::CollapsingHeader("Quality")) return;
  const HybridMesh& m = s.inspector().mesh();
  ImGui::PushTextWrapPos(0);
  ImGui::TextDisabled("assembled mesh: %zu nodes, %zu quads, %zu triangles", m.nodes.size(), m.quads.size(), m.triangles.size());
  ImGui::PopTextWrapPos();
  for (int k = 0; k < MeshInspector::kHistogramCount; ++k) draw_histogram(app, k);
  if (s.selected_histogram() >= 0) {
    ImGui::Text("%zu highlighted", s.selected_elements().size());
    ImGui::SameLine();
    if (ImGui::SmallButton("clear")) s.select_histogram_bin(-1, -1);
  }
}

}  // namespace hymesh::viewer
