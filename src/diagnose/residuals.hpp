// Locate: each configuration's residual between the recordings and the model, judged against
// the noise estimated from the repeated trials, with the correlation of samples 5 ms apart
// accounted for; and the windows where the disagreement is systematic.
//
// Each trial is simulated from its own rest angle, so the trials' scatter about their
// simulations is measurement noise (markers, soft-tissue drift) and not the spread of the
// starting angle, which the model explains.
#pragma once

#include <vector>

#include "armfit/effects.hpp"
#include "records.hpp"
#include "../fit/objective.hpp"
#include "../fit/thread_pool.hpp"
#include "../simulate/simulator.hpp"

namespace armfit {

/// A full model state: the seven passive parameters and the candidate terms.
struct ModelPoint {
  PassiveParams<double> passive{};
  EffectParams<double> effects{};
};

/// Simulations of one target: from its mean rest angle (what the fit compares) and from each
/// trial's own rest angle.
struct TargetSimulations {
  Trajectory mean;
  std::vector<Trajectory> trials;
  bool ok = true;  ///< every simulation succeeded
};

/// Simulates targets and their trials in parallel, one Simulator per pool thread; the results
/// do not depend on the thread count.
class TrialSimulator {
 public:
  TrialSimulator(const Subject& subject, ThreadPool& pool, SolverOptions solver = {});
  std::vector<TargetSimulations> run(const std::vector<FitTarget>& targets, const ModelPoint& point);

 private:
  const Subject& subject_;
  ThreadPool& pool_;
  std::vector<Simulator> simulators_;
};

/// Smoothing of the trials' variance over time [s] (half width): more degrees of freedom for
/// the noise estimate than n - 1 at each sample.
inline constexpr double noise_smoothing_s = 0.5;

/// Residual statistics of one configuration (see ConfigurationResidual). The noise of the
/// mean residual at sample k is sqrt(s_k^2 / n), s_k^2 the trials' variance about their own
/// simulations averaged over +-noise_smoothing_s; tau_int from the standardised deviations.
ConfigurationResidual configuration_residual(const Subject& subject, const FitTarget& target,
                                             const TargetSimulations& sims, const ModelPoint& point,
                                             bool held_out);

/// Recomputes chi2 and p_value from residual, noise, noise_dof and tau_int.
void update_chi2(ConfigurationResidual& c);

/// Moderates each configuration's noise estimate with the subject's pooled one (empirical
/// Bayes, as the moderated t-statistic of Smyth 2004): s^2 -> (nu s^2 + d0 s0^2) / (nu + d0),
/// nu -> nu + d0, s0^2 the trials' variance pooled over all configurations. Three trials
/// alone say little about their noise; the same markers and skin in the other
/// configurations say more.
void moderate_noise(std::vector<ConfigurationResidual>& residuals, double prior_dof = 4);

/// Windows of systematic disagreement. Fixed windows (0.1-1.6 s, shifted by half their
/// length, and the whole configuration) are each tested by their mean residual against its
/// SD under the noise (per-sample SDs and autocorrelation rho), Student's t with the noise
/// estimate's degrees of freedom, two-sided, Bonferroni-adjusted over the effective number of
/// windows of all configurations, at alpha / 2; significant windows that overlap are one
/// mismatch. A configuration whose chi-square test fails at alpha / 2 (Bonferroni over the
/// configurations) without such a window is reported at its strongest window.
std::vector<Mismatch> locate_mismatches(const std::vector<ConfigurationResidual>& residuals,
                                        double alpha);

/// Sum of chi2 and of n_eff over the residuals.
struct ResidualTotals {
  double chi2 = 0, n_eff = 0, mae = 0;  ///< mae: mean of the configurations' MAEs
};
ResidualTotals residual_totals(const std::vector<ConfigurationResidual>& residuals);

}  // namespace armfit
