// The one output path (see atomic_file.hpp). The temporaries still pending are kept in a fixed
// table of heap strings published through atomics, so the signal handler can read it with
// async-signal-safe calls only (kill, waitpid, unlink, rmdir, signal, raise).
#include "io/atomic_file.hpp"
#include <atomic>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <dirent.h>
#include <fcntl.h>
#include <filesystem>
#include <random>
#include <utility>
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

// The files this run reads (register_input_file): an output must never replace one of them.
struct InputFile {
  dev_t dev;
  ino_t ino;
  std::string canonical;
};
std::vector<InputFile> g_inputs;

// Why path may not be an output, or "": an existing node that is not a regular file (a device,
// a FIFO, a socket, a folder: a rename would replace the node itself), or one of the inputs.
std::string refusal(const std::string& path) {
  struct stat st {};
  std::error_code ec;
  const std::string canonical = fs::weakly_canonical(path, ec).string();
  for (const InputFile& in : g_inputs)
    if (!ec && canonical == in.canonical) return "it is an input of this command";
  if (::stat(path.c_str(), &st) != 0) return "";
  if (S_ISDIR(st.st_mode)) return "it is a folder";
  if (!S_ISREG(st.st_mode)) return "it is a device, FIFO or socket, not a regular file";
  for (const InputFile& in : g_inputs)
    if (st.st_dev == in.dev && st.st_ino == in.ino) return "it is an input of this command";
  return "";
}

// The temporary of path is ".STEM.tmp-XXXXXXXXXX" in path's folder, STEM the file name cut (at a
// UTF-8 character boundary) so that the whole fits in the folder's NAME_MAX.
constexpr std::size_t kRandomChars = 10;
constexpr std::string_view kTempMark = ".tmp-";

fs::path folder_of(const fs::path& target) {
  return target.parent_path().empty() ? fs::path(".") : target.parent_path();
}

std::string temporary_prefix(const fs::path& target) {
  const fs::path dir = folder_of(target);
  long name_max = ::pathconf(dir.c_str(), _PC_NAME_MAX);
  if (name_max <= 0) name_max = 255;
  const std::size_t room = std::size_t(name_max) - 1 - kTempMark.size() - kRandomChars;
  std::string stem = target.filename().string();
  if (stem.size() > room) {
    stem.resize(room);
    while (!stem.empty() && (static_cast<unsigned char>(stem.back()) & 0xC0) == 0x80) stem.pop_back();
    if (!stem.empty() && static_cast<unsigned char>(stem.back()) >= 0xC0) stem.pop_back();
  }
  return "." + stem + std::string(kTempMark);
}

// A temporary older than this was left by a run killed with SIGKILL (or a crash or power loss):
// no run writes one output for that long between creating its temporary and renaming it.
constexpr std::time_t kStaleSeconds = 600;

// Removes, in the folder of target, the temporaries of our exact naming for the same output
// (prefix + kRandomChars letters and digits) that this user owns and that are stale.
void remove_stale_temporaries(const fs::path& target, const std::string& prefix, bool directory) {
  const fs::path dir = folder_of(target);
  DIR* d = ::opendir(dir.c_str());
  if (!d) return;
  const std::time_t now = std::time(nullptr);
  while (const dirent* e = ::readdir(d)) {
    const std::string_view name(e->d_name);
    if (name.size() != prefix.size() + kRandomChars || name.substr(0, prefix.size()) != prefix) continue;
    bool ours = true;
    for (char c : name.substr(prefix.size())) ours = ours && std::isalnum(static_cast<unsigned char>(c));
    struct stat st {};
    const fs::path p = dir / std::string(name);
    if (!ours || ::lstat(p.c_str(), &st) != 0 || st.st_uid != ::geteuid() || now - st.st_mtime < kStaleSeconds) continue;
    std::error_code ec;
    if (directory ? S_ISDIR(st.st_mode) : S_ISREG(st.st_mode)) fs::remove_all(p, ec);
  }
  ::closedir(d);
}

// A new temporary for path: make(candidate) creates it exclusively and returns false if it
// already exists.
template <class Make>
std::string make_unique_temporary(const std::string& path, bool directory, Make make) {
  const fs::path target(path);
  const std::string prefix = temporary_prefix(target);
  remove_stale_temporaries(target, prefix, directory);
  static const char kChars[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  std::random_device device;
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string name = prefix;
    for (std::size_t k = 0; k < kRandomChars; ++k) name += kChars[device() % (sizeof kChars - 1)];
    const std::string candidate = (folder_of(target) / name).string();
    if (make(candidate)) return candidate;
    if (errno != EEXIST) fail(path, std::strerror(errno));
  }
  fail(path, "no free temporary name");
}

}  // namespace

AtomicOutput::AtomicOutput(const std::string& path) : path_(path) {
  if (fs::path(path).filename().empty()) fail(path, "not a file name");
  check_output_path(path);
  temp_ = make_unique_temporary(path, false, [&](const std::string& candidate) {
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
    if (n < 0) fail(path_, std::strerror(errno));
    if (n == 0) fail(path_, "nothing could be written");
    bytes.remove_prefix(size_t(n));
  }
}

void AtomicOutput::commit() {
  const int fd = fd_;
  fd_ = -1;
  if (::fsync(fd) != 0 && errno != EINVAL) {
    const int error = errno;
    ::close(fd);
    fail(path_, std::strerror(error));
  }
  if (::close(fd) != 0) fail(path_, std::strerror(errno));
  check_output_path(path_);  // again: the node may have appeared since the start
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
  if (const std::string why = refusal(path_); why == "it is an input of this command") fail(path_, why);
  temp_ = make_unique_temporary(path_, true, [](const std::string& candidate) { return ::mkdir(candidate.c_str(), 0777) == 0; });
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

std::string AtomicDirectory::with_target_path(std::string message) const {
  for (std::size_t at = message.find(temp_); at != std::string::npos; at = message.find(temp_, at + path_.size()))
    message.replace(at, temp_.size(), path_);
  return message;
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

void forget_input_files() { g_inputs.clear(); }

void register_input_file(const std::string& path) {
  struct stat st {};
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(path, ec);
  if (::stat(path.c_str(), &st) == 0 && !ec) g_inputs.push_back({st.st_dev, st.st_ino, canonical.string()});
}

void check_output_path(const std::string& path) {
  if (const std::string why = refusal(path); !why.empty()) fail(path, why);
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
