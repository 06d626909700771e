// The Timeline panel: the stages as a bar (progress, steps so far; a click goes to a stage's
// first step), the transport buttons, the play speed, the step field, and where the pipeline
// stands. No paper equation.
#include "viewer/panels/panels.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace hymesh::viewer {

namespace {

std::string short_number(std::uint64_t n) {
  char buf[32];
  if (n >= 10'000'000) std::snprintf(buf, sizeof buf, "%.1fM", double(n) / 1e6);
  else if (n >= 100'000) std::snprintf(buf, sizeof buf, "%.0fk", double(n) / 1e3);
  else std::snprintf(buf, sizeof buf, "%llu", static_cast<unsigned long long>(n));
  return buf;
}

void draw_stage_bar(ViewerApp& app, const PipelinePosition& at) {
  Session& s = app.session();
  const std::vector<StageInfo>& info = s.stages();
  const float full_w = ImGui::GetContentRegionAvail().x;
  const float h = 2.3f * ImGui::GetTextLineHeight();
  const float gap = 4.0f * app.ui().scale;
  const float seg_w = (full_w - gap * float(info.size() - 1)) / float(std::max<size_t>(info.size(), 1));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const int current = at.finished ? -1 : at.stage_index;
  const ImU32 accent = IM_COL32(86, 180, 233, 255), current_fill = IM_COL32(38, 88, 140, 255),
              done_fill = IM_COL32(40, 92, 74, 255);
  std::string target;
  for (int i = 0; i < int(info.size()); ++i) {
    const StageInfo& st = info[size_t(i)];
    const ImVec2 a(origin.x + float(i) * (seg_w + gap), origin.y), b(a.x + seg_w, a.y + h);
    double frac = st.finished ? 1.0 : 0.0;
    if (i == current) frac = std::clamp(at.progress, 0.0, 1.0);
    dl->AddRectFilled(a, b, IM_COL32(45, 48, 56, 255), 4.0f);
    if (frac > 0) dl->AddRectFilled(a, ImVec2(a.x + float(frac) * seg_w, b.y), i == current ? current_fill : done_fill, 4.0f);
    if (i == current) dl->AddRect(a, b, accent, 4.0f, 0, 2.0f);
    if (at.failed && i == at.stage_index) dl->AddRect(a, b, IM_COL32(230, 80, 70, 255), 4.0f, 0, 2.0f);
    char line1[160], line2[96];
    std::snprintf(line1, sizeof line1, "%d  %s", i + 1, st.title.c_str());
    if (st.started) std::snprintf(line2, sizeof line2, "%s steps%s", short_number(st.steps).c_str(), st.finished ? "  done" : i == current ? "  ..." : "");
    else std::snprintf(line2, sizeof line2, "not started");
    const ImVec4 clip(a.x + 4, a.y, b.x - 4, b.y);
    const float pad = 0.15f * ImGui::GetTextLineHeight();
    dl->AddText(nullptr, 0, ImVec2(a.x + 8, a.y + pad), IM_COL32(235, 235, 235, 255), line1, nullptr, 0, &clip);
    dl->AddText(nullptr, 0, ImVec2(a.x + 8, a.y + pad + ImGui::GetTextLineHeight()), IM_COL32(170, 175, 185, 255), line2, nullptr, 0, &clip);
    ImGui::SetCursorScreenPos(a);
    if (ImGui::InvisibleButton(("stage" + std::to_string(i)).c_str(), ImVec2(seg_w, h))) target = st.name;
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s (%s)\n%s\nclick: go to its first step", st.title.c_str(), st.name.c_str(),
                        st.started ? ("first step " + std::to_string(st.first_step) + ", " + std::to_string(st.steps) + " steps so far").c_str() : "not reached yet");
  }
  ImGui::SetCursorScreenPos(ImVec2(origin.x, origin.y + h + ImGui::GetStyle().ItemSpacing.y));
  if (!target.empty()) s.run_to_stage(target);  // after the loop: moving changes the stage table
}

}  // namespace

void draw_timeline_panel(ViewerApp& app) {
  Session& s = app.session();
  UiState& ui = app.ui();
  draw_stage_bar(app, s.position());

  // Transport: reset, back x100/x10/x1, play, step x1/x10/x100, end of stage, run all.
  if (ImGui::Button("|< Reset")) s.seek(0);
  ImGui::SameLine();
  if (ImGui::Button("-100")) s.step_back(100);
  ImGui::SameLine();
  if (ImGui::Button("-10")) s.step_back(10);
  ImGui::SameLine();
  if (ImGui::Button("< Back")) s.step_back(1);
  ImGui::SameLine();
  if (ImGui::Button(s.playing() ? "  Pause  " : "  Play  ")) s.set_playing(!s.playing());
  ImGui::SameLine();
  if (ImGui::Button("Step >")) s.step_forward(1);
  ImGui::SameLine();
  if (ImGui::Button("+10")) s.step_forward(10);
  ImGui::SameLine();
  if (ImGui::Button("+100")) s.step_forward(100);
  ImGui::SameLine();
  if (ImGui::Button("End of stage >|")) s.run_to_stage_end();
  ImGui::SameLine();
  if (ImGui::Button("Run all >>|")) s.run_all();
  ImGui::SameLine();
  ImGui::SetNextItemWidth(150.0f * ui.scale);
  float speed = s.speed();
  bool max_speed = s.max_speed();
  ImGui::BeginDisabled(max_speed);
  const bool slid = ImGui::SliderFloat("##speed", &speed, 1.0f, 5000.0f, "%.0f steps/s", ImGuiSliderFlags_Logarithmic);
  ImGui::EndDisabled();
  ImGui::SameLine();
  const bool ticked = ImGui::Checkbox("max", &max_speed);
  if (slid || ticked) s.set_speed(speed, max_speed);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("as fast as possible: step for %.0f ms each frame", Session::kPlayBudgetSeconds * 1e3);

  // Seek field, then where we are.
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Go to step");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(110.0f * ui.scale);
  const bool go = ImGui::InputScalar("##seek", ImGuiDataType_U64, &ui.seek_field, nullptr, nullptr, "%llu", ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if (ImGui::Button("Go") || go) s.seek(ui.seek_field);
  ImGui::SameLine(0, 24.0f * ui.scale);
  const PipelinePosition at = s.position();
  const auto step = static_cast<unsigned long long>(at.step);
  if (at.failed) {
    ImGui::TextColored(ImVec4(0.95f, 0.45f, 0.4f, 1), "Step %llu: stopped with an error", step);
  } else if (at.finished) {
    ImGui::Text("Step %llu: all stages finished", step);
  } else {
    ImGui::Text("Step %llu   stage %d/%zu  %s  %.0f%%%s", step, at.stage_index + 1, at.stage_count, at.stage_title.c_str(),
                100.0 * at.progress, s.playing() ? "   playing" : "");
  }
}

}  // namespace hymesh::viewer
