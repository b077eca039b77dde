// Marker trajectories of one motion-capture trial, as read from (or written to) a Vicon
// Nexus CSV export, a C3D file or an OpenSim TRC file, with the file's events and analog
// channels (C3D) that a release may be read from.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace armfit {

/// A 3-D marker position in the lab frame [m]. A gap (marker not seen) is all NaN.
using Point3 = std::array<double, 3>;

/// An event of the file (C3D EVENT group): a label at a time on the file's clock, frame 1 at
/// 0 s (io/recording_entry.hpp ReleaseSpec).
struct FileEvent {
  std::string label;
  std::string context;  ///< "Left", "Right", "General", or empty
  double time_s = 0;    ///< [s] on the file's clock
};

/// An analog channel of the file (C3D ANALOG group), scaled to its unit.
struct AnalogChannel {
  std::string name;
  std::string unit;       ///< as the file gives it ("V", "N"), may be empty
  double rate_hz = 0;     ///< [Hz], > 0
  double t0_s = 0;        ///< time of sample 0 on the file's clock [s]
  std::vector<double> v;  ///< samples, in `unit`
};

/// The markers of one trial, each sampled at every frame.
struct MarkerData {
  std::string file;                       ///< where it came from, for messages
  double rate_hz = 0;                     ///< frame rate [Hz], > 0
  std::string subject_prefix;             ///< "P1" of "P1:ShoTop"; empty when the file has none
  std::vector<std::string> names;         ///< marker names without prefix, in file order
  std::vector<long> frame;                ///< frame numbers, strictly increasing
  std::vector<int> line;                  ///< 1-based file line of each frame (0 if generated)
  std::vector<std::vector<Point3>> xyz;   ///< xyz[marker][frame] [m]; NaN where a gap
  std::vector<FileEvent> events;          ///< the file's events (C3D); empty for CSV and TRC
  std::vector<AnalogChannel> analog;      ///< the file's analog channels (C3D); empty for CSV and TRC

  std::size_t frames() const { return frame.size(); }
  /// Index of a marker by name (without prefix), or nothing.
  std::optional<std::size_t> find(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return i;
    return std::nullopt;
  }
};

/// Why the writers (format_vicon_csv, format_trc, format_c3d) cannot write `m` so that it
/// reads back as `m`, or "" when they can: no markers or no frames; names, trajectories and
/// frames of different sizes; a marker name that is empty, a prefix or name that holds one of
/// `forbidden` (the format's separators) or a control character, is longer than `max_name`
/// bytes, or starts or ends with a space; a name given twice; frames not strictly increasing;
/// a point with only some coordinates NaN; a coordinate not finite or beyond 100 m (a unit or
/// data error, as the readers say).
std::string unwritable_reason(const MarkerData& m, std::string_view forbidden, std::size_t max_name = 100000);

}  // namespace armfit
