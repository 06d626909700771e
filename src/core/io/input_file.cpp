// The one reader of input files (see input_file.hpp).
#include "io/input_file.hpp"
#include "io/input_error.hpp"
#include <fmt/format.h>
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace hymesh {

namespace {

constexpr const char* kOther = "other";

const char* file_type(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return kOther;
}

struct Fd {
  int fd;
  ~Fd() { ::close(fd); }
};

}  // namespace

std::string strip_utf8_bom(std::string text) {
  if (text.starts_with("\xef\xbb\xbf")) text.erase(0, 3);
  return text;
}

std::string read_input_file(const std::string& path, const std::string& what) {
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) throw InputError(path + ": cannot open the " + what + " (" + std::strerror(errno) + ")");
  Fd guard{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw InputError(path + ": cannot read the " + what + " (" + std::strerror(errno) + ")");
  if (!S_ISREG(st.st_mode)) {
    const char* type = file_type(st.st_mode);
    if (type == kOther) throw InputError(path + ": is not a regular file");
    throw InputError(path + ": is " + type + ", not a " + what);
  }
  if (std::size_t(st.st_size) > kMaxInputBytes)
    throw InputError(fmt::format("{}: the {} is {} bytes, more than the limit of {} MiB", path, what,
                                 std::size_t(st.st_size), kMaxInputBytes >> 20));
  std::string text;
  text.resize(std::size_t(st.st_size));
  std::size_t got = 0;
  // Read one byte past the size found by fstat, to notice a file that grows while we read it.
  text.resize(text.size() + 1);
  for (;;) {
    const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path + ": cannot read the " + what + " (" + std::strerror(errno) + ")");
    if (n == 0) break;
    got += std::size_t(n);
    if (got == text.size()) {
      if (got > kMaxInputBytes)
        throw InputError(fmt::format("{}: the {} grew past the limit of {} MiB while being read", path, what,
                                     kMaxInputBytes >> 20));
      text.resize(std::min(text.size() * 2, kMaxInputBytes + 1));
    }
  }
  text.resize(got);
  return strip_utf8_bom(std::move(text));
}

}  // namespace hymesh
