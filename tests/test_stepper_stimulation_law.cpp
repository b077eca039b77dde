// A continuous state-feedback law commanding stimulation (Stepper::step(dt, law)): the two
// activations integrated with (theta, theta') in one four-state CVODE system. Checked
// against the held stimulation step (whose activation is the exact exponential), the
// analytic first-order response, a fine zero-order hold of the same feedback law, and for
// the law's exceptions.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "armfit/activation.hpp"
#include "simulate/simulator.hpp"
#include "simulate/stepper.hpp"
#include "table2.hpp"

using namespace armfit;

namespace {

SolverOptions tolerance(double rtol, IntegrationMethod method = IntegrationMethod::adams_fixed_point) {
  SolverOptions o;
  o.rtol = rtol;
  o.atol = rtol * 1e-2;
  o.method = method;
  o.max_steps = 2000000;
  o.max_events = 100000;
  return o;
}

std::unique_ptr<Stepper> make_stepper(SolverOptions solver, double theta0 = 1.6) {
  StepperOptions o;
  o.solver = solver;
  auto st = std::make_unique<Stepper>(armfit_test::subject(1), armfit_test::table3(1), 0.0, o);  // upper arm hanging
  StepperState x;
  x.theta = theta0;
  st->set_state(x);
  return st;
}

// Intensities held for 0.25 s, then lowered: the activations rise with tau_act, then the
// biceps' falls with tau_deact.
struct Schedule {
  MuscleCommand at(int k) const {
    return k < 250 ? MuscleCommand::intensity(0.4, 0.3) : MuscleCommand::intensity(0.15, 0.3);
  }
};

struct Run {
  std::vector<double> theta, a0, a1;
};

// 0.5 s at 1 ms: the held command per step, or a continuous law returning that command.
Run run_schedule(SolverOptions solver, bool as_law) {
  const auto stp = make_stepper(solver);
  Stepper& st = *stp;
  Schedule sch;
  Run r;
  for (int k = 0; k < 500; ++k) {
    const MuscleCommand c = sch.at(k);
    StepOutput o;
    if (as_law) {
      Controller law = [c](double, const StepperState&) { return c; };
      o = st.step(1e-3, law);
    } else {
      o = st.step(1e-3, c);
    }
    REQUIRE(o.sim.ok());
    r.theta.push_back(o.state.theta);
    r.a0.push_back(o.state.activation[0]);
    r.a1.push_back(o.state.activation[1]);
  }
  return r;
}

double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::fabs(a[i] - b[i]));
  return m;
}

}  // namespace

TEST_CASE("stimulation law: a constant law converges to the held stimulation step as rtol shrinks",
          "[stepper][stimulation_law]") {
  // The held step's activation is exact; only its mechanics are integrated (rtol 1e-12).
  const Run ref = run_schedule(tolerance(1e-12), false);
  double prev_theta = 1e300, prev_a = 1e300;
  for (double rtol : {1e-6, 1e-8, 1e-10}) {
    const Run law = run_schedule(tolerance(rtol), true);
    const double d_theta = max_diff(law.theta, ref.theta);
    const double d_a = std::max(max_diff(law.a0, ref.a0), max_diff(law.a1, ref.a1));
    INFO("rtol " << rtol << ": max |dtheta| " << d_theta << " rad, max |da| " << d_a);
    CHECK(d_theta < 1e3 * rtol);
    CHECK(d_a < 1e3 * rtol);
    // Converging: each hundredfold tighter tolerance gains at least a factor 10.
    CHECK(d_theta < 0.1 * prev_theta);
    CHECK(d_a < 0.1 * prev_a);
    prev_theta = d_theta;
    prev_a = d_a;
  }
  CHECK(prev_theta < 1e-7);
  // The Newton methods integrate the four states too (Jacobian by differences, 4x4 LU).
  for (IntegrationMethod m : {IntegrationMethod::adams_newton, IntegrationMethod::bdf_newton}) {
    const Run law = run_schedule(tolerance(1e-8, m), true);
    INFO("method " << static_cast<int>(m));
    CHECK(max_diff(law.theta, ref.theta) < 1e-5);
    CHECK(std::max(max_diff(law.a0, ref.a0), max_diff(law.a1, ref.a1)) < 1e-5);
  }
}

