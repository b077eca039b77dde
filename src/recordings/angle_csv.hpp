// Plain elbow-angle recordings: a CSV of t [s] and theta [rad], e.g. angles computed
// elsewhere from marker data (journal sec. 4.5) or a simulated trajectory cut to two columns.
//
//   # optional comment lines (and blank lines) before the header
//   t,theta
//   -0.010,1.5708
//   -0.005,1.5708
//   0.000,1.5708      <- release at t = 0; samples before it are the rest before release
//   0.005,1.5702
//   ...
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "../io/input_error.hpp"

namespace armfit {

/// One angle recording, sample i at time t[i] [s] (release at t = 0) with elbow angle
/// theta[i] [rad], read from 1-based file line line[i].
struct AngleRecording {
  std::string file;            ///< where it came from, for messages
  std::vector<double> t;       ///< [s], strictly increasing, on a uniform grid (holes allowed)
  std::vector<double> theta;   ///< [rad]
  std::vector<int> line;       ///< 1-based file line of each sample
  double rate_hz = 0;          ///< grid spacings / (t.back() - t.front())
};

/// Reads a CSV with the header `t,theta` (seconds, radians). t must be strictly increasing
/// and on a uniform grid (each step a whole number m of the median step, within 1e-6 relative
/// of m steps; rate_hz inferred; a step of m > 1 is a hole of m - 1 missing samples, which the
/// trial's quality control judges like deleted rows), with at least 2 samples and at least one at or after t = 0. Blank lines, CRLF,
/// a UTF-8 byte order mark, trailing empty cells and '#' comment lines before the header are
/// tolerated. |theta| > 2 pi is rejected as not an angle in radians (degrees?), a rate outside
/// [csv_detail::min_rate_hz, max_rate_hz] as a wrong time base. Throws InputError (file, line,
/// field "t" / "theta", reason).
AngleRecording read_angle_csv(const std::filesystem::path& file);

/// Parses text already in memory (`file` is used for messages only). The same rules.
AngleRecording parse_angle_csv(std::string_view text, const std::string& file);

}  // namespace armfit
