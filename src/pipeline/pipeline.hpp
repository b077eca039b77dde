// The pipeline as separate stages with plain structs between them: subject -> recordings
// (from the files a subject file lists, or from an in-memory generated protocol) -> targets
// -> fit -> assessment (prediction, uncertainty, MAE surfaces) -> diagnosis -> report.
// run_subject_fit (pipeline/subject_fit.hpp) composes them with the results folder; the
// benchmarks and tests call the same stages, so that what they time or check is what ships.
#pragma once

#include <atomic>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "../diagnose/diagnosis.hpp"
#include "../fit/fit_procedure.hpp"
#include "../fit/objective.hpp"
#include "../fit/thread_pool.hpp"
#include "../io/subject_file.hpp"
#include "../recordings/coverage.hpp"
#include "../recordings/session.hpp"
#include "../report/fit_report.hpp"
#include "../simulate/simulator.hpp"

namespace armfit {

struct GeneratedProtocol;

// ---- Subject ---------------------------------------------------------------------------

/// A subject file as the fit uses it.
struct SubjectInput {
  LoadedSubject loaded;  ///< fit.muscle_torque_sign, when given, already applied to the subject
  std::optional<PassiveParams<double>> earlier;  ///< fit.earlier_fit, read
};

/// Reads the subject file and its earlier fit (both checked before any work). Throws
/// InputError naming file, line and field.
SubjectInput read_subject_input(const std::filesystem::path& subject_file);

// ---- Recordings ------------------------------------------------------------------------

struct Recordings {
  RecordingsResult result;             ///< trials and per-configuration averages
  std::optional<FitCoverage> coverage;  ///< what of the fit section they cover (from files only)
};

/// The window every trial is processed over: the longer of the fit's and the held-out
/// prediction's [s].
double recordings_window(const FitSettings& settings);

/// The recordings the subject file lists, read, processed, checked and averaged, with the
/// fit section's coverage. Throws InputError when no fitted configuration keeps a trial.
Recordings recordings_from_files(const LoadedSubject& subject);

/// A generated protocol (synth/protocol.hpp, in memory, never written) through the same
/// processing as a file: each Vicon CSV parsed, processed over `window_s`, quality-checked
/// and averaged. `subject` gives the marker names. No coverage (the subject file's list is
/// not the protocol's). Throws std::logic_error when a trial's file is missing.
Recordings recordings_from_protocol(const LoadedSubject& subject, const GeneratedProtocol& protocol,
                                    double window_s);

// ---- Targets ---------------------------------------------------------------------------

struct TargetSet {
  std::vector<FitTarget> fitted;      ///< fit.experiments x fit.loads over fit.window_s, with trials
  std::vector<FitTarget> validation;  ///< held out over validation_window_s: the prediction's MAE
  std::vector<FitTarget> held_out;    ///< held out over fit.window_s, with trials: for the diagnosis
};

/// The targets of the fit section. Throws InputError (field "fit" of subject.file) when no
/// fitted configuration has a usable trial.
TargetSet make_target_set(const Recordings& recordings, const LoadedSubject& subject);

// ---- Fit -------------------------------------------------------------------------------

/// What the fit and the stages after it evaluate: a thread pool and one objective per target
/// group. Not movable (the objectives refer to the pool); build it in place.
struct FitProblem {
  FitProblem(const Subject& subject, TargetSet targets, unsigned threads, const SolverOptions& solver = {});
  SolverOptions solver;
  ThreadPool pool;
  Objective objective;                 ///< the fitted configurations
  std::optional<Objective> validation;  ///< the held-out prediction; absent when none is recorded
  std::vector<FitTarget> held_out;     ///< for the diagnosis
};

/// The journal's seeds: the earlier fit (when given), the physiological point, zeros.
std::vector<Seed> fit_seeds(const std::optional<PassiveParams<double>>& earlier);

/// The fit's local algorithm etc. as the subject's fit section asks.
FitProcedureOptions fit_procedure_options(const FitSettings& settings);

struct FitRun {
  FitOutcome outcome;
  double wall_s = 0;  ///< both stages
};

/// Both stages of the fit (fit/fit_procedure.hpp) on problem.objective.
FitRun run_fit(FitProblem& problem, const std::vector<Seed>& seeds, const FitProcedureOptions& options,
               const std::atomic<bool>* stop = nullptr, const FitProgressFunction& progress = {});

// ---- Assessment ------------------------------------------------------------------------

struct AssessmentOptions {
  bool uncertainty = true;  ///< false: unknown (NaN), e.g. after an interrupt
  bool surfaces = false;    ///< the 21 MAE surfaces
  int surface_points = 11;  ///< per axis
};

struct FitAssessment {
  ConfigurationResults fitted, validation;  ///< the simulations at the fitted values
  ParameterUncertainty uncertainty;
  std::vector<MaeGrid> surfaces;
};

/// The fitted and held-out configurations simulated at `params`, the uncertainty and (when
/// asked) the MAE surfaces, all on problem's objectives (their counters count them).
FitAssessment assess_fit(FitProblem& problem, const PassiveParams<double>& params, const AssessmentOptions& options,
                         const std::atomic<bool>* stop = nullptr);

/// The uncertainty of a run that did not estimate it: unknown (NaN, written as null), never
/// the zeros of a default that would read as certainty.
ParameterUncertainty unknown_uncertainty();

// ---- Diagnosis -------------------------------------------------------------------------

/// The diagnosis (diagnose/diagnosis.hpp) of the model fitted at `params`, over the fitted
/// and the held-out configurations (fit window, with trials).
Diagnosis diagnose_fit(FitProblem& problem, const PassiveParams<double>& params, const DiagnosisOptions& options,
                       const std::atomic<bool>* stop = nullptr, const DiagnosisProgress& progress = {});

// ---- Report ----------------------------------------------------------------------------

/// The report of a run, ready for write_fit_report (report/fit_report.hpp). Points into
/// `recordings` and `diagnosis` (nullptr: not run), which must outlive it. Timing counts the
/// problem's objectives as they stand.
FitReport make_report(const SubjectInput& subject, const std::filesystem::path& subject_file,
                      const Recordings& recordings, const FitProblem& problem, const FitRun& fit,
                      FitAssessment assessment, const Diagnosis* diagnosis);

}  // namespace armfit
