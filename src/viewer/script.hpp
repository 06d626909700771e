// The viewer's script language (testing mode, `hymesh-view FILE --script SCRIPT`): one command a
// line, blank lines and '#' comments ignored. The whole script is parsed and checked before the
// window runs anything, so a mistake is reported with its line number and nothing is drawn.
//   step N | back N | seek N        move the pipeline (N defaults to 1 for step/back)
//   play FRAMES                     play at the current speed for FRAMES frames, then pause
//   speed STEPS_PER_SECOND|max      play speed (one frame is 1/60 s of script time)
//   stage NAME                      run to the start of that stage
//   granularity operation|sub-step  what step/back (and the Step/Back buttons and keys) move by
//   layer NAME on|off               toggle a layer group
//   zoom FACTOR | pan DX DY         camera about the view centre / by pixels
//   click X Y                       a left click at window coordinates (through ImGui)
//   key NAME                        a key press, e.g. Right, Shift+Right, Ctrl+Left, Space, F, F1, Tab
//   frames N                        just render N frames
//   open PATH | reload              open a domain file / reload the current one
//   palette dark|light              on-screen palette
//   export OUT.png|.svg|.msh|.vtu   export the current view, or the assembled mesh, as the Export
//                                   panel does
//   set NAME VALUE                  a parameter (JSON path of the domain, e.g. zones[0].layers, or
//                                   a pipeline option, e.g. smoothing_sweeps); re-runs to the step
//   reset-parameters                back to the file's values
//   histogram min-angle|jacobian BIN|off   highlight the elements of a Quality histogram bar
//   click-bar min-angle|jacobian BIN   a real click on that bar of the Quality panel
//   beat N | next | prev            lesson mode: go to beat N (from 1), the next or previous one
//   ui-scale F                      the UI scale, as --ui-scale and the View panel's slider
//   until EVENT                     run until the next event: rejection, flip, fold, refusal or a
//                                   stage name (its next step), as keys 1-5 and the Timeline's buttons
//   marks EVENT                     the kind of event marked on the Timeline's step bar
//   compare PATH=VALUE... | off     compare mode: a second pipeline with these overrides beside
//                                   this one (as the Parameters panel's Compare field), or none
//   report                          print one line of the window's state (ViewerApp::report)
//   exercise next-point|cavity|flip ask the next step of that kind (predict the next step)
//   guess X Y                       a guess at world coordinates X Y, as a click in the view makes
//                                   (cavity: toggles the triangle there; flip: the nearest edge)
//   reveal                          score the guess and show the step
//   export-scores OUT.csv           the session's scores as CSV (the Exercise panel's button)
// No paper equation.
#pragma once
#include "viewer/session/bindings.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace hymesh::viewer {

struct ScriptError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class ScriptOp { Step, Back, Seek, Play, Speed, Stage, Layer, Zoom, Pan, Click, Key, Frames, Open, Reload, Palette, Export,
                      Set, ResetParameters, Histogram, ClickBar, Beat, NextBeat, PreviousBeat, UiScale, Report,
                      Until, Marks, Exercise, Guess, Reveal, ExportScores, Compare, Granularity };

struct ScriptCommand {
  int line = 0;
  ScriptOp op = ScriptOp::Frames;
  std::string text;            // stage, layer, key, path, palette name, parameter; "max" for speed
  std::string value;           // set: the value
  double a = 0, b = 0;         // numbers: counts, factor, offsets, coordinates, speed
  bool on = true;              // layer on|off
};

// "Right", "Shift+Right", "Ctrl+Left", "Space", "F", "F1", ... (session/bindings.hpp); throws
// ScriptError listing the names.
KeyChord parse_key_chord(const std::string& name);

// The most frames one `frames N` may play (N above it is an error naming the line; about
// 4.6 hours at 60 frames a second).
inline constexpr double kMaxScriptFrames = 1000000;
// ui-scale's range (viewer_app.hpp kMinUiScale, kMaxUiScale; this header stays ImGui-free).
inline constexpr double kMinScriptUiScale = 0.5, kMaxScriptUiScale = 4.0;

// Throws ScriptError("FILE:LINE: reason") for an unknown command or bad argument.
std::vector<ScriptCommand> parse_script(const std::string& text, const std::string& file_name);
std::vector<ScriptCommand> read_script_file(const std::string& path);

}  // namespace hymesh::viewer
