// Any recording armfit reads, told apart by its content (never by its name): C3D (binary),
// Vicon Nexus CSV, OpenSim TRC (markers) and MOT/STO (angles), and angle CSVs. A file that is
// none of them gets a message saying what it looks like and what armfit reads.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "../io/recording_entry.hpp"
#include "angle_csv.hpp"
#include "marker_data.hpp"

namespace armfit {

enum class RecordingFormat { vicon_csv, c3d, trc, opensim_storage, angle_csv };

/// "Vicon Nexus CSV", "C3D", "OpenSim TRC", "OpenSim MOT/STO", "angle CSV".
const char* to_string(RecordingFormat f);

/// One recording: marker trajectories, or an elbow-angle recording.
struct RecordingFile {
  RecordingFormat format = RecordingFormat::vicon_csv;
  std::optional<MarkerData> markers;     ///< Vicon CSV, C3D, TRC
  std::optional<AngleRecording> angle;   ///< angle CSV, MOT/STO
};

/// What armfit reads, for messages: "armfit reads C3D, Vicon Nexus CSV (a Trajectories
/// section), OpenSim TRC and MOT/STO, and CSVs of time and angle with a header".
std::string accepted_recording_formats();

/// The format of `bytes` by its content: C3D by its header (the parameter-section marker 0x50
/// in byte 2); text by its first lines: `PathFileType` (TRC), a header ending in `endheader`
/// (MOT/STO), a `Trajectories` or other Nexus section name (Vicon), a header naming time and
/// angle columns (`columns` or the names of angle_csv.hpp). Nothing recognised: nothing.
std::optional<RecordingFormat> recording_format(std::string_view bytes, const AngleColumns& columns = {});

/// Reads a recording of any accepted format (the bounded read of io/text_file.hpp, at most
/// max_recording_file_bytes). `columns` chooses the columns of angle CSVs and MOT/STO files.
/// Throws InputError: the format's reader's messages, and for an unrecognised file "not a
/// recording armfit reads: it looks like WHAT; armfit reads ...".
RecordingFile read_recording(const std::filesystem::path& file, const AngleColumns& columns = {});

/// The same for bytes in memory (`file` for messages).
RecordingFile parse_recording(std::string_view bytes, const std::string& file, const AngleColumns& columns = {});

}  // namespace armfit
