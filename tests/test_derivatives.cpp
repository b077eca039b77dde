// Physics tests of the model's derivatives: muscle path moment arms and lengthening rates
// (eqs. 5, 7), and the analytic Jacobian of the acceleration against central differences and
// against forward-mode automatic differentiation (Eigen AutoDiffScalar through the templated
// model).
#include <catch2/catch.hpp>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "armfit/model.hpp"
#include "reference_rk4.hpp"
#include "table2.hpp"

using armfit::LimitZone;
using armfit::Mode;
using armfit::Muscle;
using armfit::MuscleTorqueSign;

namespace {

armfit::PassiveParams<double> random_params(std::mt19937& rng) {
  std::uniform_real_distribution<double> spring(0.0, 400.0), damper(0.0, 3.0), klim(0.0, 20.0);
  return {damper(rng), spring(rng), damper(rng), spring(rng), damper(rng), klim(rng), damper(rng)};
}

Mode random_mode(std::mt19937& rng) {
  std::uniform_int_distribution<int> zone(0, 2), bit(0, 1);
  Mode m;
  m.zone = static_cast<LimitZone>(zone(rng));
  m.limit_damping = bit(rng) == 1;
  m.taut = {bit(rng) == 1, bit(rng) == 1};
  return m;
}

double bulk(Muscle mu, const armfit::ArmGeometry<double>& a, double theta) {
  return armfit::bulk_length(mu, a, armfit::muscle_path(mu, a, theta).l);
}

}  // namespace

TEST_CASE("derivatives: path moment arms dl/dtheta and d2l/dtheta2 match central differences") {
  for (int p = 1; p <= 4; ++p) {
    const auto& a = armfit_test::table2(p).arm;
    for (double th = 0.2; th < 3.3; th += 0.137) {
      for (Muscle mu : {Muscle::biceps, Muscle::triceps}) {
        const double d = 1e-5;
        const auto pc = armfit::muscle_path(mu, a, th);
        const auto pp = armfit::muscle_path(mu, a, th + d);
        const auto pm = armfit::muscle_path(mu, a, th - d);
        INFO("P" << p << " muscle " << static_cast<int>(mu) << " theta " << th);
        CHECK(pc.dl == Approx((pp.l - pm.l) / (2 * d)).epsilon(1e-8).margin(1e-11));
        // Second difference with a larger step (its round-off grows like eps / d^2).
        const double d2 = 1e-4;
        const double l_p = armfit::muscle_path(mu, a, th + d2).l, l_m = armfit::muscle_path(mu, a, th - d2).l;
        CHECK(pc.d2l == Approx((l_p - 2 * pc.l + l_m) / (d2 * d2)).epsilon(1e-5).margin(1e-7));
        CHECK(pc.d2l == Approx((pp.dl - pm.dl) / (2 * d)).epsilon(1e-8).margin(1e-11));
      }
      // Eq. 5 and eq. 7 as printed.
      const auto p1 = armfit::biceps_path(a, th);
      const double l1 = std::sqrt(a.d11 * a.d11 + a.d12 * a.d12 - 2 * a.d11 * a.d12 * std::cos(th));
      CHECK(p1.dl == Approx(a.d11 * a.d12 * std::sin(th) / l1).epsilon(1e-13));
      CHECK(armfit::triceps_path(a, th).dl == Approx(-a.d21).epsilon(1e-15));
    }
  }
}

