#include "diagnose/step_consistency.hpp"

#include <algorithm>
#include <string>

#include <fmt/format.h>

#include "diagnose/parameter_layout.hpp"
#include "diagnose/step_refit.hpp"
#include "diagnose/step_test.hpp"

namespace armfit {

RangeRefit range_refit(ConfigurationSet& set, const ModelPoint& point, const ParameterLayout& layout,
                       const std::vector<std::size_t>& fit_set, const std::vector<ImplausibleParameter>& outside,
                       double alpha, const LocalRunOptions& local, int restarts) {
  RangeRefit r;
  r.alpha = alpha;
  ParameterLayout held = layout;
  for (const ImplausibleParameter& p : outside)
    for (std::size_t k = 0; k < held.names.size(); ++k)
      if (held.names[k] == p.parameter) {
        held.lo[k] = std::max(held.lo[k], p.range_low);
        held.hi[k] = std::min(held.hi[k], p.range_high);
        r.parameters.push_back(p.parameter);
      }
  const RefitResult fit = refit_step(set, point, held, fit_set, local, restarts);
  if (fit.interrupted) return r;
  const Analysis at_point = set.analyse(point, false);
  const ResidualTotals free_tot = totals_on(at_point.residuals, fit_set);
  r.mae_free = mean_mae_on(at_point.residuals, fit_set);
  const Analysis in_range = set.analyse(fit.point, false);
  const ResidualTotals held_tot = totals_on(in_range.residuals, fit_set);
  r.chi2_free = free_tot.chi2;
  r.chi2_in_range = held_tot.chi2;
  r.mae_in_range = mean_mae_on(in_range.residuals, fit_set);
  r.n_eff = free_tot.n_eff;
  const std::size_t q = r.parameters.size();
  const NestedFTest test = nested_f_test(held_tot.chi2, free_tot.chi2, free_tot.n_eff, layout.names.size() - q, q);
  r.F = test.F;
  r.p_value = test.p;
  r.done = test.testable();
  return r;
}

ConsistencyCheck consistency_step(ConfigurationSet& set, const ModelPoint& point,
                                  const std::vector<std::size_t>& free_effects, const std::vector<std::size_t>& fit_set,
                                  double alpha, const LocalRunOptions& local, int restarts) {
  ConsistencyCheck check;
  const ParameterLayout layout = set.layout(free_effects, fit_set);
  const LinearisedFit lin = set.linearise(point, free_effects, fit_set);
  if (!lin.ok()) return check;
  const std::vector<FitTarget>& all = set.all();
  std::vector<PartitionTest> partitions;
  const auto split = [&](const std::string& partition, auto key, auto label) {
    std::vector<double> keys;
    for (std::size_t i : fit_set)
      if (std::find(keys.begin(), keys.end(), key(all[i])) == keys.end()) keys.push_back(key(all[i]));
    if (keys.size() < 2) return;
    PartitionTest part;
    part.partition = partition;
    for (double k : keys) {
      std::vector<std::size_t> group;  // positions in fit_set
      for (std::size_t pos = 0; pos < fit_set.size(); ++pos)
        if (key(all[fit_set[pos]]) == k) group.push_back(pos);
      GroupEstimate g;
      g.label = label(k);
      g.value = lin.refit(group);
      g.se = lin.subset_uncertainty(group, g.value).se;
      for (std::size_t pos : group)
        g.dof += static_cast<double>(std::max<std::size_t>(all[fit_set[pos]].n_trials, 1) - 1);
      part.groups.push_back(g);
    }
    partitions.push_back(part);
  };
  // The groups' labels name them in result.json ("2 kg", "experiment 3").
  split("load", [](const FitTarget& t) { return t.load_kg; }, [](double k) { return fmt::format("{:g} kg", k); });
  split("experiment", [](const FitTarget& t) { return static_cast<double>(number(t.experiment)); },
        [](double k) { return fmt::format("experiment {:g}", k); });
  if (partitions.empty()) return check;
  test_agreement(check, partitions, layout.names, layout.scale, alpha / 2);
  std::vector<std::size_t> whole;
  for (std::size_t pos = 0; pos < fit_set.size(); ++pos) whole.push_back(pos);
  std::vector<double> lo, hi;
  for (const EffectParameterEstimate& e : layout.with_intervals(lin.x(), lin.subset_uncertainty(whole, lin.x()).se)) {
    lo.push_back(e.ci_low);
    hi.push_back(e.ci_high);
  }
  const std::vector<ImplausibleParameter> outside = implausible_parameters(layout.names, layout.units, lin.x(), lo, hi);
  if (outside.empty() || set.stopped()) {
    check.implausible = outside;
    return check;
  }
  check.range_refit = range_refit(set, point, layout, fit_set, outside, alpha / 2, local, restarts);
  (check.range_refit.p_value < check.range_refit.alpha || !check.range_refit.done ? check.implausible
                                                                                  : check.outside_range_compatible) =
      outside;
  return check;
}

}  // namespace armfit
