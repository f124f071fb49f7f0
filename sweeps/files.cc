#include "sweeps/files.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <filesystem>
#include <iostream>
#include <streambuf>
#include <sys/stat.h>
#include <unistd.h>

#include <ringtire/params.h>

namespace ringtire::files {
namespace fs = std::filesystem;

namespace {

std::string what_it_is(const struct stat& st) {
  if (S_ISDIR(st.st_mode)) return "a folder";
  if (S_ISCHR(st.st_mode)) return "a character device";
  if (S_ISBLK(st.st_mode)) return "a block device";
  if (S_ISFIFO(st.st_mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "not a regular file";
}

std::string folder_of(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? "." : parent.string();
}

void write_all_fd(int fd, const char* p, std::size_t n, int& error) {
  while (n > 0 && error == 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      error = errno;
      return;
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

}  // namespace

std::string errno_text(int err) { return std::strerror(err); }

void require_regular_file(const std::string& path, const std::string& what) {
  struct stat st {};
  if (path.empty()) throw InputError(what + ": the file name is empty");
  if (::stat(path.c_str(), &st) != 0) {
    throw InputError(what + " '" + path + "' cannot be read: " + errno_text(errno));
  }
  if (!S_ISREG(st.st_mode)) {
    throw InputError(what + " '" + path + "' is " + what_it_is(st) +
                     ", not a regular file");
  }
}

std::string read_regular_file(const std::string& path, const std::string& what,
                              std::size_t max_bytes) {
  require_regular_file(path, what);
  // O_NONBLOCK: a file replaced by a FIFO between the check and the open cannot block the run.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw InputError(what + " '" + path + "' cannot be read: " + errno_text(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError(what + " '" + path + "' is not a regular file");
  }
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes) {
    ::close(fd);
    throw InputError(what + " '" + path + "' is " + std::to_string(st.st_size) +
                     " bytes, larger than the limit of " + std::to_string(max_bytes) + " bytes");
  }
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  char buf[65536];
  while (true) {
    const ssize_t r = ::read(fd, buf, sizeof buf);
    if (r < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      throw InputError(what + " '" + path + "' cannot be read: " + errno_text(err));
    }
    if (r == 0) break;
    text.append(buf, static_cast<std::size_t>(r));
    if (text.size() > max_bytes) {  // the file grew while being read
      ::close(fd);
      throw InputError(what + " '" + path + "' is larger than the limit of " +
                       std::to_string(max_bytes) + " bytes");
    }
  }
  ::close(fd);
  return text;
}

OutputTarget resolve_output(const std::string& path, const std::string& what,
                            bool allow_passthrough) {
  OutputTarget t;
  if (path.empty() || path == "-") {
    t.kind = OutputKind::stdout_stream;
    return t;
  }
  t.path = path;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISREG(st.st_mode)) {
      // Follow a symbolic link: the link stays, its target is replaced.
      std::error_code ec;
      const fs::path real = fs::canonical(path, ec);
      if (!ec) t.path = real.string();
      return t;
    }
    if (allow_passthrough && (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode))) {
      t.kind = OutputKind::passthrough;
      return t;
    }
    throw InputError(what + " '" + path + "' is " + what_it_is(st) +
                     (S_ISDIR(st.st_mode) ? " (Is a directory)" : "") +
                     ": give the name of a regular file to write");
  }
  if (errno != ENOENT) {
    throw InputError(what + " '" + path + "' cannot be used: " + errno_text(errno));
  }
  const std::string folder = folder_of(path);
  struct stat dst {};
  if (::stat(folder.c_str(), &dst) != 0) {
    throw InputError(what + " '" + path + "': the folder '" + folder +
                     "' does not exist (" + errno_text(errno) + ")");
  }
  if (!S_ISDIR(dst.st_mode)) {
    throw InputError(what + " '" + path + "': '" + folder + "' is not a folder");
  }
  return t;
}

void require_not_an_input(const std::string& output, const std::string& what,
                          const std::vector<std::pair<std::string, std::string>>& inputs) {
  struct stat out {};
  if (output.empty() || output == "-" || ::stat(output.c_str(), &out) != 0) return;
  for (const auto& [description, path] : inputs) {
    struct stat in {};
    if (path.empty() || ::stat(path.c_str(), &in) != 0) continue;
    if (in.st_dev == out.st_dev && in.st_ino == out.st_ino) {
      throw InputError(what + " '" + output + "' is the " + description + " '" + path +
                       "', one of the inputs of this run: writing it would destroy the input; "
                       "choose another output name");
    }
  }
}

std::string temp_path(const std::string& path) {
  const fs::path p(path);
  std::string name = ".";
  name += p.filename().string();
  name += ".tmp.";
  name += std::to_string(::getpid());
  return (p.parent_path() / name).string();
}

