// The one output path of the program: every file hymesh writes (meshes, PNG, SVG, GIF, MP4,
// statistics, lesson folders, figures) is written under an unpredictable temporary name in the
// target's directory (created with O_CREAT|O_EXCL|O_NOFOLLOW, never an existing file or a
// symlink) and renamed over the target only when complete. A failure removes the temporary, and
// so does SIGINT, SIGTERM or SIGHUP once install_output_cleanup_on_signals() has run: an
// interrupted or failed run leaves neither a partial file nor a temporary behind; only SIGKILL
// (or a crash) does, and the next write of the same output removes such a temporary once it is
// stale (ours by its exact name, owned by this user, untouched for 10 minutes).
// An output is never an existing non-regular node (device, FIFO, socket, folder: the rename
// would replace the node) nor one of the run's inputs (register_input_file), compared by device
// and inode and by canonical path. The temporary's name is cut to fit NAME_MAX.
#pragma once
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>
#include <sys/types.h>

namespace hymesh {

// An output that could not be written: "PATH: cannot write (reason)".
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A file being written: a new temporary next to `path`, open for writing (fd()), renamed to
// `path` by commit(); removed by the destructor if not committed.
class AtomicOutput {
 public:
  explicit AtomicOutput(const std::string& path);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_; }
  int fd() const { return fd_; }
  void write(std::string_view bytes);  // all of them, or OutputError
  void commit();                       // closes and renames over path(); OutputError on failure

 private:
  std::string path_, temp_;
  int fd_ = -1;
  int slot_ = -1;  // in the table of temporaries removed on a signal
};

// A directory being filled: a new temporary directory next to `path`; commit() moves it to
// `path`, replacing an existing directory there only if replaceable_old() accepted it (checked
// again at commit). Files are written inside with write_file_atomically(dir.file(NAME), ...) or
// an AtomicOutput on dir.file(NAME). Removed with its files if not committed.
class AtomicDirectory {
 public:
  // replaceable_old(dir): may an existing directory at path be replaced (its files deleted)?
  AtomicDirectory(const std::string& path, bool (*replaceable_old)(const std::string& dir));
  ~AtomicDirectory();
  AtomicDirectory(const AtomicDirectory&) = delete;
  AtomicDirectory& operator=(const AtomicDirectory&) = delete;

  // The path of the file NAME inside the temporary directory, registered for removal on a signal.
  std::string file(const std::string& name);
  const std::string& temp_path() const { return temp_; }
  // message with the temporary folder's path replaced by the folder's own (for errors).
  std::string with_target_path(std::string message) const;
  void commit();

 private:
  void remove_all() noexcept;
  std::string path_, temp_;
  bool (*replaceable_)(const std::string&);
  int slot_ = -1;
  std::vector<int> file_slots_;
  bool committed_ = false;
};

// Records a file the run reads, so that no output replaces it.
void register_input_file(const std::string& path);
// Empties that list (a new run in the same process, as in the command-line fuzz target).
void forget_input_files();
// Throws OutputError "PATH: cannot write (why)" if path is an input or an existing node other
// than a regular file.
void check_output_path(const std::string& path);

// Writes bytes to path through an AtomicOutput. Throws OutputError on failure.
void write_file_atomically(const std::string& path, std::string_view bytes);

// While a child process writes into a temporary (ffmpeg), a signal also kills it and waits for
// it before the temporaries are removed.
void register_child_for_signals(pid_t pid);
void unregister_child_for_signals(pid_t pid);

// Installs the SIGINT/SIGTERM/SIGHUP handler that removes the pending temporaries and then dies
// of the signal; also ignores SIGPIPE, so a child that stops reading is an error, not a death.
void install_output_cleanup_on_signals();

}  // namespace hymesh
