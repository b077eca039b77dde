// The term added as the proof of one-header terms (armfit/terms/fading_muscle_tone.hpp): its
// force is F_fade,i exp(-t / tau_fade) on muscle i's contractile force, so the tension of a
// taut muscle grows by exactly that and the other muscle's not at all; it fades with the
// declared (fixed, changeable) tau_fade; it enters the simulation like a contractile force
// (the Simulator with the term equals the Simulator driven by that F_CE(t), an independent
// path through ActiveForceFunction). The generic tests (test_effects.cpp, test_terms.cpp)
// cover it too: RK4 reference, Jacobian vs central differences and AutoDiffScalar.
#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <vector>

#include "armfit/model.hpp"
#include "simulate/simulator.hpp"
#include "table2.hpp"

TEST_CASE("fading_muscle_tone: the tension grows by F_fade exp(-t / tau_fade) on its muscle only", "[terms]") {
  auto m = armfit_test::model(4, armfit_test::table3(4), 3, 1.0);
  auto on = m;
  on.effects["F_fade1"] = 12.0;
  const double tau = on.effects["tau_fade"];
  CHECK(tau == 0.3);
  for (double t : {0.0, 0.1, tau, 1.0, 3.0}) {
    armfit::EffectInputs<double> in;
    in.t = t;
    for (double th : {0.9, 1.6, 2.4}) {
      const double om = 1.7;
      const auto p1 = armfit::biceps_path(m.arm, th);
      const auto p2 = armfit::triceps_path(m.arm, th);
      const double d1 = armfit::muscle_tension_unclipped(on, armfit::Muscle::biceps, p1, om, 0.0, in) -
                        armfit::muscle_tension_unclipped(m, armfit::Muscle::biceps, p1, om, 0.0, in);
      const double d2 = armfit::muscle_tension_unclipped(on, armfit::Muscle::triceps, p2, om, 0.0, in) -
                        armfit::muscle_tension_unclipped(m, armfit::Muscle::triceps, p2, om, 0.0, in);
      CHECK(d1 == Approx(12.0 * std::exp(-t / tau)).epsilon(1e-12).margin(1e-12));
      CHECK(d2 == 0.0);
    }
  }
  // The fade time is a parameter: doubling it doubles the time to the same fraction.
  on.effects["tau_fade"] = 2 * tau;
  armfit::EffectInputs<double> in;
  in.t = 2 * tau;
  const auto p1 = armfit::biceps_path(m.arm, 1.6);
  CHECK(armfit::muscle_tension_unclipped(on, armfit::Muscle::biceps, p1, 0.0, 0.0, in) -
            armfit::muscle_tension_unclipped(m, armfit::Muscle::biceps, p1, 0.0, 0.0, in) ==
        Approx(12.0 / M_E).epsilon(1e-12));
}

TEST_CASE("fading_muscle_tone: simulating the term equals simulating its force as F_CE(t)", "[terms]") {
  armfit::SolverOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  armfit::Simulator sim(o);
  std::vector<double> t;
  for (int k = 0; k <= 400; ++k) t.push_back(k / 200.0);
  double worst = 0, change = 0;
  for (int ex = 1; ex <= 3; ++ex) {
    const auto m = armfit_test::model(4, armfit_test::table3(4), ex, 0.0);
    auto on = m;
    on.effects["F_fade2"] = 15.0;
    const double tau = on.effects["tau_fade"];
    const double th0 = armfit::nominal_theta0(m.experiment, m.limits.theta_lim1);
    armfit::Trajectory a, b, c;
    REQUIRE(sim.simulate(on, th0, t, a).ok());
    const armfit::ActiveForceFunction fce = [tau](double time) {
      return armfit::ActiveForces<double>{0.0, 15.0 * std::exp(-time / tau)};
    };
    REQUIRE(sim.simulate(m, th0, t, b, &fce).ok());
    REQUIRE(sim.simulate(m, th0, t, c).ok());
    for (std::size_t k = 0; k < t.size(); ++k) {
      worst = std::max(worst, std::fabs(a.theta[k] - b.theta[k]));
      change = std::max(change, std::fabs(a.theta[k] - c.theta[k]));
    }
  }
  CHECK(worst < 1e-7);
  CHECK(change > 1e-2);
  std::cout << "fading_muscle_tone: term vs F_CE(t) " << worst << " rad; effect on theta up to " << change << " rad\n";
}
