// What a fit writes into the results folder: params.yaml, result.json, one CSV per
// configuration (measured mean, spread, simulated) and the figures (measured against
// simulated, MAE surfaces).
#pragma once

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include "../fit/fit_procedure.hpp"
#include "../fit/mae_surfaces.hpp"
#include "../fit/uncertainty.hpp"
#include "../io/fit_settings.hpp"
#include "../recordings/coverage.hpp"
#include "../recordings/session.hpp"

namespace armfit {

struct Diagnosis;

/// The targets of one group (fitted or held out) with the simulation at the fitted values.
struct ConfigurationResults {
  std::vector<FitTarget> targets;
  std::vector<ConfigurationFit> fits;
  double mae = 0;  ///< mean over the group's configurations [rad]; NaN when the group is empty
};

struct FitTiming {
  double wall_s = 0;          ///< the fit (both stages)
  double total_s = 0;         ///< the whole run
  std::size_t evaluations = 0, simulations = 0, failures = 0;
  unsigned threads = 1;
};

struct FitReport {
  std::string subject;
  std::string subject_file;
  FitSettings settings;
  MuscleTorqueSign sign = MuscleTorqueSign::consistent;
  SolverOptions solver;
  const RecordingsResult* recordings = nullptr;
  /// What of the fit section the recordings cover (result.json "fit"."fitted_experiments",
  /// "not_fitted"); nullptr: not known.
  const FitCoverage* coverage = nullptr;
  /// Warnings of the run (subject file, coverage), result.json "warnings".
  std::vector<std::string> warnings;
  FitOutcome outcome;
  ConfigurationResults fitted, validation;
  ParameterUncertainty uncertainty = ParameterUncertainty::unknown(PassiveParams<>::size);  ///< of outcome.params
  std::vector<MaeGrid> surfaces;
  FitTiming timing;
  /// The diagnosis of the fitted model (diagnose/diagnosis.hpp); nullptr: it was not run.
  const Diagnosis* diagnosis = nullptr;
};

/// The versions of armfit and the libraries it was built with, for result.json.
std::string armfit_version();

/// The CVODE armfit was built with: "SUNDIALS 6.4.1 (optimised build of Debian source
/// 6.4.1+dfsg1-3)" or "... (Debian package, unoptimised)" (CMakeLists.txt, docs/cvode-build.md).
std::string sundials_build();

/// result.json as text (also used by the tests). With a diagnosis it has the object
/// "diagnosis" (report/diagnosis_report.hpp; its wall time moved to timing.diagnosis_wall_s so
/// that everything outside "timing" is reproducible), otherwise "diagnosis": null.
std::string format_result_json(const FitReport& r);

/// Writes fit_<config>.csv, fit.png, (when surfaces were computed) mae_surfaces.png, (with a
/// diagnosis) diagnosis.md, diagnosis_residuals.png, diagnosis_moment.png and
/// diagnosis_fit.png, (when the diagnosis accepted terms) the final model's params.final.yaml
/// (io/subject_file.hpp, load_model_params) and final_<config>.csv (t, theta_mean,
/// theta_final: its trajectories, from each configuration's mean rest angle, as
/// result.json's diagnosis.final_model lists them), then params.yaml and result.json into
/// `dir`, each atomically.
/// result.json is written last, so its presence means the rest is complete. When `stop` is
/// set by then (an interrupt while the figures were drawn), r.outcome.interrupted is set
/// first, so that params.yaml and result.json say so.
void write_fit_report(const std::filesystem::path& dir, FitReport& r, const std::atomic<bool>* stop = nullptr);

}  // namespace armfit
