// The linearised fit (src/diagnose/linearised): exact on a model linear in its parameters
// (against ordinary least squares computed independently), and on the arm model close to
// real refits of a subset of configurations.
#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <memory>
#include <random>

#include "diagnose/linearised.hpp"
#include "fit/optimizer.hpp"
#include "io/fit_settings.hpp"
#include "fit/thread_pool.hpp"
#include "synthetic_protocol.hpp"

using namespace armfit;

namespace {

// Three "configurations" of 50 samples each of y = A x + noise, A fixed.
struct LinearProblem {
  std::vector<FitTarget> targets;
  Eigen::MatrixXd A;
  Eigen::VectorXd y;
};

LinearProblem linear_problem() {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n01;
  LinearProblem p;
  const int rows = 150, cols = 3;
  p.A.resize(rows, cols);
  p.y.resize(rows);
  const Eigen::Vector3d truth(1.0, -2.0, 0.5);
  for (int k = 0; k < rows; ++k) {
    const double t = k / 50.0;
    p.A(k, 0) = 1;
    p.A(k, 1) = std::sin(3 * t + k / 50);
    p.A(k, 2) = t * t;
    p.y[k] = p.A.row(k).dot(truth) + 0.05 * n01(rng);
  }
  for (int c = 0; c < 3; ++c) {
    FitTarget t;
    for (int k = 0; k < 50; ++k) {
      t.t.push_back(k * 0.005);
      t.mean.push_back(p.y[c * 50 + k]);
    }
    p.targets.push_back(t);
  }
  return p;
}

SampleJacobian linear_jacobian(const LinearProblem& p, const Eigen::Vector3d& x) {
  SampleJacobian s;
  s.ok = true;
  s.rows = static_cast<std::size_t>(p.A.rows());
  s.cols = 3;
  const Eigen::VectorXd f = p.A * x;
  s.base.assign(f.data(), f.data() + f.size());
  s.J.assign(p.A.data(), p.A.data() + p.A.size());  // Eigen is column-major, as SampleJacobian
  return s;
}

Eigen::VectorXd ols(const Eigen::MatrixXd& A, const Eigen::VectorXd& y) {
  return A.colPivHouseholderQr().solve(y);
}

}  // namespace

TEST_CASE("linearised fit: on a linear model a subset's refit is its least-squares solution", "[linearised]") {
  const LinearProblem p = linear_problem();
  const Eigen::Vector3d x0(0.3, 0.1, -1.0);  // anywhere: the model is linear
  const double big = 1e9;
  const LinearisedFit lin(p.targets, linear_jacobian(p, x0), {x0[0], x0[1], x0[2]}, {-big, -big, -big},
                          {big, big, big});
  // Configurations 0 and 2.
  Eigen::MatrixXd A(100, 3);
  Eigen::VectorXd y(100);
  A << p.A.topRows(50), p.A.bottomRows(50);
  y << p.y.head(50), p.y.tail(50);
  const Eigen::VectorXd expected = ols(A, y);
  const std::vector<double> got = lin.refit({0, 2});
  for (int i = 0; i < 3; ++i) CHECK(got[static_cast<std::size_t>(i)] == Approx(expected[i]).epsilon(1e-9));
  // Leave-one-out: configuration 1 predicted by that fit.
  const Eigen::VectorXd pred = p.A.middleRows(50, 50) * expected;
  const double mae = (p.y.segment(50, 50) - pred).cwiseAbs().mean();
  CHECK(lin.leave_one_out()[1] == Approx(mae).epsilon(1e-9));
  CHECK(lin.predicted_mae(1, got) == Approx(mae).epsilon(1e-9));
}

TEST_CASE("linearised fit: a bound holds the step and an unseen direction stays put", "[linearised]") {
  const LinearProblem p = linear_problem();
  const Eigen::Vector3d x0(0.0, 0.0, 0.0);
  const LinearisedFit lin(p.targets, linear_jacobian(p, x0), {0, 0, 0}, {-10, 0, -10}, {10, 10, 10});
  const std::vector<double> got = lin.refit({0, 1, 2});
  CHECK(got[1] == 0.0);  // the least-squares value (-2) lies below the bound
  // A target with an all-zero Jacobian column: that parameter is not moved.
  SampleJacobian s = linear_jacobian(p, x0);
  for (std::size_t k = 0; k < s.rows; ++k) s.J[2 * s.rows + k] = 0;
  const LinearisedFit blind(p.targets, s, {0, 0, 0.7}, {-10, -10, -10}, {10, 10, 10});
  CHECK(blind.refit({0, 1, 2})[2] == 0.7);
}

