// How well the recordings determine each fitted parameter: a Gauss-Newton approximation of
// the parameters' covariance from the sensitivity of the simulated trajectories, with the
// residual noise corrected for the strong correlation of samples 5 ms apart.
#pragma once

#include <functional>
#include <vector>

#include "objective.hpp"

namespace armfit {

/// The uncertainty of any number of fitted parameters, in the order of the parameter vector
/// (the seven passive ones for the fit, passive plus terms' for the diagnosis).
struct ParameterUncertainty {
  std::vector<double> se;            ///< standard error: the larger of the two below
  std::vector<double> se_residuals;  ///< from the residuals (a)
  std::vector<double> se_trials;     ///< from the trial-to-trial scatter (b); NaN without trials
  /// se <= 25 % of max(|x|, 0.1 typical scale); empty when the Jacobian came without x and
  /// scales (SampleJacobian filled by hand)
  std::vector<bool> determined;
  std::vector<std::vector<double>> correlation;  ///< NaN where undefined
  double residual_sd = 0;              ///< SD of the residuals [rad]
  double lag1_correlation = 0;         ///< of the residuals at adjacent samples
  double effective_fraction = 1;       ///< effective / actual sample count, (1 - rho) / (1 + rho)
  std::size_t samples = 0;

  /// An uncertainty not estimated (an interrupted run) of n parameters: every value NaN
  /// (written as null), never the zeros of a default that would read as certainty.
  static ParameterUncertainty unknown(std::size_t n);
};

/// The former name of ParameterUncertainty (one type), kept while src/diagnose still uses it.
using VectorUncertainty = ParameterUncertainty;

/// Two estimates, of which the larger counts:
/// (a) Cov(p) ~= s^2 (J^T J)^+ (1 + rho) / (1 - rho): J the central-difference Jacobian of all
/// fitted samples' simulated angles (one-sided at a bound), s^2 the residual variance with
/// N - 7 degrees of freedom, rho the residuals' lag-1 autocorrelation (an AR(1) correction:
/// N correlated samples carry the information of about N (1 - rho) / (1 + rho) independent
/// ones). The pseudo-inverse drops directions the data do not see; a parameter with no
/// effect on the trajectories gets an infinite SE.
/// (b) A sandwich estimate from the repeated trials (FitTarget::trials): the averaged
/// trajectory is the mean of n trials, so its noise covariance is the trials' covariance / n,
/// whatever its correlation in time (soft-tissue drift, resting-angle spread):
/// Cov(p) ~= A^+ J^T Sigma J A^+ with A = J^T J.
/// Costs 14 objective evaluations. Bounds and scales: passive_parameters.
/// Approximation: the fit minimises absolute, not squared errors; near the optimum of data
/// with Gaussian noise the two curvatures differ by a constant factor only.
ParameterUncertainty estimate_uncertainty(Objective& objective, const PassiveParams<double>& p);

/// The same two estimates for any parameter vector x: `simulate(x, samples)` returns the
/// simulated angles of all `targets`, concatenated in order, and false if a simulation
/// failed. 2 x.size() + 1 calls (estimate_uncertainty is estimate_uncertainty_vector for the
/// seven parameters).
using SampleFunction = std::function<bool(const std::vector<double>& x, std::vector<double>& samples)>;

/// The simulated angles of all of the objective's targets for (p, e), concatenated in target
/// order into `out`; false if a simulation failed. `scratch` is reused between calls.
bool simulated_samples(Objective& objective, const PassiveParams<double>& p, const EffectParams<double>& e,
                       std::vector<double>& out, std::vector<ConfigurationFit>& scratch);
/// Simulated samples at x and their central-difference Jacobian with respect to x (one-sided
/// at a bound; a column is zero where a perturbed simulation failed). 2 x.size() + 1 calls.
struct SampleJacobian {
  std::vector<double> base;  ///< simulate(x)
  std::vector<double> J;     ///< column-major, base.size() rows, x.size() columns
  std::size_t rows = 0, cols = 0;
  bool ok = false;           ///< the simulation at x succeeded
  std::vector<double> x, scale;  ///< where, and the parameters' typical magnitudes (for `determined`)
  double at(std::size_t k, std::size_t i) const { return J[i * rows + k]; }
};
SampleJacobian sample_jacobian(const SampleFunction& simulate, const std::vector<double>& x,
                               const std::vector<double>& lo, const std::vector<double>& hi,
                               const std::vector<double>& scale);

/// estimate_uncertainty_vector from a computed Jacobian of the targets' samples.
ParameterUncertainty uncertainty_from_jacobian(const std::vector<FitTarget>& targets, const SampleJacobian& s);

ParameterUncertainty estimate_uncertainty_vector(const std::vector<FitTarget>& targets,
                                                 const SampleFunction& simulate, const std::vector<double>& x,
                                                 const std::vector<double>& lo, const std::vector<double>& hi,
                                                 const std::vector<double>& scale);

}  // namespace armfit
