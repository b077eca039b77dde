// Step "refit": the model (base terms plus, for a candidate, its term) refitted to some
// configurations from a start next to the optimum, by local runs of the optimiser.
#pragma once

#include <cstddef>
#include <vector>

#include "configurations.hpp"
#include "parameter_layout.hpp"
#include "../fit/optimizer.hpp"
#include "../fit/thread_pool.hpp"

namespace armfit {

struct RefitResult {
  ModelPoint point;
  double mae = 0;               ///< mean configuration MAE on the configurations refitted [rad]
  std::size_t evaluations = 0;
  bool interrupted = false;
};

/// Refits the passive parameters and those of `free_effects` (ParameterLayout) to the
/// configurations `targets` of `set`, from `start`: a subplex run, then up to `restarts`
/// runs alternating Nelder-Mead and subplex from the best point, stopping when one gains
/// less than a relative 1e-5. `local` sets the runs' tolerances (its algorithm is ignored).
/// The objective runs on `pool` (default: the set's); the result does not depend on which,
/// nor on its number of threads.
RefitResult refit_step(const ConfigurationSet& set, const ModelPoint& start,
                       const std::vector<std::size_t>& free_effects, const std::vector<std::size_t>& targets,
                       const LocalRunOptions& local, int restarts, ThreadPool* pool = nullptr);

/// The same over the parameters of `layout`, within its bounds (which may be narrower than
/// the fit's, e.g. a physiological range); `start` is clamped into them.
RefitResult refit_step(const ConfigurationSet& set, const ModelPoint& start, const ParameterLayout& layout,
                       const std::vector<std::size_t>& targets, const LocalRunOptions& local, int restarts,
                       ThreadPool* pool = nullptr);

/// One refit of refit_steps: from `start`, with `free_effects` free.
struct RefitJob {
  ModelPoint start;
  std::vector<std::size_t> free_effects;
};

/// Independent refits (refit_step each, to `targets`) run side by side, one per thread of the
/// set's pool, each simulating on its own thread: on two cores faster than one after the
/// other with two threads each (the configurations' uneven cost caps that at 1.4-1.9x).
/// Results in job order, identical to refit_step's one by one; the exception of the lowest
/// throwing job is rethrown.
std::vector<RefitResult> refit_steps(const ConfigurationSet& set, const std::vector<RefitJob>& jobs,
                                     const std::vector<std::size_t>& targets, const LocalRunOptions& local,
                                     int restarts);

/// refit_steps over groups of jobs (one group per candidate, one job per start), all side by
/// side; the results per group, in order.
std::vector<std::vector<RefitResult>> refit_groups(const ConfigurationSet& set,
                                                   const std::vector<std::vector<RefitJob>>& groups,
                                                   const std::vector<std::size_t>& targets,
                                                   const LocalRunOptions& local, int restarts);

/// Successive halving's choice: the `kept` groups whose lowest MAE is lowest (ties: the
/// earlier group), in group order.
std::vector<std::size_t> lowest_mae_groups(const std::vector<std::vector<RefitResult>>& groups, std::size_t kept);

}  // namespace armfit
