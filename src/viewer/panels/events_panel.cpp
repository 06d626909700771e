// The Step events panel of the inspector: the typed events of the last step (what it located,
// tested, accepted, rejected and why, flipped, moved, refused), one line each, as the stage
// recorded them (stages/step_events.hpp); the narration and the view's highlights come from the
// same events. No paper equation.
#include "viewer/panels/panels.hpp"
#include "viewer/viewer_app.hpp"

#include <imgui.h>

namespace hymesh::viewer {

void draw_events_panel(ViewerApp& app) {
  const Session& s = app.session();
  const std::size_t count = s.step_event_count();
  const std::string header = "Step events (" + std::to_string(count) + ")###events";
  if (!ImGui::CollapsingHeader(header.c_str())) return;
  if (count == 0) {
    ImGui::TextDisabled("the events of the last step appear here");
    return;
  }
  constexpr std::size_t kShown = 200;
  ImGui::PushTextWrapPos(0);
  for (const std::string& line : s.step_events(kShown)) ImGui::BulletText("%s", line.c_str());
  if (count > kShown) ImGui::TextDisabled("... and %zu more", count - kShown);
  ImGui::PopTextWrapPos();
}

}  // namespace hymesh::viewer
