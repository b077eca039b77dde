// Synthetic recordings of the journal's free-fall protocol (sec. 4): the generator behind
// armfit_synth. For each experiment 1, 2, 3 it makes 16 trials (5 x 0 kg, 5 x 1 kg,
// 3 x 2 kg, 3 x 0 kg), each a 10-s Vicon Nexus CSV at 200 Hz of the ten markers of
// canonical_marker_names() in a lab frame with Z up:
//
//  - the forearm rests at theta0 (nominal start of the experiment plus a normal spread,
//    truth noise.theta0_sd_deg) until the trigger block is removed at a continuous random
//    instant t_r, uniform in 0.5-5 s; from t_r on, the angle is the model's trajectory from
//    rest at theta0 (CVODE, rtol 1e-8), simulated on the frame times shifted by t_r;
//  - the trigger-block markers TrigA/TrigB sit 4 cm below the wrist centre, 5 cm either side
//    along Y; at t_r they fall with a constant acceleration drawn from 15-25 m/s^2 and stop
//    40 cm lower (the floor);
//  - every marker gets white noise (truth noise.marker_sd_mm); the eight arm markers
//    (skin markers) also a slow soft-tissue drift, per axis a sum of 2-3 sinusoids of
//    0.05-0.5 Hz with amplitudes from drift_mm/3 to drift_mm; the block is rigid: noise only;
//  - marker gaps (truth `gaps`): a count drawn at random (3-15 frames each, the first half
//    of them, rounded up, inside the first 2.5 s after the release, the rest outside it,
//    in one of the seven markers of the angle, eqs. 13-15), or an explicit list;
//  - the truth's not_relaxed trial has a constant contractile force (ActiveForceFunction);
//  - positions rounded to 0.1 mm (Vicon's resolution) and written with one decimal in mm;
//  - the truth's hidden effects (armfit/terms/) in every trial's simulation, those needing
//    time, the rest angle or the delayed state from the trial's own rest angle and release;
//    measurement terms place the arm markers at the true angle + their offset (the
//    measurement is biased, the dynamics are not).
//
// Output formats: Vicon Nexus CSV files as above, or (OutputFormat::angle, for compact
// datasets) plain t,theta CSVs (recordings/angle_csv.hpp) computed from those same noisy
// markers by the normal processing: the elbow angle of eqs. 13-18 and the release detected
// from the trigger block, t from the detected release, from angle_rest_s before it to
// angle_after_s after it; t with 9 decimals (the release is sub-frame), theta with 5
// (1e-5 rad, far below the marker noise). Gaps cannot be written in that format (an angle
// CSV has no missing samples): a truth with gaps is rejected.
//
// Seeded: each trial draws from its own stream, derived from (seed, subject name,
// experiment, trial), and the gap plan from a stream of its own (seed, subject name), so one
// trial's text does not depend on any other trial and two subjects run with the same seed
// are still independent. The same truth, subject and seed give byte-identical files (the
// draws are platform-independent; the trajectories and sin/cos/log come from the platform's
// libm and CVODE, which could in rare cases move a value across a 0.1 mm rounding edge on a
// different platform or compiler).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "armfit/experiment.hpp"
#include "armfit/subject.hpp"
#include "../recordings/marker_data.hpp"
#include "../simulate/simulator.hpp"
#include "marker_kinematics.hpp"
#include "truth_file.hpp"

namespace armfit {

/// What the generator writes per trial.
enum class OutputFormat {
  vicon,  ///< Vicon Nexus CSV of the ten markers (the default)
  angle,  ///< t,theta CSV from the processed markers (see above)
};

/// Fixed properties of the recording protocol (not part of the hidden truth).
struct ProtocolOptions {
  OutputFormat format = OutputFormat::vicon;
  double angle_rest_s = 0.5;       ///< angle format: rest written before the release [s]
  double angle_after_s = 2.5;      ///< angle format: motion written after the release [s]
  double rate_hz = 200.0;          ///< Vicon frame rate [Hz]
  int frames = 2000;               ///< frames per trial (10 s at 200 Hz); frame k at (k-1)/rate
  double release_min = 0.5;        ///< earliest release after the first frame [s]
  double release_max = 5.0;        ///< latest release [s]
  double trigger_below_wrist = 0.04;   ///< block markers below the wrist centre [m]
  double trigger_half_spacing = 0.05;  ///< TrigA at +Y, TrigB at -Y of the wrist [m]
  double trigger_accel_min = 15.0;     ///< block acceleration range [m/s^2]
  double trigger_accel_max = 25.0;
  double trigger_drop = 0.40;          ///< fall of the block to the floor [m]
  double qc_window = 2.0;          ///< the analysis window: a gap from the rest window before the release to this long after it spoils a trial [s]
  int gap_frames_min = 3;          ///< length range of random gaps [frames]
  int gap_frames_max = 15;
  double resolution = 1e-4;        ///< position quantum written to the files [m] (0.1 mm)
  /// Where the markers sit; see marker_geometry_for for the subject-scaled default.
  MarkerGeometry geometry{};
  /// Solver for the trajectories: rtol 1e-8, generous step and event budgets for 9.5 s.
  SolverOptions solver = default_solver();

