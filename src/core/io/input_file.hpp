// Reading an input file whole (a domain, lesson or airfoil file, a viewer script), with the checks
// every reader needs before trusting the bytes: the path names a regular file (a FIFO is opened
// without blocking and refused, so it never hangs; a directory or a device such as /dev/zero is
// refused), of at most kMaxInputBytes. A UTF-8 byte order mark at the start is removed. Errors are
// InputErrors "PATH: REASON".
#pragma once
#include <cstddef>
#include <string>

namespace hymesh {

inline constexpr std::size_t kMaxInputBytes = std::size_t(64) << 20;  // 64 MiB

// what names the kind of file in the messages, e.g. "airfoil file": "x.dat: cannot open the
// airfoil file (No such file or directory)", "d: is a directory, not an airfoil file".
std::string read_input_file(const std::string& path, const std::string& what);

// text without a UTF-8 byte order mark at its start.
std::string strip_utf8_bom(std::string text);

}  // namespace hymesh