void check_writable_location(const std::string& path, const std::string& what) {
  const std::string probe = temp_path(path);
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw InputError(what + " '" + path + "' cannot be written: creating a file in '" +
                     folder_of(path) + "' failed: " + errno_text(errno));
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

int remove_stale_temps(const std::string& path) {
  const fs::path p(path);
  std::string prefix = ".";
  prefix += p.filename().string();
  prefix += ".tmp.";
  const std::string folder = folder_of(path);
  int removed = 0;
  DIR* dir = ::opendir(folder.c_str());
  if (dir == nullptr) return 0;
  while (const dirent* e = ::readdir(dir)) {
    const std::string name = e->d_name;
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string pid = name.substr(prefix.size());
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    if (pid == std::to_string(::getpid())) continue;
    if (::unlink((fs::path(folder) / name).c_str()) == 0) ++removed;
  }
  ::closedir(dir);
  return removed;
}

void fault_point(const char* name) {
  const char* fault = std::getenv("RINGTIRE_FAULT");
  if (fault != nullptr && std::strcmp(fault, name) == 0) ::kill(::getpid(), SIGKILL);
}

void sync_file(const std::string& path, const std::string& target) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  int err = fd < 0 ? errno : 0;
  if (fd >= 0) {
    if (::fsync(fd) != 0) err = errno;
    ::close(fd);
  }
  if (err != 0) {
    throw std::runtime_error("writing '" + target + "' failed: " + errno_text(err));
  }
}

void commit_temp(const std::string& tmp, const std::string& path) {
  fault_point("kill-before-rename");
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw std::runtime_error("renaming '" + tmp + "' to '" + path + "' failed: " +
                             errno_text(err));
  }
}

// ---- AtomicFile ---------------------------------------------------------------------------------

/// A stream buffer over a file descriptor that keeps the first write error's errno.
class AtomicFile::Buffer : public std::streambuf {
 public:
  explicit Buffer(int fd) : fd_(fd), data_(1 << 16) { setp(data_.data(), data_.data() + data_.size()); }
  int error() const { return error_; }
  bool drain() {
    write_all_fd(fd_, pbase(), static_cast<std::size_t>(pptr() - pbase()), error_);
    setp(data_.data(), data_.data() + data_.size());
    return error_ == 0;
  }

 protected:
  int_type overflow(int_type ch) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(ch, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(ch);
      pbump(1);
    }
    return traits_type::not_eof(ch);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  int fd_;
  int error_ = 0;
  std::vector<char> data_;
};

AtomicFile::AtomicFile(const OutputTarget& target, const std::string& what) : target_(target) {
  if (target_.kind == OutputKind::stdout_stream) return;
  if (target_.kind == OutputKind::passthrough) {
    // A FIFO without a reader fails at once (ENXIO) instead of blocking the run.
    fd_ = ::open(target_.path.c_str(), O_WRONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd_ >= 0) ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
  } else {
    tmp_ = temp_path(target_.path);
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  }
  if (fd_ < 0) {
    throw InputError(what + " '" + target_.path + "' cannot be written: " + errno_text(errno));
  }
  buf_ = std::make_unique<Buffer>(fd_);
  os_ = std::make_unique<std::ostream>(buf_.get());
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !tmp_.empty()) ::unlink(tmp_.c_str());
}

std::ostream& AtomicFile::stream() { return os_ ? *os_ : std::cout; }

void AtomicFile::commit() {
  if (target_.kind == OutputKind::stdout_stream) {
    flush_stdout();
    committed_ = true;
    return;
  }
  os_->flush();
  buf_->drain();
  int err = buf_->error();
  if (err == 0 && target_.kind == OutputKind::regular && ::fsync(fd_) != 0) err = errno;
  if (::close(fd_) != 0 && err == 0) err = errno;
  fd_ = -1;
  if (err != 0) {
    if (!tmp_.empty()) ::unlink(tmp_.c_str());
    throw std::runtime_error("writing '" + target_.path + "' failed: " + errno_text(err));
  }
  if (target_.kind == OutputKind::regular) commit_temp(tmp_, target_.path);
  committed_ = true;
}

void write_file_atomically(const std::string& path, const std::string& content,
                           const std::string& what) {
  AtomicFile f(resolve_output(path, what, false), what);
  f.stream() << content;
  f.commit();
}

void flush_stdout() {
  std::cout.flush();
  errno = 0;
  const bool failed = std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout;
  if (failed) {
    int err = errno;
    if (err == 0) {
      // The buffered data was dropped at an earlier failed write, and its errno with it: the
      // output is broken already, so one more byte asks the system for the reason.
      if (::write(STDOUT_FILENO, "\n", 1) < 0) err = errno;
    }
    throw std::runtime_error("writing to standard output failed: " +
                             (err != 0 ? errno_text(err) : std::string("write error")));
  }
}

}  // namespace ringtire::files
