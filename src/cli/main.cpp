// hymesh: the command-line program. Subcommands:
//   check DOMAIN         validate a domain file and print a summary
//   steps DOMAIN         print the narration of every step (the debugging view of every stage)
//   render DOMAIN -o F   render the state after N steps to PNG (headless OSMesa) or SVG
//   figures              regenerate the figures in screenshots/
//   lesson LESSON        render a lesson's beats and an index.html
//   animate DOMAIN       a GIF or MP4 of the steps between two positions
// Bad input: one line "hymesh: FILE: PLACE: reason" on stderr, exit status 2, no output file.
#include "cli/commands.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

using namespace hymesh;

static const char* kUsage =
    "usage: hymesh <command> [options]\n"
    "\n"
    "Step-by-step 2-D hybrid mesh generation after J. Kucwaj, \"Generation of hybrid grids over\n"
    "plane domains\" (CAMES, 2000).\n"
    "\n"
    "commands:\n"
    "  check DOMAIN.json        validate a domain file and print a summary\n"
    "  steps DOMAIN.json        print one narration line per step of the pipeline\n"
    "  render DOMAIN.json -o OUT.png|OUT.svg   draw the pipeline state after some steps\n"
    "  mesh DOMAIN.json -o OUT.msh|OUT.vtu|OUT.svg   run the pipeline, write the mesh\n"
    "  figures [--out DIR]      regenerate the figures of screenshots/\n"
    "  lesson LESSON.json --out DIR [--svg]   render a lesson's beats and an index.html\n"
    "  animate DOMAIN.json --from A --to B -o OUT.gif|OUT.mp4   animate the steps between two positions\n"
    "\n"
    "  hymesh <command> --help  options of a command\n"
    "  hymesh --version         print the version\n";

int main(int argc, char** argv) {
  install_output_cleanup_on_signals();
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::printf("hymesh %s\n", HYMESH_VERSION);
    return 0;
  }
  std::string cmd = args[0];
  args.erase(args.begin());
  try {
    for (const Command& c : commands())
      if (cmd == c.name) return c.run(args);
    std::fprintf(stderr, "hymesh: unknown command '%s' (see hymesh --help)\n", cmd.c_str());
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "hymesh: %s\n", e.what());
    return 2;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "hymesh %s: %s (see hymesh %s --help)\n", cmd.c_str(), e.what(), cmd.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hymesh: %s: %s\n", cmd.c_str(), e.what());
    return 1;
  }
}
