// One run of the hymesh command line (command_line.hpp): the table of subcommands, CLI11's
// parse (which generates each command's --help), and every failure turned into one line on the
// message stream and an exit status (cli/report.hpp, README "Exit codes"): bad usage or input 2
// ("hymesh: FILE: PLACE: reason", and no output file), an internal error 3, an output that cannot
// be written 4 (standard output included: it is flushed and checked before the run ends), out of
// memory 5.
#include "cli/command_line.hpp"
#include "cli/commands.hpp"
#include "cli/report.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "sizing/memory_estimate.hpp"
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <new>
#include <cstring>
#include <exception>
#include <string>

using namespace hymesh;

namespace {

// Whatever a command printed must have reached standard output: a full device or a closed pipe
// is an output error like a file that cannot be written.
int checked_stdout_status(std::FILE* err) {
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0;
  if (flushed && !std::ferror(stdout)) return kExitOk;
  const int error = errno;
  std::fprintf(err, "hymesh: standard output: %s\n", error ? std::strerror(error) : "write error");
  return kExitOutput;
}

}  // namespace

namespace hymesh {

// HYMESH_CLI_NO_HEADLESS: the commands that draw with OSMesa are left out (the node build of the
// browser build, cmake/web.cmake, which compares its narration and meshes with the native ones).
const std::vector<CommandSpec>& commands() {
  static const std::vector<CommandSpec> list = {
      {"check", "validate a domain file and print a summary", setup_check},
      {"steps", "print one narration line per step of the pipeline", setup_steps},
#ifndef HYMESH_CLI_NO_HEADLESS
      {"render", "draw the pipeline state at a position, to PNG or SVG", setup_render},
#endif
      {"mesh", "run the pipeline, write the mesh (.msh, .vtu or .svg)", setup_mesh},
#ifndef HYMESH_CLI_NO_HEADLESS
      {"figures", "regenerate the figures of screenshots/", setup_figures},
      {"lesson", "render a lesson's beats and an index.html", setup_lesson},
      {"animate", "a GIF or MP4 of the steps between two positions", setup_animate},
#endif
      {"wall-spacing", "the first-cell height for a target y+, Reynolds number and chord", setup_wall_spacing},
  };
  return list;
}

}  // namespace hymesh

int hymesh::run_command_line(int argc, char** argv, std::FILE* messages) {
  begin_run(messages);
  forget_input_files();
  std::FILE* const err = message_stream();
  CLI::App app("Step-by-step 2-D hybrid mesh generation after J. Kucwaj, \"Generation of hybrid grids over plane "
               "domains\" (CAMES, 2000).",
               "hymesh");
  app.set_version_flag("--version", std::string("hymesh ") + HYMESH_VERSION);
  app.require_subcommand(1);
  app.footer("hymesh COMMAND --help lists the options of a command.");
  std::vector<std::pair<CLI::App*, CommandRun>> runs;
  for (const CommandSpec& c : commands()) {
    CLI::App* cmd = app.add_subcommand(c.name, c.summary);
    cmd->footer("");
    runs.emplace_back(cmd, c.setup(*cmd));
  }
  std::string command, names;
  for (const CommandSpec& c : commands()) names += (names.empty() ? "" : ", ") + std::string(c.name);
  if (argc < 2) {
    std::fprintf(err, "hymesh: a command is needed: %s (see hymesh --help)\n", names.c_str());
    return kExitBadInput;
  }
  if (std::strcmp(argv[1], "help") == 0) argv[1] = const_cast<char*>("--help");
  if (argv[1][0] != '-') {
    command = argv[1];
    if (std::none_of(commands().begin(), commands().end(), [&](const CommandSpec& c) { return command == c.name; })) {
      std::fprintf(err, "hymesh: unknown command '%s' (commands: %s)\n", argv[1], names.c_str());
      return kExitBadInput;
    }
  }
  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
      throw UsageError(e.what());
    }
    for (auto& [cmd, run] : runs)
      if (cmd->parsed()) {
        const int status = run();
        return status == kExitOk ? checked_stdout_status(err) : status;
      }
    return kExitBadInput;
  } catch (const UsageError& e) {
    if (command.empty()) std::fprintf(err, "hymesh: %s (see hymesh --help)\n", e.what());
    else std::fprintf(err, "hymesh %s: %s (see hymesh %s --help)\n", command.c_str(), e.what(), command.c_str());
    return kExitBadInput;
  } catch (const InputError& e) {
    std::fprintf(err, "hymesh: %s\n", e.what());
    return kExitBadInput;
  } catch (const InternalError& e) {
    std::fprintf(err, "hymesh: internal error: %s\n", e.what());
    return kExitInternal;
  } catch (const OutputError& e) {
    std::fprintf(err, "hymesh: %s\n", e.what());
    return kExitOutput;
  } catch (const OutOfMemoryError& e) {
    std::fprintf(err, "hymesh: %s\n", e.what());
    return kExitOutOfMemory;
  } catch (const std::bad_alloc&) {
    std::fprintf(err, "hymesh: %s: out of memory (use a larger h, a smaller --max-elements, or a smaller --size)\n",
                 command.empty() ? "error" : command.c_str());
    return kExitOutOfMemory;
  } catch (const std::exception& e) {
    std::fprintf(err, "hymesh: %s: %s\n", command.empty() ? "error" : command.c_str(), e.what());
    return kExitFailure;
  }
}
