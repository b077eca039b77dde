#include "fit/objective.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "recordings/median.hpp"

namespace armfit {

std::vector<FitTarget> make_targets(const std::vector<ConfigurationAverage>& averages,
                                    const std::vector<Experiment>& experiments,
                                    const std::vector<double>& loads, double window_s,
                                    bool weight_by_spread, const std::vector<ProcessedTrial>* trials) {
  std::vector<FitTarget> targets;
  for (Experiment e : experiments) {
    for (double load : loads) {
      const auto it = std::find_if(averages.begin(), averages.end(), [&](const ConfigurationAverage& a) {
        return a.experiment == e && std::abs(a.load_kg - load) < 1e-9;
      });
      if (it == averages.end()) continue;
      FitTarget t;
      t.experiment = e;
      t.load_kg = load;
      t.theta0 = it->theta0_mean;
      t.n_trials = it->n_trials;
      for (std::size_t k = 0; k < it->t.size(); ++k) {
        if (it->t[k] > window_s * (1 + 1e-12)) break;
        if (!std::isfinite(it->mean[k])) break;  // the recordings end: the window ends here
        t.t.push_back(it->t[k]);
        t.mean.push_back(it->mean[k]);
        t.sd.push_back(std::isfinite(it->sd[k]) ? it->sd[k] : 0.0);
      }
      if (t.t.size() < 2) continue;
      if (trials)
        for (std::size_t i : it->trials) {
          const std::vector<double>& th = (*trials)[i].theta;
          if (th.size() < t.t.size()) continue;
          t.trials.emplace_back(th.begin(), th.begin() + static_cast<std::ptrdiff_t>(t.t.size()));
          t.trial_theta0.push_back((*trials)[i].theta0);
        }
      t.weight.assign(t.t.size(), 1.0);
      if (weight_by_spread) {
        const double floor = std::max(median_of(t.sd), 1e-6);
        for (std::size_t k = 0; k < t.t.size(); ++k) t.weight[k] = 1.0 / (t.sd[k] + floor);
      }
      double total = 0;
      for (double w : t.weight) total += w;
      for (double& w : t.weight) w /= total;
      targets.push_back(std::move(t));
    }
  }
  return targets;
}

double configuration_mae(const FitTarget& target, const std::vector<double>& simulated) {
  if (simulated.size() != target.mean.size())
    throw std::invalid_argument("configuration_mae: simulated and measured lengths differ");
  double sum = 0;
  for (std::size_t k = 0; k < simulated.size(); ++k)
    sum += target.weight[k] * std::abs(target.mean[k] - simulated[k]);
  return sum;
}

Objective::Objective(const Subject& subject, std::vector<FitTarget> targets, ThreadPool& pool,
                     SolverOptions solver)
    : subject_(subject), targets_(std::move(targets)), pool_(pool) {
  if (targets_.empty()) throw std::invalid_argument("Objective: no configuration to fit");
  simulators_.reserve(pool_.size());
  for (unsigned i = 0; i < pool_.size(); ++i) simulators_.emplace_back(solver);
  scratch_.resize(targets_.size());
  order_.resize(targets_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = i;
  cost_.assign(targets_.size(), 0);
}

double Objective::operator()(const PassiveParams<double>& p) { return evaluate(p, {}, scratch_); }

double Objective::operator()(const PassiveParams<double>& p, const EffectParams<double>& e) {
  return evaluate(p, e, scratch_);
}

double Objective::evaluate(const PassiveParams<double>& p, std::vector<ConfigurationFit>& out) {
  return evaluate(p, {}, out);
}

double Objective::evaluate(const PassiveParams<double>& p, const EffectParams<double>& e,
                           std::vector<ConfigurationFit>& out) {
  out.resize(targets_.size());
  // The pool hands out tasks in order; the costliest simulations go first (largest first),
  // so that the threads finish together. The values are stored by target: the order does
  // not change them.
  pool_.parallel_for(targets_.size(), [&](std::size_t slot, unsigned worker) {
    const std::size_t i = order_[slot];
    const FitTarget& t = targets_[i];
    ConfigurationFit& r = out[i];
    const ArmModel<double> model = make_model(subject_, p, t.experiment, t.load_kg, e);
    r.sim = simulators_[worker].simulate(model, true_angle(e, t.experiment, t.theta0), t.t, r.trajectory);
    add_measurement(e, t.experiment, r.trajectory.theta);
    r.mae = r.sim.ok() ? configuration_mae(t, r.trajectory.theta) : failed_simulation_mae;
  });
  double total = 0;  // in target order: independent of the thread count
  for (std::size_t i = 0; i < out.size(); ++i) {
    total += out[i].mae;
    if (!out[i].sim.ok()) ++counters_.failures;
    cost_[i] = out[i].sim.rhs_evals + out[i].sim.root_evals;
  }
  // Stable insertion sort, costliest first: a handful of entries, and no allocation (std::stable_sort
  // takes a buffer at every call).
  for (std::size_t i = 1; i < order_.size(); ++i)
    for (std::size_t j = i; j > 0 && cost_[order_[j]] > cost_[order_[j - 1]]; --j) std::swap(order_[j], order_[j - 1]);
  ++counters_.evaluations;
  counters_.simulations += targets_.size();
  return total / static_cast<double>(targets_.size());
}

}  // namespace armfit
