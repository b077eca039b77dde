// What passive free-fall data can determine of the nine-muscle model (Wojnicz & Wittbrodt,
// Part II): the Fisher information of its 21 passive parameters in log space (9 kappa, 9 eta,
// K_lig, w_lig, b_arm; muscle_set.hpp) from the journal's protocol (Yu & Wilson, sec. 4.2-4.4:
// experiments 1-3 x hand loads 0, 1, 2 kg, each a free fall from the journal's start), and
// what extra measurements add: a known external moment, another posture, a stimulated muscle.
//
// Sensitivities S_kj = d alpha(t_k) / d log p_j by central differences of the simulator
// (simulator.hpp) with a log step h, checked against a second step; F = S^T S / sigma^2
// (independent Gaussian angle noise of SD sigma at every sample); fisher.hpp does the rest.
// Departure from a full Cramer-Rao analysis: the noise of the averaged recordings is
// correlated in time (a model error rather than white noise), so the standard errors here
// are lower bounds; the ranking of directions is what the study is for.
// docs/nine-muscle-identifiability.md gives the results.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "armfit/experiment.hpp"
#include "armfit/subject.hpp"
#include "fisher.hpp"
#include "muscle_data.hpp"
#include "muscle_set.hpp"
#include "simulator.hpp"

namespace armfit::nine_muscle {

/// Number of passive parameters of the study: 9 kappa, 9 eta, K_lig, w_lig, b_arm.
inline constexpr std::size_t study_parameters = 21;

/// The 21 names in the order of to_log_vector: "kappa_<muscle>" x 9, "eta_<muscle>" x 9,
/// "K_lig", "w_lig", "b_arm" (each meaning the log of that parameter).
std::vector<std::string> parameter_names(const MuscleData& d);

/// log p in the order of parameter_names (empty kappa/eta: the defaults). Every value must be
/// > 0 (a zero eta or b_arm has no log; throws std::invalid_argument).
std::vector<double> to_log_vector(const NinePassiveParams& p, std::size_t muscles);
/// The inverse of to_log_vector (w_lig, K_lig, b_arm included).
NinePassiveParams from_log_vector(const std::vector<double>& q, std::size_t muscles);

/// One free fall of a protocol.
struct StudyConfiguration {
  std::string label;               ///< e.g. "exp1 0kg", "exp2 1kg +chirp"
  Experiment experiment = Experiment::extension_vertical;  ///< for the subject's J and load lever
  double load_kg = 0;              ///< hand load [kg], >= 0
  double phi = 0;                  ///< upper-arm posture angle [rad] (posture_angle for the journal's)
  double beta = 0;                 ///< abduction [rad]
  double alpha0 = 0;               ///< start, flexion from full extension [rad]
  std::function<double(double)> M_ext;  ///< known external moment [N m] (flexion > 0); empty: none
  int stimulated = -1;                  ///< muscle index with known internal forces, -1: none
  std::function<double(double)> stimulation;  ///< its belly force F(t) [N]: P11 = P12 = P2 = P31 = P32 = F
};

struct StudyProtocol {
  std::string name;         ///< "journal", "external moment", ...
  std::string description;  ///< one line
  std::vector<StudyConfiguration> configurations;
};

/// The journal's nine: experiments 1-3 x loads 0, 1, 2 kg, alpha0 = pi - nominal_theta0(e,
/// theta_lim1), phi = posture_angle(e), beta = 0.
StudyProtocol journal_protocol(const Subject& s);

struct StudyOptions {
  NinePassiveParams nominal{};  ///< where the information is evaluated (empty kappa/eta: defaults)
  /// Angle noise SD [rad]: the two-muscle fit of P1 leaves an MAE of 0.0081 rad
  /// (docs/recording-formats.md), sigma = MAE sqrt(pi/2) for Gaussian residuals.
  double sigma = 0.0102;
  double rate_hz = 200;        ///< sampling of the recordings (data/synthetic/P1: Vicon CSV at 200 Hz)
  double duration_s = 2;       ///< the fit window after the release [s]
  double log_step = 0.01;      ///< central-difference step in log p
  double log_step_check = 0.03;///< second step, journal protocol only (0: no check)
  double se_threshold = 0.1;   ///< determined: standard error in log p below this
  double prior_sd = 10;        ///< weak prior of the marginal errors [log p]
  unsigned threads = 2;        ///< >= 1; results do not depend on it
  /// Start each muscle at the two-muscle model's natural-length angle of its group (reduction
  /// .hpp) instead of the paper's relaxed start (zero force at release).
  bool natural_length_start = false;
  bool extra_measurements = true;   ///< also the three extra protocols below
  double chirp_amplitude = 0.5;     ///< (a) M_ext = A sin(2 pi (f0 t + (f1 - f0) t^2 / (2 T))) [N m]
  double chirp_f0 = 0.5, chirp_f1 = 5;  ///< [Hz]
  double other_phi = M_PI;          ///< (b) upper arm overhead, start at full extension
  std::string stimulated_muscle = "BRD";  ///< (c) FES of one muscle
  double stimulation_force = 20;    ///< (c) plateau of its belly force [N] (ramps 0.2-0.4 s up, 1.0-1.2 s down)
  SimulationOptions simulation{};
};

/// The information of one protocol (for an extra one: alone, and with the journal's).
struct ProtocolIdentifiability {
  std::string name, description;
  std::vector<std::string> configuration_labels;
  std::size_t samples = 0;
  FisherAnalysis fisher;          ///< this protocol alone
  FisherAnalysis with_journal;    ///< extra protocols: this + the journal's (journal: = fisher)
  std::vector<FisherDirection> new_directions;  ///< determined by with_journal beyond the journal's
  int failures = 0;               ///< simulations that failed (their columns are zero)
};

/// The sec. 7.1 test of one pair of muscles (or groups) for one parameter kind.
struct SeparationTest {
  std::string name;         ///< e.g. "kappa: BIClong vs BICshort"
  std::vector<double> a, b; ///< the two combinations of log p compared
  double angle_deg = 0;     ///< angle between their sensitivity columns (journal protocol)
  DirectionError se;        ///< of the difference direction a/|a| - b/|b| (journal protocol)
  DirectionError se_all;    ///< the same with every extra protocol added
  /// The pair alone (every other parameter known): q = q0 + x_a a + x_b b, the 2 x 2 Fisher
  /// information of (x_a, x_b) and the standard error 1/sqrt(lambda_min) of its weaker
  /// combination (infinite for collinear columns): can the two be split at all.
  double se_pair = 0;
  double se_pair_all = 0;   ///< the same with every extra protocol added
};

/// One configuration's nominal trajectory (for figures).
struct StudyTrajectory {
  std::string protocol, label;
  std::vector<double> t, alpha;  ///< [s], [rad]
};

struct IdentifiabilityReport {
  std::vector<std::string> names;       ///< parameter_names
  std::vector<double> nominal_log;      ///< log p at the evaluation point
  std::string subject;
  double sigma = 0, rate_hz = 0, duration_s = 0, log_step = 0, log_step_check = 0;
  bool natural_length_start = false;
  /// Per parameter: |S_h - S_h2| / |S_h| (Frobenius over the journal protocol's samples).
  std::vector<double> step_check;
  int rank_check = -1;                  ///< the journal protocol's rank with the second step
  ProtocolIdentifiability journal;
  std::vector<ProtocolIdentifiability> extras;
  FisherAnalysis all;                   ///< journal + every extra
  std::vector<SeparationTest> separation;
  std::vector<StudyTrajectory> trajectories;
  long simulations = 0;
  double wall_s = 0;
  unsigned threads = 0;

  std::string to_markdown() const;
  std::string to_json() const;  ///< everything above (FIMs, eigenvectors, trajectories)
};

/// The study (see the file). Throws std::invalid_argument for bad options.
IdentifiabilityReport study_identifiability(const MuscleData& d, const Subject& s, const StudyOptions& options = {});

/// Central-difference sensitivities of alpha at the grid times to log p (columns in
/// parameter_names order) for each configuration of `protocol`, rows stacked configuration
/// by configuration; the nominal trajectories in `trajectories` when not null. `failures`
/// counts failed simulations (their columns stay zero). Runs on `threads` std::threads,
/// results by index (independent of the thread count).
SensitivityMatrix protocol_sensitivities(const MuscleData& d, const Subject& s, const StudyProtocol& protocol,
                                         const std::vector<double>& q, double log_step, const std::vector<double>& t,
                                         const StudyOptions& options, std::vector<StudyTrajectory>* trajectories,
                                         int* failures, long* simulations);

}  // namespace armfit::nine_muscle
