#pragma once
// Safe file access for every front end (cli, sweeps, reports): inputs that are regular files of
// bounded size, outputs written under a temporary name and renamed into place only when complete,
// never over a device, FIFO or folder, never over one of the run's own inputs, and every failure
// reported with the operating system's reason ("No space left on device", "Is a directory").
//
// Errors: InputError (exit 2) for a path that cannot serve (a folder given as a file, a missing
// folder, an output that is an input); std::runtime_error (exit 1) for a failure while writing.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace ringtire::files {

/// Largest input text file read into memory (parameter files, sweep specs, measured CSV) [bytes].
inline constexpr std::size_t kMaxInputBytes = 64u << 20;

/// strerror(err), e.g. "No space left on device".
std::string errno_text(int err);

/// Reads a regular file of at most max_bytes. InputError naming `what`, the path and the reason
/// for a missing file, a folder, a device, a FIFO (never opened, so it cannot block) or a file
/// that is too large.
std::string read_regular_file(const std::string& path, const std::string& what,
                              std::size_t max_bytes = kMaxInputBytes);
/// The same checks without reading (for files that a library opens itself, such as HDF5).
void require_regular_file(const std::string& path, const std::string& what);

/// Where an output path leads.
enum class OutputKind {
  stdout_stream,  ///< "" or "-"
  regular,        ///< a new file, or an existing regular file (replaced atomically)
  passthrough,    ///< an existing character device or FIFO: written through, never replaced
};
struct OutputTarget {
  OutputKind kind = OutputKind::regular;
  std::string path;  ///< the file that is written: a symbolic link is followed to its target
};
/// Checks an output path before any work. `allow_passthrough`: whether a character device or FIFO
/// may be written through (text outputs); otherwise, like a folder, block device or socket, it is
/// refused with an InputError naming `what` (e.g. "--output"), the path and what it is.
/// A new file's folder must exist.
OutputTarget resolve_output(const std::string& path, const std::string& what,
                            bool allow_passthrough);

/// InputError when `output` is the same file (device and inode) as one of the inputs
/// ({description, path}); missing inputs and a missing output are fine.
void require_not_an_input(const std::string& output, const std::string& what,
                          const std::vector<std::pair<std::string, std::string>>& inputs);

/// The temporary name of an output: ".NAME.tmp.PID" beside it.
std::string temp_path(const std::string& path);
/// Creates and removes a temporary file beside `path`, so that an output that cannot be written
/// (read-only or missing folder, no permission) is reported before any work; InputError with the
/// reason.
void check_writable_location(const std::string& path, const std::string& what);
/// Removes the temporary files ".NAME.tmp.*" that runs killed while writing `path` left behind.
/// Only for a caller that holds the run's lock on this output. Returns how many were removed.
int remove_stale_temps(const std::string& path);
/// Makes a finished file durable (fsync) before it is renamed; runtime_error "writing 'TARGET'
/// failed: REASON".
void sync_file(const std::string& path, const std::string& target);
/// Renames a finished temporary file onto its final path (runtime_error with the reason).
void commit_temp(const std::string& tmp, const std::string& path);

/// Testing aid: the environment variable RINGTIRE_FAULT=kill-before-rename makes a writer kill
/// its own process (SIGKILL) right before the final rename of an output.
void fault_point(const char* name);

/// An output file: a temporary file beside the target that commit() makes durable (fsync) and
/// renames into place; destroyed without commit() it is removed. A passthrough target (character
/// device, FIFO) is written directly. Every write error is kept with its errno and reported by
/// commit() as "writing 'PATH' failed: REASON".
class AtomicFile {
 public:
  AtomicFile(const OutputTarget& target, const std::string& what);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream();
  void commit();
  const std::string& path() const { return target_.path; }

 private:
  class Buffer;
  OutputTarget target_;
  std::string tmp_;
  int fd_ = -1;
  std::unique_ptr<Buffer> buf_;
  std::unique_ptr<std::ostream> os_;
  bool committed_ = false;
};

/// Writes a whole text file atomically (temporary file, fsync, rename).
void write_file_atomically(const std::string& path, const std::string& content,
                           const std::string& what);

/// Flushes standard output and reports a failed write (a full disk, a closed pipe) as a
/// runtime_error "writing to standard output failed: REASON".
void flush_stdout();

}  // namespace ringtire::files
