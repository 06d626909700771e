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

// The stages as segments of a bar, in as many rows as it takes for every title to fit (a
// projector's 1024 pixels hold the six titles in two rows), each as wide as its title needs.
std::string percent(double progress) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.0f%%", 100.0 * std::clamp(progress, 0.0, 1.0));
  return buf;
}

void draw_stage_bar(ViewerApp& app, const PipelinePosition& at) {
  Session& s = app.session();
  UiState& ui = app.ui();
  const std::vector<StageInfo>& info = s.stages();
  const int n = int(info.size());
  if (n == 0) return;
  const float full_w = ImGui::GetContentRegionAvail().x;
  const float line_h = ImGui::GetTextLineHeight();
  const float h = 2.3f * line_h;
  const float gap = 4.0f * ui.scale, text_pad = 8.0f * ui.scale;
  const int current = at.finished ? -1 : at.stage_index;
  std::vector<std::string> line1(static_cast<size_t>(n)), line2(static_cast<size_t>(n));
  std::vector<float> need(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const StageInfo& st = info[size_t(i)];
    line1[size_t(i)] = std::to_string(i + 1) + "  " + st.title;
    if (!st.started) line2[size_t(i)] = "not started";
    else if (st.finished) line2[size_t(i)] = short_number(st.steps) + " steps  done";
    else line2[size_t(i)] = short_number(st.steps) + " steps" + (i == current ? "  " + percent(at.progress) : "");
    // The longer of the two lines, and room for a stage's longest step count.
    need[size_t(i)] = 2 * text_pad + std::max({text_width(line1[size_t(i)].c_str()), text_width(line2[size_t(i)].c_str()),
                                               text_width("000k steps  done")});
  }
  // The fewest rows (of consecutive stages, as even as can be) in which every title fits; each
  // segment is as wide as its title needs plus an equal share of what is left of its row.
  int rows = 1, per_row = n;
  auto row_fits = [&](int k) {
    for (int first = 0; first < n; first += k) {
      float sum = gap * float(std::min(k, n - first) - 1);
      for (int i = first; i < std::min(n, first + k); ++i) sum += need[size_t(i)];
      if (sum > full_w) return false;
    }
    return true;
  };
  while (rows < n && !row_fits(per_row)) {
    ++rows;
    per_row = (n + rows - 1) / rows;
  }
  std::vector<float> seg_x(static_cast<size_t>(n)), seg_w(static_cast<size_t>(n));
  for (int first = 0; first < n; first += per_row) {
    const int last = std::min(n, first + per_row);
    float sum = gap * float(last - first - 1);
    for (int i = first; i < last; ++i) sum += need[size_t(i)];
    const float extra = std::max(0.0f, full_w - sum) / float(last - first);
    float x = 0;
    for (int i = first; i < last; ++i) {
      seg_x[size_t(i)] = x;
      seg_w[size_t(i)] = std::min(need[size_t(i)] + extra, full_w);
      x += seg_w[size_t(i)] + gap;
    }
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImU32 accent = IM_COL32(86, 180, 233, 255), current_fill = IM_COL32(38, 88, 140, 255),
              done_fill = IM_COL32(40, 92, 74, 255);
  std::string target;
  for (int i = 0; i < n; ++i) {
    const StageInfo& st = info[size_t(i)];
    const int row = i / per_row;
    const float w = seg_w[size_t(i)];
    const ImVec2 a(origin.x + seg_x[size_t(i)], origin.y + float(row) * (h + gap)), b(a.x + w, a.y + h);
    double frac = st.finished ? 1.0 : 0.0;
    if (i == current) frac = std::clamp(at.progress, 0.0, 1.0);
    dl->AddRectFilled(a, b, IM_COL32(45, 48, 56, 255), 4.0f);
    if (frac > 0) dl->AddRectFilled(a, ImVec2(a.x + float(frac) * w, b.y), i == current ? current_fill : done_fill, 4.0f);
    if (i == current) dl->AddRect(a, b, accent, 4.0f, 0, 2.0f);
    if (at.failed && i == at.stage_index) dl->AddRect(a, b, IM_COL32(230, 80, 70, 255), 4.0f, 0, 2.0f);
    const ImVec4 clip(a.x + 4, a.y, b.x - 4, b.y);
    const float pad = 0.15f * line_h;
    for (const std::string* line : {&line1[size_t(i)], &line2[size_t(i)]})
      if (text_width(line->c_str()) > w - 2 * text_pad + 0.5f)
        ui.cut.push_back({"Timeline", "stage bar: '" + *line + "' cut"});
    dl->AddText(nullptr, 0, ImVec2(a.x + text_pad, a.y + pad), IM_COL32(235, 235, 235, 255), line1[size_t(i)].c_str(), nullptr, 0, &clip);
    dl->AddText(nullptr, 0, ImVec2(a.x + text_pad, a.y + pad + line_h), IM_COL32(170, 175, 185, 255), line2[size_t(i)].c_str(), nullptr, 0, &clip);
    ImGui::SetCursorScreenPos(a);
    if (ImGui::InvisibleButton(("stage" + std::to_string(i)).c_str(), ImVec2(w, h))) target = st.name;
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s (%s)\n%s\nclick: go to its first step", st.title.c_str(), st.name.c_str(),
                        st.started ? ("first step " + std::to_string(st.first_step) + ", " + std::to_string(st.steps) + " steps so far").c_str() : "not reached yet");
  }
  ImGui::SetCursorScreenPos(ImVec2(origin.x, origin.y + float(rows) * (h + gap) - gap + ImGui::GetStyle().ItemSpacing.y));
  if (!target.empty()) s.run_to_stage(target);  // after the loop: moving changes the stage table
}

}  // namespace