TEST_CASE("derivatives: muscle lengthening rate x' = (dl/dtheta) theta' along a trajectory") {
  // Trajectory from the independent RK4 reference (experiment 2, P1, a limit entered), sampled
  // at 10 kHz; x_i(t) differenced in time and compared to the rate the Hill damper uses.
  auto params = armfit_test::table3(1);
  params.k_lim = 5.0;
  const auto m = armfit_test::model(1, params, 2, 1.0);
  std::vector<double> grid;
  for (int k = 0; k <= 15000; ++k) grid.push_back(k * 1e-4);
  armfit_test::RefOptions opt;
  opt.h = 1e-5;
  const auto ref = armfit_test::rk4_reference(m, m.limits.theta_lim1, grid, opt);
  REQUIRE(ref.ok);
  REQUIRE(ref.events.size() >= 2);
  // A rate-only muscle (k = 0, b = 1): its unclipped force is exactly b x'.
  auto rate_only = m.params;
  rate_only.k_m1 = rate_only.k_m2 = 0.0;
  rate_only.b_m1 = rate_only.b_m2 = 1.0;
  int compared = 0;
  double worst = 0;
  for (std::size_t k = 1; k + 1 < grid.size(); ++k) {
    // Skip samples whose difference stencil straddles a switching event (theta'' jumps there).
    const bool straddles = std::any_of(ref.events.begin(), ref.events.end(), [&](const auto& ev) {
      return ev.t > grid[k - 1] - 1e-12 && ev.t < grid[k + 1] + 1e-12;
    });
    if (straddles) continue;
    const double dt = grid[k + 1] - grid[k - 1];
    for (Muscle mu : {Muscle::biceps, Muscle::triceps}) {
      const double xdot_fd = (bulk(mu, m.arm, ref.theta[k + 1]) - bulk(mu, m.arm, ref.theta[k - 1])) / dt;
      const auto path = armfit::muscle_path(mu, m.arm, ref.theta[k]);
      const double xdot = path.dl * ref.omega[k];
      const double from_force = armfit::muscle_force_unclipped(mu, m.arm, rate_only, path, ref.omega[k], 0.0);
      CHECK(from_force == Approx(xdot).epsilon(1e-14).margin(1e-15));
      // Central-difference error ~ dt^2/6 x''' : allow 1e-6 of the scale of x'.
      const double err = std::fabs(xdot - xdot_fd);
      worst = std::max(worst, err);
      CHECK(err < 1e-6 * (1.0 + std::fabs(xdot)));
      ++compared;
    }
  }
  INFO("worst |x' - dx/dt| " << worst);
  CHECK(compared > 20000);
}

TEST_CASE("derivatives: acceleration_jacobian matches central differences in a fixed mode") {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> th(0.2, 3.1), om(-10.0, 10.0), u(0.0, 1.0);
  double worst = 0;
  for (int n = 0; n < 3000; ++n) {
    const int p = 1 + static_cast<int>(u(rng) * 4) % 4;
    const int e = 1 + static_cast<int>(u(rng) * 3) % 3;
    const auto sign = n % 2 == 0 ? MuscleTorqueSign::consistent : MuscleTorqueSign::as_printed;
    const auto m = armfit_test::model(p, random_params(rng), e, std::floor(u(rng) * 3), sign);
    const Mode mode = random_mode(rng);
    const double theta = th(rng), omega = om(rng);
    armfit::ActiveForces<double> fce{};
    if (n % 3 != 0) fce = {40.0 * u(rng), 40.0 * u(rng)};
    const auto jac = armfit::acceleration_jacobian(m, mode, theta, omega, fce);
    const double h = 1e-6;
    auto acc = [&](double a, double b) { return armfit::acceleration(m, mode, a, b, fce); };
    const double fd_th = (acc(theta + h, omega) - acc(theta - h, omega)) / (2 * h);
    const double fd_om = (acc(theta, omega + h) - acc(theta, omega - h)) / (2 * h);
    // Round-off of the difference quotient ~ 1e-16 |acc| / h; truncation ~ h^2.
    const double scale = 1.0 + std::fabs(acc(theta, omega));
    INFO("P" << p << " exp " << e << " theta " << theta << " omega " << omega);
    CHECK(jac.dtheta == Approx(fd_th).epsilon(1e-6).margin(1e-7 * scale));
    CHECK(jac.domega == Approx(fd_om).epsilon(1e-6).margin(1e-7 * scale));
    worst = std::max({worst, std::fabs(jac.dtheta - fd_th) / (std::fabs(fd_th) + scale),
                      std::fabs(jac.domega - fd_om) / (std::fabs(fd_om) + scale)});
  }
  std::cout << "derivatives: worst Jacobian vs central difference (relative) " << worst << "\n";
}

