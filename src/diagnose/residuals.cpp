#include "diagnose/residuals.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "diagnose/statistics.hpp"

namespace armfit {

TrialSimulator::TrialSimulator(const Subject& subject, ThreadPool& pool, SolverOptions solver)
    : subject_(subject), pool_(pool) {
  simulators_.reserve(pool_.size());
  for (unsigned i = 0; i < pool_.size(); ++i) simulators_.emplace_back(solver);
}

std::vector<TargetSimulations> TrialSimulator::run(const std::vector<FitTarget>& targets,
                                                   const ModelPoint& point) {
  std::vector<TargetSimulations> out(targets.size());
  struct Job {
    std::size_t target;
    long trial;  // -1: the mean rest angle
  };
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    out[i].trials.resize(targets[i].trial_theta0.size());
    jobs.push_back({i, -1});
    for (std::size_t j = 0; j < targets[i].trial_theta0.size(); ++j)
      jobs.push_back({i, static_cast<long>(j)});
  }
  std::vector<unsigned char> ok(jobs.size(), 1);
  pool_.parallel_for(jobs.size(), [&](std::size_t k, unsigned worker) {
    const Job& job = jobs[k];
    const FitTarget& t = targets[job.target];
    const ArmModel<double> model =
        make_model(subject_, point.passive, t.experiment, t.load_kg, point.effects);
    const double theta0 = job.trial < 0 ? t.theta0 : t.trial_theta0[static_cast<std::size_t>(job.trial)];
    Trajectory& traj = job.trial < 0 ? out[job.target].mean
                                     : out[job.target].trials[static_cast<std::size_t>(job.trial)];
    const SimResult r =
        simulators_[worker].simulate(model, true_angle(point.effects, t.experiment, theta0), t.t, traj);
    ok[k] = r.ok();
    add_measurement(point.effects, t.experiment, traj.theta);
  });
  for (std::size_t k = 0; k < jobs.size(); ++k)
    if (!ok[k]) out[jobs[k].target].ok = false;
  return out;
}

