// What the recordings stage writes into a results folder: the trial decisions (JSON), the
// averaged trajectory per configuration (CSV) and one figure per configuration (PNG).
#pragma once

#include <filesystem>
#include <string>

#include "../recordings/session.hpp"

namespace armfit {

/// File-name stem of a configuration, e.g. "exp2_1kg".
std::string configuration_stem(Experiment e, double load_kg);

/// Writes recordings.json, measured_<stem>.csv and recordings_<stem>.png into `dir` (created
/// if missing), each atomically. Throws std::runtime_error naming the file on failure.
void write_recordings_report(const std::filesystem::path& dir, const std::string& subject,
                             const RecordingsResult& r);

}  // namespace armfit
