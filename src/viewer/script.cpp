// Parsing the viewer's test scripts (see script.hpp). Stage and layer names are checked against
// Pipeline::stage_names() and the layer groups here, so a typo fails before any frame is drawn.
// No paper equation.
#include "viewer/script.hpp"
#include "viewer/session/inspector.hpp"
#include "viewer/session/layers.hpp"
#include "stages/exercise.hpp"
#include "stages/pipeline.hpp"
#include "stages/run_until.hpp"
#include "io/input_error.hpp"
#include "io/input_file.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace hymesh::viewer {

namespace {

bool parse_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(out);
}

bool parse_count(const std::string& s, double& out) {
  return parse_number(s, out) && out >= 0 && out == std::floor(out) && out <= 1e15;
}

}  // namespace

KeyChord parse_key_chord(const std::string& name) {
  if (auto chord = find_key_chord(name)) return *chord;
  throw ScriptError("unknown key '" + name + "' (keys: " + key_name_list() + ")");
}

std::vector<ScriptCommand> parse_script(const std::string& text, const std::string& file_name) {
  std::vector<ScriptCommand> out;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    if (auto hash = raw.find('#'); hash != std::string::npos) raw.erase(hash);
    std::istringstream words(raw);
    std::vector<std::string> w;
    for (std::string s; words >> s;) w.push_back(s);
    if (w.empty()) continue;
    auto fail = [&](const std::string& why) -> ScriptError {
      return ScriptError(file_name + ":" + std::to_string(line_no) + ": " + why);
    };
    auto want_args = [&](size_t lo, size_t hi, const char* usage) {
      if (w.size() - 1 < lo || w.size() - 1 > hi) throw fail(std::string("usage: ") + usage);
    };
    ScriptCommand c;
    c.line = line_no;
    const std::string& op = w[0];
    if (op == "step" || op == "back" || op == "seek" || op == "play" || op == "frames") {
      bool optional = op == "step" || op == "back";
      want_args(optional ? 0 : 1, 1, (op + " N").c_str());
      c.op = op == "step" ? ScriptOp::Step : op == "back" ? ScriptOp::Back : op == "seek" ? ScriptOp::Seek
           : op == "play" ? ScriptOp::Play : ScriptOp::Frames;
      c.a = 1;
      if (w.size() == 2 && !parse_count(w[1], c.a)) throw fail(op + ": expected a count >= 0, got '" + w[1] + "'");
      if (c.op == ScriptOp::Frames && c.a > kMaxScriptFrames)
        throw fail("frames: at most " + std::to_string(int(kMaxScriptFrames)) + " frames, got '" + w[1] + "'");
    } else if (op == "speed") {
      want_args(1, 1, "speed STEPS_PER_SECOND|max");
      c.op = ScriptOp::Speed;
      if (w[1] == "max") c.text = "max";
      else if (!parse_number(w[1], c.a) || c.a <= 0) throw fail("speed: expected a positive number or max, got '" + w[1] + "'");
    } else if (op == "stage") {
      want_args(1, 1, "stage NAME");
      c.op = ScriptOp::Stage;
      c.text = w[1];
      bool known = false;
      std::string list;
      for (const auto& n : Pipeline::stage_names()) known |= n == c.text, list += (list.empty() ? "" : ", ") + n;
      if (!known) throw fail("unknown stage '" + c.text + "' (stages: " + list + ")");
    } else if (op == "layer") {
      want_args(2, 2, "layer NAME on|off");
      c.op = ScriptOp::Layer;
      c.text = w[1];
      if (find_layer(c.text) < 0) throw fail("unknown layer '" + c.text + "' (layers: " + layer_name_list() + ")");
      if (w[2] != "on" && w[2] != "off") throw fail("layer: expected on or off, got '" + w[2] + "'");
      c.on = w[2] == "on";
    } else if (op == "zoom") {
      want_args(1, 1, "zoom FACTOR");
      c.op = ScriptOp::Zoom;
      if (!parse_number(w[1], c.a) || c.a <= 0) throw fail("zoom: expected a positive factor, got '" + w[1] + "'");
    } else if (op == "pan" || op == "click") {
      want_args(2, 2, (op + (op == "pan" ? " DX DY" : " X Y")).c_str());
      c.op = op == "pan" ? ScriptOp::Pan : ScriptOp::Click;
      if (!parse_number(w[1], c.a) || !parse_number(w[2], c.b)) throw fail(op + ": expected two numbers");
    } else if (op == "key") {
      want_args(1, 1, "key NAME");
      c.op = ScriptOp::Key;
      c.text = w[1];
      try {
        parse_key_chord(c.text);
      } catch (const ScriptError& e) {
        throw fail(e.what());
      }
    } else if (op == "open" || op == "export") {
      want_args(1, 1, (op + " PATH").c_str());
      c.op = op == "open" ? ScriptOp::Open : ScriptOp::Export;
      c.text = w[1];
      if (op == "export" && !(c.text.ends_with(".png") || c.text.ends_with(".svg") || c.text.ends_with(".msh") ||
                              c.text.ends_with(".vtu")))
        throw fail("export: the file must end in .png, .svg, .msh or .vtu, got '" + c.text + "'");
    } else if (op == "set") {
      want_args(2, 2, "set NAME VALUE");
      c.op = ScriptOp::Set;
      c.text = w[1];
      c.value = w[2];
    } else if (op == "reset-parameters") {
      want_args(0, 0, "reset-parameters");
      c.op = ScriptOp::ResetParameters;
    } else if (op == "histogram" || op == "click-bar") {
      const bool click = op == "click-bar";
      want_args(2, 2, click ? "click-bar min-angle|jacobian BIN" : "histogram min-angle|jacobian BIN|off");
      c.op = click ? ScriptOp::ClickBar : ScriptOp::Histogram;
      c.text = w[1];
      if (MeshInspector::find_histogram(c.text) < 0)
        throw fail(op + ": expected min-angle or jacobian, got '" + c.text + "'");
      c.a = -1;
      if ((click || w[2] != "off") && !parse_count(w[2], c.a))
        throw fail(op + ": expected a bar number >= 0" + (click ? "" : " or off") + ", got '" + w[2] + "'");
    } else if (op == "beat") {
      want_args(1, 1, "beat N");
      c.op = ScriptOp::Beat;
      if (!parse_count(w[1], c.a) || c.a < 1) throw fail("beat: expected a beat number >= 1, got '" + w[1] + "'");
    } else if (op == "next" || op == "prev") {
      want_args(0, 0, op.c_str());
      c.op = op == "next" ? ScriptOp::NextBeat : ScriptOp::PreviousBeat;
    } else if (op == "until" || op == "marks") {
      want_args(1, 1, (op + " EVENT").c_str());
      c.op = op == "until" ? ScriptOp::Until : ScriptOp::Marks;
      c.text = w[1];
      if (!parse_until_target(c.text)) throw fail(op + ": expected " + until_target_list() + "; got '" + c.text + "'");
    } else if (op == "exercise") {
      want_args(1, 1, "exercise next-point|cavity|flip");
      c.op = ScriptOp::Exercise;
      c.text = w[1];
      if (!exercise_kind_from_name(c.text))
        throw fail("exercise: expected one of " + std::string(exercise_kind_names()) + ", got '" + c.text + "'");
    } else if (op == "guess") {
      want_args(2, 2, "guess X Y");
      c.op = ScriptOp::Guess;
      if (!parse_number(w[1], c.a) || !parse_number(w[2], c.b)) throw fail("guess: expected two numbers");
    } else if (op == "reveal") {
      want_args(0, 0, "reveal");
      c.op = ScriptOp::Reveal;
    } else if (op == "export-scores") {
      want_args(1, 1, "export-scores OUT.csv");
      c.op = ScriptOp::ExportScores;
      c.text = w[1];
      if (!c.text.ends_with(".csv")) throw fail("export-scores: the file must end in .csv, got '" + c.text + "'");
    } else if (op == "compare") {
      want_args(1, 64, "compare PATH=VALUE... | off");
      c.op = ScriptOp::Compare;
      if (!(w.size() == 2 && w[1] == "off"))
        for (size_t k = 1; k < w.size(); ++k) {
          if (w[k].find('=') == std::string::npos || w[k].front() == '=')
            throw fail("compare: expected PATH=VALUE or off, got '" + w[k] + "'");
          if (!c.text.empty()) c.text += ' ';
          c.text += w[k];
        }
    } else if (op == "report") {
      want_args(0, 0, "report");
      c.op = ScriptOp::Report;
    } else if (op == "ui-scale") {
      want_args(1, 1, "ui-scale F");
      c.op = ScriptOp::UiScale;
      if (!parse_number(w[1], c.a) || c.a < kMinScriptUiScale || c.a > kMaxScriptUiScale)
        throw fail("ui-scale: expected a number from 0.5 to 4, got '" + w[1] + "'");
    } else if (op == "granularity") {
      want_args(1, 1, "granularity operation|sub-step");
      c.op = ScriptOp::Granularity;
      if (w[1] != "operation" && w[1] != "sub-step")
        throw fail("granularity: expected operation or sub-step, got '" + w[1] + "'");
      c.on = w[1] == "sub-step";
    } else if (op == "reload") {
      want_args(0, 0, "reload");
      c.op = ScriptOp::Reload;
    } else if (op == "palette") {
      want_args(1, 1, "palette dark|light");
      c.op = ScriptOp::Palette;
      c.text = w[1];
      if (c.text != "dark" && c.text != "light") throw fail("palette: expected dark or light, got '" + c.text + "'");
    } else {
      throw fail("unknown command '" + op + "'");
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<ScriptCommand> read_script_file(const std::string& path) {
  std::string text;
  try {
    text = read_input_file(path, "script");
  } catch (const InputError& e) {
    throw ScriptError(e.what());
  }
  return parse_script(text, path);
}

}  // namespace hymesh::viewer
