// Step "describe": what the accepted terms leave unexplained (a mismatch, or disagreeing
// parameters) described, never named: the sparse fit of the final dM(t) over all
// configurations (sparse.hpp).
#pragma once

#include <vector>

#include "configurations.hpp"

namespace armfit {

struct Description {
  std::vector<SparseTerm> terms;
  double explained_fraction = 0;  ///< of the weighted dM variance of all configurations
};

/// The sparse description of `moments` (the final model's, one per configuration of `set`)
/// over all configurations, their effective samples from `residuals`. Missing physics acts
/// everywhere, and one configuration alone has too few effective samples to describe it.
Description describe_step(const ConfigurationSet& set, const std::vector<MomentDeviation>& moments,
                          const std::vector<ConfigurationResidual>& residuals, const ModelPoint& point);

}  // namespace armfit
