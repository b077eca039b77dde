// The fit's objective: the mean absolute error between averaged measured and simulated elbow
// angles (journal eqs. 19-20), evaluated for all configurations of one parameter set in
// parallel.
#pragma once

#include <atomic>
#include <cstddef>
#include <string>
#include <vector>

#include "armfit/model.hpp"
#include "thread_pool.hpp"
#include "../recordings/averaging.hpp"
#include "../simulate/simulator.hpp"

namespace armfit {

/// One configuration's measured data, cut to the MAE window.
struct FitTarget {
  Experiment experiment = Experiment::flexion_horizontal;
  double load_kg = 0;
  double theta0 = 0;              ///< measured rest angle: the simulation's start [rad]
  std::vector<double> t;          ///< sample times after release, 0 .. window [s]
  std::vector<double> mean, sd;   ///< averaged measured angle and trial SD [rad]
  std::vector<double> weight;     ///< per-sample weight, summing to 1
  std::size_t n_trials = 0;
  /// The averaged trials' own trajectories on the same grid (empty when not given): their
  /// scatter about the mean is the measurement noise of the mean (fit/uncertainty.hpp).
  std::vector<std::vector<double>> trials;
  std::vector<double> trial_theta0;  ///< each of those trials' rest angle [rad]
};

/// The targets of the given experiments and loads (cut to `window_s`), in the order
/// experiment, then load. With `weight_by_spread` each sample weighs 1 / (sd + floor), the
/// floor being the median SD of the configuration (so that a single trial or a sample where
/// all trials agree does not dominate); otherwise all samples weigh the same (eq. 19).
/// `trials`, when given, are the trials the averages were made of (ConfigurationAverage::
/// trials indexes them); their trajectories are copied into the targets.
std::vector<FitTarget> make_targets(const std::vector<ConfigurationAverage>& averages,
                                    const std::vector<Experiment>& experiments,
                                    const std::vector<double>& loads, double window_s,
                                    bool weight_by_spread,
                                    const std::vector<ProcessedTrial>* trials = nullptr);

/// MAE of one configuration (eq. 19): sum_k w_k |theta_measured(t_k) - theta_sim(t_k)| with
/// the target's weights (1/N each for the journal's form). [rad]
double configuration_mae(const FitTarget& target, const std::vector<double>& simulated);

/// The MAE charged for a configuration whose simulation failed [rad]: far above any real
/// fit (an angle error of pi/2 at every sample), so the optimiser moves away, but finite.
inline constexpr double failed_simulation_mae = M_PI / 2;

struct ObjectiveCounters {
  std::size_t evaluations = 0;   ///< parameter sets evaluated
  std::size_t simulations = 0;   ///< configurations simulated
  std::size_t failures = 0;      ///< simulations that failed (penalised)
};

/// Per-configuration outcome of one evaluation.
struct ConfigurationFit {
  double mae = 0;                ///< [rad]; failed_simulation_mae when the simulation failed
  SimResult sim;                 ///< solver outcome and counters
  Trajectory trajectory;         ///< the simulated trajectory on the target's grid
};

/// Overall MAE of a parameter set over a fixed list of targets (eq. 20: the mean of the
/// configurations' MAEs). Each configuration is simulated by one thread of the pool with
/// that thread's own Simulator; the sum runs in target order, so the value does not depend
/// on the number of threads. Not itself thread-safe: one caller at a time.
class Objective {
 public:
  Objective(const Subject& subject, std::vector<FitTarget> targets, ThreadPool& pool,
            SolverOptions solver = {});

  /// Eq. 20 for p; a failed simulation adds failed_simulation_mae for its configuration.
  double operator()(const PassiveParams<double>& p);
  /// The same with candidate terms added (armfit/terms/). Measurement terms act on the
  /// measurement: with their offset delta the simulation starts at theta0 - delta and delta
  /// is added to its angles.
  double operator()(const PassiveParams<double>& p, const EffectParams<double>& e);

  /// The same, keeping each configuration's MAE and trajectory in `out` (resized).
  double evaluate(const PassiveParams<double>& p, std::vector<ConfigurationFit>& out);
  double evaluate(const PassiveParams<double>& p, const EffectParams<double>& e,
                  std::vector<ConfigurationFit>& out);

  const std::vector<FitTarget>& targets() const { return targets_; }
  const ObjectiveCounters& counters() const { return counters_; }
  const Subject& subject() const { return subject_; }

 private:
  Subject subject_;
  std::vector<FitTarget> targets_;
  ThreadPool& pool_;
  std::vector<Simulator> simulators_;     // one per pool thread
  std::vector<ConfigurationFit> scratch_; // reused by operator()
  std::vector<std::size_t> order_;        // targets, costliest first (balances the threads)
  std::vector<long> cost_;                // right-hand-side evaluations of each, last time
  ObjectiveCounters counters_;
};

}  // namespace armfit
