// The viewer's key and mouse bindings, one table: the window's key handling dispatches on it,
// the script's `key NAME` and the help overlay (F1 or ?) and --help read their names and
// descriptions from it, so a key cannot do one thing and be documented as another. Key codes are
// GLFW's (its header only; nothing here opens a window). Presentation only; no paper equation.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace hymesh::viewer {

// What a key does (ViewerApp::press_key carries it out).
enum class KeyCommand { StepForward, StepBack, PlayPause, Reset, RunAll, NextBeatOrStageEnd, PreviousBeat, Fit, Reload,
                        Palette, ZoomIn, ZoomOut, Dismiss, Help, Presentation, Fullscreen, Follow,
                        NextRejection, NextFlip, NextFold, NextRefusal, NextStageStep };
inline constexpr KeyCommand kLastKeyCommand = KeyCommand::NextStageStep;

struct KeyBinding {
  const char* name;           // as the script writes it and the help shows it: "Right", "PageDown", "F1"
  std::vector<int> keys;      // GLFW key codes, the first the one `name` presses
  bool shift_required;        // only with Shift ("?" is Shift+/ on a US keyboard)
  bool repeats;               // held down, the key repeats
  KeyCommand command;
  const char* what;           // "step forward (Shift x10, Ctrl x100)"
  const char* shown = nullptr;  // the help's spelling when not `name`: "+ / =", "?"
};

struct MouseBinding {
  const char* gesture;  // "wheel"
  const char* what;     // "zoom about the cursor"
};

const std::vector<KeyBinding>& key_bindings();
const std::vector<MouseBinding>& mouse_bindings();

// A key as the viewer handles it: a GLFW key code plus modifiers.
struct KeyChord {
  int key = 0;
  bool shift = false, ctrl = false;
};
// "Right", "Shift+Right", "Ctrl+Left", "Space", "F", "F1", ...; nullopt for an unknown name.
std::optional<KeyChord> find_key_chord(const std::string& name);
// The binding a pressed key chord triggers, or nullptr.
const KeyBinding* binding_of(const KeyChord& chord);
// The key names find_key_chord accepts, comma-separated.
std::string key_name_list();
// One line per binding, keys then mouse, "Right          step forward (Shift x10, Ctrl x100)",
// as the help overlay and --help show them.
std::vector<std::pair<std::string, std::string>> binding_help();

}  // namespace hymesh::viewer
