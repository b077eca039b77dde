// The configurations the diagnosis works on (the fitted ones and the held-out ones, in that
// order) and the model runs every step shares: the residuals and moment deviations of a
// model point, the mean MAE on some configurations, and the model linearised over them.
#pragma once

#include <atomic>
#include <cstddef>
#include <vector>

#include "linearised.hpp"
#include "parameter_layout.hpp"
#include "records.hpp"
#include "residuals.hpp"
#include "../fit/objective.hpp"
#include "../fit/thread_pool.hpp"
#include "../simulate/simulator.hpp"

namespace armfit {

/// A model point's simulations with the residuals and (optionally) moment deviations of
/// every configuration.
struct Analysis {
  std::vector<TargetSimulations> sims;
  std::vector<ConfigurationResidual> residuals;
  std::vector<MomentDeviation> moments;
};

class ConfigurationSet {
 public:
  /// `held_out[i]`: configuration i was not among those fitted.
  ConfigurationSet(const Subject& subject, std::vector<FitTarget> all, std::vector<bool> held_out, ThreadPool& pool,
                   SolverOptions solver, const std::atomic<bool>* stop);

  const Subject& subject() const { return subject_; }
  const std::vector<FitTarget>& all() const { return all_; }
  std::size_t size() const { return all_.size(); }
  bool held_out(std::size_t i) const { return held_out_[i]; }
  bool stopped() const { return stop_ && stop_->load(); }
  ThreadPool& pool() const { return pool_; }
  const SolverOptions& solver() const { return solver_; }
  const std::atomic<bool>* stop() const { return stop_; }

  /// Simulates every configuration at `point`: residuals (noise moderated over all of
  /// them) and, with `moments`, the moment deviations.
  Analysis analyse(const ModelPoint& point, bool moments = true);

  /// The moment deviations of an analysis made without them (from its simulations).
  void add_moments(Analysis& a, const ModelPoint& point) const;

  /// The configurations `idx`, in that order, as the refits see them: each averaged
  /// recording less the rest-angle spread correction (set_spread_correction).
  std::vector<FitTarget> subset(const std::vector<std::size_t>& idx) const;
  /// The refits, like the journal's fit, simulate each configuration from its trials' mean
  /// rest angle; the residuals the diagnosis tests simulate each trial from its own. Where
  /// the trials start on both sides of a joint limit (experiment 2 rests at theta_lim1) the
  /// two differ by more than the noise, and a model fitted one way fails the other's test.
  /// From `a` (simulations of every configuration, per trial and from the mean), the
  /// correction d_i(t) = mean_j sim_ij(t) - sim_i(t) is subtracted from each averaged
  /// recording the refits fit, so that they fit what the residuals test.
  void set_spread_correction(const Analysis& a);

  /// The model at `point` (`free_effects` free, ParameterLayout) linearised over the
  /// configurations `configs` (linearised.hpp).
  LinearisedFit linearise(const ModelPoint& point, const std::vector<std::size_t>& free_effects,
                          const std::vector<std::size_t>& configs) const;
  /// The same over the parameters of `layout`.
  LinearisedFit linearise(const ModelPoint& point, const ParameterLayout& layout,
                          const std::vector<std::size_t>& configs) const;

  /// The free parameters of `free_effects` fitted to the configurations `configs`: a
  /// per-experiment parameter only for the experiments among them (ParameterLayout).
  ParameterLayout layout(const std::vector<std::size_t>& free_effects, const std::vector<std::size_t>& configs) const;

 private:
  const Subject& subject_;
  std::vector<FitTarget> all_;
  std::vector<std::vector<double>> spread_;  // per configuration, on its grid; empty: none
  std::vector<bool> held_out_;
  ThreadPool& pool_;
  SolverOptions solver_;
  const std::atomic<bool>* stop_;
  TrialSimulator trials_;
};

/// Residual totals (residual_totals) of the configurations `idx`.
ResidualTotals totals_on(const std::vector<ConfigurationResidual>& r, const std::vector<std::size_t>& idx);

/// Mean MAE of the configurations `idx`; -1 for none.
double mean_mae_on(const std::vector<ConfigurationResidual>& r, const std::vector<std::size_t>& idx);

}  // namespace armfit
