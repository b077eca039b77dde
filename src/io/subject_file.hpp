// Subject files (anthropometry of one subject, journal Table 2) and parameters files (the
// seven passive parameters, journal Table 3): reading with full validation, and writing.
//
// Subject file, SI units, keys after the paper's symbols:
//
//   subject: P1
//   body: {height: 1.65, mass: 55}
//   arm: {m_arm: 0.92, d11: 0.045, d12: 0.269, d21: 0.045, d22: 0.240, x1t: 0.100,
//         x2t: 0.123, x10: 0.146, x20: 0.155, l_arm: 0.340, d_arm: 0.150, d_load: 0.330,
//         r_arm: 0.035, J: {0: 0.0279, 1: 0.133, 2: 0.246}}   # J optional, per hand load [kg]
//   limits: {theta_lim1: 2.618, theta_lim2: 0.873}
//   model: {muscle_torque_sign: consistent, gravity: 9.81}    # optional, both keys optional
//   markers: {WriA: RadStyl, WriB: UlnStyl}                   # optional
//   joint_centres:                                             # optional, each centre optional
//     shoulder: {marker: RSHO}
//     elbow: {mean: [RELB, RMEL]}
//     wrist: {functional: {calibration: cal/wrist.c3d, reference: [RFRA1, RFRA2, RFRA3],
//             moving: [RFIN, RHAND]}}
//   release: motion                                            # optional default for every entry
//   recordings:                                                # optional
//     - {file: trials/exp2_0kg_1.csv, experiment: 2, load: 0}
//     - {file: trials/exp2_0kg_2.csv, experiment: 2, load: 0, exclude: true,
//        note: "biceps not relaxed"}
//     - {file: trials/exp3_1kg.c3d, experiment: 3, load: 1, release: {event: Release}}
//     - {file: gonio/exp3_2kg.csv, experiment: 3, load: 2, release: {time: 3.215},
//        columns: {time: Time, angle: Elbow, time_unit: ms, angle_unit: deg}}
//   fit:                                                       # optional, every key optional
//     experiments: [2, 3]          # fitted experiments (1, 2, 3), non-empty, distinct
//     loads: [0, 1, 2]             # fitted hand loads [kg], >= 0, non-empty, distinct
//     window: 2.0                  # MAE window after the release [s], > 0 and <= 10
//     weight_by_spread: false      # true|false
//     validation: {experiments: [1], window: 0.4}   # held out; [] for none; window [s] > 0
//     earlier_fit: P1.table3.yaml  # parameters file of an earlier fit (the first seed)
//     algorithm: subplex           # subplex|nelder_mead
//     muscle_torque_sign: consistent   # overrides model.muscle_torque_sign for the fit
//
// markers: canonical marker name of the journal's Table 1 (ShoTop, ShoFro, ShoRea, ElbOut,
// ElbIn, WriA, WriB, Hand, plus the trigger block's TrigA, TrigB) -> the name used in the
// recording files, without the subject prefix ("P1:"). Markers not listed are looked up under
// their own name. No two markers may end up with the same file name (an unlisted marker counts
// with its own name, so {WriA: WriB} alone is an error; {WriA: WriB, WriB: WriA} is a swap).
//
// recordings: one entry per trial. file: path relative to the subject file's folder (or
// absolute), not checked for existence here (the recordings stage reports a missing file per
// trial); experiment: 1, 2 or 3 (journal sec. 4.2-4.4); load: hand load [kg], >= 0; exclude
// (optional): true forces the trial out, false forces it in, absent leaves it to the automatic
// quality control; only true and false (also True/TRUE/False/FALSE, YAML 1.2) are booleans,
// YAML 1.1's yes/no/on/off are rejected; note (optional): free text; release (optional, else
// the top-level release:, else automatic): how the release is found, a method name
// (automatic, trigger, motion, file_zero) or {time: SECONDS on the file's clock},
// {event: LABEL}, {analog: CHANNEL, threshold: LEVEL} (io/recording_entry.hpp ReleaseSpec,
// recordings/release_method.hpp); columns (optional): the time and angle columns of an angle
// CSV or MOT/STO file and their units (time_unit s|ms|us, angle_unit rad|deg), when the names
// do not say them (recordings/angle_csv.hpp). A file may be listed only
// once: compared after resolving ("a.csv" and "./a.csv" are the same) and, for a file that
// exists, by identity (device and inode), so that an absolute path, a symbolic link, a hard
// link or "a/../x.csv" cannot count one recording twice; the message names both entries. A
// path with ".." through a symbolic link is used as written (its lexical normal form would
// name another file). Messages name an
// entry as recordings[N], N counted from 1, with the entry's line.
//
// joint_centres: how the shoulder, elbow and wrist centres of the elbow angle (eqs. 16-18)
// are found when the lab's markers are not the journal's (io/joint_centre_spec.hpp): the mean
// of named markers {mean: [A, B, ...]}, one marker {marker: A}, or a functional centre
// {functional: {calibration: FILE, reference: [>= 3 markers on the proximal segment],
// moving: [>= 1 on the distal one], axis_markers: [optional, a hinge's centre nearest their
// mean]}}, estimated from the calibration recording (any recording format; its path
// resolved like the recordings'). Names are those in the files (no `markers:` mapping).
// A centre left out is the journal's (eqs. 13-15, through `markers:`).
//
// fit: the defaults are FitSettings' (the journal's protocol). Lists are compared by value
// (2 and 2.0 are one experiment, 1 and 1.0 one load); entries are named fit.experiments[N],
// N counted from 1. An experiment may not be both fitted and held out, also when one of the two
// lists is left at its default (so fitting experiment 1 needs validation: {experiments: []}
// or another held-out list). earlier_fit is resolved like a recording's file and not opened
// here; weight_by_spread takes the same booleans as exclude.
//
// Parameters file (flat): optional `subject` and `note`, and b_arm, k_m1, b_m1, k_m2, b_m2,
// k_lim, b_lim, all required, each within its range of armfit/parameters.hpp
// (passive_parameters: springs [0, 1000], dampers [0, 100]). A final-model file (the
// diagnosis's params.final.yaml, read by load_model_params) may add any candidate term's
// parameters under their catalogue names (armfit/terms/*.hpp: tau_c, k_thix, ...), each
// optional (the term's default otherwise) and within its bounds; a per-experiment parameter
// is a list of three numbers, e.g. phi_exp: [0.01, 0, -0.02].
//
// Values must also be plausible in their unit: height <= 2.5 m, body mass <= 300 kg,
// m_arm <= 10 kg, every arm length <= 1 m, J <= 5 kg m^2, gravity <= 100 m/s^2, a hand load
// (recordings' load, fit.loads, the keys of J) <= max_hand_load_kg (a height of
// 165 is in cm; the message says "165 is not a plausible value (a length in m, at most 2.5;
// cm instead of m?)").
//
// Unknown keys are errors (with a "did you mean" hint), not silently ignored: a misspelt
// optional key would otherwise fall back to a default without anyone noticing.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "armfit/effects.hpp"
#include "armfit/muscle.hpp"
#include "armfit/parameters.hpp"
#include "armfit/subject.hpp"
#include "fit_settings.hpp"
#include "input_error.hpp"
#include "joint_centre_spec.hpp"
#include "recording_entry.hpp"
#include "marker_names.hpp"

