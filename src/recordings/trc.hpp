// TRC marker files (the Motion Analysis "PathFileType 4" text format that OpenSim reads and
// writes, and that Vicon Nexus, Cortex, Qualisys and others export): reading into
// MarkerData, and writing MarkerData in the same form.
//
// The layout, tab-separated (docs/opensim-files.md):
//
//   PathFileType  4  (X/Y/Z)  trial01.trc
//   DataRate  CameraRate  NumFrames  NumMarkers  Units  OrigDataRate  OrigDataStartFrame  OrigNumFrames
//   200       200         400        3           mm     200           1                   400
//   Frame#    Time   P1:ShoTop             P1:ElbOut            P1:WriA
//                    X1   Y1   Z1          X2   Y2   Z2          X3   Y3   Z3
//   (optional blank lines)
//   1         0      102.5 -33.25 1450.125  110.75 -40.5 1160.25  ...
//   ...
//   (end of file, or blank lines up to it)
//
// Accepted variations (all seen in real exporters' files): LF, CRLF or CR line endings; a
// UTF-8 byte order mark; header lines padded with tabs or spaces, values padded with spaces
// ("    200.0"), empty cells between header values; header keys in any order (extra keys
// ignored; DataRate, NumMarkers and Units required); marker names anywhere on their line
// after Frame# and Time, one per marker in order (their columns are Frame#, Time, then three
// per marker in name order, as OpenSim reads them); coordinate labels X1 Y1 Z1 ... or
// X Y Z ...; any subject prefix or none (stripped like the Vicon reader: `P1:ShoTop` ->
// `ShoTop`, the first marker's prefix kept in subject_prefix); units mm, cm or m (any case;
// converted to metres); a gap written as three empty cells or three NaN (any case); trailing
// tabs on data lines; data lines without the trailing cells of markers missing at the end
// of the line (each left-out marker a gap), except on a last line without its line end
// (a truncated file); frame numbers with holes (deleted frames).
//
// NumFrames is not trusted: the data lines win (OpenSim ignores NumFrames when it reads, and
// files trimmed by hand keep the old count). NumMarkers must equal the names given.
//
// Everything else is an InputError naming the file, the 1-based line and, where there is
// one, the field (`DataRate`, `Units`, `Frame#`, `Time`, `ElbIn Y`, ...).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "../io/input_error.hpp"
#include "marker_data.hpp"

namespace armfit {

/// Reads a TRC file into MarkerData: positions [m], rate_hz from DataRate [Hz], frame
/// numbers from Frame#, MarkerData::line the 1-based line of each frame. The Time column
/// must increase and agree with Frame# / DataRate (t - t0 within a quarter frame of
/// (frame - frame0) / DataRate): a file whose DataRate is wrong is rejected, not read at the
/// wrong speed. Throws InputError (file, line, field, reason) for a file that cannot be read
/// or is not a valid TRC (docs/opensim-files.md lists the rules and messages).
MarkerData read_trc(const std::filesystem::path& file);

/// Parses text already in memory (`file` is used for messages and MarkerData::file only).
/// The same rules as read_trc.
MarkerData parse_trc(std::string_view text, const std::string& file);

/// The text of a TRC of `m` as OpenSim writes one (TRCFileAdapter): LF line endings, every
/// cell followed by a tab, the eight header keys, Units m, positions in metres in the
/// shortest form that reads back to the same double, Time = (frame - frame[0]) / rate_hz,
/// gaps as three empty cells, markers written "Prefix:Name" when subject_prefix is
/// non-empty, a blank line before the data. parse_trc of the result gives `m` back bit for
/// bit (positions, rate, frame numbers, names, prefix). Throws std::invalid_argument for
/// data that could not be read back: sizes that disagree, no markers or no frames, a rate
/// outside [1, 100000] Hz, frames not strictly increasing, a name that is empty or holds ':', a
/// name or prefix that holds a control character (a tab included) or starts or ends with a
/// space, a duplicated name, a point with
/// only some coordinates NaN, a coordinate that is infinite or beyond 100 m.
std::string format_trc(const MarkerData& m);

}  // namespace armfit
