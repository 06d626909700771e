// See atomic_file.hpp.
#include "io/atomic_file.hpp"
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

namespace hymesh {

namespace {
// The temporary being written, for the signal handler (which may only use async-signal-safe
// calls: unlink, signal, raise).
char g_pending[4096];
volatile std::sig_atomic_t g_has_pending = 0;

extern "C" void remove_pending_and_die(int sig) {
  if (g_has_pending) ::unlink(g_pending);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}
}  // namespace

PendingOutput::PendingOutput(const std::string& temp) {
  if (temp.size() >= sizeof g_pending) return;  // too long to register: no cleanup on a signal
  std::memcpy(g_pending, temp.c_str(), temp.size() + 1);
  g_has_pending = 1;
}

PendingOutput::~PendingOutput() { g_has_pending = 0; }

void install_output_cleanup_on_signals() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, remove_pending_and_die);
}

void write_file_atomically(const std::string& path, std::string_view bytes) {
  namespace fs = std::filesystem;
  fs::path target(path);
  fs::path temp = target;
  temp += ".tmp." + std::to_string(::getpid());
  PendingOutput pending(temp.string());
  std::FILE* f = std::fopen(temp.c_str(), "wb");
  if (!f) throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
  bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  ok = (std::fclose(f) == 0) && ok;
  std::error_code ec;
  if (ok) fs::rename(temp, target, ec);
  if (!ok || ec) {
    fs::remove(temp, ec);
    throw std::runtime_error(path + ": cannot write (" + (ok ? ec.message() : std::string("write failed")) + ")");
  }
}

}  // namespace hymesh