namespace armfit {

/// Largest plausible hand load [kg], for every reader of one (subject files, `simulate
/// --load`): the journal's protocol uses 0-2 kg, and a forearm in free fall with more than
/// this in the hand is no longer the experiment; 50 or 1e6 is a wrong unit or a typo.
inline constexpr double max_hand_load_kg = 10;

struct LoadedSubject {
  Subject subject;
  /// Things worth telling the user that are not errors, one line each, e.g. a listed J that
  /// disagrees with eq. 12 by more than 5 %.
  std::vector<std::string> warnings;
  /// The trials of `recordings:` in file order, paths resolved; empty when absent.
  std::vector<RecordingEntry> recordings;
  /// Marker names of the recording files (`markers:`); empty when the section is absent.
  MarkerNameMap markers;
  /// `joint_centres:`: the lab's own definition of a centre; absent ones are the journal's.
  JointCentresSection joint_centres;
  /// The subject file as given to load_subject (not made absolute).
  std::filesystem::path file;
  /// The `fit:` section; FitSettings' defaults for absent keys (all of them when absent).
  FitSettings fit;
};

/// Reads and checks a subject file. Throws InputError on any problem. Neither the recording
/// files nor fit.earlier_fit are opened.
LoadedSubject load_subject(const std::filesystem::path& file);

/// Reads and checks a parameters file: each of the seven values a finite number within its
/// valid range (passive_parameters, the fit's bounds: a value the fit could never reach is
/// a typo or a wrong unit). A candidate term's key is refused (it names the term, and
/// load_model_params). Throws InputError.
PassiveParams<double> load_params(const std::filesystem::path& file);

/// The values of a parameters file as the model takes them (make_model(subject, passive,
/// experiment, load, effects)).
struct ModelParams {
  PassiveParams<double> passive{};
  EffectParams<double> effects{};  ///< the terms' defaults (all off) for terms the file leaves out
  std::vector<std::string> terms;  ///< the terms the file gives values for, in catalogue order
};

/// Reads a parameters file or a final-model file: the seven passive parameters as load_params,
/// and any candidate term's parameters (see the format above). A file without term keys gives
/// exactly load_params' values and all terms off. Throws InputError naming file, line, key.
ModelParams load_model_params(const std::filesystem::path& file);

/// Why `value` (written `text` in a file) is not valid for passive parameter `index` (its
/// range in passive_parameters), e.g. "must be <= 1000 (valid range [0, 1000] N/m), got
/// 5000"; empty when it is valid. Every reader of a parameter value reports through this.
std::string passive_param_range_problem(std::size_t index, double value, std::string_view text);

/// The same for any parameter's description (a passive one or a term's).
std::string param_range_problem(const ParamSpec& spec, double value, std::string_view text);

/// A parameters file's text in the format load_params reads: a header comment, `subject` and
/// `note` (each omitted when empty), and the seven keys with their units as comments. Numbers
/// are written in shortest round-trip form, so load_params of the text gives p bit-exactly.
std::string format_params_yaml(const PassiveParams<double>& p, const std::string& subject,
                               const std::string& note);

/// A final-model file's text: format_params_yaml's lines for m.passive, then, for every term
/// that is on in m.effects (an amplitude non-zero), a comment naming it and all its
/// parameters (fitted and fixed). load_model_params of the text gives m.passive and
/// m.effects bit-exactly (terms that are off read back at their defaults).
std::string format_model_params_yaml(const ModelParams& m, const std::string& subject, const std::string& note);

/// "consistent" or "as_printed"; throws std::invalid_argument naming the accepted values
/// otherwise.
MuscleTorqueSign parse_muscle_torque_sign(std::string_view text);

/// "consistent" or "as_printed".
std::string_view to_string(MuscleTorqueSign s);

}  // namespace armfit
