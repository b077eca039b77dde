#include "io/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <string>
#include <thread>

#include <fmt/format.h>

namespace armfit {

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, std::string_view step, int err) {
  throw std::runtime_error(fmt::format("cannot lock the results folder: {}: {}: {}", file.string(), step,
                                       std::strerror(err)));
}

/// The pid the holder wrote; 0 when none is there (yet).
long read_pid(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  if (n <= 0) return 0;
  char* end = nullptr;
  const long pid = std::strtol(buf, &end, 10);
  return pid > 0 && end && *end == '\n' ? pid : 0;
}

}  // namespace

FolderLock::FolderLock(std::filesystem::path lock_file) : file_(std::move(lock_file)) {
  for (int attempt = 0;; ++attempt) {
    const int fd = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd < 0) fail(file_, "cannot open the lock file", errno);
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      if (err != EWOULDBLOCK) {
        ::close(fd);
        fail(file_, "flock failed", err);
      }
      // The holder writes its pid right after locking: give it a moment to do so.
      long holder = read_pid(fd);
      for (int i = 0; holder == 0 && i < 20; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        holder = read_pid(fd);
      }
      ::close(fd);
      throw FolderLocked(holder ? fmt::format("another armfit run (pid {}) is writing it (lock file {})", holder,
                                              file_.string())
                                : fmt::format("another process holds its lock file {}", file_.string()),
                         holder);
    }
    // Locked; but the holder may have removed the file between our open and our flock:
    // then our lock is on a name that no longer exists, and a third run could lock a new
    // file. Only a lock on the file the name now refers to counts.
    struct stat mine {}, named {};
    if (::fstat(fd, &mine) == 0 && ::stat(file_.c_str(), &named) == 0 && mine.st_dev == named.st_dev &&
        mine.st_ino == named.st_ino) {
      fd_ = fd;
      break;
    }
    ::close(fd);
    if (attempt >= 100) fail(file_, "the lock file keeps being replaced", EAGAIN);
  }
  const std::string pid = fmt::format("{}\n", ::getpid());
  // Best effort: without the pid a second run still finds the folder locked.
  if (::ftruncate(fd_, 0) == 0) {
    [[maybe_unused]] const ssize_t n = ::pwrite(fd_, pid.data(), pid.size(), 0);
  }
}

FolderLock::~FolderLock() {
  if (fd_ < 0) return;
  ::unlink(file_.c_str());  // while still locked: see the constructor
  ::close(fd_);
}

}  // namespace armfit
