#include "diagnose/configurations.hpp"

#include <algorithm>
#include <cmath>

#include "diagnose/inverse_dynamics.hpp"
#include "diagnose/parameter_layout.hpp"
#include "fit/uncertainty.hpp"

namespace armfit {

ConfigurationSet::ConfigurationSet(const Subject& subject, std::vector<FitTarget> all, std::vector<bool> held_out,
                                   ThreadPool& pool, SolverOptions solver, const std::atomic<bool>* stop)
    : subject_(subject), all_(std::move(all)), held_out_(std::move(held_out)), pool_(pool), solver_(solver),
      stop_(stop), trials_(subject, pool, solver) {}

Analysis ConfigurationSet::analyse(const ModelPoint& point, bool moments) {
  Analysis a;
  a.sims = trials_.run(all_, point);
  for (std::size_t i = 0; i < all_.size(); ++i) {
    a.residuals.push_back(configuration_residual(subject_, all_[i], a.sims[i], point, held_out_[i]));
    if (moments) a.moments.push_back(moment_deviation(subject_, all_[i], a.sims[i], point, held_out_[i]));
  }
  moderate_noise(a.residuals);
  return a;
}

void ConfigurationSet::add_moments(Analysis& a, const ModelPoint& point) const {
  a.moments.clear();
  for (std::size_t i = 0; i < all_.size(); ++i)
    a.moments.push_back(moment_deviation(subject_, all_[i], a.sims[i], point, held_out_[i]));
}

std::vector<FitTarget> ConfigurationSet::subset(const std::vector<std::size_t>& idx) const {
  std::vector<FitTarget> out;
  for (std::size_t i : idx) {
    out.push_back(all_[i]);
    if (i < spread_.size() && spread_[i].size() == out.back().mean.size())
      for (std::size_t k = 0; k < spread_[i].size(); ++k) out.back().mean[k] -= spread_[i][k];
  }
  return out;
}

void ConfigurationSet::set_spread_correction(const Analysis& a) {
  spread_.assign(all_.size(), {});
  for (std::size_t i = 0; i < all_.size() && i < a.sims.size(); ++i) {
    const TargetSimulations& s = a.sims[i];
    const std::size_t N = s.mean.theta.size();
    if (!s.ok || s.trials.size() < 2 || N != all_[i].mean.size() ||
        std::any_of(s.trials.begin(), s.trials.end(), [N](const Trajectory& tr) { return tr.theta.size() != N; }))
      continue;
    std::vector<double> d(N, 0.0);
    for (const Trajectory& tr : s.trials)
      for (std::size_t k = 0; k < N; ++k) d[k] += tr.theta[k] / static_cast<double>(s.trials.size());
    for (std::size_t k = 0; k < N; ++k) d[k] -= s.mean.theta[k];
    if (std::all_of(d.begin(), d.end(), [](double x) { return std::isfinite(x); })) spread_[i] = std::move(d);
  }
}

LinearisedFit ConfigurationSet::linearise(const ModelPoint& point, const std::vector<std::size_t>& free_effects,
                                          const std::vector<std::size_t>& configs) const {
  return linearise(point, layout(free_effects, configs), configs);
}

LinearisedFit ConfigurationSet::linearise(const ModelPoint& point, const ParameterLayout& layout,
                                          const std::vector<std::size_t>& configs) const {
  Objective objective(subject_, subset(configs), pool_, solver_);
  std::vector<ConfigurationFit> scratch;
  const SampleFunction simulate = [&](const std::vector<double>& x, std::vector<double>& out) {
    const ModelPoint m = layout.unpack(x, point);
    return simulated_samples(objective, m.passive, m.effects, out, scratch);
  };
  const std::vector<double> x = layout.pack(point);
  return LinearisedFit(objective.targets(), sample_jacobian(simulate, x, layout.lo, layout.hi, layout.scale), x,
                       layout.lo, layout.hi);
}

ParameterLayout ConfigurationSet::layout(const std::vector<std::size_t>& free_effects,
                                         const std::vector<std::size_t>& configs) const {
  return ParameterLayout(free_effects, experiments_of(subset(configs)));
}

ResidualTotals totals_on(const std::vector<ConfigurationResidual>& r, const std::vector<std::size_t>& idx) {
  std::vector<ConfigurationResidual> sub;
  for (std::size_t i : idx) sub.push_back(r[i]);
  return residual_totals(sub);
}

double mean_mae_on(const std::vector<ConfigurationResidual>& r, const std::vector<std::size_t>& idx) {
  if (idx.empty()) return -1;
  double s = 0;
  for (std::size_t i : idx) s += r[i].mae;
  return s / static_cast<double>(idx.size());
}

}  // namespace armfit