void draw_timeline_panel(ViewerApp& app) {
  Session& s = app.session();
  UiState& ui = app.ui();
  draw_stage_bar(app, s.position());

  // Transport: reset, back x100/x10/x1, play, step x1/x10/x100, end of stage, run all, speed;
  // wrapped onto a second row when the window is narrow.
  bool first = true;
  auto button = [&](const char* label) {
    if (!first) same_line_if_fits(button_width(label));
    first = false;
    return ImGui::Button(label);
  };
  if (button("|< Reset")) s.seek(0);
  if (button("-100")) s.step_back(100);
  if (button("-10")) s.step_back(10);
  if (button("< Back")) s.step_back(1);
  if (button(s.playing() ? "  Pause  " : "  Play  ")) s.set_playing(!s.playing());
  if (button("Step >")) s.step_forward(1);
  if (button("+10")) s.step_forward(10);
  if (button("+100")) s.step_forward(100);
  if (button("End of stage >|")) s.run_to_stage_end();
  if (button("Run all >>|")) s.run_all();
  const float slider_w = 150.0f * ui.scale;
  const ImGuiStyle& style = ImGui::GetStyle();
  same_line_if_fits(slider_w + style.ItemSpacing.x + ImGui::GetFrameHeight() + style.ItemInnerSpacing.x + text_width("max"));
  ImGui::SetNextItemWidth(slider_w);
  float speed = s.speed();
  bool max_speed = s.max_speed();
  ImGui::BeginDisabled(max_speed);
  const bool slid = ImGui::SliderFloat("##speed", &speed, 1.0f, 5000.0f, "%.0f steps/s", ImGuiSliderFlags_Logarithmic);
  ImGui::EndDisabled();
  ImGui::SameLine();
  const bool ticked = ImGui::Checkbox("max", &max_speed);
  if (slid || ticked) s.set_speed(speed, max_speed);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("as fast as possible: step for %.0f ms each frame", Session::kPlayBudgetSeconds * 1e3);

  // Seek field (the current step unless it is being typed into), then where we are.
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Go to step");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(110.0f * ui.scale);
  if (!ui.seek_editing) ui.seek_field = s.step();
  const bool go = ImGui::InputScalar("##seek", ImGuiDataType_U64, &ui.seek_field, nullptr, nullptr, "%llu", ImGuiInputTextFlags_EnterReturnsTrue);
  ui.seek_editing = ImGui::IsItemActive();
  ImGui::SameLine();
  if (ImGui::Button("Go") || go) s.seek(ui.seek_field);
  const std::string where = s.status_line() + (s.playing() ? "   playing" : "");
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  if (ImGui::GetItemRectMax().x + 24.0f * ui.scale + text_width(where.c_str()) <= right) ImGui::SameLine(0, 24.0f * ui.scale);
  if (s.position().failed) ImGui::TextColored(ImVec4(0.95f, 0.45f, 0.4f, 1), "%s", where.c_str());
  else ImGui::TextUnformatted(where.c_str());
}

}  // namespace hymesh::viewer
