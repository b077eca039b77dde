// Physics test: small oscillations about an equilibrium inside the limits with both muscles
// taut. Linearisation predicts the damped frequency w_d = sqrt(K/J - (C/2J)^2) and the decay
// exp(-C/(2J) T) per period, with K = -J d(theta'')/d(theta), C = -J d(theta'')/d(theta');
// the simulated trajectory must show both.
#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "armfit/model.hpp"
#include "simulate/simulator.hpp"
#include "table2.hpp"

namespace {

/// Net torque at rest decided directly from the state (the paper's literal form).
double rest_torque(const armfit::ArmModel<double>& m, double theta) {
  return armfit::torque_terms_from_state(m, theta, 0.0).total();
}

double equilibrium(const armfit::ArmModel<double>& m, double lo, double hi) {
  double flo = rest_torque(m, lo);
  const double fhi = rest_torque(m, hi);
  REQUIRE(flo * fhi < 0);
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double fm = rest_torque(m, mid);
    if ((fm < 0) == (flo < 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

struct Crossing {
  double t;      ///< time of an upward zero crossing of theta - theta*
  double omega;  ///< theta' there
};

std::vector<Crossing> upward_crossings(const armfit::Trajectory& tr, double theta_star) {
  std::vector<Crossing> c;
  for (std::size_t k = 0; k + 1 < tr.t.size(); ++k) {
    const double a = tr.theta[k] - theta_star, b = tr.theta[k + 1] - theta_star;
    if (a < 0 && b >= 0) {
      const double s = a / (a - b);  // linear interpolation
      c.push_back({tr.t[k] + s * (tr.t[k + 1] - tr.t[k]), tr.omega[k] + s * (tr.omega[k + 1] - tr.omega[k])});
    }
  }
  return c;
}

}  // namespace

TEST_CASE("oscillation: period and decay of small oscillations match the linearisation") {
  // Experiment 2 (upper arm horizontal), P1 geometry, both muscle springs 200 N/m: the
  // equilibrium lies near 90 deg, between the slack angles of the biceps (~0.96 rad) and of
  // the triceps (~2.20 rad), well inside the limits.
  const auto base = armfit_test::table3(1);
  struct Case { std::string name; double damper_scale; };
  for (const Case& c : {Case{"undamped", 0.0}, Case{"Table 3 P1 dampers", 1.0},
                        Case{"0.1 x Table 3 P1 dampers", 0.1}}) {
    armfit::PassiveParams<double> p = base;
    p.k_m1 = p.k_m2 = 200.0;
    p.b_arm *= c.damper_scale;
    p.b_m1 *= c.damper_scale;
    p.b_m2 *= c.damper_scale;
    p.b_lim *= c.damper_scale;
    const auto m = armfit_test::model(1, p, 2, 0.0);
    const double th_star = equilibrium(m, 1.1, 2.1);
    INFO(c.name << ": theta* = " << th_star);
    // Strictly inside the limits, both muscles taut, by a margin much larger than 1e-3 rad.
    REQUIRE(th_star > m.limits.theta_lim2 + 0.1);
    REQUIRE(th_star < m.limits.theta_lim1 - 0.1);
    const armfit::Mode mode = armfit::mode_from_state(m, th_star, 0.0);
    REQUIRE(mode.zone == armfit::LimitZone::none);
    REQUIRE(mode.taut[0]);
    REQUIRE(mode.taut[1]);
    for (double dth : {-0.05, 0.05}) {
      REQUIRE(armfit::mode_from_state(m, th_star + dth, 0.0).taut[0]);
      REQUIRE(armfit::mode_from_state(m, th_star + dth, 0.0).taut[1]);
    }
    CHECK(std::fabs(armfit::acceleration(m, mode, th_star, 0.0)) < 1e-12);

    const auto jac = armfit::acceleration_jacobian(m, mode, th_star, 0.0);
    const double K = -m.J * jac.dtheta, C = -m.J * jac.domega;
    REQUIRE(K > 0);
    const double sigma = C / (2 * m.J);
    const double wd = std::sqrt(K / m.J - sigma * sigma);
    const double T = 2 * M_PI / wd;
    const double decay = std::exp(-sigma * T);

    const int periods = c.damper_scale == 0.0 ? 20 : c.damper_scale < 0.5 ? 10 : 4;
    std::vector<double> grid;
    const double dt = T / 2000;
    for (long k = 0; k <= 2000L * periods; ++k) grid.push_back(static_cast<double>(k) * dt);
    armfit::SolverOptions opt;
    opt.rtol = 1e-10;
    opt.atol = 1e-12;
    opt.max_steps = 1000000;
    armfit::Simulator sim(opt);
    armfit::Trajectory tr;
    const auto r = sim.simulate(m, th_star + 1e-3, grid, tr);
    REQUIRE(r.ok());
    CHECK(sim.events().empty());  // the motion stays in one mode

    const auto up = upward_crossings(tr, th_star);
    REQUIRE(up.size() >= static_cast<std::size_t>(periods - 1));
    double worst_T = 0, worst_decay = 0;
    for (std::size_t i = 1; i < up.size(); ++i) {
      const double Ti = up[i].t - up[i - 1].t;
      const double ratio = up[i].omega / up[i - 1].omega;
      worst_T = std::max(worst_T, std::fabs(Ti - T) / T);
      worst_decay = std::max(worst_decay, std::fabs(ratio - decay) / decay);
      INFO("period " << i << ": " << Ti << " s vs " << T << " s; decay " << ratio << " vs " << decay);
      CHECK(Ti == Approx(T).epsilon(1e-4));
      CHECK(ratio == Approx(decay).epsilon(1e-3));
    }
    std::cout << "oscillation: " << c.name << ": theta* " << th_star << " rad, K " << K << " Nm/rad, C "
              << C << " Nms/rad, J " << m.J << ", T_pred " << T << " s, zeta "
              << C / (2 * std::sqrt(K * m.J)) << "; " << up.size() - 1
              << " periods: max rel period error " << worst_T << ", max rel decay-ratio error "
              << worst_decay << " (predicted ratio " << decay << ")\n";
  }
}

TEST_CASE("oscillation: the linearised stiffness is the sum of gravity and muscle spring terms") {
  // Independent of acceleration_jacobian: at rest in experiment 2 with both muscles taut,
  // K = m g d sin(theta) + sum_i [k_i (dl_i)^2 + F_i d2l_i]  (theta'' = -K (theta - theta*)/J).
  auto p = armfit_test::table3(1);
  p.k_m1 = p.k_m2 = 200.0;
  const auto m = armfit_test::model(1, p, 2, 0.0);
  const double th = equilibrium(m, 1.1, 2.1);
  const auto p1 = armfit::biceps_path(m.arm, th);
  const auto p2 = armfit::triceps_path(m.arm, th);
  const double F1 = p.k_m1 * (p1.l - m.arm.x1t - m.arm.x10);
  const double F2 = p.k_m2 * (p2.l - m.arm.x2t - m.arm.x20);
  const double K_hand = armfit::gravity_moment(m) * m.g * std::sin(th) + p.k_m1 * p1.dl * p1.dl + F1 * p1.d2l +
                        p.k_m2 * p2.dl * p2.dl + F2 * p2.d2l;
  const double C_hand = p.b_arm + p.b_m1 * p1.dl * p1.dl + p.b_m2 * p2.dl * p2.dl;
  const auto jac = armfit::acceleration_jacobian(m, armfit::mode_from_state(m, th, 0.0), th, 0.0);
  CHECK(-m.J * jac.dtheta == Approx(K_hand).epsilon(1e-12));
  CHECK(-m.J * jac.domega == Approx(C_hand).epsilon(1e-12));
}
