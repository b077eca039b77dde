// The stepper (src/simulate/stepper.hpp) against the free-fall simulator, energy
// conservation, the exact activation step response, the sampled-data hold, and the
// feedforward inverse model fed forward into the stepper.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "armfit/activation.hpp"
#include "armfit/inverse.hpp"
#include "armfit/model.hpp"
#include "armfit/terms/dual.hpp"
#include "simulate/feedforward.hpp"
#include "simulate/simulator.hpp"
#include "simulate/stepper.hpp"
#include "table2.hpp"
#include "tight_solver.hpp"

using namespace armfit;

namespace {

using armfit_test::tight;

StepperOptions options_for(Experiment e, SolverOptions solver = tight()) {
  StepperOptions o;
  o.experiment = e;
  o.solver = solver;
  return o;
}

}  // namespace

TEST_CASE("stepper: a free fall stepped at 1 ms agrees with Simulator::simulate, events included",
          "[stepper]") {
  // P1, Table 3, each experiment with the journal's start: experiment 2 starts on the
  // extension limit and crosses muscle slack surfaces; all three have events.
  for (int e = 1; e <= 3; ++e) {
    const Experiment ex = *experiment_from_number(e);
    const Subject s = armfit_test::subject(1);
    const PassiveParams<double> p = armfit_test::table3(1);
    const ArmModel<double> m = make_model(s, p, ex, 0.0);
    const double theta0 = nominal_theta0(ex, s.limits.theta_lim1);
    const std::vector<double> grid = uniform_grid(2.0, 1000.0);
    Simulator sim(tight());
    Trajectory ref;
    REQUIRE(sim.simulate(m, theta0, grid, ref).ok());
    const std::size_t ref_events = sim.events().size();

    Stepper st(s, p, posture_angle(ex), options_for(ex));
    StepperState x;
    x.theta = theta0;
    st.set_state(x);
    st.set_release(0.0, theta0);
    double worst = 0;
    std::size_t events = 0;
    for (std::size_t k = 1; k < grid.size(); ++k) {
      const StepOutput o = st.step(1e-3, MuscleCommand::forces(0, 0));
      REQUIRE(o.sim.ok());
      events += st.events().size();
      worst = std::max(worst, std::fabs(o.state.theta - ref.theta[k]));
    }
    INFO("experiment " << e << ": " << ref_events << " events in the free fall, " << events
                       << " stepped; max |dtheta| " << worst << " rad");
    CHECK(ref_events > 0);
    CHECK(events == ref_events);
    CHECK(worst < 1e-6);
  }
}

TEST_CASE("stepper: the passive model without damping conserves energy in a general posture",
          "[stepper]") {
  PassiveParams<double> p{};
  p.k_m1 = 200.0;
  p.k_m2 = 200.0;
  p.k_lim = 5.0;  // dampers zero
  const Subject s = armfit_test::subject(2);
  for (double phi : {0.3, -1.0, 2.5}) {
    Stepper st(s, p, phi, options_for(Experiment::extension_vertical));
    StepperState x;
    x.theta = 1.6;
    x.omega = 6.0;  // enough to reach the limits and switch the muscles
    st.set_state(x);
    const ArmModel<double>& m = st.model();
    const double E0 = energy_terms(m, x.theta, x.omega).total();
    double dmax = 0, kmax = 0;
    long events = 0;
    for (int k = 0; k < 3000; ++k) {
      const StepOutput o = st.step(1e-3, MuscleCommand::forces(0, 0));
      REQUIRE(o.sim.ok());
      events += o.sim.events;
      const auto e = energy_terms(m, o.state.theta, o.state.omega);
      dmax = std::max(dmax, std::fabs(e.total() - E0));
      kmax = std::max(kmax, e.kinetic);
      // The reported torques are the model's at the state (sum = J theta'').
      CHECK(o.torques.total() == Approx(torque_terms_from_state(m, o.state.theta, o.state.omega).total()));
    }
    INFO("phi " << phi << ": " << events << " events, drift " << dmax / kmax);
    CHECK(events > 4);
    CHECK(dmax / kmax < 1e-6);  // the free-fall energy test's bound
  }
}