ConfigurationResidual configuration_residual(const Subject& subject, const FitTarget& target,
                                             const TargetSimulations& sims, const ModelPoint& point,
                                             bool held_out) {
  ConfigurationResidual c;
  c.experiment = target.experiment;
  c.load_kg = target.load_kg;
  c.held_out = held_out;
  c.t = target.t;
  c.measured = target.mean;
  c.n_trials = target.trials.size();
  const std::size_t N = target.t.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  c.simulated.assign(N, nan);
  c.omega.assign(N, nan);
  c.residual.assign(N, nan);
  c.noise.assign(N, nan);
  c.zone.assign(N, 0);
  c.taut.assign(N, 0);
  if (!sims.ok || sims.mean.theta.size() != N) {
    c.chi2 = std::numeric_limits<double>::infinity();
    c.p_value = 0;
    c.mae = failed_simulation_mae;
    return c;
  }
  c.simulated = sims.mean.theta;
  c.omega = sims.mean.omega;
  c.mae = configuration_mae(target, sims.mean.theta);
  const ArmModel<double> model =
      make_model(subject, point.passive, target.experiment, target.load_kg, point.effects);
  for (std::size_t k = 0; k < N; ++k) {
    const double th = true_angle(point.effects, target.experiment, sims.mean.theta[k]), om = sims.mean.omega[k];
    c.zone[k] = th > model.limits.theta_lim1 ? 1 : th < model.limits.theta_lim2 ? 2 : 0;
    const TorqueTerms<double> tt = torque_terms_from_state(model, th, om);
    c.taut[k] = static_cast<unsigned char>((tt.F1 > 0 ? 1 : 0) | (tt.F2 > 0 ? 2 : 0));
  }
  const std::size_t n = target.trials.size();
  if (n < 2) {  // no noise estimate: the residual is reported, not tested
    for (std::size_t k = 0; k < N; ++k) c.residual[k] = target.mean[k] - sims.mean.theta[k];
    c.n_eff = 0;
    return c;
  }
  // Residual of each trial against its own simulation, their mean and scatter.
  std::vector<std::vector<double>> r(n, std::vector<double>(N));
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t k = 0; k < N; ++k) r[j][k] = target.trials[j][k] - sims.trials[j].theta[k];
  std::vector<double> var(N, 0.0);
  for (std::size_t k = 0; k < N; ++k) {
    double mean = 0;
    for (std::size_t j = 0; j < n; ++j) mean += r[j][k];
    mean /= static_cast<double>(n);
    c.residual[k] = mean;
    double ss = 0;
    for (std::size_t j = 0; j < n; ++j) ss += (r[j][k] - mean) * (r[j][k] - mean);
    var[k] = ss / static_cast<double>(n - 1);
  }
  const double dt = N > 1 ? (target.t.back() - target.t.front()) / static_cast<double>(N - 1) : 0.005;
  const auto half = static_cast<std::size_t>(std::lround(noise_smoothing_s / dt));
  const std::vector<double> var_s = moving_average(var, half);
  // A floor keeps a sample where all trials happen to agree from dividing by ~0.
  std::vector<double> sorted = var_s;
  std::sort(sorted.begin(), sorted.end());
  const double floor = std::max(0.05 * sorted[sorted.size() / 2], 1e-14);
  std::vector<std::vector<double>> u(n, std::vector<double>(N));
  for (std::size_t k = 0; k < N; ++k) {
    const double v = std::max(var_s[k], floor);
    c.noise[k] = std::sqrt(v / static_cast<double>(n));
    for (std::size_t j = 0; j < n; ++j) u[j][k] = (r[j][k] - c.residual[k]) / std::sqrt(v);
  }
  c.rho = autocorrelation(u);
  c.tau_int = integrated_autocorrelation_time(u);
  c.n_eff = static_cast<double>(N) / c.tau_int;
  // The noise estimate has about (n - 1) (2 half + 1) / tau_int degrees of freedom; with few,
  // z_k = residual / noise is Student- rather than normal-distributed, and E z^2 = nu / (nu - 2).
  const double nu = static_cast<double>(n - 1) *
                    std::max(1.0, static_cast<double>(std::min(N, 2 * half + 1)) / c.tau_int);
  c.noise_dof = nu;
  update_chi2(c);
  c.trial_residuals = std::move(r);
  return c;
}

void update_chi2(ConfigurationResidual& c) {
  const double nu = c.noise_dof;
  double sum = 0;
  for (std::size_t k = 0; k < c.t.size(); ++k) sum += (c.residual[k] / c.noise[k]) * (c.residual[k] / c.noise[k]);
  // The noise estimate's error is common to all samples (it is smoothed over a second), so
  // (chi2 / n_eff) / (s^2 / sigma^2) ~ F(n_eff, nu).
  c.chi2 = sum / c.tau_int;
  c.p_value = nu > 0 && c.n_eff > 0 ? f_sf(c.chi2 / c.n_eff, c.n_eff, nu) : 1.0;
}

void moderate_noise(std::vector<ConfigurationResidual>& residuals, double prior_dof) {
  // The prior: the trials' variance pooled over the configurations and their samples,
  // weighted by each estimate's degrees of freedom.
  double num = 0, den = 0;
  for (const auto& c : residuals) {
    if (!(c.noise_dof > 0) || c.n_trials < 2) continue;
    double mean_var = 0;
    for (double s : c.noise) mean_var += s * s * static_cast<double>(c.n_trials);
    mean_var /= static_cast<double>(c.noise.size());
    num += c.noise_dof * mean_var;
    den += c.noise_dof;
  }
  if (!(den > 0)) return;
  const double prior_var = num / den;
  for (auto& c : residuals) {
    if (!(c.noise_dof > 0) || c.n_trials < 2) continue;
    const double n = static_cast<double>(c.n_trials);
    for (double& s : c.noise) {
      const double v = s * s * n;
      s = std::sqrt((c.noise_dof * v + prior_dof * prior_var) / (c.noise_dof + prior_dof) / n);
    }
    c.noise_dof += prior_dof;
    update_chi2(c);
  }
}

