// The viewer's key and mouse bindings (see bindings.hpp). No paper equation.
#include "viewer/session/bindings.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>

namespace hymesh::viewer {

const std::vector<KeyBinding>& key_bindings() {
  static const std::vector<KeyBinding> table = {
      {"Right", {GLFW_KEY_RIGHT}, false, true, KeyCommand::StepForward, "step forward (Shift x10, Ctrl x100)"},
      {"Left", {GLFW_KEY_LEFT}, false, true, KeyCommand::StepBack, "step back (Shift x10, Ctrl x100)"},
      {"Space", {GLFW_KEY_SPACE}, false, false, KeyCommand::PlayPause, "play / pause"},
      {"Home", {GLFW_KEY_HOME}, false, false, KeyCommand::Reset, "back to step 0"},
      {"End", {GLFW_KEY_END}, false, false, KeyCommand::RunAll, "run all stages"},
      {"PageDown", {GLFW_KEY_PAGE_DOWN}, false, false, KeyCommand::NextBeatOrStageEnd, "end of the stage; in a lesson, the next beat"},
      {"PageUp", {GLFW_KEY_PAGE_UP}, false, false, KeyCommand::PreviousBeat, "in a lesson, the previous beat"},
      {"F", {GLFW_KEY_F}, false, false, KeyCommand::Fit, "fit the view"},
      {"R", {GLFW_KEY_R}, false, false, KeyCommand::Reload, "reload the file"},
      {"P", {GLFW_KEY_P}, false, false, KeyCommand::Palette, "dark / light palette"},
      {"Plus", {GLFW_KEY_EQUAL, GLFW_KEY_KP_ADD}, false, false, KeyCommand::ZoomIn, "zoom in", "+ ="},
      {"Minus", {GLFW_KEY_MINUS, GLFW_KEY_KP_SUBTRACT}, false, false, KeyCommand::ZoomOut, "zoom out", "-"},
      {"Escape", {GLFW_KEY_ESCAPE}, false, false, KeyCommand::Dismiss, "unpin, clear the highlight, dismiss the error, close the help", "Esc"},
      {"F1", {GLFW_KEY_F1}, false, false, KeyCommand::Help, "this help"},
      {"Question", {GLFW_KEY_SLASH}, true, false, KeyCommand::Help, "this help", "?"},
      {"Tab", {GLFW_KEY_TAB}, false, false, KeyCommand::Presentation, "presentation mode: the panels hidden, the step's caption large"},
      {"F11", {GLFW_KEY_F11}, false, false, KeyCommand::Fullscreen, "full screen / window"},
      {"O", {GLFW_KEY_O}, false, false, KeyCommand::Follow, "follow the current operation: the view frames it at every step (on / off)"},
      {"1", {GLFW_KEY_1}, false, false, KeyCommand::NextRejection, "run until the next rejected candidate"},
      {"2", {GLFW_KEY_2}, false, false, KeyCommand::NextFlip, "run until the next recovery flip"},
      {"3", {GLFW_KEY_3}, false, false, KeyCommand::NextFold, "run until the next folded ring"},
      {"4", {GLFW_KEY_4}, false, false, KeyCommand::NextRefusal, "run until the next refused smoothing move"},
      {"5", {GLFW_KEY_5}, false, false, KeyCommand::NextStageStep, "run until the next step of the Timeline's chosen stage"},
  };
  return table;
}

const std::vector<MouseBinding>& mouse_bindings() {
  static const std::vector<MouseBinding> table = {
      {"wheel", "zoom about the cursor"},
      {"drag", "pan"},
      {"double-click", "fit the view"},
      {"click", "pin the point (and the element) under the cursor"},
      {"click a stage", "go to its first step"},
      {"click a narration line", "go back to that step"},
      {"click a histogram bar", "highlight its elements"},
  };
  return table;
}

std::optional<KeyChord> find_key_chord(const std::string& name) {
  KeyChord chord;
  std::string rest = name;
  for (;;) {
    if (rest.rfind("Shift+", 0) == 0) chord.shift = true, rest = rest.substr(6);
    else if (rest.rfind("Ctrl+", 0) == 0) chord.ctrl = true, rest = rest.substr(5);
    else break;
  }
  for (const KeyBinding& b : key_bindings())
    if (rest == b.name) {
      chord.key = b.keys.front();
      chord.shift = chord.shift || b.shift_required;
      return chord;
    }
  return std::nullopt;
}

const KeyBinding* binding_of(const KeyChord& chord) {
  for (const KeyBinding& b : key_bindings())
    if (std::find(b.keys.begin(), b.keys.end(), chord.key) != b.keys.end() && (!b.shift_required || chord.shift)) return &b;
  return nullptr;
}

std::string key_name_list() {
  std::string out;
  for (const KeyBinding& b : key_bindings()) out += (out.empty() ? "" : ", ") + std::string(b.name);
  return out + " (with Shift+ or Ctrl+)";
}

std::vector<std::pair<std::string, std::string>> binding_help() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const KeyBinding& b : key_bindings()) out.emplace_back(b.shown ? b.shown : b.name, b.what);
  for (const MouseBinding& m : mouse_bindings()) out.emplace_back(m.gesture, m.what);
  return out;
}

}  // namespace hymesh::viewer