TEST_CASE("stepper: a general posture at the experiments' angles is the experiments' gravity",
          "[stepper]") {
  const Subject s = armfit_test::subject(1);
  for (int e = 1; e <= 3; ++e) {
    const Experiment ex = *experiment_from_number(e);
    ArmModel<double> m = make_model(s, armfit_test::table3(1), ex, 1.0);
    ArmModel<double> g = m;
    g.upper_arm_angle = posture_angle(ex);
    for (double th : {0.9, 1.5, 2.4})
      CHECK(torque_terms_from_state(g, th, 0.0).gravity ==
            Approx(torque_terms_from_state(m, th, 0.0).gravity).margin(1e-12));
  }
}

TEST_CASE("activation: a held excitation gives the analytic first-order step response", "[stepper]") {
  // Activation does not depend on the mechanics (the arm falls meanwhile).
  const Subject s = armfit_test::subject(1);
  Stepper st(s, armfit_test::table3(1), 0.0, options_for(Experiment::extension_vertical));
  const auto& mu = st.muscles();
  const double q = 0.5;  // 250 us: recruitment (250 - 50) / 250 = 0.8
  const double u = recruitment(mu[0].recruitment, stimulation_pulse_width(mu[0].recruitment, StimulationUnit::intensity, q));
  REQUIRE(u == Approx(0.8));
  double t = 0;
  for (int k = 0; k < 100; ++k) {  // rise: tau_act = 10 ms
    const StepOutput o = st.step(1e-3, MuscleCommand::intensity(q, 0));
    t += 1e-3;
    CHECK(o.state.activation[0] == Approx(u * (1 - std::exp(-t / 0.010))).epsilon(1e-12));
    CHECK(o.state.activation[1] == 0.0);
    CHECK(o.excitation[0] == Approx(u));
  }
  const double a_top = st.state().activation[0];
  for (int k = 1; k <= 100; ++k) {  // fall: tau_deact = 40 ms
    const StepOutput o = st.step(1e-3, MuscleCommand::pulse_width(0, 0));
    CHECK(o.state.activation[0] == Approx(a_top * std::exp(-k * 1e-3 / 0.040)).epsilon(1e-10));
  }
  // The contractile force reported is a F_max f_l f_v at the state.
  const StepOutput o = st.step(1e-3, MuscleCommand::intensity(1, 1));
  const ActiveForces<double> f = st.contractile_forces(o.state.activation, o.state.theta, o.state.omega);
  CHECK(o.F_CE[0] == Approx(f.F_CE1));
  CHECK(o.F_CE[1] == Approx(f.F_CE2));
  CHECK(o.F_CE[0] > 0);
}

TEST_CASE("activation: exact inverse of the held step and of recruitment", "[stepper]") {
  ActivationParams<double> a;
  for (double a0 : {0.0, 0.3, 0.9})
    for (double a1 : {0.05, 0.5, 0.95}) {
      const double u = excitation_for_activation(a, a0, a1, 1e-3);
      CHECK(activation_after(a, u, a0, 1e-3) == Approx(a1).epsilon(1e-12));
    }
  RecruitmentParams<double> r;
  CHECK(recruitment(r, 10.0) == 0.0);
  CHECK(recruitment(r, 50.0) == 0.0);
  CHECK(recruitment(r, 175.0) == Approx(0.5));
  CHECK(recruitment(r, 300.0) == 1.0);
  CHECK(recruitment(r, 480.0) == 1.0);
  for (double u : {0.1, 0.5, 1.0}) CHECK(recruitment(r, pulse_width_for_recruitment(r, u)) == Approx(u));
}