namespace {

struct Run {
  std::size_t a, b;  // inclusive
  int sign;
};

// Mean residual over [a, b] divided by its SD under the noise model: per-sample noise SDs and
// the autocorrelation rho, Var = sum_{k,l} s_k s_l rho(|k - l|) / L^2.
double window_statistic(const ConfigurationResidual& c, std::size_t a, std::size_t b) {
  double mean = 0, var = 0;
  const std::size_t L = b - a + 1, m = c.rho.size();
  for (std::size_t k = a; k <= b; ++k) {
    mean += c.residual[k];
    var += c.noise[k] * c.noise[k];
    for (std::size_t lag = 1; lag < m && k + lag <= b; ++lag) var += 2 * c.noise[k] * c.noise[k + lag] * c.rho[lag];
  }
  mean /= static_cast<double>(L);
  var /= static_cast<double>(L) * static_cast<double>(L);
  return var > 0 ? mean / std::sqrt(var) : 0.0;
}

// The fixed windows tested: lengths 0.1, 0.2, 0.4, 0.8, 1.6 s and the whole configuration,
// each shifted by half its length. Fixed in advance, so that their number is the count of
// tests (Bonferroni) rather than a data-dependent search.
std::vector<std::pair<std::size_t, std::size_t>> test_windows(const ConfigurationResidual& c) {
  std::vector<std::pair<std::size_t, std::size_t>> w;
  const std::size_t N = c.t.size();
  if (N < 4) return w;
  const double dt = (c.t.back() - c.t.front()) / static_cast<double>(N - 1);
  for (double len : {0.1, 0.2, 0.4, 0.8, 1.6}) {
    const auto L = static_cast<std::size_t>(std::lround(len / dt));
    if (L < 4 || L >= N) continue;
    for (std::size_t a = 0; a + L <= N; a += L / 2) w.emplace_back(a, a + L - 1);
  }
  w.emplace_back(0, N - 1);
  return w;
}

Mismatch describe(const ConfigurationResidual& c, const Run& r, double z, double p) {
  Mismatch m;
  m.experiment = c.experiment;
  m.load_kg = c.load_kg;
  m.held_out = c.held_out;
  m.t_start = c.t[r.a];
  m.t_end = c.t[r.b];
  m.theta_min = m.theta_max = c.measured[r.a];
  std::size_t ext = 0, flex = 0, in_ext = 0, in_flex = 0, between = 0;
  std::array<std::size_t, 2> taut_count{0, 0};
  double sum_abs = 0, sum_noise = 0;
  for (std::size_t k = r.a; k <= r.b; ++k) {
    m.theta_min = std::min(m.theta_min, c.measured[k]);
    m.theta_max = std::max(m.theta_max, c.measured[k]);
    if (c.omega[k] > 0) ++ext;
    if (c.omega[k] < 0) ++flex;
    (c.zone[k] == 1 ? in_ext : c.zone[k] == 2 ? in_flex : between)++;
    if (c.taut[k] & 1) ++taut_count[0];
    if (c.taut[k] & 2) ++taut_count[1];
    sum_abs += std::fabs(c.residual[k]);
    sum_noise += c.noise[k];
    if (std::fabs(c.residual[k]) > std::fabs(m.peak_rad)) m.peak_rad = c.residual[k];
  }
  const double L = static_cast<double>(r.b - r.a + 1);
  m.direction = static_cast<double>(ext) >= 0.8 * L    ? MotionDirection::extending
                : static_cast<double>(flex) >= 0.8 * L ? MotionDirection::flexing
                                                       : MotionDirection::both;
  m.zone = between == r.b - r.a + 1   ? LimitPosition::between_limits
           : in_ext == r.b - r.a + 1  ? LimitPosition::extension_limit
           : in_flex == r.b - r.a + 1 ? LimitPosition::flexion_limit
                                      : (in_ext > 0 ? LimitPosition::mixed_extension : LimitPosition::mixed_flexion);
  const bool b = static_cast<double>(taut_count[0]) > L / 2, t = static_cast<double>(taut_count[1]) > L / 2;
  m.taut = b && t ? TautMuscles::both
           : b    ? TautMuscles::biceps
           : t    ? TautMuscles::triceps
                  : TautMuscles::neither;
  m.size_rad = sum_abs / L;
  m.size_noise = sum_abs / sum_noise;
  m.z = z;
  m.p_value = p;
  return m;
}

}  // namespace

