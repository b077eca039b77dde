#include "fit/mae_surfaces.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fit/optimizer.hpp"

namespace armfit {

std::vector<MaeGrid> mae_surfaces(Objective& objective, const PassiveParams<double>& optimum, int m,
                                  const std::atomic<bool>* stop) {
  if (m < 3) throw std::invalid_argument("mae_surfaces: at least 3 points per axis");
  if (m % 2 == 0) ++m;
  constexpr std::size_t n = PassiveParams<>::size;
  const auto lo = lower_bounds(), hi = upper_bounds(), scale = typical_scale();
  const auto x0 = optimum.as_array();
  std::array<std::vector<double>, n> axis;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = std::max(std::abs(x0[i]) / 2, scale[i] / 4);
    const double a = std::max(lo[i], x0[i] - d), b = std::min(hi[i], x0[i] + d);
    // The optimum is a grid point: the middle one, or an end where it sits on a bound (the
    // axis then runs to the other side only, so that its values stay strictly increasing).
    const int half = m / 2;
    if (x0[i] - a <= 1e-12 * d) {
      for (int k = 0; k < m; ++k) axis[i].push_back(x0[i] + (b - x0[i]) * k / (m - 1));
    } else if (b - x0[i] <= 1e-12 * d) {
      for (int k = 0; k < m; ++k) axis[i].push_back(a + (x0[i] - a) * k / (m - 1));
    } else {
      for (int k = -half; k <= half; ++k)
        axis[i].push_back(k < 0 ? x0[i] + (x0[i] - a) * k / half : x0[i] + (b - x0[i]) * k / half);
    }
  }
  std::vector<MaeGrid> out;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      MaeGrid g;
      g.x_param = i;
      g.y_param = j;
      g.xs = axis[i];
      g.ys = axis[j];
      g.values.assign(g.ys.size(), std::vector<double>(g.xs.size()));
      for (std::size_t iy = 0; iy < g.ys.size(); ++iy)
        for (std::size_t ix = 0; ix < g.xs.size(); ++ix) {
          if (stop && stop->load()) return {};
          auto x = x0;
          x[i] = g.xs[ix];
          x[j] = g.ys[iy];
          g.values[iy][ix] = objective(PassiveParams<double>::from_array(x));
        }
      out.push_back(std::move(g));
    }
  }
  return out;
}

}  // namespace armfit
