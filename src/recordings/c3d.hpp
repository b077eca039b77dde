// C3D motion-capture files (the binary format of c3d.org's "C3D User Guide"): reading the
// 3-D points, analog channels and events, and writing markers as a C3D file.
//
// A C3D file is a sequence of 512-byte blocks:
//   block 1        the header: 16-bit words (parameter block number and the key byte 0x50,
//                  point count, analog measurements per frame, first and last frame, maximum
//                  interpolation gap, scale, data start block, analog samples per frame, frame
//                  rate, up to 18 events)
//   block P..      the parameter section (P = header byte 0): 4 bytes (byte 3 is the
//                  processor type: 84 Intel, 85 DEC, 86 MIPS), then groups and parameters,
//                  each linked to the next by a byte offset
//   block D..      the data (D = POINT:DATA_START or header word 9): per frame, each point's
//                  X, Y, Z and residual word, then the analog samples
// Numbers are little-endian IEEE (Intel), little-endian integers with VAX F-floats (DEC), or
// big-endian IEEE (MIPS). POINT:SCALE < 0 means floating-point data; > 0 means int16 data
// multiplied by the scale.
//
// Everything inconsistent is an InputError(file, 0, field, reason) with field "header",
// "parameter section", "parameter POINT:SCALE", "data frame 17" and so on; binary files have
// no lines, so messages give byte offsets (0-based) where they help.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "../io/input_error.hpp"
#include "marker_data.hpp"

namespace armfit {

/// The analog channels (ANALOG group).
struct C3dAnalog {
  double rate_hz = 0;  ///< ANALOG:RATE, or POINT:RATE x samples per frame [Hz]; 0 without channels
  std::vector<std::string> names;         ///< ANALOG:LABELS (LABELS2, ...), trimmed; "" where missing
  std::vector<std::string> descriptions;  ///< ANALOG:DESCRIPTIONS, trimmed; "" where missing
  std::vector<std::string> units;         ///< ANALOG:UNITS, trimmed; "" where missing
  /// samples[channel][k], k = frame index x samples per frame + sub-sample; in the channel's
  /// unit: (raw - OFFSET) x SCALE x GEN_SCALE.
  std::vector<std::vector<double>> samples;
};

/// One event: from the EVENT group (time = TIMES(1) minutes x 60 + TIMES(2) seconds), or from
/// the header's event block (context "", label the 4-character header label).
struct C3dEvent {
  std::string label, context;
  double time_s = 0;  ///< [s] from the start of the trial as the writer counts it
};

/// What parse_c3d reads.
struct C3dFile {
  /// The points as markers: names = POINT:LABELS (LABELS2, ...) trimmed, a "Prefix:Name"
  /// label split as the Vicon reader does (the first label's prefix in subject_prefix);
  /// xyz in metres; frame = first_frame, first_frame + 1, ...; line all 0; rate_hz =
  /// POINT:RATE; file = the name given. An invalid sample (negative residual word) is a gap.
  MarkerData points;
  std::vector<std::string> descriptions;  ///< POINT:DESCRIPTIONS per marker, trimmed; "" where missing
  /// residual_m[marker][frame]: the point's residual [m] (the residual word's low byte x
  /// |POINT:SCALE|); NaN for a gap.
  std::vector<std::vector<double>> residual_m;
  C3dAnalog analog;
  std::vector<C3dEvent> events;         ///< the EVENT group, in file order
  std::vector<C3dEvent> header_events;  ///< the header's event block (most writers repeat them in EVENT)
  std::string processor;                ///< "Intel", "DEC" or "MIPS"
  bool float_storage = false;           ///< POINT:SCALE < 0
  double point_scale = 0;               ///< POINT:SCALE (header words 7-8 without the parameter)
  long first_frame = 1;  ///< header word 4, or TRIAL:ACTUAL_START_FIELD when TRIAL gives at least as many frames
  int max_interpolation_gap = 0;  ///< header word 6 [frames]
  std::string units;              ///< POINT:UNITS as written ("mm", "cm" or "m")
};

/// True when `bytes` begin like a C3D file: at least 512 bytes, byte 1 is 0x50, byte 0 (the
/// parameter block number) is at least 2 and that block begins inside `bytes` with a known
/// processor type byte. Cheap; says nothing about the rest of the file.
bool looks_like_c3d(std::string_view bytes);

/// Parses a whole C3D file held in memory (`file` names it in messages and MarkerData::file).
/// Accepts Intel, DEC and MIPS files with integer or floating-point data, POINT:UNITS mm, cm
/// or m, more than 255 points (LABELS2, ...), more than 65535 frames (TRIAL:ACTUAL_START_FIELD
/// / ACTUAL_END_FIELD or POINT:FRAMES). Throws InputError for a file that is not a consistent
/// C3D file of at least one point and one frame: truncated blocks, pointers or counts that do
/// not fit the file, an unknown processor type, a scale or rate that is not finite (or a rate
/// outside 1 Hz to 100 kHz), unsupported units, missing, empty or duplicate labels, a valid
/// point with a coordinate that is not finite or beyond 100 m. Every allocation is bounded by
/// the size of `bytes`.
C3dFile parse_c3d(std::string_view bytes, const std::string& file);

/// Reads and parses a C3D file (at most max_recording_file_bytes, io/text_file.hpp). Throws
/// InputError as read_text_file does ("file not found", "file too large: ...", ...), "file
/// is empty", and as parse_c3d does.
C3dFile read_c3d(const std::filesystem::path& file);

/// How format_c3d stores the data.
struct C3dWriteOptions {
  enum class Storage { float32, int16 };
  Storage storage = Storage::float32;
  /// int16 storage: the size of one count in `units` (POINT:SCALE); float32 storage writes
  /// -int_scale as POINT:SCALE (the residual unit).
  double int_scale = 0.1;
  std::string processor = "Intel";  ///< "Intel", "DEC" or "MIPS"
  std::string units = "mm";         ///< "mm", "cm" or "m"
};

/// The bytes of a C3D file holding the markers of `m` (no analog channels, no events): frames
/// m.frame[0], m.frame[0] + 1, ... (header words 4-5 capped at 65535, TRIAL:ACTUAL_START_FIELD
/// and ACTUAL_END_FIELD always written), labels "Prefix:Name" when subject_prefix is set
/// (LABELS2, LABELS3, ... past 255 markers or 32 kB of labels), a gap written as X = Y = Z = 0
/// with residual word -1 (valid points get residual 0). parse_c3d of the result gives `m`
/// back (float32 rounding of the value in `units`, or int16 quantisation to int_scale, aside).
/// Throws std::invalid_argument for data that cannot be written or read back: sizes that
/// disagree, no markers, more than 65535 markers, no frames, frames that are not consecutive
/// or start below 1, a rate not in 1 Hz to 100 kHz, a name or prefix that is empty, longer
/// than 255 bytes or holds ':' or a control character, a duplicated name, a point only partly
/// NaN, a coordinate infinite or beyond 100 m, an int16 count out of range, unknown options.
std::string format_c3d(const MarkerData& m, const C3dWriteOptions& options = {});

}  // namespace armfit
