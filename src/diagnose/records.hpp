// The diagnosis's records: what each step (diagnose/step_*.hpp) finds and the orchestrator
// (diagnose/diagnosis.hpp) collects. Facts only, codes and numbers; the sentences that say
// them are written by the report layer (report/diagnosis_report.hpp).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "armfit/effects.hpp"
#include "armfit/parameters.hpp"
#include "consistency.hpp"
#include "../fit/objective.hpp"
#include "../fit/optimizer.hpp"

namespace armfit {

/// Residuals of one configuration: the trials against simulations from their own rest angles.
struct ConfigurationResidual {
  Experiment experiment = Experiment::flexion_horizontal;
  double load_kg = 0;
  bool held_out = false;          ///< not among the configurations fitted
  std::vector<double> t;          ///< [s] after release
  std::vector<double> measured;   ///< averaged measured angle [rad]
  std::vector<double> simulated;  ///< mean of the trials' simulations [rad]
  std::vector<double> residual;   ///< mean over trials of (trial - its simulation) [rad]
  std::vector<double> noise;      ///< SD of that mean, from the trials' scatter (smoothed) [rad]
  std::vector<double> omega;      ///< simulated angular velocity (mean) [rad/s]
  std::vector<unsigned char> zone;   ///< 0 between limits, 1 extension limit, 2 flexion limit
  std::vector<unsigned char> taut;   ///< bit 0 biceps, bit 1 triceps taut in the simulation
  std::vector<std::vector<double>> trial_residuals;  ///< each trial minus its own simulation [rad]
  std::vector<double> rho;   ///< autocorrelation of the noise at lags 0.. (cut where it fades)
  double noise_dof = 0;      ///< degrees of freedom of the noise estimate
  double tau_int = 1;   ///< integrated autocorrelation time of the noise [samples]
  double n_eff = 0;     ///< effective independent samples = N / tau_int
  double chi2 = 0;      ///< sum (residual / noise)^2 / tau_int: ~ n_eff F(n_eff, noise_dof) under the null
  double p_value = 1;   ///< of chi2 / n_eff against F(n_eff, noise_dof)
  double mae = 0;       ///< mean |measured - simulated| (configuration_mae of the averaged fit) [rad]
  std::size_t n_trials = 0;
};

/// Whether a configuration has a noise estimate to judge its residual against: two or more
/// trials with an effective sample count and degrees of freedom. One without is reported,
/// never judged.
inline bool has_noise_estimate(const ConfigurationResidual& r) {
  return r.n_trials >= 2 && r.n_eff > 0 && r.noise_dof > 0;
}

/// Which way the arm moves over a mismatch window: extending or flexing in at least 80 % of
/// its samples, both otherwise.
enum class MotionDirection { extending, flexing, both };

/// Where a mismatch window lies: wholly between the joint limits, wholly beyond one, or
/// partly beyond the extension (mixed_extension) or only the flexion limit (mixed_flexion).
enum class LimitPosition { between_limits, extension_limit, flexion_limit, mixed_extension, mixed_flexion };

/// The muscles taut in the simulation over more than half of a mismatch window.
enum class TautMuscles { neither, biceps, triceps, both };

/// A window in which the disagreement is systematic.
struct Mismatch {
  Experiment experiment = Experiment::flexion_horizontal;
  double load_kg = 0;
  bool held_out = false;
  double t_start = 0, t_end = 0;        ///< [s] after release
  double theta_min = 0, theta_max = 0;  ///< measured angle range in the window [rad]
  MotionDirection direction = MotionDirection::both;
  LimitPosition zone = LimitPosition::between_limits;
  TautMuscles taut = TautMuscles::neither;  ///< taut in the simulation
  double size_rad = 0;     ///< mean |residual| over the window [rad]
  double peak_rad = 0;     ///< largest residual, signed (measured - simulated) [rad]
  double size_noise = 0;   ///< mean |residual| / noise of the mean
  double z = 0;            ///< window statistic: mean residual / its SD under the noise (with its correlation)
  double p_value = 1;      ///< two-sided, Bonferroni-adjusted over the independent blocks of all configurations
  std::string explained_by;  ///< catalogue term that removed it; empty if none did
};

/// The moment deviation of one configuration, dM(t) = J theta'' - sum of the model's torques.
struct MomentDeviation {
  Experiment experiment = Experiment::flexion_horizontal;
  double load_kg = 0;
  bool held_out = false;
  std::vector<double> t, theta, omega, alpha;  ///< smoothed measured trajectory [s, rad, rad/s, rad/s^2]
  std::vector<double> dM;        ///< [N m]
  std::vector<double> dM_noise;  ///< SD of dM from the trials' scatter [N m]
};

/// One fitted parameter of an accepted term, with its 95 % confidence interval.
struct EffectParameterEstimate {
  std::string name, unit;
  double value = 0, se = 0, ci_low = 0, ci_high = 0;
  /// Not estimated: one experiment's value of a per-experiment parameter whose experiment is
  /// not among the configurations fitted (held at 0; se and interval NaN).
  bool held = false;
};

/// A shape parameter of a term (a delay, a threshold, a smoothing width, a fade time) as the
/// diagnosis chose it from its grid (ParamSpec::grid; diagnose/shape_grid.hpp).
struct ShapeChoice {
  std::string name, unit;
  double value = 0;
  std::vector<double> grid;  ///< the values it was chosen from
};

/// Why a candidate was accepted or not (the report says it in words, candidate_reason in
/// report/diagnosis_report.hpp, from these codes and the candidate's numbers).
enum class CandidateOutcome {
  not_refitted,         ///< screened only (below the refit cut, or the run was stopped)
  too_few_samples,      ///< fewer effective samples than parameters + 1: no F-test
  not_significant,      ///< p >= alpha
  significant,          ///< p < alpha, not decided: a more significant candidate was accepted first
  not_cross_validated,  ///< significant, but a simulation of the cross-validation failed
  cv_not_improved,      ///< significant, but the cross-validated prediction is not better
  accepted,             ///< significant and the cross-validated prediction is better
};

/// How a candidate fared in one round.
struct CandidateResult {
  std::string name;
  double screening_score = 0;   ///< fraction of the weighted dM variance its signature explains beyond the base model
  bool refitted = false;
  double mae = 0;               ///< after the refit, on the fitted configurations [rad]
  double chi2 = 0;              ///< sum over fitted configurations, after the refit
  double f_statistic = 0, p_value = 1;
  double validation_mae = 0;    ///< on the held-out configurations [rad]
  /// Cross-validation (leave one configuration out, every configuration in turn, held-out
  /// ones included): mean MAE of the left-out configuration predicted from a fit without it,
  /// with the term and without (-1: not computed).
  double cv_mae = -1, cv_mae_base = -1;
  int cv_folds = 0, cv_folds_improved = 0;
  double alpha = 0;             ///< the level it was tested at (alpha over the candidates refitted)
  /// Refitted in the round's second pass: none of the screen's choices was accepted, so the
  /// rest of the catalogue was refitted too (DiagnosisOptions::refit_beyond_screen).
  bool beyond_screen = false;
  /// Judged from a short refit (DiagnosisOptions::quick_evaluations): in the second pass, its
  /// short refit was not among the DiagnosisOptions::quick_kept best, so it was not refitted
  /// to convergence.
  bool quick_refit = false;
  /// Its profiled shapes at the refit kept (the lowest chi2 of those refitted); the number
  /// of grid points (variants) the screen scored and the refit tried; and the folds of the
  /// cross-validation whose training configurations chose another variant than all of them did.
  std::vector<ShapeChoice> shapes;
  int shape_variants_screened = 0, shape_variants_refitted = 0, cv_folds_other_shape = 0;
  bool accepted = false;
  CandidateOutcome outcome = CandidateOutcome::not_refitted;  ///< why it was accepted or not
};

/// The evidence that decided an accepted term.
struct EffectEvidence {
  double screening_score = 0;
  double chi2_before = 0, chi2_after = 0;  ///< residual statistic on the fitted configurations
  double n_eff = 0;                        ///< effective samples of the fitted configurations
  int added_parameters = 0;
  double f_statistic = 0, p_value = 1, alpha = 0.05;  ///< F-test; alpha after the correction for the candidates tried
  double exp1_mae_before = -1, exp1_mae_after = -1;  ///< held-out experiment 1 (-1: it was fitted)
  /// Leave-one-configuration-out cross-validation over all configurations: mean MAE of each
  /// configuration predicted from a fit without it, without and with the term [rad].
  int cv_folds = 0, cv_folds_improved = 0;
  double cv_mae_before = -1, cv_mae_after = -1;
};

struct AcceptedEffect {
  std::string name;
  std::string physics;
  std::vector<EffectParameterEstimate> params;
  std::vector<ShapeChoice> shapes;  ///< its profiled shapes as chosen (held in the final model)
  double mae_before = 0, mae_after = 0;                       ///< fitted configurations [rad]
  /// Unseen data: the cross-validation's mean MAE (each configuration predicted from a fit
  /// without it), without and with the term [rad].
  double validation_mae_before = 0, validation_mae_after = 0;
  EffectEvidence evidence;
  PassiveParams<double> passive_after{};  ///< the refitted passive parameters
  bool fitted_with_exp1 = false;          ///< experiment 1 joined the fit to determine it
};

/// One term of the sparse description of dM(t).
struct SparseTerm {
  std::string term;        ///< e.g. "theta'^3", "sign(theta')", "exp((theta - theta_lim1)/0.1)"
  double coefficient = 0;  ///< [N m per unit of the term]
  double share = 0;        ///< fraction of the weighted dM variance it explains
};

struct UnexplainedMismatch {
  Mismatch where;
  std::vector<SparseTerm> description;  ///< sparse fit of dM(t) over a generic library (all configurations)
  double explained_fraction = 0;        ///< of the weighted dM variance of all configurations
};

/// none: no mismatch, or none that a catalogue term explains significantly; explained: the
/// accepted terms explain the mismatches; unexplained: a mismatch remains; cannot_judge: no
/// configuration has two or more trials, so there is no trial-to-trial noise to test any
/// residual against (the report says so; nothing is located or refitted).
enum class Verdict { none, explained, unexplained, cannot_judge };
const char* to_string(Verdict v);

struct DiagnosisRound {
  std::vector<Mismatch> mismatches;          ///< located at the start of the round
  std::vector<CandidateResult> candidates;   ///< screened, best first
};

struct Diagnosis {
  Verdict verdict = Verdict::none;
  std::vector<Mismatch> mismatches;          ///< located with the fitted model (before any term)
  /// Whether the parameters agree when each load and each experiment is fitted alone, and
  /// lie in their physiological ranges: with the fitted model, and with the final one.
  ConsistencyCheck consistency_before, consistency_after;
  std::vector<AcceptedEffect> effects;       ///< accepted, in order
  std::vector<UnexplainedMismatch> unexplained;
  /// The sparse description of the final dM(t) whenever something is left unexplained (a
  /// mismatch or inconsistent parameters), over all configurations.
  std::vector<SparseTerm> description;
  double description_explained_fraction = 0;
  std::vector<DiagnosisRound> rounds;
  std::vector<ConfigurationResidual> residuals_before, residuals_after;  ///< all configurations
  std::vector<MomentDeviation> moment_before, moment_after;
  PassiveParams<double> passive_after{};
  EffectParams<double> effects_after{};
  /// Simulated averaged trajectories (on each configuration's grid) before and after, in
  /// residuals_before order, for the before/after figure.
  std::vector<std::vector<double>> simulated_before, simulated_after;
  /// The held-out configurations joined the fit (a mismatch there) and, refitted with them,
  /// the base model followed every configuration: the search stopped there.
  bool held_out_absorbed = false;
  /// The fitted model refitted to the trials' own rest angles before anything was located
  /// (DiagnosisOptions::refit_base): its passive parameters; every "before" is this model's.
  bool base_refitted = false;
  PassiveParams<double> passive_base{};
  double seconds = 0;
  /// Wall seconds spent in each step (base_refit, locate, consistency, screen, refit,
  /// cross_validation, uncertainty, held_out, describe), summed over the rounds: where a
  /// diagnosis's time goes.
  std::vector<std::pair<std::string, double>> step_seconds;
  bool interrupted = false;
};

/// The refits' local runs: they start next to the optimum, so a looser tolerance than the
/// fit's (1e-6) loses nothing measurable and halves their cost.
inline LocalRunOptions refit_run_options() {
  LocalRunOptions o;
  o.ftol_rel = 1e-5;
  o.xtol_rel = 1e-5;
  o.max_evaluations = 2500;
  return o;
}

struct DiagnosisOptions {
  /// Refit the fitted model first to the trials' own rest angles (the residuals' test), and
  /// have every refit fit that (ConfigurationSet::set_spread_correction).
  bool refit_base = true;
  int max_effects = 3;          ///< terms accepted at most
  int refit_candidates = 4;     ///< best screened candidates refitted per round (3 until the catalogue had 14 terms)
  double refit_score_ratio = 0.2;  ///< ... if their screening score is at least this fraction of the best's
  /// When none of the screen's choices is accepted, refit every other candidate too, each
  /// tested at alpha over the number of candidates of the round. The screen is linear in
  /// the missing torque about the base fit; a large effect that the base fit's parameters
  /// bent to absorb (a 4-deg angle offset, a limit reached earlier) can rank low there and
  /// still be the one term whose refit explains the recordings.
  bool refit_beyond_screen = true;
  /// The second pass by successive halving: every candidate refitted by one short run of
  /// this many evaluations, then the `quick_kept` of lowest MAE refitted to convergence
  /// (continuing from their short runs) and the others judged from their short runs.
  /// 0: every candidate refitted to convergence.
  std::size_t quick_evaluations = 300;
  int quick_kept = 3;
  double alpha = 0.05;          ///< family-wise level of each test
  double window_s = 2.0;        ///< analysis window after release [s]
  LocalRunOptions local = refit_run_options();  ///< optimiser runs of the refits
  int refit_restarts = 1;       ///< restarts after the first run of a refit
  bool check_consistency = true;  ///< fit each load and experiment alone (absorbed effects)
  /// Profile a candidate's shapes over their grids (diagnose/shape_grid.hpp): the screen
  /// scores every grid point, the best `shape_refits` are refitted and the lowest chi2 kept;
  /// each profiled shape counts as a parameter in the F-test. Off: shapes held at their values.
  bool profile_shapes = true;
  int shape_refits = 2;
  /// Catalogue terms not to consider (names): to rule out physics known to be absent, or to
  /// see what the diagnosis says of an effect outside the catalogue.
  std::vector<std::string> excluded_terms;
};

}  // namespace armfit
