// Which trials enter the averages (journal sec. 4.5: "Measurements with missing marker data
// or where the muscles were not fully relaxed were excluded from parameter estimation").
//
// Rules, in order; the first that applies decides:
//  1. no release detected                       -> out ("no release detected: ...")
//  2. the recording starts after release - 0.25 s (its first frames missing; an angle
//     recording that starts at t = 0 exactly is complete) -> out ("the recording starts only
//     0.035 s before the release, short of the 0.25 s rest window ...")
//  3. the recording ends before release + window -> out
//  4. frame numbers without a row (deleted rows; in an angle recording a hole in t) inside
//     [release - 0.25 s, release + window] -> out ("no rows for frames 350-409 (0.300 s of
//     the recording missing), inside the analysis window")
//  5. a marker gap inside [release - 0.25 s, release + window] -> out ("missing samples of
//     ElbIn in frames 812-815, inside the analysis window"); gaps outside are harmless
//  6. not relaxed -> out. Journal sec. 7.3 and Fig. 9: with a muscle not fully relaxed "the
//     initial rate of change is less steep as a result of the active contractile element
//     exerting a resistive force". Two statistics of the first swing, W = the first turning
//     point of the median |theta - theta0| of the configuration's trials (trial.hpp): the mean
//     excursion S = mean |theta - theta0| over (0, W] (how fast the arm leaves theta0; it sees
//     a tone even where a joint limit caps the swing, as in experiment 1) and the peak
//     excursion P = max |theta - theta0| over (0, 1.5 W] (the amplitude of the swing, which the
//     short push of a limit zone at the start hardly changes, as in experiment 3, whose 45 deg
//     start lies inside the flexion-limit zone). Within one configuration (experiment, load),
//     trial i is compared with the OTHER trials that passed rules 1-5, whatever their exclude
//     flag (leave-one-out, so a tense trial does not pull its own reference down): the
//     deficit of a statistic X is the smaller of 1 - X_i / median_{j != i} X_j and
//     1 - X_i / (their Theil-Sen line over theta0, at theta0_i), since where the start lies in
//     a limit zone the swing depends on the resting angle; d_i = max(deficit of S, of P);
//     out when d_i > max_swing_deficit (default 0.12). One usable trial: nothing to compare
//     with, the trial is kept and the reason says that relaxation was not checked.
//  7. the subject file's exclude flag (RecordingEntry::exclude), applied last: true forces
//     out, false forces in; the reason keeps the automatic verdict ("forced in by the subject
//     file (automatic check: ...)"). A trial without a release or trajectory cannot be
//     forced in.
//
// Choice of the 12 % threshold. An early-swing statistic alone (the mean excursion over the
// first 0.25 s, an earlier version) mistook relaxed trials of experiment 3 for tense ones
// (deficits up to 19.5 %) when the flexion-limit spring is stiff (k_lim 50-60 N m/rad): the
// limit torque at the release then varies strongly with theta0. Over the whole first swing
// and against the theta0 trend the deficit of a relaxed trial stays small. Measured: in
// tests/test_quality.cpp (P1 geometry, params {0.3, 150, 1, 150, 1, 10, 0.5}, theta0 SD 0.02
// rad, 0.3 mm noise; 150 configurations of 5 and of 3 trials) 0 of 900 relaxed trials are
// flagged and 300 of 300 tense ones at 0 kg (10 N: exp. 1 biceps, exp. 2 triceps; 15 N:
// exp. 3 biceps); on the generator's protocols (tests/test_recordings_pipeline.cpp, default
// truths P1-P4 with k_lim 50-90 N m/rad, 6 seeds each) 0 of 1080 clean trials and 12 of 12
// unloaded tense trials (P1 exp. 3, P4 exp. 1), but 0 of 12 tense trials under a 1 kg load
// (P2 exp. 2, P3 exp. 3). With a hand load the same tone changes the swing by only a few
// per cent and cannot be told from the natural variation by the trajectory alone: there the
// subject's own report (sec. 7.3) and the subject file's exclude flag are the evidence.
#pragma once

#include <vector>

#include "trial.hpp"

namespace armfit {

struct QualityOptions {
  /// Largest allowed deficit of the initial swing against the median of the other trials of
  /// the configuration (see the file comment for the choice).
  double max_swing_deficit = 0.12;
  /// Window of the initial-swing statistic [s]; 0 (the default): the whole first swing of
  /// the configuration, up to the first turning point of its median excursion.
  double swing_window_s = 0;
};

/// The statistic's window is this many times the configuration's first-swing time.
inline constexpr double first_swing_margin = 1.5;

/// The automatic first-swing window is never shorter than this [s].
inline constexpr double min_first_swing_s = 0.1;

/// Two loads are the same configuration when they differ by less than this [kg].
inline constexpr double same_load_kg = 1e-6;

/// Sets used, reason and quality of every trial (rules in the file comment). Deterministic:
/// depends only on the trials and their order.
void apply_quality_control(std::vector<ProcessedTrial>& trials, const QualityOptions& options = {});

}  // namespace armfit
