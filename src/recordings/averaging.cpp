#include "recordings/averaging.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "recordings/quality.hpp"

namespace armfit {

namespace {

bool same_grid(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (std::fabs(a[k] - b[k]) > 1e-9) return false;
  return true;
}

}  // namespace

std::vector<ConfigurationAverage> average_configurations(const std::vector<ProcessedTrial>& trials) {
  const double nan_v = std::numeric_limits<double>::quiet_NaN();
  // Configurations of the used trials, in (experiment, load) order.
  std::vector<std::size_t> used;
  for (std::size_t i = 0; i < trials.size(); ++i)
    if (trials[i].used && !trials[i].t.empty()) used.push_back(i);
  std::stable_sort(used.begin(), used.end(), [&](std::size_t a, std::size_t b) {
    const ProcessedTrial &p = trials[a], &q = trials[b];
    if (p.experiment != q.experiment) return number(p.experiment) < number(q.experiment);
    if (std::fabs(p.load_kg - q.load_kg) >= same_load_kg) return p.load_kg < q.load_kg;
    return false;
  });

  std::vector<ConfigurationAverage> out;
  std::size_t i = 0;
  while (i < used.size()) {
    const ProcessedTrial& first = trials[used[i]];
    std::size_t j = i;
    while (j < used.size() && trials[used[j]].experiment == first.experiment &&
           std::fabs(trials[used[j]].load_kg - first.load_kg) < same_load_kg)
      ++j;
    ConfigurationAverage c;
    c.experiment = first.experiment;
    c.load_kg = first.load_kg;
    c.t = first.t;
    c.trials.assign(used.begin() + static_cast<std::ptrdiff_t>(i),
                    used.begin() + static_cast<std::ptrdiff_t>(j));
    std::sort(c.trials.begin(), c.trials.end());
    c.n_trials = c.trials.size();

    // Every trial on the configuration grid.
    std::vector<std::vector<double>> th;
    for (std::size_t idx : c.trials) {
      const ProcessedTrial& p = trials[idx];
      if (same_grid(p.t, c.t)) {
        th.push_back(p.theta);
        th.back().resize(c.t.size(), nan_v);
      } else {
        std::vector<double> x, y;
        for (std::size_t k = 0; k < p.t.size(); ++k)
          if (std::isfinite(p.theta[k])) {
            x.push_back(p.t[k]);
            y.push_back(p.theta[k]);
          }
        th.push_back(cubic_resample(x, y, c.t, 0.0));
      }
    }
    const std::size_t K = c.t.size();
    c.mean.assign(K, nan_v);
    c.sd.assign(K, nan_v);
    c.n.assign(K, 0);
    for (std::size_t k = 0; k < K; ++k) {
      double s = 0;
      std::size_t m = 0;
      for (const auto& v : th)
        if (std::isfinite(v[k])) {
          s += v[k];
          ++m;
        }
      c.n[k] = m;
      if (m == 0) continue;
      const double mean = s / static_cast<double>(m);
      double ss = 0;
      for (const auto& v : th)
        if (std::isfinite(v[k])) ss += (v[k] - mean) * (v[k] - mean);
      c.mean[k] = mean;
      c.sd[k] = m > 1 ? std::sqrt(ss / static_cast<double>(m - 1)) : 0.0;
    }
    double s0 = 0;
    for (std::size_t idx : c.trials) s0 += trials[idx].theta0;
    c.theta0_mean = s0 / static_cast<double>(c.n_trials);
    double ss0 = 0;
    for (std::size_t idx : c.trials) ss0 += (trials[idx].theta0 - c.theta0_mean) * (trials[idx].theta0 - c.theta0_mean);
    c.theta0_sd = c.n_trials > 1 ? std::sqrt(ss0 / static_cast<double>(c.n_trials - 1)) : 0.0;
    out.push_back(std::move(c));
    i = j;
  }
  return out;
}

}  // namespace armfit
