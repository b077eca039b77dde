// The MAE over pairs of parameters around the optimum, the others held there (journal sec.
// 7.4): where the bowl is steep the data pin the pair down; a long flat valley means they
// do not.
#pragma once

#include <atomic>
#include <cstddef>
#include <vector>

#include "objective.hpp"

namespace armfit {

struct MaeGrid {
  std::size_t x_param = 0, y_param = 0;     ///< indices into PassiveParams order
  std::vector<double> xs, ys;               ///< grid values
  std::vector<std::vector<double>> values;  ///< values[iy][ix]: overall MAE [rad]
};

/// For every pair of parameters, an m x m grid over [p - d, p + d] clipped to the bounds,
/// d = max(|p| / 2, typical scale / 4) for each of the pair. m >= 3 (odd, so that the optimum
/// lies on the grid). Costs 21 m^2 objective evaluations. When `stop` is set (an interrupt)
/// it returns at the next evaluation, with no surfaces: a partial grid is not drawn.
std::vector<MaeGrid> mae_surfaces(Objective& objective, const PassiveParams<double>& optimum, int m,
                                  const std::atomic<bool>* stop = nullptr);

}  // namespace armfit
