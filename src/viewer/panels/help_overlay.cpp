// The help overlay (F1 or ?): every key and mouse binding in two columns, read from the one table
// the key handling dispatches on (session/bindings.hpp), scrolling when the window is too short.
// No paper equation.
#include "viewer/panels/panels.hpp"
#include "viewer/session/bindings.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>

#include <algorithm>

namespace hymesh::viewer {

void draw_help_overlay(ViewerApp& app) {
  UiState& ui = app.ui();
  const auto rows = binding_help();
  float key_w = 0;
  for (const auto& [keys, what] : rows) key_w = std::max(key_w, text_width(keys.c_str()));
  const ImGuiStyle& style = ImGui::GetStyle();
  const float line = ImGui::GetTextLineHeightWithSpacing();
  const float w = std::min(ui.win_w - 2 * line, 720.0f * ui.scale);
  // Every row on one line where the width allows; the window is as tall as its rows need.
  const float what_w = w - 2 * style.WindowPadding.x - key_w - 3 * style.ItemSpacing.x;
  float h = 2 * style.WindowPadding.y + 3 * line;
  for (const auto& [keys, what] : rows)
    h += std::max(ImGui::GetTextLineHeight(), ImGui::CalcTextSize(what.c_str(), nullptr, false, what_w).y) + style.ItemSpacing.y;
  // On a short window (1920x1080 at UI scale 2 is 540 rows of scale-1 text) the rows scroll.
  const bool scrolls = h > ui.win_h - 2 * line;
  h = std::min(h, ui.win_h - 2 * line);
  ImGui::SetNextWindowPos(ImVec2(0.5f * ui.win_w, 0.5f * ui.win_h), 0, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(w, h));
  ImGui::SetNextWindowBgAlpha(1.0f);
  ImGui::Begin("Help", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoTitleBar);
  ImGui::TextColored(ImVec4(0.35f, 0.71f, 0.91f, 1), "Keys and mouse");
  same_line_if_fits(text_width("F1, ? or Esc: close"));
  ImGui::TextDisabled("F1, ? or Esc: close");
  ImGui::Separator();
  if (ImGui::BeginTable("bindings", 2, scrolls ? ImGuiTableFlags_ScrollY : 0,
                        scrolls ? ImVec2(0, ImGui::GetContentRegionAvail().y) : ImVec2(0, 0))) {
    ImGui::TableSetupColumn("keys", ImGuiTableColumnFlags_WidthFixed, key_w);
    ImGui::TableSetupColumn("what", ImGuiTableColumnFlags_WidthStretch);
    for (const auto& [keys, what] : rows) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(keys.c_str());
      ImGui::TableNextColumn();
      ImGui::PushTextWrapPos(0);
      ImGui::TextUnformatted(what.c_str());
      ImGui::PopTextWrapPos();
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

}  // namespace hymesh::viewer
