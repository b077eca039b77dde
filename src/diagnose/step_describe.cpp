#include "diagnose/step_describe.hpp"

#include "diagnose/sparse.hpp"

namespace armfit {

Description describe_step(const ConfigurationSet& set, const std::vector<MomentDeviation>& moments,
                          const std::vector<ConfigurationResidual>& residuals, const ModelPoint& point) {
  std::vector<ScreeningRows> rows;
  for (std::size_t i = 0; i < set.size(); ++i) rows.push_back({&set.all()[i], &moments[i]});
  const ScreeningProblem problem = build_screening_problem(set.subject(), rows, point);
  std::vector<std::size_t> configs;
  double n_eff = 0;
  for (std::size_t i = 0; i < set.size(); ++i) {
    configs.push_back(i);
    n_eff += residuals[i].n_eff;
  }
  Description d;
  d.terms = sparse_description(problem, rows, configs, set.subject().limits, n_eff, d.explained_fraction);
  return d;
}

}  // namespace armfit