TEST_CASE("contraction: force-length and force-velocity at known points", "[stepper]") {
  ContractionParams<double> c;
  c.F_max = 1000;
  c.l_opt = 0.15;
  CHECK(force_length(c, 1.0) == 1.0);
  CHECK(force_length(c, 1.0 + std::sqrt(0.45)) == Approx(std::exp(-1.0)));
  CHECK(force_length(c, 0.5) == Approx(std::exp(-0.25 / 0.45)));
  CHECK(force_velocity(c, 0.0) == 1.0);
  CHECK(force_velocity(c, -1.0) == 0.0);
  CHECK(force_velocity(c, -2.0) == 0.0);
  // Hill's hyperbola (F + a)(v + b) = const with a / F_max = A_f: at v~ = -0.5, (0.5)/(1 + 2) = 1/6.
  CHECK(force_velocity(c, -0.5) == Approx(1.0 / 6.0));
  CHECK(force_velocity(c, 1e6) == Approx(1.8).epsilon(1e-5));
  // C1 at v~ = 0: one-sided slopes equal (1 + 1 / A_f = 5).
  const double h = 1e-7;
  CHECK((force_velocity(c, h) - 1.0) / h == Approx(5.0).epsilon(1e-5));
  CHECK((1.0 - force_velocity(c, -h)) / h == Approx(5.0).epsilon(1e-5));
  CHECK(contractile_force(c, 0.5, 0.15, 0.0) == Approx(500.0));
}

TEST_CASE("contraction: the templated force's derivatives match central differences", "[stepper]") {
  const Subject s = armfit_test::subject(3);
  for (Muscle mu : {Muscle::biceps, Muscle::triceps}) {
    const ContractionParams<double> c = default_active_params(mu, s.arm).contraction;
    const ContractionParams<Dual<double>> cd{c.F_max, c.l_opt, c.gamma, c.v_max, c.A_f, c.f_len};
    const ArmGeometry<Dual<double>> arm = s.arm.cast<Dual<double>>();
    for (double th : {0.9, 1.6, 2.4})
      for (double om : {-3.0, -0.4, 0.5, 4.0}) {
        const Dual<double> F = contractile_force_at(cd, mu, arm, Dual<double>(0.6), Dual<double>(th, 1, 0),
                                                    Dual<double>(om, 0, 1));
        auto f = [&](double a, double b) { return contractile_force_at(c, mu, s.arm, 0.6, a, b); };
        const double h = 1e-6;
        const double d_th = (f(th + h, om) - f(th - h, om)) / (2 * h);
        const double d_om = (f(th, om + h) - f(th, om - h)) / (2 * h);
        CHECK(F.v == Approx(f(th, om)));
        CHECK(F.d[0] == Approx(d_th).epsilon(1e-6).margin(1e-6));
        CHECK(F.d[1] == Approx(d_om).epsilon(1e-6).margin(1e-6));
      }
  }
}

TEST_CASE("stepper: a zero-order hold holds the law's command over its period", "[stepper]") {
  const Subject s = armfit_test::subject(1);
  Stepper st(s, armfit_test::table3(1), 0.0, options_for(Experiment::extension_vertical, SolverOptions{}));
  std::vector<double> sample_times;
  // The law's output changes with every state: a held value shows as steps of 5 ms.
  ZeroOrderHold zoh(
      [&](double t, const StepperState& x) {
        sample_times.push_back(t);
        return MuscleCommand::forces(100.0 + 50.0 * x.theta, 20.0 * std::fabs(x.omega));
      },
      5e-3);
  std::vector<StepOutput> outs;
  for (int k = 0; k < 50; ++k) outs.push_back(st.step(1e-3, zoh));
  REQUIRE(zoh.samples() == 10);
  REQUIRE(sample_times.size() == 10);
  for (std::size_t i = 0; i < sample_times.size(); ++i) CHECK(sample_times[i] == Approx(5e-3 * static_cast<double>(i)).margin(1e-12));
  for (int k = 0; k < 50; ++k) {
    const int first = (k / 5) * 5;  // the step that started the period
    CHECK(outs[k].command.value[0] == outs[first].command.value[0]);
    CHECK(outs[k].F_CE[0] == outs[k].command.value[0]);
    if (k % 5 == 0 && k > 0) CHECK(outs[k].command.value[0] != outs[k - 1].command.value[0]);
  }
  // One step longer than the period samples inside it.
  Stepper st2(s, armfit_test::table3(1), 0.0, options_for(Experiment::extension_vertical, SolverOptions{}));
  sample_times.clear();
  ZeroOrderHold zoh2([&](double t, const StepperState&) {
    sample_times.push_back(t);
    return MuscleCommand::forces(0, 0);
  }, 4e-3);
  st2.step(0.01, zoh2);
  CHECK(sample_times.size() == 3);  // 0, 4, 8 ms
  CHECK(st2.state().t == 0.01);
}

