// The subject file's `fit:` section: what the fit compares and how (journal sec. 5, 7.4).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "armfit/experiment.hpp"
#include "armfit/muscle.hpp"

namespace armfit {

/// The local optimiser of NLopt used for every seed and restart.
enum class FitAlgorithm { subplex, nelder_mead };

struct FitSettings {
  /// Experiments whose configurations enter the MAE (eq. 20). Journal: 2 and 3.
  std::vector<Experiment> experiments{Experiment::flexion_horizontal, Experiment::extension_leaned};
  /// Hand loads [kg] of the fitted configurations. Journal: 0, 1, 2.
  std::vector<double> loads{0.0, 1.0, 2.0};
  /// MAE window after the release [s], > 0. Journal: 2.
  double window_s = 2.0;
  /// Weight each sample's absolute error by 1 / (trial SD + floor) (normalised), so that
  /// samples where the trials disagree count less. Journal: no weighting.
  bool weight_by_spread = false;
  /// Held-out experiments, predicted after the fit. Journal: experiment 1.
  std::vector<Experiment> validation_experiments{Experiment::extension_vertical};
  /// Window of the held-out prediction's MAE [s], > 0. Journal: the first 0.4 s of exp. 1.
  double validation_window_s = 0.4;
  /// A parameters file of an earlier fit, the journal's first seed (resolved against the
  /// subject file's folder); absent: that seed is skipped.
  std::optional<std::filesystem::path> earlier_fit;
  /// Nelder-Mead by measurement: on the synthetic P1 protocol it reached the same MAE as
  /// Subplex (0.0081188 vs 0.0081187 rad) with 2171 instead of 6088 evaluations (docs/benchmarks-2026-12-13.md).
  FitAlgorithm algorithm = FitAlgorithm::nelder_mead;
  /// Overrides the subject file's model.muscle_torque_sign for the fit, when given.
  std::optional<MuscleTorqueSign> muscle_torque_sign;
};

}  // namespace armfit
