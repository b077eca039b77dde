#include "diagnose/step_refit.hpp"

#include <algorithm>
#include <iterator>
#include <limits>
#include <memory>

#include "diagnose/parameter_layout.hpp"

namespace armfit {

RefitResult refit_step(const ConfigurationSet& set, const ModelPoint& start,
                       const std::vector<std::size_t>& free_effects, const std::vector<std::size_t>& targets,
                       const LocalRunOptions& local_options, int restarts, ThreadPool* pool) {
  return refit_step(set, start, set.layout(free_effects, targets), targets, local_options, restarts, pool);
}

RefitResult refit_step(const ConfigurationSet& set, const ModelPoint& start, const ParameterLayout& layout,
                       const std::vector<std::size_t>& targets, const LocalRunOptions& local_options, int restarts,
                       ThreadPool* pool) {
  Objective objective(set.subject(), set.subset(targets), pool ? *pool : set.pool(), set.solver());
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

std::vector<RefitResult> refit_steps(const ConfigurationSet& set, const std::vector<RefitJob>& jobs,
                                     const std::vector<std::size_t>& targets, const LocalRunOptions& local,
                                     int restarts) {
  std::vector<RefitResult> out(jobs.size());
  if (jobs.size() == 1 || set.pool().size() == 1) {
    for (std::size_t i = 0; i < jobs.size(); ++i)
      out[i] = refit_step(set, jobs[i].start, jobs[i].free_effects, targets, local, restarts);
    return out;
  }
  // One single-threaded pool per worker of the set's pool (each runs inline on its worker).
  std::vector<std::unique_ptr<ThreadPool>> solo;
  for (unsigned w = 0; w < set.pool().size(); ++w) solo.push_back(std::make_unique<ThreadPool>(1));
  set.pool().parallel_for(jobs.size(), [&](std::size_t i, unsigned worker) {
    out[i] = refit_step(set, jobs[i].start, jobs[i].free_effects, targets, local, restarts, solo[worker].get());
  });
  return out;
}

std::vector<std::vector<RefitResult>> refit_groups(const ConfigurationSet& set,
                                                   const std::vector<std::vector<RefitJob>>& groups,
                                                   const std::vector<std::size_t>& targets,
                                                   const LocalRunOptions& local, int restarts) {
  std::vector<RefitJob> jobs;
  for (const auto& g : groups) jobs.insert(jobs.end(), g.begin(), g.end());
  std::vector<RefitResult> fits = refit_steps(set, jobs, targets, local, restarts);
  std::vector<std::vector<RefitResult>> out;
  auto it = fits.begin();
  for (const auto& g : groups) {
    out.emplace_back(std::make_move_iterator(it), std::make_move_iterator(it + static_cast<long>(g.size())));
    it += static_cast<long>(g.size());
  }
  return out;
}

std::vector<std::size_t> lowest_mae_groups(const std::vector<std::vector<RefitResult>>& groups, std::size_t kept) {
  const auto best = [&](std::size_t i) {
    double m = std::numeric_limits<double>::infinity();
    for (const RefitResult& r : groups[i]) m = std::min(m, r.mae);
    return m;
  };
  std::vector<std::size_t> order(groups.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return best(a) < best(b); });
  order.resize(std::min(order.size(), kept));
  std::sort(order.begin(), order.end());
  return order;
}

}  // namespace armfit
