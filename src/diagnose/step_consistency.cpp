#include "diagnose/step_consistency.hpp"

#include <algorithm>
#include <string>

#include <fmt/format.h>

#include "diagnose/parameter_layout.hpp"

namespace armfit {

ConsistencyCheck consistency_step(const ConfigurationSet& set, const ModelPoint& point,
                                  const std::vector<std::size_t>& free_effects, const std::vector<std::size_t>& fit_set,
                                  double alpha) {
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
  check.implausible = implausible_parameters(layout.names, layout.units, lin.x(), lo, hi);
  return check;
}

}  // namespace armfit
