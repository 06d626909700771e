// Writing an output file so that a failed or interrupted run leaves no partial file: the bytes go
// to a temporary name in the same directory, which is renamed over the target only when complete.
#pragma once
#include <string>
#include <string_view>

namespace hymesh {

// Throws std::runtime_error "PATH: cannot write (reason)" on failure; the temporary is removed.
void write_file_atomically(const std::string& path, std::string_view bytes);

}  // namespace hymesh