TEST_CASE("derivatives: acceleration_jacobian matches AutoDiffScalar through the templated model") {
  using AD = Eigen::AutoDiffScalar<Eigen::Vector2d>;
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> th(0.2, 3.1), om(-10.0, 10.0), u(0.0, 1.0);
  double worst = 0;
  for (int n = 0; n < 3000; ++n) {
    const int p = 1 + static_cast<int>(u(rng) * 4) % 4;
    const int e = 1 + static_cast<int>(u(rng) * 3) % 3;
    const auto sign = n % 2 == 0 ? MuscleTorqueSign::consistent : MuscleTorqueSign::as_printed;
    const auto m = armfit_test::model(p, random_params(rng), e, std::floor(u(rng) * 3), sign);
    const Mode mode = random_mode(rng);
    const double theta = th(rng), omega = om(rng);
    armfit::ActiveForces<double> fce{};
    if (n % 3 != 0) fce = {40.0 * u(rng), 40.0 * u(rng)};

    const armfit::ArmModel<AD> mad = m.cast<AD>();
    const AD theta_ad(theta, 2, 0), omega_ad(omega, 2, 1);
    const armfit::ActiveForces<AD> fce_ad{AD(fce.F_CE1), AD(fce.F_CE2)};
    const AD acc = armfit::acceleration(mad, mode, theta_ad, omega_ad, fce_ad);
    const auto jac = armfit::acceleration_jacobian(m, mode, theta, omega, fce);

    CHECK(acc.value() == Approx(armfit::acceleration(m, mode, theta, omega, fce)).epsilon(1e-13));
    const double scale_th = std::max(1.0, std::fabs(jac.dtheta));
    const double scale_om = std::max(1.0, std::fabs(jac.domega));
    INFO("P" << p << " exp " << e << " theta " << theta << " omega " << omega);
    CHECK(acc.derivatives()(0) == Approx(jac.dtheta).epsilon(1e-10).margin(1e-10 * scale_th));
    CHECK(acc.derivatives()(1) == Approx(jac.domega).epsilon(1e-10).margin(1e-10 * scale_om));
    worst = std::max({worst, std::fabs(acc.derivatives()(0) - jac.dtheta) / scale_th,
                      std::fabs(acc.derivatives()(1) - jac.domega) / scale_om});
  }
  std::cout << "derivatives: worst Jacobian vs AutoDiff (relative) " << worst << "\n";
}

TEST_CASE("derivatives: switching-function values agree between double and AutoDiff models") {
  using AD = Eigen::AutoDiffScalar<Eigen::Vector2d>;
  const auto m = armfit_test::model(2, armfit_test::table3(2), 3, 1.0);
  const auto mad = m.cast<AD>();
  for (double th = 0.3; th < 3.0; th += 0.3) {
    std::array<double, armfit::switch_count> g{};
    std::array<AD, armfit::switch_count> gad{};
    const Mode mode = armfit::mode_from_state(m, th, 1.5);
    armfit::switching_functions(m, mode, th, 1.5, {}, g.data());
    armfit::switching_functions(mad, mode, AD(th, 2, 0), AD(1.5, 2, 1), armfit::ActiveForces<AD>{}, gad.data());
    for (int i = 0; i < armfit::switch_count; ++i) CHECK(gad[i].value() == Approx(g[i]).epsilon(1e-14));
    const Mode mad_mode = armfit::mode_from_state(mad, AD(th), AD(1.5));
    CHECK(mad_mode.zone == mode.zone);
    CHECK(mad_mode.taut == mode.taut);
  }
}