TEST_CASE("stepper: a continuous force law is evaluated inside the integration", "[stepper]") {
  // A stiff virtual spring F = k (theta - theta_ref) on the triceps against gravity: the
  // continuous law and a fine zero-order hold agree, and its errors come back as exceptions.
  const Subject s = armfit_test::subject(1);
  const PassiveParams<double> p = armfit_test::table3(1);
  auto law_fn = [](double, const StepperState& x) {
    return MuscleCommand::forces(std::max(0.0, 800.0 * (x.theta - 1.2)), std::max(0.0, 800.0 * (1.2 - x.theta)));
  };
  Controller law = law_fn;
  Stepper a(s, p, 0.0, options_for(Experiment::extension_vertical));
  Stepper b(s, p, 0.0, options_for(Experiment::extension_vertical));
  ZeroOrderHold fine(law_fn, 1e-5);
  for (int k = 0; k < 200; ++k) {
    a.step(1e-3, law);
    b.step(1e-3, fine);
  }
  CHECK(a.state().theta == Approx(b.state().theta).margin(2e-4));
  // A law commanding stimulation integrates the activations (test_stepper_stimulation_law.cpp).
  Controller negative = [](double, const StepperState&) { return MuscleCommand::forces(-1, 0); };
  CHECK_THROWS_AS(a.step(1e-3, negative), std::invalid_argument);
  // The stepper is usable after an exception.
  CHECK(a.step(1e-3, MuscleCommand::forces(0, 0)).sim.ok());
}

TEST_CASE("stepper: bad parameters and inputs are refused by name", "[stepper]") {
  const Subject s = armfit_test::subject(1);
  PassiveParams<double> p = armfit_test::table3(1);
  p.k_m1 = 2000;
  CHECK_THROWS_WITH(Stepper(s, p, 0.0), Catch::Contains("k_m1"));
  StepperOptions o;
  std::array<MuscleActiveParams<double>, 2> mus{default_active_params(Muscle::biceps, s.arm),
                                                default_active_params(Muscle::triceps, s.arm)};
  mus[1].activation.tau_deact = 0;
  o.muscles = mus;
  CHECK_THROWS_WITH(Stepper(s, armfit_test::table3(1), 0.0, o), Catch::Contains("triceps") && Catch::Contains("tau_deact"));
  Stepper st(s, armfit_test::table3(1), 0.0);
  CHECK_THROWS_AS(st.step(0.0, MuscleCommand::forces(0, 0)), std::invalid_argument);
  CHECK_THROWS_WITH(st.step(1e-3, MuscleCommand::intensity(1.5, 0)), Catch::Contains("biceps"));
  StepperState bad;
  bad.activation = {0.2, 1.2};
  CHECK_THROWS_AS(st.set_state(bad), std::invalid_argument);
}

TEST_CASE("inverse model: the forces reproduce the acceleration, least activation above the floor",
          "[stepper]") {
  const Subject s = armfit_test::subject(1);
  Stepper st(s, armfit_test::table3(1), 0.4);
  const ArmModel<double>& m = st.model();
  for (double c : {0.0, 0.05})
    for (double th : {1.0, 1.7, 2.3})
      for (double alpha : {-20.0, 0.0, 15.0}) {
        const double om = 0.8;
        const InverseSolution<double> inv = inverse_muscle_forces(m, st.muscles(), th, om, alpha, c);
        REQUIRE_FALSE(inv.saturated);
        const ActiveForces<double> f{inv.F_CE[0], inv.F_CE[1]};
        CHECK(acceleration(m, mode_from_state(m, th, om, f), th, om, f) == Approx(alpha).margin(1e-9));
        // Both at or above the floor, one of them exactly on it.
        CHECK(std::min(inv.activation[0], inv.activation[1]) == Approx(c).margin(1e-12));
      }
}

