// Elbow-angle recordings as CSV: angles computed elsewhere from marker data (journal sec.
// 4.5), goniometer and IMU exports, or a simulated trajectory cut to two columns.
//
//   # optional comment lines (and blank lines) before the header
//   t,theta
//   -0.010,1.5708
//   -0.005,1.5708
//   0.000,1.5708      <- t,theta files: release at t = 0; samples before it are the rest
//   0.005,1.5702
//   ...
//
// Any other header names its time and angle columns, with their units: `time,angle_deg`,
// `t_ms,theta`, `Time (s),Elbow [deg]`, or more columns of which the subject file's
// `columns:` names two. Such files keep their own clock: the release is then found from the
// motion, or given (recordings/trial.hpp, io/recording_entry.hpp ReleaseSpec).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "../io/input_error.hpp"
#include "../io/recording_entry.hpp"

namespace armfit {

/// One angle recording, sample i at time t[i] [s] with elbow angle theta[i] [rad], read from
/// 1-based file line line[i].
struct AngleRecording {
  std::string file;            ///< where it came from, for messages
  std::vector<double> t;       ///< [s] on the file's clock, strictly increasing, on a uniform grid (holes allowed)
  std::vector<double> theta;   ///< [rad]
  std::vector<int> line;       ///< 1-based file line of each sample
  double rate_hz = 0;          ///< grid spacings / (t.back() - t.front())
  /// The header was exactly `t,theta`: the file's t = 0 is the release (the format's contract).
  bool release_at_zero = false;
  std::string time_column = "t", angle_column = "theta";  ///< the columns read
  double time_unit_s = 1;      ///< seconds per unit of the time column
  double angle_unit_rad = 1;   ///< radians per unit of the angle column
};

/// Time column names found without a subject file's `columns:` (case-insensitive, a unit
/// suffix `_s`, `_ms`, ` (s)`, ` [ms]` allowed): t, time, timestamp.
/// Angle column names: theta, angle, elbow, elbow_angle, elbow_flex, elbow_flexion,
/// flexion (unit suffix `_deg`, `_rad`, ` (deg)`, ` [rad]`).
/// Without a unit in the name or the subject file: seconds and radians.

/// Reads an angle CSV. The header `t,theta` (seconds, radians) has at least one sample at or
/// after t = 0, the release. Another header: the columns `columns` names (or, unnamed, those
/// found by the names above; several candidates or none: an InputError listing the header and
/// saying how to name them), units from `columns`, else from the names. Every row has the
/// header's number of cells (trailing empty cells aside); the two columns read must be numbers,
/// other columns are not looked at. t must be strictly increasing and on a uniform grid (each
/// step a whole number m of the median step, within 1e-6 relative of m steps; rate_hz
/// inferred; a step of m > 1 is a hole of m - 1 missing samples, which the trial's quality
/// control judges like deleted rows), with at least 2 samples. Blank lines, CRLF, a UTF-8 byte
/// order mark, trailing empty cells and '#' comment lines before the header are tolerated.
/// |theta| > 2 pi is rejected as not an angle in radians (degrees?), a rate outside
/// [csv_detail::min_rate_hz, max_rate_hz] as a wrong time base. Throws InputError (file, line,
/// field: the column's name, reason).
AngleRecording read_angle_csv(const std::filesystem::path& file, const AngleColumns& columns = {});

/// Parses text already in memory (`file` is used for messages only). The same rules.
AngleRecording parse_angle_csv(std::string_view text, const std::string& file, const AngleColumns& columns = {});

/// True when the first line after '#' comments and blank lines is a CSV header naming a time
/// and an angle column as above (or the columns of `columns`): an angle CSV, not a Vicon export.
bool looks_like_angle_csv(std::string_view text, const AngleColumns& columns = {});

/// The sampling rate [Hz] of samples at times `t` [s] (strictly increasing; sample i read
/// from 1-based file line line[i]) that lie on a uniform grid: each step a whole number m of
/// the median step, within 1e-6 relative of m steps or within `time_rounding_s` [s],
/// whichever is larger (the rounding of times printed with few decimals: OpenSim's Storage
/// writes 8, which at 120 Hz is 1.2e-6 of a step), m > 1 a hole of m - 1 missing samples, at
/// most a million; the rate is the number of grid spacings over
/// t.back() - t.front(). The rule of every angle recording (read_angle_csv, storage_angle).
/// Throws InputError(file, line of the offending sample, field, reason) for a non-uniform
/// step, a hole of more than a million steps, or a rate outside [csv_detail::min_rate_hz,
/// max_rate_hz] (messages name the time column as `field`, e.g. "t = 0.0101 is ...");
/// std::invalid_argument when t has fewer than 2 samples or line a different size.
double uniform_grid_rate(const std::vector<double>& t, const std::vector<int>& line, const std::string& file,
                         const std::string& field, double time_rounding_s = 0);

}  // namespace armfit
