// One local minimisation of the objective with NLopt's derivative-free Subplex or
// Nelder-Mead, within the bounds of the parameters' descriptions (armfit/parameters.hpp).
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "armfit/parameters.hpp"
#include "objective.hpp"
#include "../io/fit_settings.hpp"

namespace armfit {

/// Bounds and typical magnitude of each of the seven parameters, in PassiveParams order: the
/// columns of armfit/parameters.hpp's passive_parameters, in the vectors minimise_vector takes.
std::vector<double> lower_bounds();
std::vector<double> upper_bounds();
std::vector<double> typical_scale();

struct LocalRunOptions {
  FitAlgorithm algorithm = FitAlgorithm::subplex;
  double ftol_rel = 1e-6;              ///< stop when the MAE changes relatively less than this
  double xtol_rel = 1e-6;              ///< ... or every parameter relatively less than this
  std::size_t max_evaluations = 20000; ///< per run
  /// Initial simplex step of each parameter, as a fraction of its value or of its typical
  /// scale, whichever is larger (fminsearch uses 5 % of the value).
  double initial_step = 0.25;
};

struct LocalRunResult {
  PassiveParams<double> start{};
  PassiveParams<double> params{};
  double mae = 0;                 ///< [rad]
  std::size_t evaluations = 0;
  std::string stop_reason;        ///< NLopt's: "ftol_rel reached", "maxeval reached", ...
  bool interrupted = false;       ///< stopped by the stop flag (Ctrl-C)
};

/// Called after every evaluation with the best MAE of the run so far and the evaluations.
using ProgressFunction = std::function<void(double best_mae, std::size_t evaluations)>;

/// A function of a parameter vector to minimise.
using VectorObjective = std::function<double(const std::vector<double>& x)>;

struct VectorRunResult {
  std::vector<double> x;          ///< the best point evaluated
  double value = 0;
  std::size_t evaluations = 0;
  std::string stop_reason;
  bool interrupted = false;
};

/// One bounded local run of NLopt's Subplex or Nelder-Mead on any number of parameters: the
/// engine of minimise() below, also used by the diagnosis for models with added terms.
/// `x0` is clamped into [lower, upper]; the initial step of parameter i is
/// options.initial_step max(|x0_i|, scale_i), at most half its range.
VectorRunResult minimise_vector(const VectorObjective& f, std::vector<double> x0,
                                const std::vector<double>& lower, const std::vector<double>& upper,
                                const std::vector<double>& scale, const LocalRunOptions& options,
                                const std::atomic<bool>* stop = nullptr,
                                const ProgressFunction& progress = {});

/// minimise_vector on the seven passive parameters, their bounds and scales those of
/// passive_parameters: minimises objective(p) from `start` (clamped into the bounds).
/// When `stop` becomes true the run ends at once, returning the best point found. An
/// exception thrown by the objective stops NLopt and is rethrown here (it never crosses
/// NLopt's C callback).
LocalRunResult minimise(Objective& objective, const PassiveParams<double>& start,
                        const LocalRunOptions& options, const std::atomic<bool>* stop = nullptr,
                        const ProgressFunction& progress = {});

}  // namespace armfit
