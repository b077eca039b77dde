#include "pipeline/results_folder.hpp"

#include <fcntl.h>
#include <stdio.h>  // renameat2
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "io/complete_file.hpp"
#include "io/folder_lock.hpp"
#include "io/input_error.hpp"

namespace armfit {

namespace fs = std::filesystem;

namespace {

fs::path without_trailing_separator(fs::path p) {
  while (!p.empty() && p.filename().empty() && p != p.root_path()) p = p.parent_path();
  return p;
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

/// A file armfit may have written into a results folder: a regular file of one of its kinds,
/// or one of its hidden temporaries (.NAME.tmp.PID.N, .NAME.PID.png.tmp).
bool armfit_kind(const fs::directory_entry& e) {
  std::error_code ec;
  if (!e.is_regular_file(ec) || e.is_symlink(ec)) return false;
  const std::string name = e.path().filename().string();
  if (name[0] == '.') return name.find(".tmp") != std::string::npos;
  const std::string ext = e.path().extension().string();
  return ext == ".json" || ext == ".csv" || ext == ".png" || ext == ".md" || ext == ".yaml" || ext == ".sto";
}

/// Why armfit may not replace `dir` as a whole, or "" when it may: absent, empty, or an
/// earlier result (recordings.json or result.json, and nothing but armfit's kinds of file).
std::string refusal(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(dir, ec))) return "";
  std::vector<std::string> foreign;
  bool armfit_result = false, empty = true;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    empty = false;
    const std::string name = it->path().filename().string();
    if (name == "recordings.json" || name == "result.json") armfit_result = true;
    if (!armfit_kind(*it)) foreign.push_back(name);
  }
  if (ec) return "cannot list it: " + ec.message();
  if (empty) return "";
  if (!foreign.empty()) {
    std::string list;
    for (std::size_t i = 0; i < foreign.size() && i < 3; ++i) list += (i ? ", " : "") + foreign[i];
    if (foreign.size() > 3) list += fmt::format(" and {} more", foreign.size() - 3);
    return fmt::format("it holds files armfit did not write ({})", list);
  }
  if (!armfit_result) return "it holds no armfit result (no recordings.json or result.json)";
  return "";
}

void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);  // best effort: some filesystems cannot sync a directory
  ::close(fd);
}

/// Throws ResultsNotWritten: `what` failed with `err`, then `say` adds what became of the folder.
template <class Say>
[[noreturn]] void move_failed(const Say& say, const std::string& what, int err) {
  throw ResultsNotWritten(say(fmt::format("{}: {}", what, std::strerror(err))));
}

}  // namespace

bool holds_complete_result(const fs::path& dir) {
  std::error_code ec;
  const fs::path file = dir / "result.json";
  if (!fs::is_regular_file(file, ec) || fs::file_size(file, ec) > (64u << 20)) return false;
  std::ifstream in(file, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return false;
  const auto it = j.find("interrupted");
  return it != j.end() && it->is_boolean() && !it->get<bool>();
}

ResultsFolder::ResultsFolder(const fs::path& folder) : given_(without_trailing_separator(folder)) {
  const std::string shown = given_.string();
  if (given_.empty()) throw InputError("--out", 0, "", "the results folder is an empty path");
  std::error_code ec;
  const fs::file_status st = fs::status(given_, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw InputError(shown, 0, "", "cannot create the results folder: " + std::make_error_code(std::errc::not_a_directory).message());
  if (!fs::exists(st) && fs::is_symlink(fs::symlink_status(given_, ec)))
    throw InputError(shown, 0, "", "cannot create the results folder: a symbolic link to nothing is in the way");
  folder_ = fs::exists(st) ? fs::canonical(given_, ec) : fs::weakly_canonical(fs::absolute(given_, ec), ec);
  if (ec) throw InputError(shown, 0, "", "cannot create the results folder: " + ec.message());
  const std::string name = folder_.filename().string();
  if (name.empty() || folder_ == folder_.root_path())
    throw InputError(shown, 0, "", "cannot use the root folder as the results folder");
  const fs::path parent = folder_.parent_path();
  if (fs::exists(parent, ec) && !fs::is_directory(parent, ec))
    throw InputError(shown, 0, "", "cannot create the results folder: " + std::make_error_code(std::errc::not_a_directory).message());
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent))
    throw InputError(shown, 0, "", "cannot create the results folder: " + (ec ? ec.message() : std::string("Not a directory")));
  interrupted_ = parent / (name + ".interrupted");

  try {
    lock_ = std::make_unique<FolderLock>(parent / ("." + name + ".lock"));
  } catch (const FolderLocked& e) {
    throw ResultsFolderRefused(fmt::format("{}: the results folder is in use: {}; nothing was changed (wait for that "
                                           "run to end, or give another --out)",
                                           shown, e.what()));
  } catch (const std::runtime_error& e) {
    throw InputError(shown, 0, "", e.what());
  }
  // Checked under the lock, so no other run changes the folders between check and publish.
  for (const fs::path& dir : {folder_, interrupted_}) {
    const std::string why = refusal(dir);
    if (!why.empty())
      throw ResultsFolderRefused(fmt::format(
          "{}: cannot replace {}: {}; armfit replaces its results folder as a whole, so it writes only into a new "
          "or empty folder or over an earlier armfit result; nothing was changed (move those files, or give "
          "another --out)",
          shown, dir == folder_ ? "this folder" : dir.filename().string(), why));
  }
  // Staging folders (and folders being replaced) of runs that were killed: whoever made
  // them no longer holds the lock, so nothing writes into them any more.
  const std::string staging_prefix = "." + name + ".staging.", replaced_prefix = "." + name + ".replaced.";
  std::vector<fs::path> stale;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string n = it->path().filename().string();
    const std::size_t k = starts_with(n, staging_prefix)    ? staging_prefix.size()
                          : starts_with(n, replaced_prefix) ? replaced_prefix.size()
                                                            : 0;
    // .NAME.staging.PID exactly (not the staging of a folder named NAME.staging.x)
    if (k && k < n.size() && n.find_first_not_of("0123456789", k) == std::string::npos) stale.push_back(it->path());
  }
  for (const fs::path& p : stale) fs::remove_all(p, ec);

  staging_ = parent / fmt::format("{}{}", staging_prefix, ::getpid());
  fs::create_directory(staging_, ec);
  if (ec) {
    const std::string why = ec.message();
    staging_.clear();
    throw InputError(shown, 0, "", fmt::format("cannot create the results folder: cannot create {}: {}",
                                               (parent / (staging_prefix + "PID")).string(), why));
  }
}

