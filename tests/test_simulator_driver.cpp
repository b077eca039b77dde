// The Simulator's driver around CVODE: one step per call with its own switch detection and
// output sampling, the fixed-size SUNDIALS objects, and its failure paths. The physics
// (accuracy against RK4, energy, oscillation) is in test_reference, test_energy and
// test_oscillation.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "armfit/model.hpp"
#include "simulate/simulator.hpp"
#include "table2.hpp"

namespace {

armfit::PassiveParams<double> p1_klim5() {
  auto p = armfit_test::table3(1);
  p.k_lim = 5.0;  // a limit spring that stops the arm: limit events as well as muscle events
  return p;
}

// The hidden truth of the synthetic P1 protocol (data/synthetic/P1.truth.yaml): experiment 1
// comes to rest inside the extension-limit zone.
armfit::PassiveParams<double> p1_truth() { return {0.08, 380, 3.6, 40, 4.0, 50, 2.8}; }

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b, std::size_t stride_b = 1) {
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::fabs(a[k] - b[k * stride_b]));
  return d;
}

}  // namespace

TEST_CASE("simulator driver: the output grid does not change the integration") {
  // Samples are interpolated inside steps, so a 200 Hz grid gives exactly the 1000 Hz
  // simulation's values at its times, and the same steps and events.
  const auto coarse = armfit::uniform_grid(2.0, 200.0);
  const auto fine = armfit::uniform_grid(2.0, 1000.0);
  armfit::Simulator a, b;
  for (int e = 1; e <= 3; ++e) {
    for (double load : {0.0, 2.0}) {
      INFO("experiment " << e << ", " << load << " kg");
      const auto m = armfit_test::model(1, p1_klim5(), e, load);
      const double th0 = armfit::nominal_theta0(m.experiment, m.limits.theta_lim1);
      armfit::Trajectory tc, tf;
      const auto rc = a.simulate(m, th0, coarse, tc);
      const auto rf = b.simulate(m, th0, fine, tf);
      REQUIRE(rc.ok());
      REQUIRE(rf.ok());
      CHECK(rc.steps == rf.steps);
      CHECK(rc.rhs_evals == rf.rhs_evals);
      CHECK(rc.events == rf.events);
      CHECK(rc.events > 0);
      CHECK(rc.rhs_evals > rc.steps);
      CHECK(rc.root_evals >= rc.steps);
      REQUIRE(a.events().size() == b.events().size());
      for (std::size_t i = 0; i < a.events().size(); ++i) {
        CHECK(a.events()[i].t == b.events()[i].t);
        CHECK(a.events()[i].index == b.events()[i].index);
        CHECK(a.events()[i].direction == b.events()[i].direction);
      }
      CHECK(max_abs_diff(tc.theta, tf.theta, 5) == 0.0);
      CHECK(max_abs_diff(tc.omega, tf.omega, 5) == 0.0);
    }
  }
}

TEST_CASE("simulator driver: an arm at rest inside a limit zone does not chatter") {
  // At rest inside a limit zone theta' and theta'' both vanish: the limit-rate switching
  // function sits on its surface with rounding noise of either sign. Each crossing must be
  // followed by the opposite one, and a restart on the surface must not count as one, or the
  // damper toggles in a sequence of events 1e-13 s apart (the synthetic protocol's 10-s
  // recordings, at its tolerance, ended in too_many_events that way).
  armfit::SolverOptions o;
  o.rtol = 1e-8;
  o.atol = 1e-10;
  o.max_steps = 500000;
  o.max_events = 20000;
  armfit::Simulator sim(o);
  const auto t = armfit::uniform_grid(10.0, 200.0);
  long most = 0;
  for (int e = 1; e <= 3; ++e) {
    for (double load : {0.0, 1.0, 2.0}) {
      INFO("experiment " << e << ", " << load << " kg");
      const auto m = armfit_test::model(1, p1_truth(), e, load);
      armfit::Trajectory tr;
      const auto r = sim.simulate(m, armfit::nominal_theta0(m.experiment, m.limits.theta_lim1), t, tr);
      INFO(armfit::to_string(r.status) << " " << r.message);
      REQUIRE(r.ok());
      CHECK(r.events < 500);
      most = std::max(most, r.events);
      if (e == 1) {  // at rest inside the extension zone by the last second
        const auto last = std::minmax_element(tr.theta.end() - 200, tr.theta.end());
        CHECK(*last.second - *last.first < 1e-6);
        CHECK(*last.first > m.limits.theta_lim1);
      }
    }
  }
  std::cout << "simulator driver: most events in a 10-s simulation of P1's truth: " << most << "\n";
}

