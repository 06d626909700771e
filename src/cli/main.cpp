// hymesh: the command-line program. command_line.hpp runs it; here only what belongs to the
// process: outputs in progress are removed when a signal ends it.
#include "cli/command_line.hpp"
#include "io/atomic_file.hpp"
#include <cstdio>

int main(int argc, char** argv) {
  hymesh::install_output_cleanup_on_signals();
  return hymesh::run_command_line(argc, argv, stderr);
}
