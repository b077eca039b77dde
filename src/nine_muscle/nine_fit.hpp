// The nine-muscle model (Wojnicz & Wittbrodt, Part II) fitted to a subject's free-fall
// recordings: the same averaged trajectories, configurations, window and MAE (journal
// eqs. 19-20) as the two-muscle fit (fit/objective.hpp), with NLopt's Subplex or
// Nelder-Mead (fit/optimizer.hpp, minimise_vector).
//
// What is fitted: free-fall data cannot separate muscles that act in parallel (they add up
// to one moment about the elbow), so the fit moves GROUPS: one common log-scale of the
// flexors' belly stiffness kappa, one of the extensors', one common log-scale of every
// muscle's damping eta, the joint damping b_arm, the ligament moment K_lig and the ligaments'
// damper b_lig (six parameters; b_lig is armfit's addition to the paper, ligament.hpp). Each muscle's kappa_i and eta_i keep their ratio to the base parameters'
// (the data file's defaults: NinePassiveParams::default_kappa, default_eta); the ligament
// width w_lig and the chains' masses and tendons stay as the base gives them.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "../fit/objective.hpp"
#include "../fit/optimizer.hpp"
#include "../fit/thread_pool.hpp"
#include "muscle_data.hpp"
#include "muscle_set.hpp"
#include "simulator.hpp"

namespace armfit::nine_muscle {

/// The six group parameters of the nine-muscle fit.
struct GroupParams {
  double log_kappa_flexors = 0;    ///< ln of the flexors' kappa factor on the base [-], in [-7, 7] (0: the base)
  double log_kappa_extensors = 0;  ///< ln of the extensors' kappa factor [-], in [-7, 7]
  double log_eta = 0;              ///< ln of every muscle's eta factor [-], in [-7, 7]
  double b_arm = 0.05;             ///< joint damping [N m s/rad], in [0, 2]
  double K_lig = 0.5;              ///< ligament moment at a border [N m], in [0, 20]
  double b_lig = 0;                ///< ligaments' damper at a border [N m s/rad], in [0, 5]

  static constexpr std::size_t size = 6;
  static constexpr std::array<const char*, size> names{"log_kappa_flexors", "log_kappa_extensors", "log_eta",
                                                       "b_arm", "K_lig", "b_lig"};
  static constexpr std::array<const char*, size> units{"-", "-", "-", "N m s/rad", "N m", "N m s/rad"};
  std::array<double, size> as_array() const {
    return {log_kappa_flexors, log_kappa_extensors, log_eta, b_arm, K_lig, b_lig};
  }
  static GroupParams from_array(const std::array<double, size>& v) { return {v[0], v[1], v[2], v[3], v[4], v[5]}; }
};

/// Bounds and typical magnitudes of the group parameters, in GroupParams order.
std::vector<double> group_lower_bounds();
std::vector<double> group_upper_bounds();
std::vector<double> group_scale();

/// The group parameters of a base: zero log-scales, its b_arm, K_lig and b_lig.
GroupParams groups_of(const NinePassiveParams& base);

/// Which muscles are flexors: moment arm r_i = -dl_i/dalpha > 0 at alpha = 90 deg (the data's
/// triceps heads are the extensors).
std::vector<bool> flexor_mask(const MuscleData& data);

/// The per-muscle parameters of group parameters g on `base` (an empty kappa or eta there:
/// the default for every muscle): kappa_i = kappa_base_i exp(g.log_kappa_flexors) for a
/// flexor, exp(g.log_kappa_extensors) for an extensor; eta_i = eta_base_i exp(g.log_eta);
/// b_arm, K_lig, b_lig from g; w_lig from base. Vectors of one entry per muscle.
NinePassiveParams expand(const GroupParams& g, const NinePassiveParams& base, const std::vector<bool>& flexor);

/// "fitted: ...; fixed at the data file's defaults: ..." for results and reports.
std::string fitted_fixed_statement(const MuscleData& data, const std::vector<bool>& flexor);

/// One configuration at one parameter set.
struct NineConfigurationFit {
  double mae = 0;               ///< [rad]; failed_simulation_mae when the simulation failed
  bool ok = false;              ///< the simulation reached the window's end
  std::string message;          ///< the solver's reason when not ok (SimulationError's what())
  std::vector<double> theta;    ///< simulated journal angle theta = pi - alpha on the target's grid [rad]
  SimulationResult sim;         ///< the full result (states, modes, counts)
};

/// Eq. 20 for the nine-muscle model over a fixed list of targets: each configuration is the
/// model of make_nine_muscle_model(data, subject, experiment, load, expand(g)) released at rest
/// from the target's measured theta0 (alpha0 = pi - theta0, relaxed_start), simulated on the
/// target's grid, its MAE configuration_mae(target, pi - alpha). One pool thread per
/// configuration; the sum runs in target order, so the value is independent of the thread
/// count. Not itself thread-safe: one caller at a time.
class NineObjective {
 public:
  NineObjective(MuscleData data, Subject subject, std::vector<FitTarget> targets, ThreadPool& pool,
                NinePassiveParams base = {}, SimulationOptions options = {});