TEST_CASE("linearised fit: on the arm model its leave-one-out agrees with real refits", "[linearised]") {
  const auto p = armfit_test::processed_protocol("P1", 5);
  const FitSettings fs;
  const std::vector<FitTarget> targets =
      make_targets(p.averages, fs.experiments, fs.loads, fs.window_s, false, &p.trials);
  REQUIRE(targets.size() == 6);
  ThreadPool pool(2);
  const auto lo_a = lower_bounds(), hi_a = upper_bounds(), sc_a = typical_scale();
  const std::vector<double> lo(lo_a.begin(), lo_a.end()), hi(hi_a.begin(), hi_a.end()), sc(sc_a.begin(), sc_a.end());
  auto to_params = [](const std::vector<double>& x) {
    std::array<double, 7> a{};
    std::copy(x.begin(), x.end(), a.begin());
    return PassiveParams<double>::from_array(a);
  };
  // Least squares over some of the configurations, by Subplex.
  auto sse_of = [&](const std::vector<std::size_t>& subset) {
    std::vector<FitTarget> sub;
    for (std::size_t c : subset) sub.push_back(targets[c]);
    auto objective = std::make_shared<Objective>(p.subject.subject, sub, pool);
    auto fits = std::make_shared<std::vector<ConfigurationFit>>();
    return VectorObjective([objective, fits, &to_params](const std::vector<double>& x) {
      objective->evaluate(to_params(x), *fits);
      double s = 0;
      for (std::size_t c = 0; c < fits->size(); ++c)
        for (std::size_t k = 0; k < (*fits)[c].trajectory.theta.size(); ++k) {
          const double r = (*fits)[c].trajectory.theta[k] - objective->targets()[c].mean[k];
          s += r * r;
        }
      return s;
    });
  };
  LocalRunOptions opt;
  opt.ftol_rel = 1e-10;
  opt.xtol_rel = 1e-8;
  const auto truth = p.truth.params.as_array();
  const VectorObjective sse_all = sse_of({0, 1, 2, 3, 4, 5});
  const std::vector<double> x = minimise_vector(sse_all, {truth.begin(), truth.end()}, lo, hi, sc, opt).x;

  Objective all(p.subject.subject, targets, pool);
  std::vector<ConfigurationFit> scratch;
  const SampleFunction simulate = [&](const std::vector<double>& v, std::vector<double>& out) {
    return simulated_samples(all, to_params(v), {}, out, scratch);
  };
  const LinearisedFit lin(targets, sample_jacobian(simulate, x, lo, hi, sc), x, lo, hi);
  REQUIRE(lin.ok());
  const std::vector<double> loo = lin.leave_one_out();
  for (std::size_t c : {std::size_t(0), std::size_t(4)}) {
    std::vector<std::size_t> others;
    for (std::size_t i = 0; i < targets.size(); ++i)
      if (i != c) others.push_back(i);
    const VectorObjective sse = sse_of(others);
    const std::vector<double> real = minimise_vector(sse, x, lo, hi, sc, opt).x;
    const std::vector<double> step = lin.refit(others);
    Objective left(p.subject.subject, {targets[c]}, pool);
    const double real_mae = left(to_params(real)), step_mae = left(to_params(step)), full_mae = left(to_params(x));
    INFO("left out " << c << ": MAE at the full fit " << full_mae << ", after the real refit " << real_mae
                     << ", after the step " << step_mae << " (predicted " << loo[c] << "); SSE of the others "
                     << sse(x) << " -> step " << sse(step) << ", real " << sse(real));
    // The step lowers the others' squared error, towards the real refit ...
    CHECK(sse(step) < sse(x));
    CHECK(sse(step) >= sse(real));
    // ... and the predicted MAE of the left-out configuration is that of the real refit.
    CHECK(loo[c] == Approx(real_mae).epsilon(0.05));
    CHECK(step_mae == Approx(real_mae).epsilon(0.05));
  }
}
