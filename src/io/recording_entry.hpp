// One entry of a subject file's `recordings:` list.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "armfit/experiment.hpp"

namespace armfit {

struct RecordingEntry {
  std::filesystem::path file;     ///< resolved against the subject file's folder
  std::string file_as_written;    ///< as in the subject file, for messages and results
  Experiment experiment = Experiment::flexion_horizontal;
  double load_kg = 0;             ///< hand load [kg], >= 0
  /// true: forced out; false: forced in (overrides the automatic quality control);
  /// absent: quality control decides.
  std::optional<bool> exclude;
  std::string note;               ///< free text from the subject file
  int line = 0;                   ///< line of the entry in the subject file
};

}  // namespace armfit