TEST_CASE("feedforward: the inverse model fed forward reproduces a minimum-jerk movement", "[stepper]") {
  // 60 deg of flexion in 1 s from 120 deg, upper arm hanging (experiment 1's posture), P1 with
  // Table 3; stimulation at 1 kHz through recruitment and activation; no feedback.
  const Subject s = armfit_test::subject(1);
  for (double co : {0.0, 0.05}) {
    Stepper st(s, armfit_test::table3(1), 0.0);
    const double th0 = 120 * M_PI / 180, th1 = 60 * M_PI / 180;
    const DesiredTrajectory desired = minimum_jerk(th0, th1, 1.0, 0.0);
    FeedforwardOptions fo;
    fo.co_contraction = co;
    FeedforwardController ff(st.model(), st.muscles(), desired, fo);
    // Start at the desired state with the activations that hold it.
    StepperState x;
    x.theta = th0;
    x.activation = ff.inverse_at(0.0).activation;
    st.set_state(x);
    ff.reset(x.activation);
    ZeroOrderHold zoh(ff.law(1e-3), 1e-3);
    double sq = 0, worst = 0;
    const int n = 1500;
    for (int k = 1; k <= n; ++k) {
      const StepOutput o = st.step(1e-3, zoh);
      REQUIRE(o.sim.ok());
      const double err = o.state.theta - desired(o.state.t).theta;
      sq += err * err;
      worst = std::max(worst, std::fabs(err));
    }
    const double rms = std::sqrt(sq / n);
    INFO("co-contraction " << co << ": RMS " << rms * 180 / M_PI << " deg, max " << worst * 180 / M_PI << " deg");
    CHECK(ff.saturated_commands() == 0);
    CHECK(rms < 0.02 * M_PI / 180);
    CHECK(worst < 0.05 * M_PI / 180);
  }
}

TEST_CASE("stepper: a diagnosed model's terms act in the stepper as in the free fall", "[stepper]") {
  // Terms reading the time since the release and the rest angle (fading tone, thixotropy)
  // and a state term (quadratic damping); the stretch reflex, which reads the delayed state,
  // is in test_stepper_delayed_state.cpp.
  const Subject s = armfit_test::subject(1);
  const PassiveParams<double> p = armfit_test::table3(1);
  EffectParams<double> fx;
  fx["F_fade1"] = 20;
  fx["k_thix"] = 2;
  fx["b_q"] = 0.02;
  for (int e : {1, 3}) {
    const Experiment ex = *experiment_from_number(e);
    const ArmModel<double> m = make_model(s, p, ex, 1.0, fx);
    const double theta0 = nominal_theta0(ex, s.limits.theta_lim1);
    const std::vector<double> grid = uniform_grid(2.0, 1000.0);
    Simulator sim(tight());
    Trajectory ref, plain;
    REQUIRE(sim.simulate(m, theta0, grid, ref).ok());
    REQUIRE(sim.simulate(make_model(s, p, ex, 1.0), theta0, grid, plain).ok());
    StepperOptions o = options_for(ex);
    o.m_load = 1.0;
    o.effects = fx;
    Stepper st(s, p, posture_angle(ex), o);
    StepperState x;
    x.theta = theta0;
    st.set_state(x);
    st.set_release(0.0, theta0);
    double worst = 0, effect = 0;
    for (std::size_t k = 1; k < grid.size(); ++k) {
      const StepOutput out = st.step(1e-3, MuscleCommand::forces(0, 0));
      REQUIRE(out.sim.ok());
      worst = std::max(worst, std::fabs(out.state.theta - ref.theta[k]));
      effect = std::max(effect, std::fabs(ref.theta[k] - plain.theta[k]));
    }
    INFO("experiment " << e << ": max |dtheta| " << worst << " rad; the terms move theta by " << effect);
    CHECK(effect > 1e-2);
    CHECK(worst < 1e-6);
  }
}
