// The distributions and noise statistics of the diagnosis, against tabulated values and
// against simulated noise with a known correlation.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "diagnose/residuals.hpp"
#include "diagnose/statistics.hpp"

using namespace armfit;

TEST_CASE("distribution functions match tabulated quantiles", "[diagnose][statistics]") {
  CHECK(normal_sf(1.959963985) == Approx(0.025).epsilon(1e-6));
  CHECK(normal_sf(0) == Approx(0.5));
  CHECK(chi2_sf(3.841458821, 1) == Approx(0.05).epsilon(1e-6));
  CHECK(chi2_sf(18.30703805, 10) == Approx(0.05).epsilon(1e-6));
  CHECK(chi2_sf(124.3421134, 100) == Approx(0.05).epsilon(1e-6));
  CHECK(chi2_sf(2.0, 2) == Approx(std::exp(-1.0)).epsilon(1e-12));  // chi^2(2) is exponential
  CHECK(f_sf(4.964602744, 1, 10) == Approx(0.05).epsilon(1e-6));
  CHECK(f_sf(3.325834530, 5, 10) == Approx(0.05).epsilon(1e-6));
  CHECK(f_sf(1.0, 7, 7) == Approx(0.5).epsilon(1e-9));  // F(d, d) has median 1
  // I_x(a, b) = 1 - I_{1-x}(b, a); I_x(1, 1) = x.
  CHECK(incomplete_beta(0.3, 2.5, 4.0) == Approx(1 - incomplete_beta(0.7, 4.0, 2.5)).epsilon(1e-12));
  CHECK(incomplete_beta(0.37, 1, 1) == Approx(0.37).epsilon(1e-12));
  CHECK(incomplete_gamma_p(1.0, 0.5) == Approx(1 - std::exp(-0.5)).epsilon(1e-12));
}

TEST_CASE("integrated autocorrelation time of AR(1) noise is (1 + rho) / (1 - rho)", "[diagnose][statistics]") {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n01;
  for (double rho : {0.0, 0.5, 0.9}) {
    std::vector<std::vector<double>> series(20, std::vector<double>(2000));
    for (auto& s : series) {
      double x = n01(rng);
      for (double& v : s) {
        v = x;
        x = rho * x + std::sqrt(1 - rho * rho) * n01(rng);
      }
    }
    const double expected = (1 + rho) / (1 - rho);
    CHECK(integrated_autocorrelation_time(series) == Approx(expected).epsilon(0.15));
  }
}

TEST_CASE("moving average keeps constants and averages neighbours", "[diagnose][statistics]") {
  const std::vector<double> c(10, 3.0);
  for (double v : moving_average(c, 3)) CHECK(v == Approx(3.0));
  const std::vector<double> v{0, 0, 3, 0, 0};
  const auto m = moving_average(v, 1);
  CHECK(m[1] == Approx(1.0));
  CHECK(m[2] == Approx(1.0));
  CHECK(m[0] == Approx(0.0));
}

// Pure noise, strongly correlated in time (as soft-tissue drift is): the windows located in
// it must be rare. Trials are the truth plus AR(1) noise; the simulation is the truth, so any
// located mismatch is a false positive. As in the journal's protocol the configurations have
// 8, 5 or 3 trials, and their noise levels differ (a factor 4 from quietest to noisiest), so
// the pooled noise estimate is no better than it is in practice.
TEST_CASE("correlated pure noise locates few mismatches", "[diagnose][statistics]") {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n01;
  const std::size_t N = 401, configs = 6;
  const std::size_t trials_of[configs] = {8, 5, 3, 8, 5, 3};
  const double level_of[configs] = {1.0, 1.0, 2.0, 0.5, 1.5, 2.0};
  const int draws = 200;
  int false_positives = 0, config_level = 0;
  for (int d = 0; d < draws; ++d) {
    std::vector<ConfigurationResidual> rs;
    for (std::size_t c = 0; c < configs; ++c) {
      FitTarget t;
      t.t.resize(N);
      for (std::size_t k = 0; k < N; ++k) t.t[k] = 0.005 * static_cast<double>(k);
      const double rho = 0.97;  // correlation time about 0.3 s
      TargetSimulations sims;
      sims.mean.t = t.t;
      sims.mean.theta.assign(N, 1.0);
      sims.mean.omega.assign(N, 0.0);
      t.mean.assign(N, 0.0);
      const std::size_t n_trials = trials_of[c];
      for (std::size_t j = 0; j < n_trials; ++j) {
        std::vector<double> trial(N);
        double x = n01(rng);
        for (std::size_t k = 0; k < N; ++k) {
          trial[k] = 1.0 + 0.01 * level_of[c] * x;
          x = rho * x + std::sqrt(1 - rho * rho) * n01(rng);
          t.mean[k] += trial[k] / static_cast<double>(n_trials);
        }
        t.trials.push_back(trial);
        t.trial_theta0.push_back(1.0);
        sims.trials.push_back(sims.mean);
      }
      t.weight.assign(N, 1.0 / N);
      Subject s;
      s.arm = {0.92, 0.045, 0.269, 0.045, 0.24, 0.1, 0.123, 0.146, 0.155, 0.34, 0.15, 0.33, 0.035};
      s.limits = {2.618, 0.873};
      rs.push_back(configuration_residual(s, t, sims, ModelPoint{}, false));
    }
    moderate_noise(rs);
    if (!locate_mismatches(rs, 0.05).empty()) ++false_positives;
    bool cfg = false;
    for (const auto& r : rs) cfg = cfg || r.p_value * configs < 0.05;
    if (cfg) ++config_level;
  }
  // Family-wise level 5 %; the tests are conservative for correlated chi-square sums.
  CHECK(false_positives <= draws * 0.08);
  WARN("false positives on pure correlated noise: " << false_positives << " / " << draws
       << " (configuration chi-square alone: " << config_level << ")");
}
