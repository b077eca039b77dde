// Physics test: with every damper zero the model is conservative, so the total of
// armfit::energy_terms must stay constant through slack/taut switches and limit contacts.
// This decides the muscle-torque sign: with the sign printed in the journal (eqs. 2, 10, 11)
// the same energy expression is not conserved.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "armfit/model.hpp"
#include "reference_rk4.hpp"
#include "simulate/simulator.hpp"
#include "table2.hpp"
#include "tight_solver.hpp"

namespace {

// Dampers zero, springs strong enough that limits are entered and muscles switch.
armfit::PassiveParams<double> conservative_params() {
  armfit::PassiveParams<double> p{};
  p.b_arm = p.b_m1 = p.b_m2 = p.b_lim = 0.0;
  p.k_m1 = 200.0;
  p.k_m2 = 200.0;
  p.k_lim = 5.0;
  return p;
}

std::vector<double> grid(double duration, double rate_hz) {
  std::vector<double> t;
  const long n = std::lround(duration * rate_hz);
  for (long k = 0; k <= n; ++k) t.push_back(static_cast<double>(k) / rate_hz);
  return t;
}

using armfit_test::tight;

struct Drift {
  double relative = 0;  ///< max |E(t) - E(0)| / max kinetic energy
  double max_kinetic = 0;
};

Drift energy_drift(const armfit::ArmModel<double>& m, const std::vector<double>& theta,
                   const std::vector<double>& omega) {
  const double E0 = armfit::energy_terms(m, theta[0], omega[0]).total();
  double dmax = 0, kmax = 0;
  for (std::size_t k = 0; k < theta.size(); ++k) {
    const auto e = armfit::energy_terms(m, theta[k], omega[k]);
    dmax = std::max(dmax, std::fabs(e.total() - E0));
    kmax = std::max(kmax, e.kinetic);
  }
  return {kmax > 0 ? dmax / kmax : INFINITY, kmax};
}

struct EventCounts {
  int limit_entries = 0;   ///< theta crosses theta_lim1 upward or theta_lim2 downward
  int limit_exits = 0;
  int muscle_switches = 0; ///< slack <-> taut of either muscle
};

template <typename Events>
EventCounts count_events(const Events& events) {
  EventCounts c;
  for (const auto& ev : events) {
    if ((ev.index == armfit::switch_lim1 && ev.direction > 0) ||
        (ev.index == armfit::switch_lim2 && ev.direction < 0))
      ++c.limit_entries;
    if ((ev.index == armfit::switch_lim1 && ev.direction < 0) ||
        (ev.index == armfit::switch_lim2 && ev.direction > 0))
      ++c.limit_exits;
    if (ev.index == armfit::switch_biceps || ev.index == armfit::switch_triceps) ++c.muscle_switches;
  }
  return c;
}

}  // namespace

TEST_CASE("energy: undamped model conserves energy through slack switches and limit contacts") {
  const auto params = conservative_params();
  const auto t = grid(10.0, 1000.0);
  armfit::Simulator sim(tight());
  double worst = 0;
  for (int e = 1; e <= 3; ++e) {
    for (double load : {0.0, 2.0}) {
      const auto m = armfit_test::model(1, params, e, load);
      const double th0 = armfit::nominal_theta0(m.experiment, m.limits.theta_lim1);
      armfit::Trajectory traj;
      const auto r = sim.simulate(m, th0, t, traj);
      INFO("experiment " << e << ", " << load << " kg: " << armfit::to_string(r.status) << " " << r.message);
      REQUIRE(r.ok());
      const auto c = count_events(sim.events());
      const Drift d = energy_drift(m, traj.theta, traj.omega);
      worst = std::max(worst, d.relative);
      std::cout << "energy: consistent sign, exp " << e << " " << load << " kg: max|E-E0|/max KE = "
                << d.relative << " (max KE " << d.max_kinetic << " J, " << sim.events().size()
                << " events: " << c.limit_entries << " limit entries, " << c.muscle_switches
                << " muscle switches; " << r.steps << " steps)\n";
      CHECK(c.limit_entries >= 1);
      CHECK(c.muscle_switches >= 1);
      CHECK(d.relative < 1e-6);
    }
  }
  WARN("energy: worst relative drift with the consistent sign (CVODE, rtol 1e-10) = " << worst);
}

TEST_CASE("energy: the RK4 reference also conserves the energy (model check without CVODE)") {
  // Independent of the Simulator: the same statement, integrated by fixed-step RK4 with
  // located switches. Global RK4 error at h = 1e-4 s is far below the bound.
  const auto params = conservative_params();
  const auto t = grid(10.0, 200.0);
  double worst = 0;
  for (int e = 1; e <= 3; ++e) {
    for (double load : {0.0, 2.0}) {
      const auto m = armfit_test::model(1, params, e, load);
      const auto ref = armfit_test::rk4_reference(m, armfit::nominal_theta0(m.experiment, m.limits.theta_lim1), t);
      REQUIRE(ref.ok);
      const Drift d = energy_drift(m, ref.theta, ref.omega);
      const auto c = count_events(ref.events);
      INFO("experiment " << e << ", " << load << " kg");
      CHECK(c.limit_entries >= 1);
      CHECK(c.muscle_switches >= 1);
      CHECK(d.relative < 1e-6);
      worst = std::max(worst, d.relative);
    }
  }
  WARN("energy: worst relative drift with the consistent sign (RK4 reference, h 1e-4) = " << worst);
}

TEST_CASE("energy: with the muscle torque sign as printed the energy expression is not conserved") {
  const auto params = conservative_params();
  const auto t = grid(10.0, 1000.0);
  armfit::Simulator sim(tight());
  double least = INFINITY;
  for (int e = 1; e <= 3; ++e) {
    for (double load : {0.0, 2.0}) {
      const auto m = armfit_test::model(1, params, e, load, armfit::MuscleTorqueSign::as_printed);
      armfit::Trajectory traj;
      const auto r = sim.simulate(m, armfit::nominal_theta0(m.experiment, m.limits.theta_lim1), t, traj);
      INFO("experiment " << e << ", " << load << " kg: " << armfit::to_string(r.status) << " " << r.message);
      REQUIRE(r.ok());
      const Drift d = energy_drift(m, traj.theta, traj.omega);
      std::cout << "energy: as_printed sign, exp " << e << " " << load << " kg: max|E-E0|/max KE = "
                << d.relative << "\n";
      CHECK(d.relative > 1e-3);
      least = std::min(least, d.relative);
    }
  }
  WARN("energy: smallest relative drift with the sign as printed = " << least);
}
