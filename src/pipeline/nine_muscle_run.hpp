// `armfit_cli fit --model nine-muscle`: the nine-muscle model (Wojnicz & Wittbrodt, Part II)
// fitted to a subject's recordings through the pipeline's own recordings and targets stages
// (pipeline/pipeline.hpp), its group parameters by nine_muscle/nine_fit.hpp, the results
// folder written through a staging folder that replaces it only when complete
// (pipeline/results_folder.hpp), as the two-muscle fit does.
//
// The results folder (default results/<subject>-nine-muscle/):
//   params.yaml            per-muscle kappa, eta, b_arm, K_lig, w_lig, the group values and the
//                          "fitted: ...; fixed at ..." statement (nine_muscle/nine_params_file.hpp)
//   result.json            the same parameters, fitted vs fixed, MAE per configuration, runs, timing
//   mae.csv                experiment, load, fitted/held out, MAE [rad]
//   fit_<config>.csv       t, theta_mean, theta_sd, theta_sim per configuration
//   recordings.json, recordings.md and trial figures: the recordings stage's report
//   fit.png                the fitted model against the measured averages
//   moment_arms.png        the nine moment arms against alpha, 0-150 deg
//   tendon_forces.png      the tendon forces in the free fall of experiment 2, 0 kg (or the first fitted)
//   moment_deviation.png   Delta M(t) (eq. 11) of the recordings under the fitted passive model
#pragma once

#include <atomic>
#include <filesystem>
#include <ostream>
#include <string>

#include "../nine_muscle/simulator.hpp"

namespace armfit {

struct NineMuscleRunOptions {
  std::filesystem::path subject_file;
  std::filesystem::path out_dir;       ///< empty: results/SUBJECT-nine-muscle
  std::filesystem::path muscle_data;   ///< empty: nine_muscle::default_muscle_data_path()
  unsigned threads = 0;                ///< 0: the hardware's
  std::size_t max_evaluations = 400;   ///< per local run
  int max_restarts = 1;
  nine_muscle::SimulationOptions solver{1e-6, 1e-8};  ///< the fit's tolerances (as the two-muscle fit's order)
  const std::atomic<bool>* stop = nullptr;
  std::ostream* progress = nullptr;
};

struct NineMuscleRunSummary {
  bool interrupted = false;
  double mae = 0;          ///< fitted configurations [rad]
  double fit_wall_s = 0;
  std::filesystem::path out_dir;
  bool beside_earlier = false;
  std::filesystem::path earlier;
};

/// Runs the fit and writes the results folder. Throws InputError for bad input,
/// ResultsFolderRefused, ResultsNotWritten as run_subject_fit.
NineMuscleRunSummary run_nine_muscle_fit(const NineMuscleRunOptions& options);

}  // namespace armfit