TEST_CASE("simulator driver: the Newton variants agree with Adams and fixed-point iteration") {
  // They use the driver's 2x2 dense linear solver (sundials_fixed2.hpp).
  const auto t = armfit::uniform_grid(2.0, 200.0);
  armfit::SolverOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  o.max_steps = 1000000;
  armfit::Simulator fp(o);
  o.method = armfit::IntegrationMethod::adams_newton;
  armfit::Simulator an(o);
  o.method = armfit::IntegrationMethod::bdf_newton;
  armfit::Simulator bdf(o);
  for (int e = 1; e <= 3; ++e) {
    for (double load : {0.0, 1.0, 2.0}) {
      INFO("experiment " << e << ", " << load << " kg");
      const auto m = armfit_test::model(1, p1_klim5(), e, load);
      const double th0 = armfit::nominal_theta0(m.experiment, m.limits.theta_lim1);
      armfit::Trajectory t0, t1, t2;
      REQUIRE(fp.simulate(m, th0, t, t0).ok());
      REQUIRE(an.simulate(m, th0, t, t1).ok());
      REQUIRE(bdf.simulate(m, th0, t, t2).ok());
      CHECK(max_abs_diff(t0.theta, t1.theta) < 1e-7);
      CHECK(max_abs_diff(t0.theta, t2.theta) < 1e-7);
      for (const armfit::Simulator* other : {&an, &bdf}) {
        REQUIRE(other->events().size() == fp.events().size());
        for (std::size_t i = 0; i < fp.events().size(); ++i) {
          CHECK(other->events()[i].index == fp.events()[i].index);
          CHECK(other->events()[i].direction == fp.events()[i].direction);
          CHECK(std::fabs(other->events()[i].t - fp.events()[i].t) < 1e-7);
        }
      }
    }
  }
}

TEST_CASE("simulator driver: an exception of the active-force function reaches the caller") {
  const auto t = armfit::uniform_grid(2.0, 200.0);
  const auto m = armfit_test::model(1, p1_klim5(), 3, 1.0);
  const double th0 = armfit::nominal_theta0(m.experiment, m.limits.theta_lim1);
  for (const auto method : {armfit::IntegrationMethod::adams_fixed_point, armfit::IntegrationMethod::adams_newton}) {
    armfit::SolverOptions o;
    o.method = method;
    armfit::Simulator sim(o);
    const armfit::ActiveForceFunction failing = [](double time) {
      if (time > 0.3) throw std::runtime_error("stimulator trace ended");
      return armfit::ActiveForces<double>{2.0, 0.0};
    };
    armfit::Trajectory tr;
    CHECK_THROWS_WITH(sim.simulate(m, th0, t, tr, &failing), "stimulator trace ended");
    // The Simulator stays usable.
    const auto r = sim.simulate(m, th0, t, tr);
    CHECK(r.ok());
    CHECK(r.events > 0);
  }
}

TEST_CASE("simulator driver: a right-hand side that is not finite is an rhs_failure") {
  const auto t = armfit::uniform_grid(2.0, 200.0);
  auto bad = p1_klim5();
  bad.b_arm = std::numeric_limits<double>::quiet_NaN();
  const auto m = armfit_test::model(1, bad, 2, 0.0);
  const auto good = armfit_test::model(1, p1_klim5(), 2, 0.0);
  const double th0 = armfit::nominal_theta0(m.experiment, m.limits.theta_lim1);
  for (const auto method : {armfit::IntegrationMethod::adams_fixed_point, armfit::IntegrationMethod::adams_newton,
                            armfit::IntegrationMethod::bdf_newton}) {
    INFO("method " << static_cast<int>(method));
    armfit::SolverOptions o;
    o.method = method;
    armfit::Simulator sim(o);
    armfit::Trajectory tr;
    const auto r = sim.simulate(m, th0, t, tr);
    INFO(armfit::to_string(r.status) << ": " << r.message);
    CHECK(r.status == armfit::SimStatus::rhs_failure);
    CHECK(!r.message.empty());
    CHECK(tr.theta.size() == t.size());
    CHECK(std::isnan(tr.theta.back()));
    CHECK(sim.simulate(good, th0, t, tr).ok());
  }
  // A switching function that is not finite (an active force NaN, the biceps slack or taut)
  // fails the same way rather than being taken for no crossing. From t = 0.5 on, the steps
  // creep up to the discontinuity until the step budget is spent: a failure all the same.
  for (double from : {0.0, 0.5}) {
    INFO("active force NaN from t = " << from);
    armfit::Simulator sim;
    const armfit::ActiveForceFunction nan_force = [from](double time) {
      return armfit::ActiveForces<double>{time >= from ? std::numeric_limits<double>::quiet_NaN() : 0.0, 0.0};
    };
    armfit::Trajectory tr;
    const auto r = sim.simulate(good, th0, t, tr, &nan_force);
    INFO(armfit::to_string(r.status) << ": " << r.message);
    if (from == 0.0)
      CHECK(r.status == armfit::SimStatus::rhs_failure);
    else
      CHECK_FALSE(r.ok());
    CHECK(std::isnan(tr.theta.back()));
  }
}
