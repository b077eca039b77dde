// write-temporary, fsync, rename: rename(2) within one directory is atomic, so readers and a
// crash see the old contents or the new, never a mixture.
#include "io/atomic_file.hpp"

#include "io/stale_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <stdexcept>
#include <string>
#include <system_error>

#include <fmt/format.h>

namespace armfit {
namespace {

std::string os_reason(int err) { return std::generic_category().message(err); }

[[noreturn]] void fail(const std::filesystem::path& file, std::string_view step, int err) {
  throw std::runtime_error(fmt::format("cannot write {}: {}: {}", file.string(), step, os_reason(err)));
}

/// Closes the descriptor and removes the temporary unless released (the success path).
class Temporary {
 public:
  Temporary(int fd, std::filesystem::path path) : fd_(fd), path_(std::move(path)) {}
  Temporary(const Temporary&) = delete;
  Temporary& operator=(const Temporary&) = delete;
  ~Temporary() {
    if (fd_ >= 0) ::close(fd_);
    if (!released_) ::unlink(path_.c_str());
  }
  int fd() const { return fd_; }
  const std::filesystem::path& path() const { return path_; }
  /// Closes the descriptor, reporting the error close(2) may be the first to see (NFS, quota).
  int close() {
    const int rc = ::close(fd_);
    fd_ = -1;
    return rc == 0 ? 0 : errno;
  }
  void release() { released_ = true; }

 private:
  int fd_;
  std::filesystem::path path_;
  bool released_ = false;
};

/// O_EXCL on a fresh name rather than mkstemp: mkstemp forces mode 0600, whereas open's mode
/// argument lets the umask give the file the permissions any other new file would get.
Temporary create_temporary(const std::filesystem::path& file) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path dir = file.parent_path().empty() ? "." : file.parent_path();
  for (int attempt = 0;; ++attempt) {
    const std::filesystem::path tmp =
        dir / fmt::format(".{}.tmp.{}.{}", file.filename().string(), ::getpid(), counter++);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) return Temporary(fd, tmp);
    const int err = errno;
    if (err != EEXIST || attempt >= 100) {
      fail(file, fmt::format("cannot create a temporary file in {}", dir.string()), err);
    }
  }
}

void write_all(const std::filesystem::path& file, int fd, std::string_view contents) {
  const char* p = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(file, "writing the temporary file failed", errno);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

/// Makes the rename itself durable. Best effort: the rename has already happened, so the
/// contract (old or new file, never a partial one) holds whatever this returns, and some
/// filesystems do not support fsync on directories.
void sync_directory(const std::filesystem::path& file) {
  const std::filesystem::path dir = file.parent_path().empty() ? "." : file.parent_path();
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

/// Removes the temporaries of `file` that a killed writer left behind: `.NAME.tmp.PID.N` in
/// the same directory whose PID is no running process (a live one may be writing it; our
/// own are never stale while we run). SIGKILL or a power cut can leave such a file; the
/// next run that writes `file` removes it. Best effort: errors are ignored.
void remove_stale_temporaries(const std::filesystem::path& file) {
  const std::filesystem::path dir = file.parent_path().empty() ? "." : file.parent_path();
  const std::string prefix = "." + file.filename().string() + ".tmp.";
  std::error_code ec;
  std::filesystem::directory_iterator it(dir, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    // PID.N, both decimal
    const std::string rest = name.substr(prefix.size());
    const std::size_t dot = rest.find('.');
    if (dot == 0 || dot == std::string::npos || dot + 1 == rest.size()) continue;
    if (rest.find_first_not_of("0123456789.") != std::string::npos || rest.find('.', dot + 1) != std::string::npos)
      continue;
    if (dot > 9) continue;  // not a pid_t
    const long pid = std::stol(rest.substr(0, dot));
    if (pid <= 0 || pid == ::getpid()) continue;
    if (!process_is_gone(pid)) continue;  // alive (or not ours to judge)
    std::error_code rm;
    std::filesystem::remove(it->path(), rm);
  }
}

}  // namespace

void write_file_atomically(const std::filesystem::path& file, std::string_view contents) {
  if (file.filename().empty()) {
    throw std::runtime_error(fmt::format("cannot write {}: not a file name", file.string()));
  }
  Temporary tmp = create_temporary(file);
  struct stat old {};
  if (::stat(file.c_str(), &old) == 0 && S_ISREG(old.st_mode)) {
    if (::fchmod(tmp.fd(), old.st_mode & 07777) != 0) {
      fail(file, "cannot copy the permissions of the existing file", errno);
    }
  }
  write_all(file, tmp.fd(), contents);
  if (::fsync(tmp.fd()) != 0) fail(file, "fsync of the temporary file failed", errno);
  // The size on disk, checked before the rename: the file is complete or is not renamed.
  struct stat written {};
  if (::fstat(tmp.fd(), &written) != 0) fail(file, "cannot check the temporary file's size", errno);
  if (static_cast<std::uintmax_t>(written.st_size) != contents.size()) {
    throw std::runtime_error(fmt::format("cannot write {}: the temporary file has {} of {} bytes",
                                         file.string(), written.st_size, contents.size()));
  }
  if (const int err = tmp.close(); err != 0) fail(file, "closing the temporary file failed", err);
  if (::rename(tmp.path().c_str(), file.c_str()) != 0) {
    const int err = errno;
    fail(file, fmt::format("cannot rename {} over it", tmp.path().filename().string()), err);
  }
  tmp.release();
  sync_directory(file);
  remove_stale_temporaries(file);
}

}  // namespace armfit
