// Step "consistency": absorbed effects (consistency.hpp). The model refitted to each load
// and to each experiment of the fitted configurations alone (a Gauss-Newton step of the
// linearised fit) and the groups' parameters compared; the parameters against their
// physiological ranges.
#pragma once

#include <cstddef>
#include <vector>

#include "configurations.hpp"

namespace armfit {

/// The check of `point` (`free_effects` free) on the configurations `fit_set` of `set`, the
/// comparisons at level alpha / 2 (two partitions). Not done (done = false) when the
/// linearisation failed or no partition has two groups.
ConsistencyCheck consistency_step(const ConfigurationSet& set, const ModelPoint& point,
                                  const std::vector<std::size_t>& free_effects, const std::vector<std::size_t>& fit_set,
                                  double alpha);

}  // namespace armfit
