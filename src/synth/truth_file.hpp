// The hidden truth of the synthetic-recording generator (armfit_synth): the passive
// parameters the synthetic recordings are simulated with, the noise levels and the
// deliberate faults (a trial with muscles not fully relaxed, marker gaps). Only the
// generator and the tests that check a fit against the truth read it; the fit never does.
//
// Truth file (YAML):
//
//   # HIDDEN TRUTH of the synthetic-recording generator ... never read by the fit.
//   synthetic: true                  # required, must be true
//   subject: P1                      # must match the subject file's `subject`
//   params: {b_arm: 0.08, k_m1: 380, b_m1: 3.6, k_m2: 40, b_m2: 4.0, k_lim: 50, b_lim: 2.8}
//   noise:
//     marker_sd_mm: 0.3              # white noise per coordinate, all markers [mm]
//     drift_mm: 3.0                  # soft-tissue drift of skin markers: largest amplitude
//                                    # of one drift sinusoid per axis [mm]
//     theta0_sd_deg: 1.0             # trial-to-trial spread of the resting angle [deg]
//   not_relaxed: {experiment: 3, load: 0, trial: 2, muscle: biceps, force: 10}   # or null
//   gaps: 3                          # count drawn at random, or an explicit list:
//   # gaps: [{experiment: 2, trial: 4, marker: WriA, start: 0.8, frames: 10}]
//   #        start: seconds after the release (negative: before it); frames: length
//   effects:                         # hidden candidate terms (armfit/terms/), or []
//     - {name: joint_coulomb_friction, tau_c: 0.05}
//     - {name: joint_limit_stiffening, k_lim_exp1: 150}   # a term's parameters not given are 0
//
// An effect is a catalogue name (effect_catalogue()) with values for one or more of its
// parameters (EffectParameterInfo::name), each finite and within the catalogue's bounds; an
// effect may be listed once. The generator simulates every trial with them (measurement
// terms, e.g. angle_offset: the markers are placed at the true angle + their offset).
//
// `trial` is the trial number 1-16 within the experiment (the NN of exp{E}_{L}kg_t{NN}.csv);
// `load` must be that trial's hand load in the journal's protocol (a check against a slip).
// Every problem is an InputError naming file, line and dotted key.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "armfit/effects.hpp"
#include "armfit/experiment.hpp"
#include "armfit/muscle.hpp"
#include "armfit/parameters.hpp"
#include "../io/input_error.hpp"

namespace armfit {

/// Trials per experiment in the journal's protocol (sec. 4.2): 5 x 0 kg, 5 x 1 kg, 3 x 2 kg,
/// then 3 x 0 kg.
inline constexpr int trials_per_experiment = 16;

/// Hand load [kg] of trial number `trial` (1-16) of any experiment; throws
/// std::out_of_range for another number.
double protocol_trial_load(int trial);

/// The one trial recorded with muscles not fully relaxed: a constant contractile force.
struct NotRelaxedTrial {
  Experiment experiment = Experiment::extension_vertical;
  int trial = 1;          ///< 1-16 within the experiment
  double load_kg = 0;     ///< that trial's hand load (checked against the protocol)
  Muscle muscle = Muscle::biceps;
  double force = 0;       ///< contractile force F_CE [N], >= 0
};

/// A gap given explicitly in the truth file.
struct GapSpec {
  Experiment experiment = Experiment::extension_vertical;
  int trial = 1;               ///< 1-16 within the experiment
  std::string marker;          ///< canonical marker name (ShoTop ... TrigB)
  double start = 0;            ///< first missing frame's time after the release [s] (may be < 0)
  int frames = 1;              ///< number of missing frames, >= 1
};

struct SyntheticTruth {
  std::string file;                       ///< where it was read from, for messages
  std::string subject;                    ///< subject name, e.g. "P1"
  PassiveParams<double> params{};         ///< the true passive parameters
  double marker_sd = 0.3e-3;              ///< white marker noise SD per coordinate [m], >= 0
  double drift = 3e-3;                    ///< largest drift-sinusoid amplitude per axis [m], >= 0
  double theta0_sd = M_PI / 180;          ///< SD of the resting angle about nominal [rad], >= 0
  std::optional<NotRelaxedTrial> not_relaxed;
  bool gaps_explicit = false;             ///< true: `gaps` is a list (gap_list); false: a count
  int gap_count = 0;                      ///< random gaps, when !gaps_explicit
  std::vector<GapSpec> gap_list;          ///< explicit gaps, when gaps_explicit
  EffectParams<double> effects{};         ///< hidden candidate terms (all zero: none)
  std::vector<std::string> effect_names;  ///< catalogue names of the listed effects, in file order
};

/// Reads and checks a truth file. Throws InputError.
SyntheticTruth load_truth(const std::filesystem::path& file);

/// The same for text in memory (`file` names it in messages).
SyntheticTruth parse_truth(std::string_view text, const std::string& file);

}  // namespace armfit
