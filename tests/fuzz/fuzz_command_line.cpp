// libFuzzer target: the whole command line (cli/command_line.hpp), every command run for real on
// a small domain, lesson and airfoil file of its own, in a private working folder. The input is
// the argument list, one argument per line (at most 24 arguments of at most 120 bytes). The
// properties, for any arguments:
//  - the exit status is 0, 2 (bad usage or input) or 4 (an output that cannot be written): never
//    1, 3 (internal error) or 5 (out of memory), and no crash, leak, hang or undefined behaviour;
//  - a failure is reported in exactly one line that is not a warning (every line of the messages
//    starts with "hymesh");
//  - a failed run leaves no file behind (but render's figure of a pipeline its input stopped,
//    which the error names), and no run leaves a temporary (".NAME.tmp-...").
// What the harness keeps out, and why: arguments with '/' (an output outside the working folder:
// the fuzzer runs as whoever starts it), the `figures` command (it renders the fixed paper figures
// at their own sizes; no argument reaches anything else) and `.mp4` outputs (they run ffmpeg,
// tested by tests/cli/hostile_outputs.sh). The resources are capped below the program's own limits
// (cli/options.hpp ResourceCeilings: 2000 elements, 160-pixel images, 12 frames) so a run stays
// small; the checks that enforce them are the program's own.
#include "fixture_domain.hpp"
#include "cli/command_line.hpp"
#include "cli/options.hpp"
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

namespace {

const char* const kDomain = hymesh::fuzz::kFixtureDomain;

const char* const kLesson = R"({
  "title": "fuzz lesson",
  "domain": "d.json",
  "beats": [
    { "title": "start", "text": "The *start* of `sample`.", "at": { "stage": "sample", "step": 0 } },
    { "title": "mapped", "text": "- one\n- two", "at": { "stage": "structured", "end": true },
      "layers": { "hide": ["sample"] }, "view": [-1, -1, 1, 1] },
    { "title": "uniform", "at": { "stage": "front", "step": 5 }, "overrides": { "zones[0].layers": 1 } }
  ]
})";

const char* const kAirfoil =
    "NACA 0012 (coarse)\n1.00000 0.00126\n0.97553 0.00350\n0.90451 0.01307\n"
    "0.79389 0.02640\n0.65451 0.04069\n0.50000 0.05286\n0.34549 0.05956\n"
    "0.20611 0.05771\n0.09549 0.04605\n0.02447 0.02589\n0.00000 0.00000\n"
    "0.02447 -0.02589\n0.09549 -0.04605\n0.20611 -0.05771\n0.34549 -0.05956\n"
    "0.50000 -0.05286\n0.65451 -0.04069\n0.79389 -0.02640\n0.90451 -0.01307\n"
    "0.97553 -0.00350\n1.00000 -0.00126\n";

const char* const kAirfoilDomain = R"({
  "name": "fuzz airfoil",
  "loops": [
    { "name": "far", "kind": "outer", "curves": [ { "type": "circle", "center": [0.5, 0], "radius": 3 } ] },
    { "name": "wing", "kind": "hole", "airfoil": { "file": "a.dat", "chord": 1, "angle": 4, "leading_edge": [0, 0] } }
  ],
  "density": { "type": "constant", "h": 0.4 }
})";

const std::vector<std::pair<std::string, const char*>> kFixtures = {
    {"d.json", kDomain}, {"l.json", kLesson}, {"a.dat", kAirfoil}, {"w.json", kAirfoilDomain}};

bool is_fixture(const std::string& name) {
  for (const auto& f : kFixtures)
    if (f.first == name) return true;
  return false;
}

// Written afresh before every run: a run may have replaced one (--stats l.json is a valid output).
void write_fixtures() {
  for (const auto& [name, text] : kFixtures) {
    std::error_code ec;
    fs::remove_all(name, ec);
    std::ofstream(name, std::ios::binary) << text;
  }
}

std::vector<std::string> entries() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(".")) names.push_back(e.path().filename().string());
  return names;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  char dir[] = "/tmp/hymesh-fuzz-cli-XXXXXX";
  if (!::mkdtemp(dir) || ::chdir(dir) != 0) std::abort();
  if (!std::freopen("/dev/null", "w", stdout)) std::abort();  // steps, check: their text is not checked here
  hymesh::ResourceCeilings& c = hymesh::resource_ceilings();
  c.max_elements = 2000;
  c.max_image_side = 160;
  c.max_frames = 12;
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args{"hymesh"};
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  while (!rest.empty()) {
    const std::size_t nl = rest.find('\n');
    args.emplace_back(rest.substr(0, nl));
    rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
  }
  if (args.size() > 25) return 0;
  for (const std::string& a : args)
    if (a.size() > 120 || a.find('/') != std::string::npos || a.find('\0') != std::string::npos ||
        a.find(".mp4") != std::string::npos || a.find(".MP4") != std::string::npos)
      return 0;
  if (args.size() > 1 && args[1] == "figures") return 0;

  write_fixtures();
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  char* text = nullptr;
  std::size_t text_size = 0;
  std::FILE* messages = ::open_memstream(&text, &text_size);
  if (!messages) std::abort();
  const int status = hymesh::run_command_line(int(args.size()), argv.data(), messages);
  std::fclose(messages);
  const std::string said(text, text_size);
  std::free(text);

  if (status != 0 && status != 2 && status != 4) {
    std::fprintf(stderr, "exit status %d: %s\n", status, said.c_str());
    std::abort();
  }
  int failures = 0;
  for (std::size_t start = 0; start < said.size();) {
    std::size_t end = said.find('\n', start);
    if (end == std::string::npos) end = said.size();
    const std::string_view line(said.data() + start, end - start);
    if (line.substr(0, 6) != "hymesh") {
      std::fprintf(stderr, "a message line not from hymesh: %s\n", said.c_str());
      std::abort();
    }
    if (line.substr(0, 16) != "hymesh: warning:") ++failures;
    start = end + 1;
  }
  if (status != 0 && failures != 1) {
    std::fprintf(stderr, "exit %d with %d failure lines: %s\n", status, failures, said.c_str());
    std::abort();
  }
  // Outputs: none after a failure, never a temporary; then the folder is emptied for the next run.
  for (const std::string& name : entries()) {
    if (is_fixture(name)) continue;
    // The one output a failure keeps: render's figure of a pipeline its input stopped, named in
    // the error ("... (the figure NAME shows it at step N, where the pipeline stopped)").
    const bool stopped_figure = status == 2 && said.find(name + " shows it at step ") != std::string::npos;
    if ((status != 0 && !stopped_figure) || name.find(".tmp-") != std::string::npos) {
      std::fprintf(stderr, "exit %d left '%s' behind: %s\n", status, name.c_str(), said.c_str());
      std::abort();
    }
    std::error_code ec;
    fs::remove_all(name, ec);
  }
  return 0;
}