  static SolverOptions default_solver() {
    SolverOptions s;
    s.rtol = 1e-8;
    s.atol = 1e-10;
    s.max_steps = 500000;
    s.max_events = 20000;
    return s;
  }
};

/// MarkerGeometry scaled to a subject: Hand marker at l_arm from the elbow, wrist centre at
/// 0.765 l_arm, upper arm 0.186 x body height; shoulder 1.30 m above the lab floor.
MarkerGeometry marker_geometry_for(const Subject& s);

/// One trial of the protocol.
struct TrialPlan {
  Experiment experiment = Experiment::extension_vertical;
  int trial = 1;            ///< 1-16 within the experiment
  double load_kg = 0;       ///< hand load [kg]
  std::string file_name;    ///< exp{E}_{L}kg_t{NN}.csv
};

/// The 48 trials in recording order: experiment 1 trials 1-16, then 2, then 3.
std::vector<TrialPlan> protocol_plan();

/// A gap as placed in a trial.
struct GapRecord {
  std::string marker;       ///< canonical name
  long first_frame = 0;     ///< frame number of the first missing frame (1-based, as in the file)
  int frames = 0;           ///< missing frames
  double start_after_release = 0;  ///< time of the first missing frame minus t_r [s]
  double end_after_release = 0;    ///< time of the last missing frame minus t_r [s]
  bool in_qc_window = false;       ///< a missing frame lies in the frames quality control checks (qc_window_frames)
};

/// What one trial holds, besides its file.
struct TrialRecord {
  TrialPlan plan;
  double release_time = 0;     ///< t_r after the first frame [s]
  long release_frame = 0;      ///< first frame at or after t_r
  double theta0 = 0;           ///< resting angle [rad]
  double trigger_accel = 0;    ///< block acceleration [m/s^2]
  bool not_relaxed = false;
  Muscle active_muscle = Muscle::biceps;  ///< when not_relaxed
  double active_force = 0;     ///< [N], when not_relaxed
  std::vector<GapRecord> gaps;
  SimResult sim;               ///< solver counters of the trajectory
};

/// One generated trial: its record, the angle at every frame and the file text.
struct GeneratedTrial {
  TrialRecord record;
  std::vector<double> time;    ///< frame times [s] (0 at the first frame)
  std::vector<double> theta;   ///< true elbow angle at each frame [rad]
  MarkerData markers;          ///< as generated (rounded, with gaps)
  std::string csv;             ///< the file text: format_vicon_csv compacted to 0.1 mm, or the angle CSV
};

struct GeneratedFile {
  std::string name;            ///< file name inside the output folder
  std::string text;
};

/// The whole protocol, in memory: 48 CSV files, then generated.yaml and recordings.yaml.
struct GeneratedProtocol {
  std::vector<TrialRecord> trials;
  std::vector<GeneratedFile> files;
};

/// Settings of one generator run that are written into its manifest.
struct GeneratorRun {
  std::uint64_t seed = 1;
  std::string truth_file;         ///< as given on the command line (manifest only)
  std::string subject_file;       ///< likewise
  /// Folder of the CSV files relative to the subject file's folder, for recordings.yaml,
  /// e.g. "synthetic/P1" (generic '/' separators).
  std::string recordings_prefix = "synthetic/P1";
};

/// One trial, as the full protocol would make it (the gap plan included). Throws
/// std::runtime_error when the solver fails (or, in the angle format, no release is
/// detected), std::invalid_argument for a trial not in the protocol, a truth whose subject
/// differs from s.name, or gaps with the angle format.
GeneratedTrial generate_trial(const Subject& s, const SyntheticTruth& truth, std::uint64_t seed,
                              Experiment e, int trial, const ProtocolOptions& opt = {});

/// The whole protocol in memory (no disk access).
GeneratedProtocol generate_protocol(const Subject& s, const SyntheticTruth& truth,
                                    const GeneratorRun& run, const ProtocolOptions& opt = {});

/// Writes every file of `p` into `folder` (created if needed) through write_file_atomically.
/// Returns the total number of bytes written.
std::uintmax_t write_protocol(const GeneratedProtocol& p, const std::filesystem::path& folder);

/// The generator's options for a subject: ProtocolOptions with marker_geometry_for(s).
ProtocolOptions protocol_options_for(const Subject& s);

// --- Qualitative checks of a truth (journal sec. 7.2-7.4) ------------------------------

/// Turning points of the trajectory simulated from rest at the nominal start, in the first
/// 2 s (and the first two turning points even if later).
struct ConfigurationObservation {
  Experiment experiment = Experiment::extension_vertical;
  double load_kg = 0;
  double first_turn_time = 0;    ///< first turning point (exp 1, 3: peak extension; exp 2: deepest flexion) [s]
  double first_turn_angle = 0;   ///< [rad]
  double second_turn_angle = 0;  ///< the rebound's turning point [rad]
  int turns_2s = 0;              ///< turning points in (0, 2 s]
  double cycles_2s = 0;          ///< turns_2s / 2
  double last_swing_amplitude = 0;  ///< half the angle between the last two turning points before 2 s [rad]
  double max_angle_2s = 0;       ///< [rad]
};

/// The nine configurations (experiments 1-3 x loads 0, 1, 2 kg) of a subject with the given
/// passive parameters. Throws std::runtime_error when the solver fails.
std::vector<ConfigurationObservation> observe_configurations(const Subject& s,
                                                             const PassiveParams<double>& p);

}  // namespace armfit
