// `armfit_cli convert`: any recording armfit reads (recordings/recording_file.hpp) written as
// a Vicon-style CSV, a t,theta CSV, TRC, C3D or an OpenSim storage, to inspect what armfit
// reads from it or to hand it to another tool.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "../io/recording_entry.hpp"
#include "../recordings/recording_file.hpp"

namespace armfit {

enum class ConvertTarget {
  vicon_csv,  ///< markers as a Nexus-style Trajectories CSV (recordings/vicon_csv.hpp)
  angle_csv,  ///< the elbow angle: t,theta from the release, or time,theta on the file's clock
  trc,        ///< markers as OpenSim TRC
  c3d,        ///< markers as C3D (Intel, floating point)
  sto,        ///< the elbow angle as an OpenSim storage (time, elbow_flex in rad)
};

/// "vicon", "angle", "trc", "c3d", "sto".
const char* to_string(ConvertTarget t);

/// By name ("vicon", "angle", "trc", "c3d", "sto"), or nothing.
std::optional<ConvertTarget> convert_target_named(const std::string& name);

struct ConvertRequest {
  std::filesystem::path input;
  /// The output's format; nothing: from `output_name`'s extension (.trc, .c3d, .sto/.mot;
  /// .csv: vicon for markers, angle for angle recordings).
  std::optional<ConvertTarget> target;
  std::string output_name;
  AngleColumns columns;          ///< an angle recording's columns (angle CSV, MOT/STO)
  ReleaseSpec release;           ///< angle output from the release: how it is found
  bool file_clock = false;       ///< angle output: time,theta on the file's clock, no release
  /// A subject file: its markers: names and joint_centres: define the elbow angle of a
  /// marker recording (else the journal's markers under their own names).
  std::optional<std::filesystem::path> subject;
};

struct ConvertResult {
  RecordingFormat from = RecordingFormat::vicon_csv;
  ConvertTarget to = ConvertTarget::vicon_csv;
  std::string bytes;    ///< the output file's content
  std::string summary;  ///< one line: what was read and written (the release, if used)
};

/// Reads `request.input` and makes the output's bytes (nothing is written). Throws InputError:
/// the readers' messages; a target the recording cannot give (markers from an angle
/// recording: field "--to"); an angle from markers the file lacks; for t,theta output, a
/// release not found (field "release", with the reason and the ways to give it).
ConvertResult convert_recording(const ConvertRequest& request);

}  // namespace armfit
