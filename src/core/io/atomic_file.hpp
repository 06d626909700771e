// Writing an output file so that a failed or interrupted run leaves no partial file: the bytes go
// to a temporary name in the same directory, which is renamed over the target only when complete.
#pragma once
#include <string>
#include <string_view>

namespace hymesh {

// Throws std::runtime_error "PATH: cannot write (reason)" on failure; the temporary is removed.
void write_file_atomically(const std::string& path, std::string_view bytes);

// While alive, `temp` is the output being written: if the program is interrupted (SIGINT,
// SIGTERM, SIGHUP, with install_output_cleanup_on_signals()), the handler removes it before
// the program dies, so Ctrl-C leaves no partial file and no temporary behind.
class PendingOutput {
 public:
  explicit PendingOutput(const std::string& temp);
  ~PendingOutput();
  PendingOutput(const PendingOutput&) = delete;
  PendingOutput& operator=(const PendingOutput&) = delete;
};
void install_output_cleanup_on_signals();

}  // namespace hymesh
