// The results folder of a run, replaced as a whole: the run writes into a fresh staging
// folder beside it, `.NAME.staging.PID`, and only a run that completes moves it into place
// (an atomic exchange of the two folders). An interrupted run keeps an earlier complete
// result and puts its own beside it as NAME.interrupted. A lock beside the folder,
// `.NAME.lock`, keeps a second run out. So the folder holds one run's files, all complete:
// an earlier complete result is never replaced by a partial one, never mixed with another
// run's files, and survives a kill, a failure and a full disk.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "../io/input_error.hpp"

namespace armfit {

class FolderLock;

/// The folder cannot be used, and nothing was touched: another run holds its lock, or it
/// (or its NAME.interrupted) holds files armfit did not write.
class ResultsFolderRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The results could not be written completely (a full disk, an I/O error, a figure that
/// failed); the staging folder is removed and the earlier result is left as it was.
class ResultsNotWritten : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where a run's results went.
struct PublishedResults {
  std::filesystem::path folder;   ///< as the user would name it (from the given path)
  bool beside_earlier = false;    ///< interrupted, put beside the earlier complete result
  std::filesystem::path earlier;  ///< that earlier result's folder (when beside_earlier)
};

class ResultsFolder {
 public:
  /// Opens `folder` (as given, e.g. results/P1 or --out DIR) for a run, before any work:
  /// checks that it is a folder (or absent) holding only armfit's files, creates its parent,
  /// takes the lock, removes staging folders that killed runs left, creates a fresh staging
  /// folder. Throws InputError when the folder cannot be created (a file in the way),
  /// ResultsFolderRefused when it is locked or holds foreign files.
  explicit ResultsFolder(const std::filesystem::path& folder);
  /// Removes the staging folder unless it was published, then releases the lock.
  ~ResultsFolder();
  ResultsFolder(const ResultsFolder&) = delete;
  ResultsFolder& operator=(const ResultsFolder&) = delete;

  /// The folder the run writes into.
  const std::filesystem::path& staging() const { return staging_; }
  /// The results folder as given (for messages).
  const std::filesystem::path& given() const { return given_; }

  /// Checks every staged file complete (io/complete_file.hpp), then moves the staging
  /// folder into place: over the results folder for a complete run (an earlier
  /// NAME.interrupted is removed as superseded), and for an interrupted one too unless the
  /// results folder holds a complete result (result.json with "interrupted": false), which
  /// it keeps: then it goes to NAME.interrupted (replacing an earlier interrupted result
  /// there, never a complete one). Throws ResultsNotWritten when a file is incomplete or the
  /// move fails; the earlier result is then intact.
  PublishedResults publish(bool interrupted);

  /// `message` with what happened to the results folder: for a failure while writing
  /// (a full disk: says so, with the free space).
  std::string not_written_message(const std::string& message) const;

 private:
  std::filesystem::path given_;        ///< as the user gave it, trailing separator removed
  std::filesystem::path folder_;       ///< absolute, symlinks resolved
  std::filesystem::path interrupted_;  ///< folder_ + ".interrupted"
  std::filesystem::path staging_;
  std::unique_ptr<FolderLock> lock_;
  bool published_ = false;
};

/// True when `dir` holds a complete result: a result.json that parses and says
/// "interrupted": false.
bool holds_complete_result(const std::filesystem::path& dir);

/// Runs a writer into the staging folder; a failure (a full disk, gnuplot) becomes
/// ResultsNotWritten, saying that the earlier result is kept. Bad input stays InputError.
template <class Write>
void staged(const ResultsFolder& folder, Write&& write) {
  try {
    write();
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw ResultsNotWritten(folder.not_written_message(e.what()));
  }
}

}  // namespace armfit
