// Step "validate": leave-one-configuration-out cross-validation. Each configuration is
// predicted by the model refitted to all the others (a Gauss-Newton step of the linearised
// fit, linearised.hpp), with and without the candidate term; the term must predict the
// configurations it did not see better than the base model does.
#pragma once

#include <cstddef>
#include <vector>

#include "configurations.hpp"

namespace armfit {

/// Each of `configs` predicted by the model (`free_effects` free) refitted from `start` to
/// the others: the left-out configuration's MAE per fold, in `configs` order [rad]; empty if
/// a simulation of the sensitivity failed.
std::vector<double> cross_validate(const ConfigurationSet& set, const ModelPoint& start,
                                   const std::vector<std::size_t>& free_effects,
                                   const std::vector<std::size_t>& configs);

/// Cross-validation of a candidate whose shapes were profiled: `variants` are its refits at
/// several points of its shapes' grid (shape_grid.hpp). Each fold chooses its variant on its
/// own training configurations (the one whose linearised refit to them has the lowest mean
/// MAE there) and predicts the left-out configuration with it, so the shape choice never sees
/// the configuration it is judged on. The left-out MAE per fold, in `configs` order, and in
/// `chosen` (if given) each fold's variant; empty if a sensitivity failed. With one variant,
/// cross_validate.
std::vector<double> cross_validate_choosing(const ConfigurationSet& set, const std::vector<ModelPoint>& variants,
                                            const std::vector<std::size_t>& free_effects,
                                            const std::vector<std::size_t>& configs,
                                            std::vector<std::size_t>* chosen = nullptr);

/// The folds of the base model and of the candidate compared.
struct CrossValidation {
  int folds = 0;            ///< 0: not compared (a fold list empty, or of other lengths)
  int folds_improved = 0;   ///< folds whose MAE the term lowers
  double mae_base = -1, mae_term = -1;  ///< mean fold MAE without and with the term (-1: not compared)
};

/// Compares the fold MAEs of the base model and of the candidate (same folds, same order).
CrossValidation compare_folds(const std::vector<double>& base, const std::vector<double>& term);

}  // namespace armfit
