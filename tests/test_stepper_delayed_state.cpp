// Terms reading the delayed state (stretch reflex) in the stepper: the history of the
// accepted states kept across steps, against the free-fall simulator's own history, and
// what set_state does to it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "armfit/model.hpp"
#include "simulate/simulator.hpp"
#include "simulate/stepper.hpp"
#include "table2.hpp"
#include "tight_solver.hpp"

using namespace armfit;

namespace {

using armfit_test::tight;

EffectParams<double> reflex(double g_r) {
  EffectParams<double> fx;
  fx["g_r"] = g_r;
  return fx;
}

}  // namespace

TEST_CASE("stepper: a free fall with a stretch reflex stepped at 1 ms agrees with Simulator::simulate",
          "[stepper][delayed_state]") {
  // P1, Table 3, the three experiments with the journal's start; the reflex (default delay
  // 50 ms, threshold 0.05 m/s) at g_r 300 N s/m.
  const Subject s = armfit_test::subject(1);
  const PassiveParams<double> p = armfit_test::table3(1);
  for (int e = 1; e <= 3; ++e) {
    const Experiment ex = *experiment_from_number(e);
    const ArmModel<double> m = make_model(s, p, ex, 0.0, reflex(300));
    const double theta0 = nominal_theta0(ex, s.limits.theta_lim1);
    const std::vector<double> grid = uniform_grid(2.0, 1000.0);
    Simulator sim(tight());
    Trajectory ref, plain;
    REQUIRE(sim.simulate(m, theta0, grid, ref).ok());
    const std::size_t ref_events = sim.events().size();
    REQUIRE(sim.simulate(make_model(s, p, ex, 0.0), theta0, grid, plain).ok());

    StepperOptions o;
    o.experiment = ex;
    o.solver = tight();
    o.effects = reflex(300);
    Stepper st(s, p, posture_angle(ex), o);
    REQUIRE(st.delay() == Approx(0.05));
    StepperState x;
    x.theta = theta0;
    st.set_state(x);
    st.set_release(0.0, theta0);
    double worst = 0, effect = 0;
    std::size_t events = 0, most_nodes = 0;
    long cvode_steps = 0;
    for (std::size_t k = 1; k < grid.size(); ++k) {
      const StepOutput out = st.step(1e-3, MuscleCommand::forces(0, 0));
      REQUIRE(out.sim.ok());
      events += st.events().size();
      worst = std::max(worst, std::fabs(out.state.theta - ref.theta[k]));
      effect = std::max(effect, std::fabs(ref.theta[k] - plain.theta[k]));
      most_nodes = std::max(most_nodes, st.history_size());
      cvode_steps += out.sim.steps;
    }
    // Nodes pushed: one per CVODE step, two per 1-ms step (its end, the next one's start).
    const long pushed = cvode_steps + 2 * static_cast<long>(grid.size() - 1);
    INFO("experiment " << e << ": max |dtheta| " << worst << " rad; the reflex moves theta by " << effect
                       << " rad; events " << ref_events << " / " << events << "; history nodes <= " << most_nodes
                       << " of " << pushed << " pushed");
    CHECK(effect > 1e-2);
    CHECK(events == ref_events);
    CHECK(worst < 1e-6);
    // Only about one delay (50 ms) of the 2 s is kept: 1/40 of the nodes, and a step's more.
    CHECK(static_cast<long>(most_nodes) < pushed / 30);
  }
}

TEST_CASE("stepper: set_state clears the delayed-state history, the new state held before it",
          "[stepper][delayed_state]") {
  const Subject s = armfit_test::subject(1);
  const PassiveParams<double> p = armfit_test::table3(1);
  const double g_r = 300, threshold = EffectParams<double>{}["reflex_threshold"];
  StepperOptions o;
  o.solver = tight();
  o.effects = reflex(g_r);
  Stepper st(s, p, 0.0, o);
  for (int k = 0; k < 300; ++k) REQUIRE(st.step(1e-3, MuscleCommand::forces(0, 0)).sim.ok());
  REQUIRE(st.history_size() > 0);

  // A state in fast motion: the triceps lengthens faster than the threshold.
  StepperState x = st.state();
  x.theta = 1.4;
  x.omega = -4.0;
  st.set_state(x);
  CHECK(st.history_size() == 0);
  const ArmModel<double>& m = st.model();
  const double v_tri = triceps_path(m.arm, x.theta).dl * x.omega;
  const double v_bi = biceps_path(m.arm, x.theta).dl * x.omega;
  INFO("lengthening velocities at the set state: biceps " << v_bi << ", triceps " << v_tri << " m/s");
  REQUIRE(std::max(v_bi, v_tri) > threshold);
  // For one delay after set_state the reflex reads that constant state: the same motion as
  // the model without the reflex driven by the constant reflex forces g_r max(0, v - threshold).
  const double F_bi = g_r * std::max(0.0, v_bi - threshold), F_tri = g_r * std::max(0.0, v_tri - threshold);
  StepperOptions plain = o;
  plain.effects = {};
  Stepper twin(s, p, 0.0, plain);
  twin.set_state(x);
  // A fresh stepper set to the same state: the cleared history is no history.
  Stepper fresh(s, p, 0.0, o);
  fresh.set_state(x);
  double within = 0, after = 0, vs_fresh = 0;
  for (int k = 1; k <= 100; ++k) {
    const StepOutput a = st.step(1e-3, MuscleCommand::forces(0, 0));
    const StepOutput b = twin.step(1e-3, MuscleCommand::forces(F_bi, F_tri));
    const StepOutput c = fresh.step(1e-3, MuscleCommand::forces(0, 0));
    REQUIRE((a.sim.ok() && b.sim.ok() && c.sim.ok()));
    const double d = std::fabs(a.state.theta - b.state.theta);
    if (k <= 50)
      within = std::max(within, d);  // up to the delay (50 ms)
    else
      after = std::max(after, d);
    vs_fresh = std::max(vs_fresh, std::fabs(a.state.theta - c.state.theta));
    if (k == 1)  // the reported tension includes the reflex read from the held state
      CHECK(a.torques.F2 == Approx(b.torques.F2).epsilon(1e-9));
  }
  INFO("within the delay " << within << " rad, after it " << after << " rad, against a fresh stepper " << vs_fresh);
  CHECK(within < 1e-9);
  CHECK(after > 1e-4);  // then the reflex reads the new motion
  CHECK(vs_fresh == 0.0);
}