std::vector<Mismatch> locate_mismatches(const std::vector<ConfigurationResidual>& residuals,
                                        double alpha) {
  // Half of alpha for the windows, half for the configurations' chi-square tests (which see
  // a disagreement spread thinly over a whole configuration). The windows' Bonferroni count
  // is their effective number: windows shorter than the noise's correlation time, or
  // overlapping by half, are not independent tests; at each length L at most 2 N / max(L, tau).
  double tests = 0;
  std::size_t configs = 0;
  for (const auto& c : residuals) {
    if (!(c.n_eff > 0) || !(c.noise_dof > 0)) continue;
    ++configs;
    std::map<std::size_t, std::size_t> per_length;
    for (const auto& [a, b] : test_windows(c)) ++per_length[b - a + 1];
    for (const auto& [L, count] : per_length)
      tests += std::min(static_cast<double>(count),
                        std::ceil(2 * static_cast<double>(c.t.size()) / std::max(static_cast<double>(L), c.tau_int)));
  }
  std::vector<Mismatch> out;
  for (const auto& c : residuals) {
    if (!(c.n_eff > 0) || !(c.noise_dof > 0)) continue;
    // Significant windows; overlapping or touching ones join into one (a residual that
    // oscillates is one mismatch, not one per half-cycle).
    std::vector<Run> found;
    std::vector<double> found_z, found_p;
    double best_z = 0;
    std::pair<std::size_t, std::size_t> best_w{0, 0};
    for (const auto& [a, b] : test_windows(c)) {
      const double z = window_statistic(c, a, b);
      if (std::fabs(z) > std::fabs(best_z)) {
        best_z = z;
        best_w = {a, b};
      }
      const double p = std::min(1.0, t_sf_two_sided(z, c.noise_dof) * tests * 2);
      if (!(p < alpha)) continue;
      const int sign = z > 0 ? 1 : -1;
      bool merged = false;
      for (std::size_t i = 0; i < found.size(); ++i)
        if (a <= found[i].b + 1 && found[i].a <= b + 1) {  // overlapping or touching: one mismatch
          found[i].a = std::min(found[i].a, a);
          found[i].b = std::max(found[i].b, b);
          if (std::fabs(z) > std::fabs(found_z[i])) found_z[i] = z;
          found_p[i] = std::min(found_p[i], p);
          merged = true;
          break;
        }
      if (!merged) {
        found.push_back({a, b, sign});
        found_z.push_back(z);
        found_p.push_back(p);
      }
    }
    const double p_config = std::min(1.0, c.p_value * static_cast<double>(configs) * 2);
    if (found.empty() && p_config < alpha)  // spread thinly: reported at its strongest window
      out.push_back(describe(c, {best_w.first, best_w.second, best_z > 0 ? 1 : -1}, best_z, p_config));
    for (std::size_t i = 0; i < found.size(); ++i) out.push_back(describe(c, found[i], found_z[i], found_p[i]));
  }
  std::stable_sort(out.begin(), out.end(), [](const Mismatch& x, const Mismatch& y) { return x.p_value < y.p_value; });
  return out;
}

ResidualTotals residual_totals(const std::vector<ConfigurationResidual>& residuals) {
  ResidualTotals t;
  for (const auto& c : residuals) {
    if (c.n_eff > 0) {
      t.chi2 += c.chi2;
      t.n_eff += c.n_eff;
    }
    t.mae += c.mae;
  }
  if (!residuals.empty()) t.mae /= static_cast<double>(residuals.size());
  return t;
}

}  // namespace armfit
