// OpenSim Storage files (.mot, .sto): a header ending in "endheader", a line of column labels
// with "time" first, then one row of numbers per time. OpenSim writes them for motions
// (inverse kinematics, simulations: joint angles in degrees or radians as inDegrees says),
// states and forces; armfit reads an elbow angle from them and writes its simulated and
// fitted trajectories in the same form for OpenSim to display.
//
//   elbow drop 3                  <- name (the first line, free text)
//   version=1
//   nRows=400
//   nColumns=3                    <- time included
//   inDegrees=yes
//   # any free comment lines; DataType=double, OpenSimVersion=4.5 and other key=value lines
//   endheader
//   time    elbow_flex    elbow_flex_speed
//   0       90            0
//   0.005   89.99         -4.1
//   ...
//
// Accepted variations (all seen in files OpenSim, SIMM and users write): LF, CRLF or CR line
// endings; a UTF-8 byte order mark; header lines padded with tabs and spaces, blank lines
// and free lines in the header (the SIMM block "# SIMM Motion File Header:", "datarows
// 121", ...); nr / nc for nRows / nColumns; inDegrees yes/no/y/n/true/false (any case), or
// a free line "Angles are in degrees." / "Angles are in radians."; blank lines after
// endheader; labels and cells separated by tabs (cells padded with spaces, as OpenSim
// writes "      0.00833333"; trailing tabs ignored), or, when the label line holds no tab,
// by runs of spaces; "time" in any case; NaN (any case) in a column other than time; blank
// lines at the end.
//
// Everything else is an InputError naming the file, the 1-based line and, where there is
// one, the field (the header key or the column label): no endheader, no label line, a first
// label other than time, an empty or duplicated label, nColumns or nRows disagreeing with
// the labels or the rows (OpenSim's own reader for version 1 files reads exactly nRows rows
// of nColumns numbers, so a file that disagrees is read differently by OpenSim), a version
// other than 1, 2 or 3 (1: Storage, 2 and 3: OpenSim 4's STOFileAdapter) or none, a
// DataType other than double, an inDegrees that is neither yes nor no, a row with too few
// or too many cells, a cell that is not a number, time not increasing, data after the
// blank line that ends the rows.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "../io/input_error.hpp"
#include "angle_csv.hpp"

namespace armfit {

/// The contents of one Storage file.
struct StorageTable {
  std::string file;                          ///< where it came from, for messages
  std::string name;                          ///< the name line (the header's first line unless key=value); may be empty
  std::vector<std::string> labels;           ///< column labels in file order; labels[0] is the time column ("time")
  std::vector<std::vector<double>> columns;  ///< columns[j][i]: column j at row i (columns[0]: time [s]); NaN where the file says NaN
  std::vector<int> line;                     ///< 1-based file line of each row
  bool in_degrees = false;                   ///< angles in degrees (inDegrees=yes); false when not given (OpenSim's default)
  bool in_degrees_given = false;             ///< the header said inDegrees (or "Angles are in ...")
  std::map<std::string, std::string> header; ///< every key=value header line, key and value trimmed
};

/// Reads a .mot/.sto file. The time column is finite and strictly increasing (not
/// necessarily uniform: OpenSim writes variable-step integrator output); other cells are
/// numbers or NaN. Throws InputError (file, line, field, reason) for a file that cannot be
/// read or is not a valid Storage file (the rules above; docs/opensim-files.md).
StorageTable read_storage(const std::filesystem::path& file);

/// Parses text already in memory (`file` is used for messages and StorageTable::file only).
/// The same rules as read_storage.
StorageTable parse_storage(std::string_view text, const std::string& file);

/// How storage_angle learns the unit of the angle column.
enum class AngleUnit {
  from_file,  ///< the header's inDegrees; an InputError when the header does not say
  degrees,    ///< the caller knows: degrees (an InputError if the header says radians)
  radians,    ///< the caller knows: radians (an InputError if the header says degrees)
};

/// The elbow angle of a Storage file as an AngleRecording: t [s] the file's time column
/// as it is (the file's clock: the release is found later, recordings/release_method.hpp),
/// time_column and angle_column the labels read, theta [rad] (degrees converted
/// when the unit is degrees), line the file line of each row, rate_hz from the uniform grid
/// rule of the angle CSV (uniform_grid_rate: holes allowed, non-uniform steps rejected),
/// with steps also allowed to be off by 2e-8 s (times printed with 8 decimals, as OpenSim's
/// Storage writes them: two such roundings).
/// The column is `column` when given (exact label); otherwise the label "elbow_flex", else
/// the one label whose coordinate name (the label, or COORD of an OpenSim 4 state path
/// "/jointset/JOINT/COORD/value") ends in "elbow_flex" or is elbow_flex_r / elbow_flex_l
/// (r_elbow_flex of arm26, elbow_flex_r of the full-body models; speeds such as
/// ".../elbow_flex/speed" or "elbow_flex_u" never match). Throws InputError: no such column
/// (the columns listed), several candidate columns (listed: name one), the unit unknown
/// (inDegrees missing and `unit` from_file: OpenSim assumes radians, but files written
/// without inDegrees in degrees exist, e.g. SIMM .mot files, so it is not guessed), the
/// unit given contradicting the header, a NaN in the column, |theta| > 2 pi (not an angle in
/// radians: the unit wrong?), fewer than 2 rows, a time grid that is not uniform or a rate
/// outside [1, 100000] Hz.
AngleRecording storage_angle(const StorageTable& table, const std::string& column = "",
                             AngleUnit unit = AngleUnit::from_file);

/// The text of an STO file that OpenSim reads (both its Storage class and its STOFileAdapter):
/// `name`, version=1, nRows, nColumns (time included), inDegrees=yes/no, endheader, the
/// labels tab-separated, then one row per time, LF line endings, every number in the
/// shortest form that reads back to the same double (parse_storage of the result gives
/// labels, columns, name and in_degrees back bit for bit). `columns[j]` is the column of
/// labels[j]; labels[0] must be "time", its column strictly increasing. Throws
/// std::invalid_argument for: no labels, labels[0] not "time", a label that is empty or holds
/// a space, tab or control character, a duplicated label, columns and labels of different
/// sizes, columns of different lengths or no rows, a value that is not finite (OpenSim's
/// Storage cannot read NaN back), time not strictly increasing, a name that is empty, holds
/// a control character or '=', starts or ends with a space, or is "endheader".
std::string format_storage(const std::vector<std::string>& labels, const std::vector<std::vector<double>>& columns,
                           const std::string& name, bool in_degrees);

}  // namespace armfit
