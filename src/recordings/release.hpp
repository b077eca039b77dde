// The release instant: when the trigger block is pulled away from under the hand (journal
// sec. 4.5: "The start of each experiment was identified by locating the instant when the
// trigger block markers moved downward").
//
// The block (markers TrigA, TrigB) rests under the hand, then is pulled down. Method:
//  1. Height signal d(k): for each trigger marker its vertical (Z) position minus its own
//     rest level, averaged over the markers seen in frame k (a gap in one marker only drops
//     it from that frame's mean; a gap in both leaves d(k) = NaN, skipped below).
//  2. Coarse onset: the first run of `sustain_frames` valid frames more than `coarse_drop_m`
//     below a provisional rest level (median of the first 0.25 s). No such run: not found,
//     "trigger block never moved down more than 5 mm".
//  3. Rest statistics from the frames before the motion (all frames up to `rest_guard_s`
//     before the coarse onset): rest level z0 = median, noise sigma = 1.4826 MAD.
//  4. Onset: the first run of `sustain_frames` valid frames below z0 by more than
//     max(noise_factor sigma, min_drop_m) whose last frame is lower than its first (still
//     descending).
//  5. Sub-frame release time t_r: least squares fit of the constant-acceleration start
//         z(t) = z0                            t <= t_r
//         z(t) = z0 - (a/2) (t - t_r)^2         t >  t_r
//     to the frames from `fit_before` frames before to `fit_after` frames after t_r.
//     Start value from the linearisation sqrt(z0 - z) = sqrt(a/2) (t - t_r) (a straight line
//     in t, fitted to the frames clearly below rest); then the exact profile least squares:
//     for fixed t_r the best a is linear, a(t_r) = 2 sum(D q) / sum(q^2) with D = z0 - z,
//     q = max(0, t - t_r)^2, and t_r minimises the residual, by a scan at 1/50 frame and a
//     golden-section refinement. The fit window is re-centred once on the result.
//
// Accuracy (tests/test_release.cpp, 400 random trials, delays 0.5-5 s, pulls 5-40 m/s^2,
// 0.3 mm noise per coordinate, every 4th with 10 % one-frame dropouts of a trigger marker):
// all within one frame (5 ms at 200 Hz), RMS error 0.35 ms, largest 1.65 ms. The error
// scales about as 1/a: RMS 1.0 ms at 5 m/s^2, 0.25 ms at 20 m/s^2, 0.13 ms at 40 m/s^2.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "marker_data.hpp"
#include "../io/marker_names.hpp"
#include "../io/recording_entry.hpp"

