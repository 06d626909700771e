// The Parameters panel: every density term's and zone's editable value and the pipeline options,
// grouped; a changed value (Enter, leaving the field, a -/+ button or a choice) re-runs the
// pipeline to the same step through the session. Reset goes back to the file's values. Below
// them the compare mode: a checkbox and the overrides of the second pipeline (Enter applies). No
// paper equation.
#include "viewer/panels/panels.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>

#include <algorithm>

#include <cstdio>
#include <optional>
#include <utility>

namespace hymesh::viewer {

void draw_parameters_panel(ViewerApp& app) {
  Session& s = app.session();
  std::map<std::string, double>& editing = app.ui().editing;
  ImGui::SetNextItemOpen(!s.in_lesson(), ImGuiCond_Once);
  if (!ImGui::CollapsingHeader("Parameters")) return;
  std::optional<std::pair<std::string, std::string>> change;
  std::string group;
  const std::vector<Parameter> params = s.parameters();
  // Half the width for the fields, less when the longest label would not fit beside them.
  float label_w = 0;
  for (const Parameter& p : params) label_w = std::max(label_w, text_width(p.label.c_str()));
  const float avail = ImGui::GetContentRegionAvail().x;
  const float field_w = std::max(0.35f * avail, std::min(0.5f * avail, avail - label_w - ImGui::GetStyle().ItemSpacing.x));
  for (const Parameter& p : params) {
    if (p.group != group) {
      group = p.group;
      ImGui::TextDisabled("%s", group.c_str());
    }
    ImGui::PushID(p.name.c_str());
    ImGui::SetNextItemWidth(field_w);
    if (p.kind == Parameter::Kind::Choice) {
      int c = p.choice;
      if (ImGui::BeginCombo("##v", p.value_text().c_str())) {
        for (int i = 0; i < int(p.choices.size()); ++i)
          if (ImGui::Selectable(p.choices[size_t(i)].c_str(), i == c) && i != c) change = {{p.name, p.choices[size_t(i)]}};
        ImGui::EndCombo();
      }
    } else {
      // Applied when the field is left or Enter pressed (not on every keystroke: each is a re-run).
      auto it = editing.find(p.name);
      double v = it != editing.end() ? it->second : p.value;
      const bool integer = p.kind == Parameter::Kind::Integer;
      const bool changed = ImGui::InputDouble("##v", &v, integer ? 1.0 : 0.0, 0.0, integer ? "%.0f" : "%.6g");
      if (changed) editing[p.name] = v;
      const bool stepped = integer && changed && !ImGui::IsItemActive();  // a -/+ button, not typing
      if ((ImGui::IsItemDeactivatedAfterEdit() || stepped) && editing.count(p.name)) {
        char buf[64];
        std::snprintf(buf, sizeof buf, integer ? "%.0f" : "%.10g", editing[p.name]);
        editing.erase(p.name);
        change = {{p.name, buf}};
      }
    }
    ImGui::SameLine();
    ImGui::TextUnformatted(p.label.c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\n%s", p.name.c_str(), p.help.c_str());
    ImGui::PopID();
  }
  if (!s.has_domain_parameters()) ImGui::TextDisabled("the domain has no density terms or zones");
  if (ImGui::Button("Reset to the file's values")) s.reset_parameters();
  if (s.changed_parameter_count() > 0) {
    char changed[48];
    std::snprintf(changed, sizeof changed, "(%zu changed)", s.changed_parameter_count());
    same_line_if_fits(text_width(changed));
    ImGui::TextDisabled("%s", changed);
  }
  if (change) s.set_parameter(change->first, change->second);

  // Compare mode: a second pipeline with these overrides, drawn beside this one, stepped with it.
  ImGui::Separator();
  static char overrides[256] = "";
  static bool seeded = false;
  if (!seeded || (!ImGui::IsAnyItemActive() && s.comparing() && s.compare_text() != overrides)) {
    std::snprintf(overrides, sizeof overrides, "%s", s.compare_text().c_str());
    seeded = true;
  }
  bool on = s.comparing();
  if (ImGui::Checkbox("Compare with", &on)) s.set_compare(on ? std::string(overrides) : std::string());
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("side by side: this pipeline (A) and one with the overrides (B), one camera, stepped together;\n"
                      "the elements in one only are highlighted, the histograms overlaid at the end");
  ImGui::SetNextItemWidth(-1);
  if (ImGui::InputTextWithHint("##compare", "triangulator=lo  zones[0].distribution=uniform", overrides,
                               sizeof overrides, ImGuiInputTextFlags_EnterReturnsTrue))
    s.set_compare(overrides);
}

}  // namespace hymesh::viewer
