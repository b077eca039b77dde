#include "nine_muscle/nine_fit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <stdexcept>

namespace armfit::nine_muscle {

std::vector<double> group_lower_bounds() { return {-7.0, -7.0, -7.0, 0.0, 0.0, 0.0}; }
std::vector<double> group_upper_bounds() { return {7.0, 7.0, 7.0, 2.0, 20.0, 5.0}; }
std::vector<double> group_scale() { return {1.0, 1.0, 1.0, 0.05, 0.5, 0.2}; }

GroupParams groups_of(const NinePassiveParams& base) {
  GroupParams g;
  g.b_arm = base.b_arm;
  g.K_lig = base.K_lig;
  g.b_lig = base.b_lig;
  return g;
}

std::vector<bool> flexor_mask(const MuscleData& data) {
  std::vector<bool> flexor;
  for (const MuscleSpec& m : data.muscles) flexor.push_back(-path_state(m.path, data.axis, M_PI / 2).dl > 0);
  return flexor;
}

NinePassiveParams expand(const GroupParams& g, const NinePassiveParams& base, const std::vector<bool>& flexor) {
  const std::size_t n = flexor.size();
  if ((!base.kappa.empty() && base.kappa.size() != n) || (!base.eta.empty() && base.eta.size() != n))
    throw std::invalid_argument("expand: the base's kappa and eta need one entry per muscle (or none)");
  NinePassiveParams p = base;
  p.kappa.resize(n);
  p.eta.resize(n);
  const double kf = std::exp(g.log_kappa_flexors), ke = std::exp(g.log_kappa_extensors), fe = std::exp(g.log_eta);
  for (std::size_t i = 0; i < n; ++i) {
    const double k0 = base.kappa.empty() ? NinePassiveParams::default_kappa : base.kappa[i];
    const double e0 = base.eta.empty() ? NinePassiveParams::default_eta : base.eta[i];
    p.kappa[i] = k0 * (flexor[i] ? kf : ke);
    p.eta[i] = e0 * fe;
  }
  p.b_arm = g.b_arm;
  p.K_lig = g.K_lig;
  p.b_lig = g.b_lig;
  return p;
}

std::string fitted_fixed_statement(const MuscleData& data, const std::vector<bool>& flexor) {
  std::string flex, ext;
  for (std::size_t i = 0; i < data.muscles.size(); ++i)
    (flexor[i] ? flex : ext) += (flexor[i] ? (flex.empty() ? "" : ", ") : (ext.empty() ? "" : ", ")) +
                                data.muscles[i].name;
  return fmt::format(
      "fitted: a common log-scale of kappa for the flexors ({}), one for the extensors ({}), a common log-scale "
      "of eta for all {} muscles, b_arm, K_lig and the ligaments' damper b_lig (6 parameters); fixed at the data file's defaults: each "
      "muscle's kappa_i and eta_i relative to its group (the default ratios), the chains' masses and tendon "
      "springs and dampers (default_chain), the ligament width w_lig and borders, the segment inertia and geometry",
      flex, ext, data.muscles.size());
}

NineConfigurationFit simulate_free_fall(NineMuscleSimulator& simulator, const NineMuscleModel& model, double theta0,
                                        const std::vector<double>& t_out) {
  NineConfigurationFit r;
  r.theta.assign(t_out.size(), std::nan(""));
  try {
    r.sim = simulator.simulate(model, relaxed_start(model, M_PI - theta0), t_out);
    r.ok = true;
  } catch (const SimulationError& e) {
    r.ok = false;
    r.message = e.what();
    return r;
  }
  for (std::size_t k = 0; k < r.sim.y.size() && k < t_out.size(); ++k) r.theta[k] = M_PI - r.sim.y[k][0];
  return r;
}

NineObjective::NineObjective(MuscleData data, Subject subject, std::vector<FitTarget> targets, ThreadPool& pool,
                             NinePassiveParams base, SimulationOptions options)
    : data_(std::move(data)), subject_(std::move(subject)), targets_(std::move(targets)), pool_(pool),
      base_(std::move(base)), options_(options), flexor_(flexor_mask(data_)) {
  if (targets_.empty()) throw std::invalid_argument("NineObjective: no configuration to fit");
  scratch_.resize(targets_.size());
  for (unsigned i = 0; i < pool_.size(); ++i) simulators_.push_back(std::make_unique<NineMuscleSimulator>(options_));
}

double NineObjective::operator()(const GroupParams& g) { return evaluate(g, scratch_); }

double NineObjective::evaluate(const GroupParams& g, std::vector<NineConfigurationFit>& out) {
  out.resize(targets_.size());
  const NinePassiveParams p = expand(g, base_, flexor_);
  pool_.parallel_for(targets_.size(), [&](std::size_t i, unsigned worker) {
    const FitTarget& t = targets_[i];
    const NineMuscleModel model = make_nine_muscle_model(data_, subject_, t.experiment, t.load_kg, p);
    NineConfigurationFit& r = out[i];
    r = simulate_free_fall(*simulators_[worker], model, t.theta0, t.t);
    r.mae = r.ok ? configuration_mae(t, r.theta) : failed_simulation_mae;
  });
  double total = 0;  // in target order: independent of the thread count
  for (const NineConfigurationFit& r : out) {
    total += r.mae;
    if (!r.ok) ++counters_.failures;
  }
  ++counters_.evaluations;
  counters_.simulations += targets_.size();
  return total / static_cast<double>(targets_.size());
}

namespace {

NineFitRun local_run(NineObjective& objective, const GroupParams& start, const LocalRunOptions& options,
                     const std::atomic<bool>* stop, const std::string& name, const NineFitProgress& progress,
                     bool& interrupted) {
  const VectorObjective f = [&](const std::vector<double>& x) {
    std::array<double, GroupParams::size> v{};
    std::copy(x.begin(), x.end(), v.begin());
    return objective(GroupParams::from_array(v));
  };
  const ProgressFunction say = [&](double best, std::size_t evaluations) {
    if (progress) progress(name, evaluations, best);
  };
  const auto x0 = start.as_array();
  const VectorRunResult r = minimise_vector(f, {x0.begin(), x0.end()}, group_lower_bounds(), group_upper_bounds(),
                                            group_scale(), options, stop, say);
  NineFitRun run;
  run.start = start;
  std::array<double, GroupParams::size> best{};
  std::copy(r.x.begin(), r.x.end(), best.begin());
  run.params = GroupParams::from_array(best);
  run.mae = r.value;
  run.evaluations = r.evaluations;
  run.stop_reason = r.stop_reason;
  interrupted = interrupted || r.interrupted;
  return run;
}

}  // namespace

NineFitResult fit_nine_muscle(NineObjective& objective, const NineFitOptions& options, const std::atomic<bool>* stop,
                              const NineFitProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  NineFitResult out;
  std::vector<GroupParams> seeds = options.seeds;
  if (seeds.empty()) seeds.push_back(groups_of(objective.base()));
  const NineFitRun* best = nullptr;
  for (std::size_t s = 0; s < seeds.size() && !out.interrupted; ++s) {
    out.runs.push_back(local_run(objective, seeds[s], options.local, stop, fmt::format("seed {}", s + 1), progress,
                                 out.interrupted));
  }
  auto pick_best = [&] {
    best = &out.runs.front();
    for (const NineFitRun& r : out.runs)
      if (r.mae < best->mae) best = &r;
  };
  pick_best();
  for (int k = 0; k < options.max_restarts && !out.interrupted; ++k) {
    const double before = best->mae;
    const GroupParams from = best->params;
    out.runs.push_back(
        local_run(objective, from, options.local, stop, fmt::format("restart {}", k + 1), progress, out.interrupted));
    pick_best();
    if (!(best->mae < before * (1 - 1e-4))) break;
  }
  out.params = best->params;
  out.mae = best->mae;
  out.passive = expand(out.params, objective.base(), objective.flexors());
  for (const NineFitRun& r : out.runs) out.evaluations += r.evaluations;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace armfit::nine_muscle
