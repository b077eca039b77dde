// One trial from markers (or from a recorded angle) to the elbow trajectory after the
// release: the input of quality control (quality.hpp) and averaging (averaging.hpp).
//
//   angle trace (eqs. 13-18, elbow_angle.hpp) + release (release.hpp)
//   theta0   = median of the angle over the rest_s = 0.25 s before the release (the forearm
//              lies on the block, at rest); rest_sd = sample SD of the same samples
//   theta(t) = the trajectory after the release on t_k = k / rate, k = 0..round(window rate),
//              t measured from the detected release, by cubic Hermite interpolation of the
//              frame samples (cubic_resample). The first knot is (0, theta0) with slope 0:
//              the arm leaves rest at the release, so theta(0) = theta0 exactly and the
//              first interval (release to the first frame after it) joins theta0 to the
//              samples after; samples before the release are rest and are not used.
//
// The analysis window is [release - rest_s, release + window], closed by the first frame at
// or after release + window (the end of the last interpolation interval). It must be complete
// in frame numbers: the recording must start at or before release - rest_s (else its first
// frames are missing and theta0 would be read from the swing) and every frame number in it
// must have a row (deleted rows would be bridged by the interpolation); either takes the trial
// out (quality.hpp), as does a gap (a frame where one of the seven angle markers is missing)
// inside it; missing frames and gaps outside it are harmless (a gap in the frame just after the window
// only changes the finite-difference slope at its end, from the remaining samples).
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "armfit/experiment.hpp"
#include "angle_csv.hpp"
#include "../io/joint_centre_spec.hpp"
#include "../io/recording_entry.hpp"
#include "elbow_angle.hpp"
#include "marker_data.hpp"
#include "../io/marker_names.hpp"
#include "release.hpp"

namespace armfit {

/// Rest period before the release used for theta0 and checked for gaps [s].
inline constexpr double rest_window_s = 0.25;

/// Window of the initial-swing statistic [s] (journal sec. 7.3, Fig. 9: "the initial rate
/// of change is less steep" when a muscle is not relaxed).
inline constexpr double default_swing_window_s = 0.25;

/// How fast the forearm leaves theta0: the statistic of the relaxation check (quality.hpp).
struct InitialSwing {
  bool valid = false;             ///< computed from a complete, gap-free start of the swing
  double window_s = default_swing_window_s;  ///< window W [s]
  /// S = mean of |theta(t_k) - theta0| over the resampled t_k in (0, W] [rad]. For a start
  /// from rest with initial acceleration alpha0, S ~ alpha0 W^2 / 6: proportional to the net
  /// torque at the release, which a resisting muscle tone lowers.
  double mean_excursion = std::numeric_limits<double>::quiet_NaN();
  /// P = max of |theta(t_k) - theta0| over (0, W] [rad]: with W past the first turning
  /// point, the amplitude of the first swing, which a resisting tone lowers over the whole
  /// swing (the statistic of the relaxation check).
  double peak_excursion = std::numeric_limits<double>::quiet_NaN();
  /// Time at which |theta - theta0| first reaches 20 deg [s] (linear between samples);
  /// NaN if not reached in the trajectory. Reported, not used by the check.
  double time_to_20deg = std::numeric_limits<double>::quiet_NaN();
  std::size_t samples = 0;        ///< samples in (0, W]
};

/// The initial-swing statistics of a resampled trajectory (t from the release).
InitialSwing initial_swing(const std::vector<double>& t, const std::vector<double>& theta,
                           double theta0, double window_s = default_swing_window_s);

/// A run of consecutive frames in which one marker is missing.
struct MarkerGap {
  std::string marker;   ///< canonical marker name ("theta" for angle recordings)
  long first_frame = 0; ///< frame number (angle recordings: 0-based sample index)
  long last_frame = 0;  ///< inclusive
};

/// "ElbIn in frames 812-815, WriA in frame 900" (empty list: "").
std::string describe_gaps(const std::vector<MarkerGap>& gaps);

/// "frames 350-409" / "frame 12, frames 30-31" (at most 4 runs, then "and N more runs").
std::string describe_frame_runs(const std::vector<std::pair<long, long>>& runs);

/// Which rule of quality control decided (quality.hpp).
enum class QualityCheck {
  pending,            ///< apply_quality_control not run yet
  ok,                 ///< passed every check
  not_checked,        ///< kept; relaxation could not be checked (no other trial to compare)
  no_release,         ///< left out: no release detected
  incomplete_rest,    ///< left out: the recording starts after release - rest window (first frames missing)
  incomplete_window,  ///< left out: the recording ends before release + window
  missing_frames,     ///< left out: frame numbers without a row inside the analysis window
  gap_in_window,      ///< left out: marker gap inside the analysis window
  not_relaxed,        ///< left out: initial swing too slow for a relaxed arm
};

const char* to_string(QualityCheck c);

/// What apply_quality_control found, with the statistic that decided.
struct QualityOutcome {
  QualityCheck check = QualityCheck::pending;  ///< the automatic verdict
  bool forced = false;        ///< the subject file's exclude flag set `used`
  /// Relaxation statistic: 1 - S / median(S of the other trials of the configuration),
  /// the fraction by which the initial swing is slower (negative: faster). NaN if not computed.
  double swing_deficit = std::numeric_limits<double>::quiet_NaN();
  double threshold = std::numeric_limits<double>::quiet_NaN();  ///< deficit limit used
  std::size_t n_compared = 0;  ///< other trials in that median
  std::string automatic;       ///< the automatic reason, before any override
};

/// One trial, processed.
struct ProcessedTrial {
  std::string file;                 ///< recording (as written in the subject file, or MarkerData::file)
  std::string format;               ///< the file's format (recordings/recording_file.hpp), "" if not read
  Experiment experiment = Experiment::flexion_horizontal;
  double load_kg = 0;               ///< hand load [kg]
  double rate_hz = 0;               ///< sample rate of the recording and of the trajectory [Hz]
  double window_s = 0;              ///< analysis window after the release [s]
  std::optional<bool> exclude;      ///< subject-file override: true out, false in (RecordingEntry)

