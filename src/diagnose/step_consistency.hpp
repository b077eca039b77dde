// Step "consistency": absorbed effects (consistency.hpp). The model refitted to each load
// and to each experiment of the fitted configurations alone (a Gauss-Newton step of the
// linearised fit) and the groups' parameters compared; the parameters against their
// physiological ranges.
#pragma once

#include <cstddef>
#include <vector>

#include "configurations.hpp"
#include "parameter_layout.hpp"
#include "../fit/optimizer.hpp"

namespace armfit {

/// The check of `point` (`free_effects` free) on the configurations `fit_set` of `set`, the
/// comparisons at level alpha / 2 (two partitions). Parameters whose linearised 95 % interval
/// lies outside their physiological range are then refitted held inside it (refit_step with
/// `local`, `restarts`; RangeRefit): implausible only when that loses significantly (nested
/// F-test at alpha / 2), else outside_range_compatible. Not done (done = false) when the
/// linearisation failed or no partition has two groups.
ConsistencyCheck consistency_step(ConfigurationSet& set, const ModelPoint& point,
                                  const std::vector<std::size_t>& free_effects, const std::vector<std::size_t>& fit_set,
                                  double alpha, const LocalRunOptions& local, int restarts);

/// RangeRefit: the model refitted to `fit_set` with the parameters of `outside` bounded by
/// [range_low, range_high] (the others within `layout`'s bounds), from `point` clamped into
/// them, and that fit's chi2 against the one at `point` by the nested F-test of q =
/// outside.size() parameters at level `alpha`. Not done when interrupted or untestable.
RangeRefit range_refit(ConfigurationSet& set, const ModelPoint& point, const ParameterLayout& layout,
                       const std::vector<std::size_t>& fit_set, const std::vector<ImplausibleParameter>& outside,
                       double alpha, const LocalRunOptions& local, int restarts);

}  // namespace armfit
