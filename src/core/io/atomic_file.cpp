// The one output path (see atomic_file.hpp). The temporaries still pending are kept in a fixed
// table of heap strings published through atomics, so the signal handler can read it with
// async-signal-safe calls only (kill, waitpid, unlink, rmdir, signal, raise).
#include "io/atomic_file.hpp"
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <random>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace hymesh {

namespace fs = std::filesystem;

namespace {

constexpr int kSlots = 512;
struct Slot {
  std::atomic<const char*> path{nullptr};
  std::atomic<bool> directory{false};
};
Slot g_slots[kSlots];
std::atomic<pid_t> g_child{0};

// Registers a temporary for removal on a signal; returns its slot (-1 if the table is full: the
// output is then still written safely, only not cleaned up on a signal).
int register_temporary(const std::string& path, bool directory) {
  char* copy = new char[path.size() + 1];
  std::memcpy(copy, path.c_str(), path.size() + 1);
  for (int k = 0; k < kSlots; ++k) {
    if (g_slots[k].path.load()) continue;
    g_slots[k].directory.store(directory);  // before the path, which makes the slot live
    g_slots[k].path.store(copy);
    return k;
  }
  delete[] copy;
  return -1;
}

void unregister_temporary(int slot) {
  if (slot < 0) return;
  delete[] g_slots[slot].path.exchange(nullptr);
}

extern "C" void remove_pending_and_die(int sig) {
  if (pid_t child = g_child.load(); child > 0) {
    ::kill(child, SIGKILL);
    ::waitpid(child, nullptr, 0);
  }
  for (int pass = 0; pass < 2; ++pass)  // files first, then the (then empty) directories
    for (Slot& s : g_slots)
      if (const char* p = s.path.load(); p && s.directory.load() == (pass == 1)) {
        if (pass == 0) ::unlink(p);
        else ::rmdir(p);
      }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw OutputError(path + ": cannot write (" + why + ")");
}

// ".NAME.tmp-XXXXXXXX" in the directory of path, XXXXXXXX random; make(candidate) creates it
// exclusively and returns false if it already exists.
template <class Make>
std::string make_unique_temporary(const std::string& path, Make make) {
  const fs::path target(path);
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  static const char kChars[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  std::random_device device;
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string name(".");
    name += target.filename().string();
    name += ".tmp-";
    for (int k = 0; k < 10; ++k) name += kChars[device() % (sizeof kChars - 1)];
    const std::string candidate = (dir / name).string();
    if (make(candidate)) return candidate;
    if (errno != EEXIST) fail(path, std::strerror(errno));
  }
  fail(path, "no free temporary name");
}

}  // namespace

AtomicOutput::AtomicOutput(const std::string& path) : path_(path) {
  if (fs::path(path).filename().empty()) fail(path, "not a file name");
  temp_ = make_unique_temporary(path, [&](const std::string& candidate) {
    fd_ = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    return fd_ >= 0;
  });
  slot_ = register_temporary(temp_, false);
}

AtomicOutput::~AtomicOutput() {
  if (fd_ >= 0) ::close(fd_);
  if (!temp_.empty()) ::unlink(temp_.c_str());
  unregister_temporary(slot_);
}

void AtomicOutput::write(std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(path_, std::strerror(errno));
    bytes.remove_prefix(size_t(n));
  }
}

void AtomicOutput::commit() {
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail(path_, std::strerror(errno));
  if (::rename(temp_.c_str(), path_.c_str()) != 0) fail(path_, std::strerror(errno));
  temp_.clear();
  unregister_temporary(slot_);
  slot_ = -1;
}

AtomicDirectory::AtomicDirectory(const std::string& path, bool (*replaceable_old)(const std::string&))
    : path_(path), replaceable_(replaceable_old) {
  while (!path_.empty() && path_.size() > 1 && path_.back() == '/') path_.pop_back();
  std::error_code ec;
  if (fs::exists(fs::symlink_status(path_, ec)) && !(fs::is_directory(fs::symlink_status(path_, ec)) && replaceable_(path_)))
    fail(path_, "it exists and is not a folder this command wrote");
  temp_ = make_unique_temporary(path_, [](const std::string& candidate) { return ::mkdir(candidate.c_str(), 0777) == 0; });
  slot_ = register_temporary(temp_, true);
}

AtomicDirectory::~AtomicDirectory() {
  if (!committed_) remove_all();
  for (int s : file_slots_) unregister_temporary(s);
  unregister_temporary(slot_);
}

void AtomicDirectory::remove_all() noexcept {
  std::error_code ec;
  fs::remove_all(temp_, ec);
}

std::string AtomicDirectory::file(const std::string& name) {
  const std::string p = (fs::path(temp_) / name).string();
  file_slots_.push_back(register_temporary(p, false));
  return p;
}

void AtomicDirectory::commit() {
  std::error_code ec;
  const fs::file_status old = fs::symlink_status(path_, ec);
  if (!fs::exists(old)) {
    if (::rename(temp_.c_str(), path_.c_str()) != 0) fail(path_, std::strerror(errno));
  } else {
    if (!fs::is_directory(old) || !replaceable_(path_)) fail(path_, "it exists and is not a folder this command wrote");
    // Swap the new folder in and the old one out in one step, then delete the old one.
    if (::renameat2(AT_FDCWD, temp_.c_str(), AT_FDCWD, path_.c_str(), RENAME_EXCHANGE) != 0)
      fail(path_, std::strerror(errno));
  }
  committed_ = true;
  remove_all();  // the old folder, now at the temporary name (nothing there after a plain rename)
}

void write_file_atomically(const std::string& path, std::string_view bytes) {
  AtomicOutput out(path);
  out.write(bytes);
  out.commit();
}

void register_child_for_signals(pid_t pid) { g_child.store(pid); }
void unregister_child_for_signals(pid_t pid) {
  pid_t expected = pid;
  g_child.compare_exchange_strong(expected, 0);
}

void install_output_cleanup_on_signals() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, remove_pending_and_die);
  std::signal(SIGPIPE, SIG_IGN);
}

}  // namespace hymesh
