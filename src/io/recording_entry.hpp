// One entry of a subject file's `recordings:` list.
#pragma once

#include <filesystem>
#include <limits>
#include <optional>
#include <string>

#include "armfit/experiment.hpp"

namespace armfit {

/// How a trial's release (the instant the forearm is let go) is found.
enum class ReleaseMethod {
  automatic,  ///< trigger markers when the file has them, else the file's own time zero
              ///< (angle recordings with t < 0 samples, or the legacy t,theta header), else motion
  trigger,    ///< the trigger block's markers move down (journal sec. 4.5; recordings/release.hpp)
  motion,     ///< the forearm's own first sustained departure from rest (release.hpp)
  event,      ///< an event of the file (C3D EVENT group), by label
  analog,     ///< an analog channel (a switch, a force sensor) crossing a level
  time,       ///< a time given in the subject file, on the file's clock
  file_zero,  ///< the file's own t = 0 (angle recordings whose time column marks the release)
};

/// "automatic", "trigger", "motion", "event", "analog", "time", "file_zero".
inline const char* to_string(ReleaseMethod m) {
  switch (m) {
    case ReleaseMethod::automatic: return "automatic";
    case ReleaseMethod::trigger: return "trigger";
    case ReleaseMethod::motion: return "motion";
    case ReleaseMethod::event: return "event";
    case ReleaseMethod::analog: return "analog";
    case ReleaseMethod::time: return "time";
    case ReleaseMethod::file_zero: return "file_zero";
  }
  return "?";
}

/// A subject file's `release:` (per entry, or the top-level default).
///
/// The file's clock: for angle recordings, their own time column; for marker recordings
/// (Vicon CSV, C3D, TRC) frame f is at (f - 1) / rate, frame 1 at 0 s, the clock C3D event
/// times and TRC's Time column use.
struct ReleaseSpec {
  ReleaseMethod method = ReleaseMethod::automatic;
  /// method time: the release on the file's clock [s].
  double time_s = std::numeric_limits<double>::quiet_NaN();
  /// method event: the event label (the first event of that label; "" any event).
  std::string event;
  /// method analog: the channel's label.
  std::string channel;
  /// method analog: crossing level in the channel's unit; absent: halfway between the
  /// level before and the level after the largest step.
  std::optional<double> threshold;
  int line = 0;  ///< line of the release key in the subject file (0: the default)
};

/// Which columns of an angle recording (CSV, OpenSim MOT/STO) hold time and angle, and in
/// which units. Empty names: found from the header (recordings/angle_csv.hpp).
struct AngleColumns {
  std::string time;                ///< time column's name in the header
  std::string angle;               ///< angle column's name
  std::optional<double> time_unit_s;    ///< seconds per unit of the time column (0.001: ms)
  std::optional<double> angle_unit_rad; ///< radians per unit of the angle column (pi/180: deg)
  int line = 0;                    ///< line of the columns key in the subject file (0: none)
  bool empty() const { return time.empty() && angle.empty() && !time_unit_s && !angle_unit_rad; }
};

struct RecordingEntry {
  std::filesystem::path file;     ///< resolved against the subject file's folder
  std::string file_as_written;    ///< as in the subject file, for messages and results
  Experiment experiment = Experiment::flexion_horizontal;
  double load_kg = 0;             ///< hand load [kg], >= 0
  /// true: forced out; false: forced in (overrides the automatic quality control);
  /// absent: quality control decides.
  std::optional<bool> exclude;
  std::string note;               ///< free text from the subject file
  ReleaseSpec release;            ///< how the release is found (entry's, else the default)
  AngleColumns columns;           ///< angle recordings: which columns
  int line = 0;                   ///< line of the entry in the subject file
};

}  // namespace armfit
