#include "diagnose/step_refit.hpp"

#include <algorithm>

#include "diagnose/parameter_layout.hpp"

namespace armfit {

RefitResult refit_step(const ConfigurationSet& set, const ModelPoint& start,
                       const std::vector<std::size_t>& free_effects, const std::vector<std::size_t>& targets,
                       const LocalRunOptions& local_options, int restarts) {
  return refit_step(set, start, set.layout(free_effects, targets), targets, local_options, restarts);
}

RefitResult refit_step(const ConfigurationSet& set, const ModelPoint& start, const ParameterLayout& layout,
                       const std::vector<std::size_t>& targets, const LocalRunOptions& local_options, int restarts) {
  Objective objective(set.subject(), set.subset(targets), set.pool(), set.solver());
  const VectorObjective f = [&](const std::vector<double>& x) {
    const ModelPoint m = layout.unpack(x, start);
    return objective(m.passive, m.effects);
  };
  std::vector<double> x0 = layout.pack(start);
  for (std::size_t k = 0; k < x0.size(); ++k) x0[k] = std::min(std::max(x0[k], layout.lo[k]), layout.hi[k]);
  LocalRunOptions local = local_options;
  local.algorithm = FitAlgorithm::subplex;
  VectorRunResult best = minimise_vector(f, x0, layout.lo, layout.hi, layout.scale, local, set.stop());
  RefitResult r;
  r.evaluations = best.evaluations;
  for (int k = 0; k < restarts && !best.interrupted; ++k) {
    local.algorithm = k % 2 == 0 ? FitAlgorithm::nelder_mead : FitAlgorithm::subplex;
    VectorRunResult next = minimise_vector(f, best.x, layout.lo, layout.hi, layout.scale, local, set.stop());
    r.evaluations += next.evaluations;
    const bool stalled = next.value > best.value * (1 - 1e-5);
    if (next.value < best.value) best = std::move(next);
    if (stalled) break;
  }
  r.point = layout.unpack(best.x, start);
  r.mae = best.value;
  r.interrupted = best.interrupted;
  return r;
}

}  // namespace armfit
