// The fitted model linearised about its optimum: the simulated angles of all configurations
// and their Jacobian with respect to the free parameters (one central-difference sensitivity,
// 2 p + 1 evaluations). From it, without simulating again:
//   - the model refitted to a subset of the configurations, by one Gauss-Newton step from the
//     full fit: x_S = x + (J_S^T J_S)^+ J_S^T (y_S - f_S), within the bounds;
//   - its prediction of configurations it was not fitted to: f_c + J_c (x_S - x);
//   - a subset's parameter uncertainty (fit/uncertainty.hpp on the subset's rows).
// Exact for a model linear in its parameters; for this one a close approximation while the
// subset's optimum lies near the full one (tests/test_linearised.cpp holds it against real
// refits). It makes cross-validation over all configurations and the per-group fits of the
// consistency check cost one sensitivity instead of dozens of refits.
#pragma once

#include <cstddef>
#include <vector>

#include "../fit/objective.hpp"
#include "../fit/uncertainty.hpp"

namespace armfit {

/// Directions of the parameter space whose curvature (eigenvalue of J_S^T J_S) is below this
/// fraction of the largest are left at the full fit: these are the long valleys of the MAE
/// surfaces, where the data say little and one linear step overshoots (measured on P1: with
/// 1e-12 a step raised the others' squared error where a real refit lowered it; from 1e-5 on
/// the left-out configuration's MAE matches the real refit's to 2 %).
inline constexpr double linearised_cutoff = 1e-5;

class LinearisedFit {
 public:
  /// `targets` all configurations, `s` the Jacobian of their concatenated samples at `x`.
  LinearisedFit(std::vector<FitTarget> targets, SampleJacobian s, std::vector<double> x, std::vector<double> lo,
                std::vector<double> hi);

  /// The parameters refitted to the configurations `subset` (indices into the targets) by one
  /// Gauss-Newton step from x within the bounds (an active set: a parameter the step would
  /// take out of its bounds is held at the bound and the others re-solved). Directions the
  /// subset does not determine (linearised_cutoff) are left at x.
  std::vector<double> refit(const std::vector<std::size_t>& subset) const;

  /// MAE of configuration c (mean |measured - predicted|) predicted at parameters x_new [rad].
  double predicted_mae(std::size_t c, const std::vector<double>& x_new) const;

  /// Leave-one-configuration-out: for each configuration, its MAE predicted from the
  /// refit to all the others, in target order [rad].
  std::vector<double> leave_one_out() const;

  /// The parameters of a subset's refit and their uncertainty (fit/uncertainty.hpp, on the
  /// subset's rows of the Jacobian, linearised about the refit).
  VectorUncertainty subset_uncertainty(const std::vector<std::size_t>& subset, const std::vector<double>& x_new) const;

  const std::vector<double>& x() const { return x_; }
  bool ok() const { return s_.ok && s_.rows == rows_; }

 private:
  std::vector<FitTarget> targets_;
  SampleJacobian s_;
  std::vector<double> x_, lo_, hi_;
  std::vector<std::size_t> start_;  // first row of each target
  std::size_t rows_ = 0;
};

}  // namespace armfit