  double operator()(const GroupParams& g);
  double evaluate(const GroupParams& g, std::vector<NineConfigurationFit>& out);

  const std::vector<FitTarget>& targets() const { return targets_; }
  const ObjectiveCounters& counters() const { return counters_; }
  const MuscleData& data() const { return data_; }
  const Subject& subject() const { return subject_; }
  const NinePassiveParams& base() const { return base_; }
  const std::vector<bool>& flexors() const { return flexor_; }
  const SimulationOptions& options() const { return options_; }

 private:
  MuscleData data_;
  Subject subject_;
  std::vector<FitTarget> targets_;
  ThreadPool& pool_;
  NinePassiveParams base_;
  SimulationOptions options_;
  std::vector<bool> flexor_;
  std::vector<std::unique_ptr<NineMuscleSimulator>> simulators_;  // one per pool thread
  std::vector<NineConfigurationFit> scratch_;
  ObjectiveCounters counters_;
};

/// One free fall of the nine-muscle model released at rest from journal angle theta0 [rad]
/// (alpha0 = pi - theta0, relaxed_start) on t_out; a SimulationError becomes ok = false with
/// its message (theta then NaN).
NineConfigurationFit simulate_free_fall(NineMuscleSimulator& simulator, const NineMuscleModel& model, double theta0,
                                        const std::vector<double>& t_out);

struct NineFitOptions {
  LocalRunOptions local{};       ///< algorithm, tolerances, evaluations per run
  int max_restarts = 2;          ///< restarts from the best point while they improve it by > 1e-4 relative
  std::vector<GroupParams> seeds;  ///< empty: the base's groups only
};

struct NineFitRun {
  GroupParams start, params;
  double mae = 0;
  std::size_t evaluations = 0;
  std::string stop_reason;
};

struct NineFitResult {
  GroupParams params;            ///< the best point
  NinePassiveParams passive;     ///< expand(params)
  double mae = 0;                ///< [rad]
  std::size_t evaluations = 0;   ///< all runs
  std::vector<NineFitRun> runs;  ///< seeds, then restarts
  bool interrupted = false;
  double wall_s = 0;
};

/// Called after every evaluation: the run's name, its evaluations and the best MAE so far.
using NineFitProgress = std::function<void(const std::string& run, std::size_t evaluations, double best_mae)>;

/// Minimises the objective over the group parameters within their bounds: one local run per
/// seed, then restarts from the best point (as the two-muscle fit's stage 2). `stop` ends the
/// run at the next evaluation with the best point reached (interrupted set).
NineFitResult fit_nine_muscle(NineObjective& objective, const NineFitOptions& options,
                              const std::atomic<bool>* stop = nullptr, const NineFitProgress& progress = {});

}  // namespace armfit::nine_muscle
