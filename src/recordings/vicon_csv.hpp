// Vicon Nexus CSV exports: reading the Trajectories section into MarkerData, and writing
// MarkerData in the same form.
//
// The Trajectories section, as Nexus writes it:
//
//   Trajectories
//   200
//   ,,P1:ShoTop,,,P1:ShoFro,,,...
//   Frame,Sub Frame,X,Y,Z,X,Y,Z,...
//   ,,mm,mm,mm,mm,mm,mm,...
//   1,0,102.5,-33.25,1450.125,...
//   ...
//   (blank line or end of file)
//
// Accepted variations: LF, CRLF or CR line endings; a UTF-8 byte order mark; lines padded
// with trailing commas (a line of only commas is blank); spaces around cells; other
// sections (Devices, Joints, Model Outputs, ...) before or after, skipped; a rate written
// `200` or `200.000000`; any subject prefix or none (stripped: `P1:ShoTop` -> `ShoTop`,
// the first marker's prefix kept in subject_prefix); units mm, cm or m, per column
// (converted to metres); a gap written as three empty cells (read as a NaN point); Sub
// Frame 0 or empty.
//
// Everything else is an InputError naming the file, the 1-based line and, where there is
// one, the field (`frame rate`, `marker names`, `Frame`, `ElbIn Y`, ...). Missing required
// markers and frame rates that differ between trials are for the caller to check.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>

#include "../io/input_error.hpp"
#include "marker_data.hpp"

namespace armfit {

/// Reads the Trajectories section of a Vicon Nexus CSV export. Throws InputError (file,
/// line, field, reason) for a file that cannot be read or is not a valid export.
MarkerData read_vicon_csv(const std::filesystem::path& file);

/// Parses text already in memory (`file` is used for messages and MarkerData::file only).
/// The same rules as read_vicon_csv.
MarkerData parse_vicon_csv(std::string_view text, const std::string& file);

/// The text of a Nexus-style export of `m`: a Trajectories section only, CRLF line endings,
/// positions in mm with 4 decimals (0.1 um), gaps as three empty cells, Sub Frame 0, markers
/// written "Prefix:Name" when subject_prefix is non-empty. parse_vicon_csv of the result
/// gives `m` back (positions to 5e-8 m, rate and frame numbers exactly). Throws
/// std::invalid_argument for data that could not be read back: sizes that disagree, no
/// markers or no frames, a rate that is not a positive finite number, frames not strictly
/// increasing, a name or prefix that is empty or holds ',' ':' or a line break, a duplicated
/// name, a point with only some coordinates NaN, a coordinate that is infinite or beyond
/// 100 m.
std::string format_vicon_csv(const MarkerData& m);

/// Text handling shared by the CSV readers of recordings/ (vicon_csv.cpp, angle_csv.cpp).
/// Not a stable interface.
namespace csv_detail {

/// Sampling rates a recording may have [Hz]: motion capture, goniometers and IMUs sample at
/// 10 Hz to a few kHz; outside [1, 100000] the file's time base is wrong (ms read as s, a
/// frame rate typed wrong), and the analysis grid would be empty or unbounded.
inline constexpr double min_rate_hz = 1.0;
inline constexpr double max_rate_hz = 1e5;

/// The whole file (io/text_file.hpp's read_text_file, bounded by max_recording_file_bytes):
/// InputError "file not found", "is a directory, not a file", "is not a regular file (a
/// FIFO)", "cannot read: REASON", "file too large: ...", "file is empty" (zero bytes).
std::string read_text_file(const std::filesystem::path& file);

/// io/text_file.hpp's checked_utf8_text (no byte order mark, UTF-8 text: "UTF-16 text",
/// "not a text file", "invalid UTF-8", each with its line), and then: empty or
/// whitespace/comma-only text gives "file is empty".
std::string_view checked_text(std::string_view text, const std::string& file);

/// The next line of `text` from `pos` (without its terminator: LF, CRLF or a lone CR);
/// advances `pos`. False at the end of the text.
bool next_line(std::string_view text, std::size_t& pos, std::string_view& line);

/// `s` without leading and trailing spaces and tabs.
std::string_view trim(std::string_view s);

/// True for a line holding nothing but commas, spaces and tabs.
bool is_blank(std::string_view line);

/// A cell for a one-line message: in double quotes, quotes and backslashes escaped, cut
/// after 40 characters.
std::string quote(std::string_view s);

enum class Number { ok, not_a_number, not_finite, out_of_range };

/// Parses a whole (trimmed) cell as a decimal number (std::from_chars; an optional leading
/// '+'). `nan`, `inf` and the like give not_finite, a number beyond the double range
/// out_of_range.
Number parse_number(std::string_view cell, double& value);

/// The line-by-line reading the text readers' parsers share (Vicon CSV, TRC, MOT/STO): the
/// text, the file's name for messages, the position and the 1-based number of the line read last.
class LineCursor {
 public:
  LineCursor(std::string_view text, const std::string& file) : text_(text), file_(file) {}

 protected:
  /// The next line (next_line's rules); counts it. False at the end of the text.
  bool next(std::string_view& line) {
    if (!next_line(text_, pos_, line)) return false;
    ++line_no_;
    return true;
  }

  [[noreturn]] void fail(int line, std::string field, std::string reason) const {
    throw InputError(file_, line, std::move(field), std::move(reason));
  }

  std::string_view text_;
  const std::string& file_;
  std::size_t pos_ = 0;
  int line_no_ = 0;
};

}  // namespace csv_detail
}  // namespace armfit