TEST_CASE("stimulation law: the integrated activation is the analytic first-order response",
          "[stepper][stimulation_law]") {
  // u = 0.8 (intensity 0.5: 250 us) from a = 0: a = u (1 - exp(-t / tau_act)); then u = 0.2
  // from a1 > u: a = u + (a1 - u) exp(-(t - t1) / tau_deact). The triceps' u = 0 from a = 0.6:
  // pure decay with tau_deact.
  const auto stp = make_stepper(tolerance(1e-10));
  Stepper& st = *stp;
  StepperState x = st.state();
  x.activation = {0.0, 0.6};
  st.set_state(x);
  const ActivationParams<double> ap = st.muscles()[0].activation;
  const double u1 = 0.8, u2 = (0.2 * 500 - 50) / 250;  // recruitment of 250 us and 100 us
  Controller rise = [](double, const StepperState&) { return MuscleCommand::intensity(0.5, 0.0); };
  Controller fall = [](double, const StepperState&) { return MuscleCommand::intensity(0.2, 0.0); };
  double worst = 0;
  for (int k = 1; k <= 100; ++k) {
    const StepOutput o = st.step(1e-3, rise);
    REQUIRE(o.sim.ok());
    const double t = k * 1e-3;
    worst = std::max(worst, std::fabs(o.state.activation[0] - u1 * (1 - std::exp(-t / ap.tau_act))));
    worst = std::max(worst, std::fabs(o.state.activation[1] - 0.6 * std::exp(-t / ap.tau_deact)));
    CHECK(o.excitation[0] == Approx(u1));
    CHECK(o.command.kind == MuscleCommand::Kind::stimulation);
  }
  const double a1 = st.state().activation[0];
  REQUIRE(a1 > u2);
  for (int k = 1; k <= 100; ++k) {
    const StepOutput o = st.step(1e-3, fall);
    REQUIRE(o.sim.ok());
    worst = std::max(worst, std::fabs(o.state.activation[0] - (u2 + (a1 - u2) * std::exp(-k * 1e-3 / ap.tau_deact))));
    // The reported force is the contractile element's at the integrated activation.
    const ActiveForces<double> f = st.contractile_forces(o.state.activation, o.state.theta, o.state.omega);
    CHECK(o.F_CE[0] == Approx(f.F_CE1).epsilon(1e-12));
  }
  INFO("max |a - analytic| " << worst);
  CHECK(worst < 1e-8);
}

TEST_CASE("stimulation law: PD feedback on stimulation runs, activations stay in [0, 1]",
          "[stepper][stimulation_law]") {
  // Hold the elbow at 1.2 rad from 1.6 rad at rest, upper arm hanging: biceps for theta
  // above the target, triceps below, damping on theta'; the intensities saturate at 0 and
  // 1, so u crosses a back and forth (activation and deactivation time constants switch).
  const double ref = 1.2, kp = 3.0, kd = 0.3;
  auto pd = [=](double, const StepperState& x) {
    const double e = kp * (x.theta - ref) + kd * x.omega;
    return MuscleCommand::intensity(std::clamp(0.05 + e, 0.0, 1.0), std::clamp(0.05 - e, 0.0, 1.0));
  };
  Controller law = pd;
  const auto stp = make_stepper(tolerance(1e-8)), fine_stp = make_stepper(tolerance(1e-8));
  Stepper& st = *stp;
  Stepper& fine = *fine_stp;
  ZeroOrderHold zoh(pd, 1e-5);
  long switches = 0;
  double amin = 1, amax = 0, worst = 0;
  for (int k = 0; k < 2000; ++k) {
    const StepOutput o = st.step(1e-3, law);
    REQUIRE(o.sim.ok());
    for (const SwitchEvent& e : st.events())
      if (e.index >= switch_count) ++switches;
    for (double a : o.state.activation) {
      amin = std::min(amin, a);
      amax = std::max(amax, a);
    }
    const StepOutput f = fine.step(1e-3, zoh);
    REQUIRE(f.sim.ok());
    worst = std::max(worst, std::fabs(o.state.theta - f.state.theta));
  }
  INFO(switches << " activation switches; a in [" << amin << ", " << amax << "]; final theta "
                << st.state().theta << "; max |theta - fine hold| " << worst);
  CHECK(switches > 0);
  CHECK(amin >= 0.0);
  CHECK(amax <= 1.0);
  CHECK(amax > 0.1);  // the law did drive the muscles
  CHECK(std::fabs(st.state().theta - ref) < 0.1);
  // A 10-us hold of the same law approaches the continuous one (first order in the period).
  CHECK(worst < 1e-3);

  // Not locating the switches: da/dt is continuous there, so the same solution to the
  // tolerance (the integrator's order drops near a crossing instead).
  StepperOptions so;
  so.solver = tolerance(1e-8);
  so.locate_activation_switches = false;
  Stepper unlocated(armfit_test::subject(1), armfit_test::table3(1), 0.0, so);
  StepperState x0;
  x0.theta = 1.6;
  unlocated.set_state(x0);
  const auto located = make_stepper(tolerance(1e-8));
  double diff = 0;
  long extra = 0;
  for (int k = 0; k < 2000; ++k) {
    const StepOutput a = located->step(1e-3, law);
    const StepOutput b = unlocated.step(1e-3, law);
    REQUIRE((a.sim.ok() && b.sim.ok()));
    for (const SwitchEvent& e : unlocated.events()) extra += e.index >= switch_count;
    diff = std::max(diff, std::fabs(a.state.theta - b.state.theta));
  }
  INFO("located vs not located: max |dtheta| " << diff);
  CHECK(extra == 0);
  CHECK(diff < 1e-5);
}