ResultsFolder::~ResultsFolder() {
  if (!published_ && !staging_.empty()) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
  lock_.reset();
}

std::string ResultsFolder::not_written_message(const std::string& message) const {
  std::string disk;
  struct statvfs vfs {};
  if (!staging_.empty() && ::statvfs(staging_.parent_path().c_str(), &vfs) == 0) {
    const unsigned long long free_bytes = static_cast<unsigned long long>(vfs.f_bavail) * vfs.f_frsize;
    if (free_bytes < (256u << 10))
      disk = fmt::format(" (the disk is full: {} kB free on the filesystem of {})", free_bytes >> 10,
                         staging_.parent_path().string());
  }
  return fmt::format("results not written: {}{}; {} is left as it was", message, disk, given_.string());
}

PublishedResults ResultsFolder::publish(bool interrupted) {
  std::error_code ec;
  // Every file complete before anything is replaced. Temporaries are not results: a
  // writer that failed may leave one only if it was killed, and then nothing publishes.
  std::vector<fs::path> files;
  for (fs::directory_iterator it(staging_, ec), end; !ec && it != end; it.increment(ec)) files.push_back(it->path());
  if (ec) throw ResultsNotWritten(not_written_message("cannot list " + staging_.string() + ": " + ec.message()));
  for (const fs::path& f : files) {
    const std::string name = f.filename().string();
    if (name[0] == '.') {
      fs::remove(f, ec);
      continue;
    }
    const std::string why = incomplete_reason(f);
    if (!why.empty())
      throw ResultsNotWritten(not_written_message(fmt::format("{} is incomplete: {}", (given_ / name).string(), why)));
  }
  sync_directory(staging_);

  const auto say = [this](const std::string& m) { return not_written_message(m); };
  PublishedResults out;
  const bool beside = interrupted && holds_complete_result(folder_);
  const fs::path target = beside ? interrupted_ : folder_;
  // NAME.interrupted may be the complete result of a subject of that name: never replace it.
  if (beside && holds_complete_result(interrupted_))
    throw ResultsNotWritten(say(fmt::format("{} holds a complete result, not an interrupted one, so the interrupted "
                                            "result cannot go there",
                                            interrupted_.string())));
  if (!fs::exists(fs::symlink_status(target, ec))) {
    if (::rename(staging_.c_str(), target.c_str()) != 0) {
      const int err = errno;
      move_failed(say, fmt::format("cannot rename {} to {}", staging_.string(), target.string()), err);
    }
  } else if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
    // One atomic step: the new result is in place; the old one is now at the staging name.
    fs::remove_all(staging_, ec);
  } else {
    // A filesystem without RENAME_EXCHANGE: two renames, with a moment in between in which
    // the folder is absent (the old one then waits under .NAME.replaced.PID).
    const int err = errno;
    if (err != EINVAL && err != ENOSYS && err != EOPNOTSUPP)
      move_failed(say, fmt::format("cannot exchange {} with {}", staging_.string(), target.string()), err);
    const fs::path replaced =
        target.parent_path() / fmt::format(".{}.replaced.{}", folder_.filename().string(), ::getpid());
    if (::rename(target.c_str(), replaced.c_str()) != 0) {
      const int err1 = errno;
      move_failed(say, fmt::format("cannot rename {} to {}", target.string(), replaced.string()), err1);
    }
    if (::rename(staging_.c_str(), target.c_str()) != 0) {
      const int err2 = errno;
      ::rename(replaced.c_str(), target.c_str());
      move_failed(say, fmt::format("cannot rename {} to {}", staging_.string(), target.string()), err2);
    }
    fs::remove_all(replaced, ec);
  }
  published_ = true;
  // A complete result supersedes the interrupted one of an earlier run (but not a complete
  // result that merely has that name).
  if (!interrupted && !holds_complete_result(interrupted_)) fs::remove_all(interrupted_, ec);
  sync_directory(folder_.parent_path());

  const std::string given_name = given_.filename().string();
  const bool plain = given_name != "." && given_name != ".." && !fs::is_symlink(fs::symlink_status(given_, ec));
  out.beside_earlier = beside;
  out.earlier = given_;
  out.folder = !beside ? given_ : plain ? given_.parent_path() / (given_name + ".interrupted") : interrupted_;
  return out;
}

}  // namespace armfit
