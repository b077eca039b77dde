// One run at a time per results folder: an exclusive flock(2) on a lock file, which holds
// the pid of the run that has it, so that a second run can say who is writing.
#pragma once

#include <filesystem>
#include <stdexcept>

namespace armfit {

/// Thrown when another process holds the lock.
class FolderLocked : public std::runtime_error {
 public:
  FolderLocked(const std::string& what, long holder) : std::runtime_error(what), holder_(holder) {}
  /// The pid written by the holder; 0 when it could not be read.
  long holder() const { return holder_; }

 private:
  long holder_;
};

/// Holds an exclusive lock on `lock_file` (created when missing) for its lifetime, with this
/// process's pid written into it. The lock dies with the process (SIGKILL included); the
/// file is removed on release, while still locked, and a run that locked a file just removed
/// by its holder retries on the new one, so two runs never both hold "the" lock. The
/// descriptor is not inherited by children (gnuplot).
class FolderLock {
 public:
  /// Throws FolderLocked (naming the lock file and the holder's pid) when another process
  /// holds the lock, std::runtime_error when the file cannot be opened or locked.
  explicit FolderLock(std::filesystem::path lock_file);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  int fd_ = -1;
};

}  // namespace armfit
