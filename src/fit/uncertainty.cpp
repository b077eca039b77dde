#include "fit/uncertainty.hpp"

#include <Eigen/Dense>

#include <array>
#include <algorithm>
#include <cmath>
#include <limits>

#include "fit/optimizer.hpp"

namespace armfit {

bool simulated_samples(Objective& objective, const PassiveParams<double>& p, const EffectParams<double>& e,
                       std::vector<double>& out, std::vector<ConfigurationFit>& scratch) {
  objective.evaluate(p, e, scratch);
  out.clear();
  bool ok = true;
  for (const ConfigurationFit& c : scratch) {
    ok = ok && c.sim.ok();
    out.insert(out.end(), c.trajectory.theta.begin(), c.trajectory.theta.end());
  }
  return ok;
}

SampleJacobian sample_jacobian(const SampleFunction& simulate, const std::vector<double>& x,
                               const std::vector<double>& lo, const std::vector<double>& hi,
                               const std::vector<double>& scale) {
  SampleJacobian s;
  s.ok = simulate(x, s.base);
  s.rows = s.base.size();
  s.cols = x.size();
  s.J.assign(s.rows * s.cols, 0.0);
  s.x = x;
  s.scale = scale;
  std::vector<double> plus, minus;
  for (std::size_t i = 0; i < s.cols; ++i) {
    const double h = std::max(1e-4 * std::abs(x[i]), 1e-4 * scale[i]);
    auto xp = x, xm = x;
    xp[i] = std::min(x[i] + h, hi[i]);
    xm[i] = std::max(x[i] - h, lo[i]);
    const bool okp = simulate(xp, plus) && plus.size() == s.rows;
    const bool okm = simulate(xm, minus) && minus.size() == s.rows;
    if (!(okp && okm)) continue;
    for (std::size_t k = 0; k < s.rows; ++k) s.J[i * s.rows + k] = (plus[k] - minus[k]) / (xp[i] - xm[i]);
  }
  return s;
}

ParameterUncertainty ParameterUncertainty::unknown(std::size_t n) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ParameterUncertainty u;
  u.se.assign(n, nan);
  u.se_residuals.assign(n, nan);
  u.se_trials.assign(n, nan);
  u.determined.assign(n, false);
  u.correlation.assign(n, std::vector<double>(n, nan));
  u.residual_sd = u.lag1_correlation = u.effective_fraction = nan;
  u.samples = 0;
  return u;
}

ParameterUncertainty estimate_uncertainty_vector(const std::vector<FitTarget>& targets,
                                                 const SampleFunction& simulate, const std::vector<double>& x,
                                                 const std::vector<double>& lo, const std::vector<double>& hi,
                                                 const std::vector<double>& scale) {
  return uncertainty_from_jacobian(targets, sample_jacobian(simulate, x, lo, hi, scale));
}

