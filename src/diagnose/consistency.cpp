#include "diagnose/consistency.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "armfit/parameters.hpp"
#include "diagnose/statistics.hpp"

namespace armfit {

bool comparable(double value, double se, double scale) {
  return std::isfinite(se) && se > 0 && se <= 0.5 * std::max(std::abs(value), scale);
}

void test_agreement(ConsistencyCheck& check, std::vector<PartitionTest> partitions,
                    const std::vector<std::string>& names, const std::vector<double>& scale, double alpha) {
  struct Pending {
    ParameterDisagreement d;
    double p_raw = 1;
  };
  std::vector<Pending> all;
  for (const PartitionTest& part : partitions)
    for (std::size_t a = 0; a < part.groups.size(); ++a)
      for (std::size_t b = a + 1; b < part.groups.size(); ++b) {
        const GroupEstimate& ga = part.groups[a];
        const GroupEstimate& gb = part.groups[b];
        for (std::size_t k = 0; k < names.size(); ++k) {
          if (!comparable(ga.value[k], ga.se[k], scale[k]) || !comparable(gb.value[k], gb.se[k], scale[k])) continue;
          Pending p;
          p.d.parameter = names[k];
          p.d.group_a = ga.label;
          p.d.group_b = gb.label;
          p.d.value_a = ga.value[k];
          p.d.se_a = ga.se[k];
          p.d.value_b = gb.value[k];
          p.d.se_b = gb.se[k];
          p.d.z = (ga.value[k] - gb.value[k]) / std::hypot(ga.se[k], gb.se[k]);
          const double va = ga.se[k] * ga.se[k], vb = gb.se[k] * gb.se[k];
          if (ga.dof > 0 && gb.dof > 0) {
            p.d.dof = (va + vb) * (va + vb) / (va * va / ga.dof + vb * vb / gb.dof);
            p.p_raw = t_sf_two_sided(std::abs(p.d.z), p.d.dof);
          } else {
            p.p_raw = 2 * normal_sf(std::abs(p.d.z));
          }
          all.push_back(p);
        }
      }
  check.partitions = std::move(partitions);
  check.comparisons = all.size();
  check.disagreements.clear();
  check.min_p = 1;
  const double m = static_cast<double>(std::max<std::size_t>(all.size(), 1));
  for (Pending& p : all) {
    p.d.p_value = std::min(1.0, p.p_raw * m);
    check.min_p = std::min(check.min_p, p.d.p_value);
    if (p.d.p_value < alpha) check.disagreements.push_back(p.d);
  }
  std::stable_sort(check.disagreements.begin(), check.disagreements.end(),
                   [](const ParameterDisagreement& a, const ParameterDisagreement& b) {
                     return std::abs(a.z) > std::abs(b.z);
                   });
  check.done = true;
}

bool physiological_range(const std::string& name, double& low, double& high) {
  // The passive parameters' ranges (armfit/parameters.hpp, passive_parameters): a fitted value
  // beyond its range by its whole interval is not a property of relaxed muscle.
  for (const ParamSpec& p : passive_parameters)
    if (name == p.name) {
      low = p.phys_low;
      high = p.phys_high;
      return true;
    }
  return false;
}

std::vector<ImplausibleParameter> implausible_parameters(const std::vector<std::string>& names,
                                                         const std::vector<std::string>& units,
                                                         const std::vector<double>& value,
                                                         const std::vector<double>& ci_low,
                                                         const std::vector<double>& ci_high) {
  std::vector<ImplausibleParameter> out;
  for (std::size_t k = 0; k < names.size(); ++k) {
    double lo = 0, hi = 0;
    if (!physiological_range(names[k], lo, hi)) continue;
    if (!(ci_low[k] > hi || ci_high[k] < lo)) continue;
    ImplausibleParameter p;
    p.parameter = names[k];
    p.unit = k < units.size() ? units[k] : "";
    p.value = value[k];
    p.ci_low = ci_low[k];
    p.ci_high = ci_high[k];
    p.range_low = lo;
    p.range_high = hi;
    out.push_back(p);
  }
  return out;
}

}  // namespace armfit
