// The viewer's script language (testing mode, `hymesh-view FILE --script SCRIPT`): one command a
// line, blank lines and '#' comments ignored. The whole script is parsed and checked before the
// window runs anything, so a mistake is reported with its line number and nothing is drawn.
//   step N | back N | seek N        move the pipeline (N defaults to 1 for step/back)
//   play FRAMES                     play at the current speed for FRAMES frames, then pause
//   speed STEPS_PER_SECOND|max      play speed (one frame is 1/60 s of script time)
//   stage NAME                      run to the start of that stage
//   layer NAME on|off               toggle a layer group
//   zoom FACTOR | pan DX DY         camera about the view centre / by pixels
//   click X Y                       a left click at window coordinates (through ImGui)
//   key NAME                        a key press, e.g. Right, Shift+Right, Ctrl+Left, Space, F
//   frames N                        just render N frames
//   open PATH | reload              open a domain file / reload the current one
//   palette dark|light              on-screen palette
//   export OUT.png|OUT.svg          export the current view through the Export panel's code
// No paper equation.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace hymesh::viewer {

struct ScriptError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class ScriptOp { Step, Back, Seek, Play, Speed, Stage, Layer, Zoom, Pan, Click, Key, Frames, Open, Reload, Palette, Export };

struct ScriptCommand {
  int line = 0;
  ScriptOp op = ScriptOp::Frames;
  std::string text;            // stage, layer, key, path, palette name; "max" for speed
  double a = 0, b = 0;         // numbers: counts, factor, offsets, coordinates, speed
  bool on = true;              // layer on|off
};

// A key as the viewer handles it: a GLFW key code plus modifiers.
struct KeyChord {
  int key = 0;
  bool shift = false, ctrl = false;
};
// "Right", "Shift+Right", "Ctrl+Left", "Space", "F", ...; throws ScriptError listing the names.
KeyChord parse_key_chord(const std::string& name);
// The key names parse_key_chord accepts, comma-separated.
std::string key_name_list();

// Throws ScriptError("FILE:LINE: reason") for an unknown command or bad argument.
std::vector<ScriptCommand> parse_script(const std::string& text, const std::string& file_name);
std::vector<ScriptCommand> read_script_file(const std::string& path);

}  // namespace hymesh::viewer
