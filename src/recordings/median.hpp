// The median, used by the robust statistics of release detection and quality control.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace armfit {

/// Median of v (mean of the two middle values for an even count); NaN for an empty v.
inline double median_of(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t h = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(h), v.end());
  const double hi = v[h];
  if (v.size() % 2) return hi;
  const double lo = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(h));
  return 0.5 * (lo + hi);
}

}  // namespace armfit