  AngleTrace angle;                 ///< the whole angle trace (t from the first frame)
  Release release;                  ///< detection details (angle recordings: t = 0, found)
  bool release_found = false;
  double t_release = 0;             ///< release time on the angle-trace time base [s]

  double theta0 = std::numeric_limits<double>::quiet_NaN();   ///< rest angle [rad]
  double rest_sd = std::numeric_limits<double>::quiet_NaN();  ///< SD of the rest samples [rad]
  std::size_t rest_samples = 0;     ///< samples in the rest window (0: theta0 from t = 0)

  std::vector<double> t;            ///< k / rate, k = 0..round(window rate) [s from release]
  std::vector<double> theta;        ///< trajectory [rad]; theta[0] = theta0; NaN past the data
  bool window_complete = false;     ///< the recording covers release + window
  double recorded_after_release_s = 0;  ///< how long the recording runs after the release [s]
  /// The recording covers the rest window [release - rest_window_s, release]: its first frame
  /// lies at or before the window's start (angle recordings: also when the first sample is at
  /// t = 0 exactly, the release itself). A recording that starts later has lost its first
  /// frames: its "rest" is the start of the swing (or none), and theta0 is wrong.
  bool rest_complete = false;
  double recorded_before_release_s = 0;  ///< how long the recording runs before the release [s]
  /// Frame numbers with no row at all (rows deleted, not empty cells) between the last frame
  /// at or before the rest window's start and the end of the analysis window, as inclusive
  /// runs; angle recordings: samples of the uniform time grid, numbered from the first.
  std::vector<std::pair<long, long>> missing_frames;

  bool gap_in_window = false;       ///< a needed marker missing inside the analysis window
  std::vector<long> gap_frames;     ///< those frames (sorted, unique)
  std::vector<MarkerGap> gaps;      ///< the same per marker, as runs

  InitialSwing swing;               ///< relaxation statistic (quality.hpp)

  bool used = false;                ///< decided by apply_quality_control
  std::string reason = "quality control not applied";  ///< why (always set by it)
  QualityOutcome quality;
};

/// One trial from its markers: angle trace, release (found as `release` says:
/// recordings/release_method.hpp; by default the trigger markers, or the forearm's motion in a
/// file without them), theta0, resampled trajectory, gaps, initial swing. Throws InputError
/// when a needed arm marker is not in the file; a release not found is not an error
/// (release_found = false, release.reason says why).
/// Throws InputError (field "rate") when window_s times the rate is more than 1e8 samples.
ProcessedTrial process_trial(const MarkerData& data, const MarkerNameMap& names,
                             Experiment experiment, double load_kg, double window_s,
                             const ReleaseSpec& release = {});

/// The same for a subject-file entry: experiment, load, exclude flag and file name from it.
ProcessedTrial process_trial(const MarkerData& data, const MarkerNameMap& names,
                             const RecordingEntry& entry, double window_s);

/// A recording of the angle itself (t [s], theta [rad]; NaN = missing) with the release at
/// t = 0: samples with t <= 0 are rest (theta0 = their median over the last rest_window_s;
/// none, i.e. the recording starts just after the release: theta0 = the first sample). rate_hz 0:
/// the rate is taken from the median sample spacing. Samples are numbered on the uniform grid
/// from the first (a time step of m sample spacings leaves m - 1 numbers without a sample,
/// reported as missing frames); gaps (NaN) are reported by that number. A recording whose
/// first sample is after t = 0 misses its rest window (rest_complete false), one whose first
/// sample is at t = 0 exactly starts at the release, theta0 being that sample. Throws
/// InputError (field "rate") when window_s times the rate is more than 1e8 samples.
ProcessedTrial process_angle_trial(const std::vector<double>& t, const std::vector<double>& theta,
                                   Experiment experiment, double load_kg, double window_s,
                                   double rate_hz = 0, const std::string& file = "");

/// A marker trial whose shoulder, elbow and wrist centres are the lab's own (the subject
/// file's joint_centres: recordings/joint_centres.hpp, functional centres already estimated):
/// the angle is elbow_angle_series, gaps are reported under the file's marker names (for a
/// functional centre, its reference markers); otherwise as process_trial above. Throws
/// InputError for a marker not in the file.
ProcessedTrial process_trial(const MarkerData& data, const MarkerNameMap& names, const ElbowAngleSpec& centres,
                             const RecordingEntry& entry, double window_s);

/// An angle recording (recordings/angle_csv.hpp) of a subject-file entry, its release found as
/// the entry says (recordings/release_method.hpp: by default the file's t = 0 when the file
/// marks it, else the forearm's motion); then as process_angle_trial with that release.
ProcessedTrial process_angle_recording(const AngleRecording& recording, const RecordingEntry& entry,
                                       double window_s);

/// Cubic Hermite interpolation through knots (x strictly increasing, y finite) at the points
/// xq; NaN outside [x.front(), x.back()]. Knot slopes are those of the parabola through the
/// knot and its two neighbours (the non-uniform generalisation of Catmull-Rom, second-order
/// accurate), the end slopes those of the parabola through the three end knots;
/// `first_slope` fixes the slope at x.front() instead. One or two knots: constant / linear.
std::vector<double> cubic_resample(const std::vector<double>& x, const std::vector<double>& y,
                                   const std::vector<double>& xq,
                                   std::optional<double> first_slope = std::nullopt);

}  // namespace armfit
