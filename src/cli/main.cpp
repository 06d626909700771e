// hymesh: the command-line program. command_line.hpp runs it; here only what belongs to the
// process: outputs in progress are removed when a signal ends it, and big structures are left to
// the OS at exit (keep_until_exit in cli/report.hpp).
#include "cli/command_line.hpp"
#include "cli/report.hpp"
#include "io/atomic_file.hpp"
#include <cstdio>

int main(int argc, char** argv) {
  hymesh::install_output_cleanup_on_signals();
  hymesh::skip_teardown_at_exit();
  return hymesh::run_command_line(argc, argv, stderr);
}
