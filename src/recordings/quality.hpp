// Which trials enter the averages (journal sec. 4.5: "Measurements with missing marker data
// or where the muscles were not fully relaxed were excluded from parameter estimation").
//
// Rules, in order; the first that applies decides:
//  1. no release detected                       -> out ("no release detected: ...")
//  2. the recording ends before release + window -> out
//  3. a marker gap inside [release - 0.25 s, release + window] -> out ("missing samples of
//     ElbIn in frames 812-815, inside the analysis window"); gaps outside are harmless
//  4. not relaxed -> out. Journal sec. 7.3 and Fig. 9: with a muscle not fully relaxed "the
//     initial rate of change is less steep as a result of the active contractile element
//     exerting a resistive force". Statistic: the initial swing S (trial.hpp, the mean of
//     |theta - theta0| over the first 0.25 s, ~ alpha0 W^2/6 with alpha0 the initial angular
//     acceleration, i.e. proportional to the net torque at the release). Within one
//     configuration (experiment, load), trial i is compared with the median S of the OTHER
//     trials that passed rules 1-3, whatever their exclude flag (leave-one-out, so a tense
//     trial does not pull its own reference down; with 3 trials the reference of the tense
//     one is the mean of the two relaxed ones, and the tense one only lowers the reference
//     of the others, which makes them look faster, never slower). Deficit d_i = 1 - S_i / median_{j != i} S_j; out when
//     d_i > max_swing_deficit (default 0.12). One usable trial: nothing to compare with, the
//     trial is kept and the reason says that relaxation was not checked.
//  5. the subject file's exclude flag (RecordingEntry::exclude), applied last: true forces
//     out, false forces in; the reason keeps the automatic verdict ("forced in by the subject
//     file (automatic check: ...)"). A trial without a release or trajectory cannot be
//     forced in.
//
// Choice of the 12 % threshold, measured with the model of tests/test_quality.cpp (P1
// geometry and J, params {b_arm 0.3, k_m1 150, b_m1 1, k_m2 150, b_m2 1, k_lim 10, b_lim 0.5},
// theta0 SD 0.02 rad about the nominal start, 0.3 mm marker noise, random release and pull;
// 150 configurations of 5 and of 3 relaxed trials each): the SD of the deficit of a relaxed
// trial is 0.5-1.3 % in experiment 1, 1.9-3.2 % in experiment 2 (start at the extension
// limit: the limit spring acts at the release or not, depending on theta0) and 1.8-4.7 % in
// experiment 3, largest at 0 kg (the 45 deg start lies inside the flexion-limit zone, so the
// limit-spring torque at the release varies with theta0). Marker noise and the release error
// (< 1 ms) contribute < 1 %. 12 % is 2.6 SD in the worst configuration (1 of 1200 relaxed
// trials above it there, none in any other) and > 4 SD elsewhere. A resisting tone F lowers
// the net torque at the release by about F r (r ~ 0.045 m) against a gravity torque of
// ~1.3 N m at 0 kg to ~8 N m at 2 kg: at 0 kg, 10 N (biceps, exp. 1; triceps, exp. 2) or
// 15 N (biceps, exp. 3) gives deficits of 14-50 %, flagged in >= 98 % of the tests; with a
// hand load the same tone changes S by only 3-14 % (15 N: flagged in about 100 % / 90 % /
// 20 % of exp. 1 / 2 / 3 trials at 1 kg, none at 2 kg) and cannot be told from the natural
// variation by the trajectory alone: there the subject's own report (sec. 7.3) and the
// subject file's exclude flag are the evidence.
#pragma once

#include <vector>

#include "recordings/trial.hpp"

namespace armfit {

struct QualityOptions {
  /// Largest allowed deficit of the initial swing against the median of the other trials of
  /// the configuration (see the file comment for the choice).
  double max_swing_deficit = 0.12;
  /// Window of the initial-swing statistic [s]; a value different from the one the trials
  /// were processed with makes the check recompute it from the trajectories.
  double swing_window_s = default_swing_window_s;
};

/// Two loads are the same configuration when they differ by less than this [kg].
inline constexpr double same_load_kg = 1e-6;

/// Sets used, reason and quality of every trial (rules in the file comment). Deterministic:
/// depends only on the trials and their order.
void apply_quality_control(std::vector<ProcessedTrial>& trials, const QualityOptions& options = {});

}  // namespace armfit