ParameterUncertainty uncertainty_from_jacobian(const std::vector<FitTarget>& targets, const SampleJacobian& s) {
  const std::size_t n = s.cols;
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ParameterUncertainty u;
  u.se.assign(n, inf);
  u.se_residuals.assign(n, inf);
  u.se_trials.assign(n, nan);
  u.correlation.assign(n, std::vector<double>(n, nan));
  const std::vector<double>& base = s.base;

  std::vector<double> measured;
  std::vector<std::size_t> starts;  // first sample of each target
  for (const FitTarget& t : targets) {
    starts.push_back(measured.size());
    measured.insert(measured.end(), t.mean.begin(), t.mean.end());
  }
  const std::size_t N = measured.size();
  u.samples = N;
  if (base.size() != N) return u;

  // Residual variance and lag-1 autocorrelation (within each target).
  Eigen::VectorXd r(static_cast<Eigen::Index>(N));
  for (std::size_t k = 0; k < N; ++k) r[static_cast<Eigen::Index>(k)] = base[k] - measured[k];
  const double ss = r.squaredNorm();
  u.residual_sd = std::sqrt(ss / static_cast<double>(N > n ? N - n : 1));
  double num = 0, den = 0;
  for (std::size_t c = 0; c < starts.size(); ++c) {
    const std::size_t a = starts[c], b = c + 1 < starts.size() ? starts[c + 1] : N;
    for (std::size_t k = a; k < b; ++k) {
      den += r[static_cast<Eigen::Index>(k)] * r[static_cast<Eigen::Index>(k)];
      if (k + 1 < b) num += r[static_cast<Eigen::Index>(k)] * r[static_cast<Eigen::Index>(k + 1)];
    }
  }
  const double rho = den > 0 ? std::clamp(num / den, 0.0, 0.999) : 0.0;
  u.lag1_correlation = rho;
  u.effective_fraction = (1 - rho) / (1 + rho);

  const Eigen::Map<const Eigen::MatrixXd> J(s.J.data(), static_cast<Eigen::Index>(N), static_cast<Eigen::Index>(n));
  // Pseudo-inverse of J^T J through its eigen-decomposition.
  const Eigen::MatrixXd JtJ = J.transpose() * J;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(JtJ);
  const Eigen::VectorXd ev = eig.eigenvalues();
  const double cutoff = ev.maxCoeff() * 1e-12;
  Eigen::MatrixXd inv = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  std::vector<bool> seen(n, false);
  for (std::size_t i = 0; i < n; ++i) seen[i] = JtJ(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)) > 0;
  for (Eigen::Index k = 0; k < ev.size(); ++k) {
    if (ev[k] > cutoff) {
      inv += eig.eigenvectors().col(k) * eig.eigenvectors().col(k).transpose() / ev[k];
      continue;
    }
    // A direction the data do not see: every parameter with a real share in it is undetermined.
    for (std::size_t i = 0; i < n; ++i)
      if (std::abs(eig.eigenvectors()(static_cast<Eigen::Index>(i), k)) > 0.1) seen[i] = false;
  }
  // (a) From the residuals: s^2 (J^T J)^+, s^2 inflated for correlated samples.
  const double s2 = u.residual_sd * u.residual_sd / u.effective_fraction;
  // (b) From the trials: the mean of n trials scatters with their covariance / n, so
  //     Cov(p) ~= A^+ B A^+ with B = sum over configurations and trials of
  //     (J_c^T d_ci)(J_c^T d_ci)^T / (n_c (n_c - 1)), d_ci the trial's deviation from the mean.
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  bool have_trials = false;
  for (std::size_t c = 0; c < starts.size(); ++c) {
    const FitTarget& t = targets[c];
    const std::size_t nc = t.trials.size();
    if (nc < 2) continue;
    have_trials = true;
    const auto rows = static_cast<Eigen::Index>(t.mean.size());
    const auto Jc = J.middleRows(static_cast<Eigen::Index>(starts[c]), rows);
    for (const std::vector<double>& trial : t.trials) {
      Eigen::VectorXd d(rows);
      for (Eigen::Index k = 0; k < rows; ++k) {
        const double v = trial[static_cast<std::size_t>(k)] - t.mean[static_cast<std::size_t>(k)];
        d[k] = std::isfinite(v) ? v : 0.0;
      }
      const Eigen::VectorXd g = Jc.transpose() * d;
      B += g * g.transpose() / static_cast<double>(nc * (nc - 1));
    }
  }
  const Eigen::MatrixXd cov_trials = inv * B * inv;
  for (std::size_t i = 0; i < n; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    u.se_residuals[i] = seen[i] ? std::sqrt(s2 * inv(ii, ii)) : inf;
    u.se_trials[i] = seen[i] && have_trials ? std::sqrt(std::max(cov_trials(ii, ii), 0.0)) : (seen[i] ? nan : inf);
    u.se[i] = std::isfinite(u.se_trials[i]) ? std::max(u.se_residuals[i], u.se_trials[i]) : u.se_residuals[i];
    for (std::size_t j = 0; j < n; ++j) {
      const auto jj = static_cast<Eigen::Index>(j);
      const double d = inv(ii, ii) * inv(jj, jj);
      u.correlation[i][j] = seen[i] && seen[j] && d > 0 ? inv(ii, jj) / std::sqrt(d) : nan;
    }
  }
  if (s.x.size() == n && s.scale.size() == n)
    for (std::size_t i = 0; i < n; ++i)
      u.determined.push_back(std::isfinite(u.se[i]) && u.se[i] <= 0.25 * std::max(std::abs(s.x[i]), 0.1 * s.scale[i]));
  return u;
}

ParameterUncertainty estimate_uncertainty(Objective& objective, const PassiveParams<double>& p) {
  constexpr std::size_t n = PassiveParams<>::size;
  std::vector<ConfigurationFit> scratch;
  const SampleFunction simulate = [&](const std::vector<double>& x, std::vector<double>& out) {
    std::array<double, n> v{};
    std::copy(x.begin(), x.end(), v.begin());
    return simulated_samples(objective, PassiveParams<double>::from_array(v), {}, out, scratch);
  };
  const auto x = p.as_array();
  return estimate_uncertainty_vector(objective.targets(), simulate, {x.begin(), x.end()}, lower_bounds(),
                                     upper_bounds(), typical_scale());
}

}  // namespace armfit