namespace armfit {

struct ReleaseOptions {
  double coarse_drop_m = 0.005;   ///< a release must take the block this far below rest [m]
  double min_drop_m = 0.002;      ///< onset threshold floor [m]
  double noise_factor = 5.0;      ///< onset threshold = max(noise_factor sigma, min_drop_m)
  int sustain_frames = 5;         ///< consecutive valid frames below the threshold
  double rest_guard_s = 0.1;      ///< rest frames end this long before the coarse onset [s]
  int fit_before = 5;             ///< frames before t_r in the fit
  int fit_after = 15;             ///< frames after t_r in the fit (15 = 75 ms at 200 Hz)
  int clarity_frames = 10;        ///< frames over which the clarity drop is measured
  double noise_floor_m = 1e-5;    ///< sigma used when the measured noise is smaller [m]
  double onset_window_m = 0;      ///< motion: the onset fit's window ends at this departure [rad]
  // How messages name the signal: "trigger block never moved down more than 5 mm".
  std::string what = "trigger block";  ///< the moving thing
  std::string moved = "moved down";    ///< its motion
  std::string change = "drop";         ///< the largest change seen, when too small
  std::string markers = "trigger markers";  ///< what is missing when the signal is
  double unit = 1e3;                   ///< message unit per signal unit (mm per m)
  std::string unit_name = "mm";
};

/// The thresholds of the detection from the forearm's own motion (detect_release_from_motion),
/// in radians where ReleaseOptions says metres: a fall of at least 3 deg (2 coarse_drop_m),
/// an onset-fit window up to a departure of 20 deg (onset_window_m); noise floor 1e-4 rad.
ReleaseOptions motion_release_options();

struct Release {
  bool found = false;
  ReleaseMethod method = ReleaseMethod::trigger;  ///< how it was found (never automatic)
  std::string source;       ///< what it was read from: "TrigA, TrigB", "event Release", ...
  double t = 0;             ///< release time, s from the first frame (sub-frame precision)
  std::size_t frame = 0;    ///< index (into MarkerData::frame) of the last frame before t
  /// Fitted drop over the `clarity_frames` frames after the release, (a/2)(10/rate)^2,
  /// divided by the rest noise SD: how far the start of the pull stands out from the noise
  /// (dimensionless; ~30-1000 for the pulls of the tests, below ~10 is doubtful). NaN for
  /// angle recordings, whose release is given.
  double clarity = 0;
  std::string reason;       ///< why not found (empty when found)
  double rest_z = 0;        ///< rest level of the height signal (d of step 1, ~0) [m]
  double noise_sd = 0;      ///< rest noise SD of the height signal, 1.4826 MAD [m]
  double accel = 0;         ///< fitted downward acceleration a of the block [m/s^2]
  double fit_rms = 0;       ///< RMS residual of the onset fit [m]
  std::size_t onset_frame = 0;  ///< index of the first frame of the detected run (step 4)
};

/// Step 2-5 on a height signal z (NaN = gap) sampled at times t (strictly increasing) [s].
/// `z` is the downward-moving coordinate of the block [m].
Release detect_release_in_height(const std::vector<double>& t, const std::vector<double>& z,
                                 const ReleaseOptions& options = {});

/// The release of a trial from its trigger markers (TrigA, TrigB through the name map; a
/// trial with one of them is handled with that one). Trigger markers absent from the file or
/// never seen: not found, reason "trigger markers missing (...)". Time base as
/// elbow_angle_trace: (frame - frame[0]) / rate.
Release detect_release(const MarkerData& data, const MarkerNameMap& names,
                       const ReleaseOptions& options = {});

/// The release from the forearm's own motion: the elbow angle theta (NaN = gap) at times t
/// [s] leaves its rest under gravity, while skin markers make the rest drift slowly (a
/// degree or two over seconds). Method:
///  1. the fall: the largest excursion from the median of the first 0.25 s, its direction
///     (flexing or extending); less than 3 deg: not found;
///  2. the start of the fast motion: from halfway through the first swing back along the
///     fall while the velocity (central difference over +-5 frames) exceeds 5 rest-noise SDs
///     (1.4826 MAD of the first 0.5 s), at least 0.05 rad/s;
///  3. a first release time: that velocity traced back to zero with the velocity's slope;
///  4. the onset fit: theta(t) = c0 + c1 d + c2 d^2 + s [u > 0] ((a/2) u^2 + (j/6) u^3),
///     d = t - t_r, u = max(d, 0) (a drifting baseline, then a start from rest with an
///     acceleration a that may change at the rate j), linear in (c0, c1, c2, a, j) for fixed
///     t_r, fitted from 0.2 s before the first estimate to where the departure reaches 20 deg
///     (0.05-0.5 s); t_r minimises the residual (scan at 1/5 frame over +-0.1 s, golden-section
///     refinement), with a > 0.
/// Accuracy, trials within one frame of the true release: armfit's generated protocols of
/// P1-P4 (192 trials at 200 Hz, 0.3 mm marker noise, soft-tissue drift;
/// tests/test_release_methods.cpp) 191/192; the independent generator's (tests/independent,
/// drift up to 2.5 mm RMS and 1 Hz, 0.2-0.5 mm noise, the hand riding the block for 1-4 ms)
/// see docs/recording-formats.md. rest_z, noise_sd, accel in rad, rad, rad/s^2; clarity the fitted departure over
/// clarity_frames in units of the fit's RMS residual. method motion, source "forearm motion
/// (flexing)" or "(extending)".
Release detect_release_from_motion(const std::vector<double>& t, const std::vector<double>& theta,
                                   const ReleaseOptions& options = motion_release_options());

/// The release from an analog channel sampled at times t [s] (a switch opening, a force
/// sensor unloading): the first crossing of `threshold` after which the channel stays on the
/// far side for `sustain` samples, located between the two samples by linear interpolation.
/// Without a threshold: halfway between the level before the largest step of the channel
/// (median of the samples before it) and the level after it. clarity: the step divided by the
/// rest noise SD (1.4826 MAD of the samples before the crossing). method analog.
Release detect_release_in_analog(const std::vector<double>& t, const std::vector<double>& v,
                                 std::optional<double> threshold, const std::string& channel,
                                 int sustain = 5);

}  // namespace armfit