TEST_CASE("stimulation law: the integrated activations leave [0, 1] by no more than the tolerance",
          "[stepper][stimulation_law]") {
  // The stepper clamps the activations it reports; the integrated values themselves
  // (Simulator::simulate_augmented, the same four-state system) must stay within the
  // tolerance of [0, 1] for that clamp to be rounding only. A PD law saturating at 0 and 1
  // drives u to both ends, where a approaches the bound exponentially.
  const Subject s = armfit_test::subject(1);
  const PassiveParams<double> p = armfit_test::table3(1);
  const ArmModel<double> m = [&] {
    ArmModel<double> a = make_model(s, p, Experiment::extension_vertical, 0.0);
    a.upper_arm_angle = 0.0;
    return a;
  }();
  const MuscleActiveParams<double> bi = default_active_params(Muscle::biceps, s.arm);
  const MuscleActiveParams<double> tri = default_active_params(Muscle::triceps, s.arm);
  AugmentedFunction f = [&](double, const double* y, AugmentedEval& out) {
    const double e = 20.0 * (y[0] - 1.2) + 2.0 * y[1];
    const double u[2] = {std::clamp(e, 0.0, 1.0), std::clamp(-e, 0.0, 1.0)};
    const ActivationParams<double>* ap[2] = {&bi.activation, &tri.activation};
    for (int i = 0; i < 2; ++i) {
      out.rate[i] = activation_rate(*ap[i], u[i], y[2 + i]);
      out.switching[i] = u[i] - y[2 + i];
    }
    out.fce = {contractile_force_at(bi.contraction, Muscle::biceps, m.arm, y[2], y[0], y[1]),
               contractile_force_at(tri.contraction, Muscle::triceps, m.arm, y[3], y[0], y[1])};
  };
  for (double rtol : {1e-6, 1e-9}) {
    Simulator sim(tolerance(rtol));
    StartState start;
    start.theta = 1.8;
    start.t_release = 0;
    const std::vector<double> grid = uniform_grid(2.0, 1000.0);
    Trajectory out;
    REQUIRE(sim.simulate_augmented(m, start, grid, out, f).ok());
    double lo = 0, hi = 0, amax = 0;
    for (const auto& z : out.z)
      for (double a : z) {
        lo = std::min(lo, a);
        hi = std::max(hi, a - 1.0);
        amax = std::max(amax, a);
      }
    long switches = 0;
    for (const SwitchEvent& e : sim.events()) switches += e.index >= switch_count;
    INFO("rtol " << rtol << ": min a " << lo << ", max a - 1 " << hi << ", max a " << amax << ", " << switches
                 << " activation switches");
    CHECK(amax > 0.9);  // saturated stimulation was reached
    CHECK(switches > 2);
    CHECK(lo > -100 * tolerance(rtol).atol);
    CHECK(hi < 100 * tolerance(rtol).atol + 10 * rtol);
  }
}

TEST_CASE("stimulation law: the law's exceptions are rethrown from step, the state kept",
          "[stepper][stimulation_law]") {
  const auto stp = make_stepper(tolerance(1e-8));
  Stepper& st = *stp;
  st.step(1e-3, MuscleCommand::intensity(0.3, 0.3));
  const StepperState before = st.state();
  // Thrown inside the integration (after the start), from CVODE's right-hand side.
  Controller throws = [t0 = before.t](double t, const StepperState&) {
    if (t > t0 + 4e-4) throw std::runtime_error("law failed");
    return MuscleCommand::intensity(0.3, 0.3);
  };
  CHECK_THROWS_WITH(st.step(1e-3, throws), "law failed");
  CHECK(st.state().t == before.t);
  CHECK(st.state().theta == before.theta);
  CHECK(st.state().activation == before.activation);
  // Changing the kind of command within a step.
  Controller changes = [t0 = before.t](double t, const StepperState&) {
    return t > t0 + 4e-4 ? MuscleCommand::forces(10, 0) : MuscleCommand::intensity(0.3, 0.3);
  };
  CHECK_THROWS_WITH(st.step(1e-3, changes), Catch::Contains("within a step"));
  Controller out_of_range = [](double, const StepperState&) { return MuscleCommand::intensity(1.5, 0); };
  CHECK_THROWS_WITH(st.step(1e-3, out_of_range), Catch::Contains("biceps"));
  // Still usable.
  Controller ok = [](double, const StepperState&) { return MuscleCommand::intensity(0.3, 0.3); };
  CHECK(st.step(1e-3, ok).sim.ok());
  CHECK(st.state().t > before.t);
}
