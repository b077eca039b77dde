#include "diagnose/inverse_dynamics.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "diagnose/statistics.hpp"

namespace armfit {

SmoothedTrajectory smooth_derivatives(const std::vector<double>& t, const std::vector<double>& y,
                                      double half_window_s) {
  const std::size_t N = t.size();
  SmoothedTrajectory s;
  s.theta.assign(N, 0.0);
  s.omega.assign(N, 0.0);
  s.alpha.assign(N, 0.0);
  if (N < 5) {
    s.theta = y;
    return s;
  }
  const double dt = (t.back() - t.front()) / static_cast<double>(N - 1);
  const std::size_t h = std::max<std::size_t>(3, static_cast<std::size_t>(std::lround(half_window_s / dt)));
  const std::size_t w = std::min(N, 2 * h + 1);
  for (std::size_t k = 0; k < N; ++k) {
    std::size_t a = k >= h ? k - h : 0;
    if (a + w > N) a = N - w;
    Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
    Eigen::Vector4d b = Eigen::Vector4d::Zero();
    for (std::size_t i = a; i < a + w; ++i) {
      const double x = (t[i] - t[k]) / (static_cast<double>(h) * dt);  // scaled for conditioning
      const Eigen::Vector4d phi(1, x, x * x, x * x * x);
      A += phi * phi.transpose();
      b += phi * y[i];
    }
    const Eigen::Vector4d c = A.ldlt().solve(b);
    const double scale = static_cast<double>(h) * dt;
    s.theta[k] = c[0];
    s.omega[k] = c[1] / scale;
    s.alpha[k] = 2 * c[2] / (scale * scale);
  }
  return s;
}

namespace {

double interpolate(const std::vector<double>& t, const std::vector<double>& v, double tq) {
  if (tq <= t.front()) return v.front();
  if (tq >= t.back()) return v.back();
  const auto it = std::upper_bound(t.begin(), t.end(), tq);
  const std::size_t i = static_cast<std::size_t>(it - t.begin());
  const double f = (tq - t[i - 1]) / (t[i] - t[i - 1]);
  return v[i - 1] + f * (v[i] - v[i - 1]);
}

}  // namespace

std::vector<double> missing_torque(const ArmModel<double>& m, double theta_rest,
                                   const std::vector<double>& t, const SmoothedTrajectory& s) {
  const std::size_t N = t.size();
  std::vector<double> g(N);
  const Experiment x = m.experiment;
  // The measured state to the model's: theta_m = theta + m(theta), so theta_m' = theta' (1 + m')
  // and theta_m'' = theta'' (1 + m') + theta'^2 m'' (exact for a constant m: m' = m'' = 0).
  const auto model_state = [&](double th_m, double om_m, double al_m) {
    const double th = true_angle(m.effects, x, th_m);
    const MeasurementMap mm = measurement_map(m.effects, x, th);
    const double om = om_m / (1 + mm.dm);
    return std::array<double, 3>{th, om, (al_m - mm.d2m * om * om) / (1 + mm.dm)};
  };
  const double lag = delayed_state_lag(m.effects);
  const double J = effective_inertia(m);
  const double model_rest = true_angle(m.effects, x, theta_rest);
  for (std::size_t k = 0; k < N; ++k) {
    EffectInputs<double> in;
    in.t = t[k] - t.front();
    in.theta_rest = model_rest;
    if (lag > 0) {
      const double td = t[k] - lag;
      if (td >= t.front()) {
        const auto d = model_state(interpolate(t, s.theta, td), interpolate(t, s.omega, td), 0);
        const double th_d = d[0], om_d = d[1];
        in.v_delayed = {biceps_path(m.arm, th_d).dl * om_d, triceps_path(m.arm, th_d).dl * om_d};
      }
    }
    const auto [th, om, al] = model_state(s.theta[k], s.omega[k], s.alpha[k]);
    g[k] = J * al - torque_terms_from_state(m, th, om, ActiveForces<double>{}, in).total();
  }
  return g;
}

MomentDeviation moment_deviation(const Subject& subject, const FitTarget& target,
                                 const TargetSimulations& sims, const ModelPoint& point,
                                 bool held_out) {
  MomentDeviation d;
  d.experiment = target.experiment;
  d.load_kg = target.load_kg;
  d.held_out = held_out;
  d.t = target.t;
  const SmoothedTrajectory s = smooth_derivatives(target.t, target.mean);
  d.theta = s.theta;
  d.omega = s.omega;
  d.alpha = s.alpha;
  const std::size_t N = target.t.size();
  const ArmModel<double> model =
      make_model(subject, point.passive, target.experiment, target.load_kg, point.effects);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  d.dM.assign(N, nan);
  d.dM_noise.assign(N, nan);
  if (!sims.ok) return d;
  const std::size_t n = target.trials.size();
  if (n < 2) {  // the averaged trajectory against its simulation; no noise estimate
    const auto gm = missing_torque(model, target.theta0, target.t, s);
    const auto gs = missing_torque(model, target.theta0, target.t, smooth_derivatives(target.t, sims.mean.theta));
    for (std::size_t k = 0; k < N; ++k) d.dM[k] = gm[k] - gs[k];
    return d;
  }
  std::vector<std::vector<double>> per(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double th0 = target.trial_theta0[j];
    const auto gm = missing_torque(model, th0, target.t, smooth_derivatives(target.t, target.trials[j]));
    const auto gs = missing_torque(model, th0, target.t, smooth_derivatives(target.t, sims.trials[j].theta));
    per[j].resize(N);
    for (std::size_t k = 0; k < N; ++k) per[j][k] = gm[k] - gs[k];
  }
  std::vector<double> var(N);
  for (std::size_t k = 0; k < N; ++k) {
    double mean = 0;
    for (std::size_t j = 0; j < n; ++j) mean += per[j][k];
    mean /= static_cast<double>(n);
    double ss = 0;
    for (std::size_t j = 0; j < n; ++j) ss += (per[j][k] - mean) * (per[j][k] - mean);
    d.dM[k] = mean;
    var[k] = ss / static_cast<double>(n - 1);
  }
  const double dt = (target.t.back() - target.t.front()) / static_cast<double>(N - 1);
  const auto vs = moving_average(var, static_cast<std::size_t>(std::lround(0.1 / dt)));
  for (std::size_t k = 0; k < N; ++k) d.dM_noise[k] = std::sqrt(vs[k] / static_cast<double>(n));
  return d;
}

}  // namespace armfit
