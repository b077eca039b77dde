// Physics tests of the candidate terms (armfit/terms/) in simulation: the Simulator with
// each term on against the independent RK4 reference (which fills the effect inputs its own
// way), the analytic Jacobian against central differences, and one analytic or independent
// statement per term: the inertia error scales the period by sqrt(1 + c_J_forearm J_forearm / J), friction
// dissipates exactly the energy its power integrates to, Coulomb friction decays a small
// oscillation linearly by 4 tau_c / K per cycle, the thixotropic spring acts about the rest
// angle and fades with tau_thix, and the stretch reflex force at t is g_r max(0, v(t - delay)
// - threshold) of the simulated trajectory itself. angle_offset is applied to the
// measurement (by the fit and the generator), not to the dynamics: nothing to test here.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "armfit/model.hpp"
#include "reference_rk4.hpp"
#include "simulate/simulator.hpp"
#include "table2.hpp"
#include "tight_solver.hpp"

using armfit::EffectParams;
using armfit::LimitZone;
using armfit::Mode;

namespace {

// The terms' fixed shape parameters (their defaults in armfit/terms/).
const double reflex_delay = EffectParams<double>{}["reflex_delay"];
const double reflex_threshold = EffectParams<double>{}["reflex_threshold"];
const double coulomb_smoothing = EffectParams<double>{}["omega_c"];
const double thixotropy_fade = EffectParams<double>{}["tau_thix"];

/// The P1 synthetic truth (data/synthetic/P1.truth.yaml): limits that stop the arm.
armfit::PassiveParams<double> p1_truth() { return {0.08, 380, 3.6, 40, 4.0, 50, 2.8}; }

using armfit_test::tight;

std::vector<double> grid(double duration, double rate_hz, double t0 = 0.0) {
  std::vector<double> t;
  const long n = std::lround(duration * rate_hz);
  for (long k = 0; k <= n; ++k) t.push_back(t0 + static_cast<double>(k) / rate_hz);
  return t;
}

/// One catalogue term switched on at a moderate magnitude (every parameter of the term).
EffectParams<double> one_effect(const std::string& name) {
  EffectParams<double> e;
  if (name == "joint_coulomb_friction") e["tau_c"] = 0.05;
  if (name == "joint_limit_stiffening") e["k_lim_exp1"] = e["k_lim_exp2"] = 100;
  if (name == "muscle_passive_nonlinear") e["k_e1"] = e["k_e2"] = 500;
  if (name == "residual_muscle_tone") e["F_tone1"] = e["F_tone2"] = 5;
  if (name == "inertia_error") e["c_J_forearm"] = 0.2;
  if (name == "gravity_moment_error") e["dmd"] = 0.02;
  if (name == "orientation_offset") e["phi"] = 0.1;
  if (name == "stretch_reflex") e["g_r"] = 200;
  if (name == "quadratic_damping") e["b_q"] = 0.05;
  if (name == "angle_offset") e["delta"] = 0.05;
  if (name == "thixotropy") e["k_thix"] = 5;
  if (name == "fading_muscle_tone") e["F_fade1"] = e["F_fade2"] = 20;
  if (name == "joint_centre_error") {
    e["c_u"] = 0.04;
    e["c_w"] = -0.03;
  }
  if (name == "orientation_per_experiment") {
    e["phi_exp1"] = 0.1;
    e["phi_exp2"] = -0.06;
    e["phi_exp3"] = 0.08;
  }
  return e;
}

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::fabs(a[k] - b[k]));
  return d;
}

/// Net torque at rest decided from the state (for equilibria).
double rest_torque(const armfit::ArmModel<double>& m, double theta) {
  return armfit::torque_terms_from_state(m, theta, 0.0).total();
}

double equilibrium(const armfit::ArmModel<double>& m, double lo, double hi) {
  double flo = rest_torque(m, lo);
  REQUIRE(flo * rest_torque(m, hi) < 0);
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

/// The oscillation test's setup: experiment 2, P1, both muscle springs 200 N/m, no damping;
/// the equilibrium lies near 90 deg with both muscles taut, well inside the limits.
armfit::ArmModel<double> oscillator(const EffectParams<double>& e = {}, double load_kg = 0.0) {
  armfit::PassiveParams<double> p = armfit_test::table3(1);
  p.k_m1 = p.k_m2 = 200.0;
  p.b_arm = p.b_m1 = p.b_m2 = p.b_lim = 0.0;
  auto m = armfit_test::model(1, p, 2, load_kg);
  m.effects = e;
  return m;
}

/// Times of upward zero crossings of theta - theta_star (linear interpolation).
std::vector<double> upward_crossings(const armfit::Trajectory& tr, double theta_star) {
  std::vector<double> c;
  for (std::size_t k = 0; k + 1 < tr.t.size(); ++k) {
    const double a = tr.theta[k] - theta_star, b = tr.theta[k + 1] - theta_star;
    if (a < 0 && b >= 0) c.push_back(tr.t[k] + a / (a - b) * (tr.t[k + 1] - tr.t[k]));
  }
  return c;
}

/// |theta - theta_star| at each maximum of theta (theta' changes sign + to -), refined by a
/// parabola through the three samples around it.
std::vector<double> peak_amplitudes(const armfit::Trajectory& tr, double theta_star) {
  std::vector<double> a;
  for (std::size_t k = 1; k + 1 < tr.t.size(); ++k) {
    if (tr.theta[k] >= tr.theta[k - 1] && tr.theta[k] > tr.theta[k + 1]) {
      const double y0 = tr.theta[k - 1], y1 = tr.theta[k], y2 = tr.theta[k + 1];
      const double den = y0 - 2 * y1 + y2;
      const double peak = den != 0 ? y1 - (y2 - y0) * (y2 - y0) / (8 * den) : y1;
      a.push_back(peak - theta_star);
    }
  }
  return a;
}

}  // namespace

TEST_CASE("effects: with each term on, the Simulator agrees with the RK4 reference") {
  const auto t = grid(2.0, 200.0);
  armfit::Simulator sim(tight());
  double worst = 0;
  for (const auto& info : armfit::effect_catalogue()) {
    const std::string name(info.name);
    if (info.acts == armfit::Acts::measurement) continue;  // not a dynamics term
    const EffectParams<double> e = one_effect(name);
    REQUIRE(e.any());
    double change = 0;
    for (int ex = 1; ex <= 3; ++ex) {
      for (double load : {0.0, 2.0}) {
        auto m = armfit_test::model(1, p1_truth(), ex, load);
        m.effects = e;
        const double th0 = armfit::nominal_theta0(m.experiment, m.limits.theta_lim1);
        const auto ref = armfit_test::rk4_reference(m, th0, t);
        REQUIRE(ref.ok);
        armfit::Trajectory tr;
        const auto r = sim.simulate(m, th0, t, tr);
        INFO(name << ", experiment " << ex << ", " << load << " kg: " << armfit::to_string(r.status) << " "
                  << r.message);
        REQUIRE(r.ok());
        const double err = max_abs_diff(tr.theta, ref.theta);
        worst = std::max(worst, err);
        CHECK(err < 1e-6);
        // How much the term changes the motion (a limit term acts only where a limit is met).
        auto m0 = m;
        m0.effects = {};
        armfit::Trajectory tr0;
        REQUIRE(sim.simulate(m0, th0, t, tr0).ok());
        change = std::max(change, max_abs_diff(tr.theta, tr0.theta));
      }
    }
    INFO(name);
    CHECK(change > 1e-2);  // far above the agreement: the term is not silently ignored
  }
  std::cout << "effects: worst |theta - RK4 reference| with one term on (rtol 1e-10): " << worst << " rad\n";
}

TEST_CASE("effects: a Simulator reused after effect runs gives bit-identical journal-model results") {
  // The reflex bounds the step (CVodeSetMaxStep) and keeps a history; both must be undone
  // for the next simulation of a model without it.
  const auto t = grid(2.0, 200.0);
  for (int ex = 1; ex <= 3; ++ex) {
    const auto m = armfit_test::model(1, p1_truth(), ex, 1.0);
    auto m_fx = m;
    m_fx.effects["g_r"] = 300;
    m_fx.effects["k_thix"] = 4;
    m_fx.effects["tau_c"] = 0.1;
    const double th0 = armfit::nominal_theta0(m.experiment, m.limits.theta_lim1);
    armfit::Simulator fresh, reused;
    armfit::Trajectory a, b, c;
    const auto ra = fresh.simulate(m, th0, t, a);
    REQUIRE(reused.simulate(m_fx, th0, t, c).ok());
    const auto rb = reused.simulate(m, th0, t, b);
    REQUIRE(ra.ok());
    REQUIRE(rb.ok());
    CHECK(ra.steps == rb.steps);
    CHECK(ra.rhs_evals == rb.rhs_evals);
    CHECK(a.theta == b.theta);
    CHECK(a.omega == b.omega);
    CHECK(max_abs_diff(a.theta, c.theta) > 1e-3);
  }
}

TEST_CASE("effects: acceleration_jacobian matches central differences with each term on") {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> th(0.2, 3.1), om(-8.0, 8.0), u(0.0, 1.0);
  double worst = 0;
  for (const auto& info : armfit::effect_catalogue()) {
    const std::string name(info.name);
    for (int n = 0; n < 600; ++n) {
      const int p = 1 + n % 4;
      const int e = 1 + (n / 4) % 3;
      const auto sign = n % 2 == 0 ? armfit::MuscleTorqueSign::consistent : armfit::MuscleTorqueSign::as_printed;
      auto m = armfit_test::model(p, armfit_test::table3(p), e, std::floor(u(rng) * 3), sign);
      m.effects = one_effect(name);
      // Larger magnitudes than the simulation cases, so that each term dominates somewhere.
      for (std::size_t i = 0; i < info.n_params; ++i) {
        auto a = m.effects.as_array();
        a[info.params[i].index] *= 1 + 4 * u(rng);
        m.effects = EffectParams<double>::from_array(a);
      }
      Mode mode;
      mode.zone = static_cast<LimitZone>(static_cast<int>(u(rng) * 3) % 3);
      mode.limit_damping = u(rng) < 0.5;
      mode.taut = {u(rng) < 0.7, u(rng) < 0.7};
      const double theta = th(rng);
      // Small speeds too: the Coulomb term's tanh turns within |theta'| ~ omega_c.
      const double omega = n % 3 == 0 ? 0.2 * (u(rng) - 0.5) : om(rng);
      armfit::EffectInputs<double> in;
      in.t = u(rng);
      in.theta_rest = th(rng);
      in.v_delayed = {0.6 * (u(rng) - 0.3), 0.6 * (u(rng) - 0.3)};
      const armfit::ActiveForces<double> fce{n % 5 == 0 ? 20 * u(rng) : 0.0, 0.0};
      const auto jac = armfit::acceleration_jacobian(m, mode, theta, omega, fce, in);
      const double h = 1e-6;
      auto acc = [&](double a, double b) { return armfit::acceleration(m, mode, a, b, fce, in); };
      const double fd_th = (acc(theta + h, omega) - acc(theta - h, omega)) / (2 * h);
      const double fd_om = (acc(theta, omega + h) - acc(theta, omega - h)) / (2 * h);
      const double scale = 1.0 + std::fabs(acc(theta, omega));
      INFO(name << ": P" << p << " exp " << e << " theta " << theta << " omega " << omega << " zone "
                << static_cast<int>(mode.zone));
      CHECK(jac.dtheta == Approx(fd_th).epsilon(1e-6).margin(1e-7 * scale));
      CHECK(jac.domega == Approx(fd_om).epsilon(1e-6).margin(1e-7 * scale));
      worst = std::max({worst, std::fabs(jac.dtheta - fd_th) / (std::fabs(fd_th) + scale),
                        std::fabs(jac.domega - fd_om) / (std::fabs(fd_om) + scale)});
    }
  }
  std::cout << "effects: worst Jacobian vs central difference with a term on (relative) " << worst << "\n";
}

TEST_CASE("effects: inertia_error scales the small-oscillation period by sqrt(1 + c_J_forearm J_forearm / J)") {
  const auto m0 = oscillator({}, 1.0);
  const double th_star = equilibrium(m0, 1.1, 2.1);
  const double K = -m0.J * armfit::acceleration_jacobian(m0, armfit::mode_from_state(m0, th_star, 0.0),
                                                         th_star, 0.0).dtheta;
  REQUIRE(K > 0);
  const double T0 = 2 * M_PI * std::sqrt(m0.J / K);
  armfit::Simulator sim(tight());
  // Only the forearm's cylinder (eq. 12 without the load) is scaled; J holds the load's part.
  const double J_forearm = m0.arm.m_arm * m0.arm.r_arm * m0.arm.r_arm / 4 + m0.arm.m_arm * m0.arm.l_arm * m0.arm.l_arm / 3;
  REQUIRE(J_forearm < m0.J);  // a 1-kg hand load, so the two scalings differ
  for (double c_J : {-0.3, 0.0, 0.25, 0.8}) {
    EffectParams<double> e;
    e["c_J_forearm"] = c_J;
    const auto m = oscillator(e, 1.0);
    CHECK(equilibrium(m, 1.1, 2.1) == Approx(th_star).margin(1e-12));  // inertia moves no equilibrium
    const double T_pred = T0 * std::sqrt(1 + c_J * J_forearm / m0.J);
    armfit::Trajectory tr;
    const auto t = grid(10 * T_pred, 2000 / T_pred);
    REQUIRE(sim.simulate(m, th_star + 1e-3, t, tr).ok());
    const auto up = upward_crossings(tr, th_star);
    REQUIRE(up.size() >= 9);
    INFO("c_J " << c_J);
    for (std::size_t i = 1; i < up.size(); ++i) CHECK(up[i] - up[i - 1] == Approx(T_pred).epsilon(1e-4));
  }
}

TEST_CASE("effects: friction dissipates the integral of its power (energy balance)") {
  // Every damper of the journal's model off: d/dt E = tau_friction theta', so E(t) - E(0)
  // must equal the integral of the friction power, through limit contacts and muscle
  // switches (the conservative terms of energy_terms, test_energy.cpp).
  armfit::PassiveParams<double> p{};
  p.k_m1 = p.k_m2 = 200.0;
  p.k_lim = 5.0;
  const double rate = 20000.0;
  const auto t = grid(3.0, rate);
  armfit::Simulator sim(tight());
  struct Case {
    const char* name;
    double tau_c, b_q;
  };
  for (const Case c : {Case{"Coulomb", 0.03, 0.0}, Case{"quadratic", 0.0, 0.02}, Case{"both", 0.02, 0.01}}) {
    for (int ex = 1; ex <= 3; ++ex) {
      auto m = armfit_test::model(1, p, ex, 0.0);
      m.effects["tau_c"] = c.tau_c;
      m.effects["b_q"] = c.b_q;
      const double th0 = armfit::nominal_theta0(m.experiment, m.limits.theta_lim1);
      armfit::Trajectory tr;
      const auto r = sim.simulate(m, th0, t, tr);
      INFO(c.name << ", experiment " << ex << ": " << armfit::to_string(r.status));
      REQUIRE(r.ok());
      auto power = [&](std::size_t k) {
        const double w = tr.omega[k];
        const double tau = -c.tau_c * std::tanh(w / coulomb_smoothing) - c.b_q * w * std::fabs(w);
        return tau * w;
      };
      const double E0 = armfit::energy_terms(m, tr.theta[0], tr.omega[0]).total();
      double W = 0, worst = 0, kmax = 0;
      for (std::size_t k = 1; k < t.size(); ++k) {
        W += 0.5 * (power(k - 1) + power(k)) / rate;  // trapezoid, error ~ 1e-9 of W here
        const auto e = armfit::energy_terms(m, tr.theta[k], tr.omega[k]);
        worst = std::max(worst, std::fabs(e.total() - E0 - W));
        kmax = std::max(kmax, e.kinetic);
      }
      INFO("dissipated " << -W << " J, max kinetic " << kmax << " J, worst imbalance " << worst << " J");
      CHECK(-W > 0.05 * kmax);  // the friction did dissipate a sizeable share
      CHECK(worst < 1e-6 * kmax);
      std::cout << "effects: energy balance, " << c.name << ", exp " << ex << ": dissipated " << -W
                << " J of max KE " << kmax << " J, worst |E - E0 - W| " << worst << " J\n";
    }
  }
}

TEST_CASE("effects: Coulomb friction decays a small oscillation linearly, viscous damping exponentially") {
  const auto m0 = oscillator();
  const double th_star = equilibrium(m0, 1.1, 2.1);
  const double K = -m0.J * armfit::acceleration_jacobian(m0, armfit::mode_from_state(m0, th_star, 0.0),
                                                         th_star, 0.0).dtheta;
  const double T = 2 * M_PI * std::sqrt(m0.J / K);
  const double A0 = 0.04;               // rad: small, both muscles stay taut
  const double drop = 0.08 * A0;        // amplitude lost per cycle
  armfit::Simulator sim(tight());
  const auto t = grid(8 * T, 4000 / T);

  // Coulomb: 4 tau_c / K per cycle.
  EffectParams<double> e;
  e["tau_c"] = drop * K / 4;
  armfit::Trajectory tr;
  REQUIRE(sim.simulate(oscillator(e), th_star + A0, t, tr).ok());
  const auto a = peak_amplitudes(tr, th_star);
  REQUIRE(a.size() >= 6);
  std::vector<double> decrements, ratios;
  for (std::size_t i = 1; i < a.size(); ++i) {
    if (a[i] < 3 * e["tau_c"] / K) break;  // near sticking the smoothed friction creeps
    decrements.push_back(a[i - 1] - a[i]);
    ratios.push_back(a[i] / a[i - 1]);
  }
  REQUIRE(decrements.size() >= 5);
  for (std::size_t i = 0; i < decrements.size(); ++i) {
    INFO("cycle " << i + 1 << ": amplitude " << a[i] << " -> " << a[i + 1]);
    CHECK(decrements[i] == Approx(drop).epsilon(0.05));
  }
  // Linear, not exponential: the ratio of successive amplitudes falls cycle by cycle.
  CHECK(ratios.back() < ratios.front() - 0.02);

  // Viscous damping with the same first-cycle loss: a constant ratio, shrinking decrements.
  auto mv = oscillator();
  const double sigma = -std::log(1 - drop / A0) / T;  // decay rate per second
  mv.params.b_arm = 2 * m0.J * sigma;
  armfit::Trajectory tv;
  REQUIRE(sim.simulate(mv, th_star + A0, t, tv).ok());
  const auto av = peak_amplitudes(tv, th_star);
  REQUIRE(av.size() >= 6);
  for (std::size_t i = 1; i < 6; ++i) CHECK(av[i] / av[i - 1] == Approx(av[1] / av[0]).epsilon(2e-3));
  CHECK(av[4] - av[5] < 0.8 * (av[0] - av[1]));
  std::cout << "effects: Coulomb oscillation: per-cycle decrements " << decrements.front() << " ... "
            << decrements.back() << " rad (4 tau_c/K = " << drop << "); viscous ratios " << av[1] / av[0]
            << " ... " << av[5] / av[4] << "\n";
}

TEST_CASE("effects: thixotropy is a spring about the rest angle that fades with tau_thix") {
  auto m = armfit_test::model(1, p1_truth(), 2, 0.0);
  m.effects["k_thix"] = 8.0;
  const Mode mode = armfit::mode_from_state(m, 2.0, 0.0);
  armfit::EffectInputs<double> in;
  in.theta_rest = 2.3;
  for (double t : {0.0, 0.1, thixotropy_fade, 1.0}) {
    in.t = t;
    const auto tt = armfit::torque_terms(m, mode, 2.0, 0.5, {}, in);
    CHECK(tt.joint_terms == Approx(-8.0 * (2.0 - 2.3) * std::exp(-t / thixotropy_fade)).epsilon(1e-14));
  }
  in.t = thixotropy_fade;
  CHECK(armfit::torque_terms(m, mode, 2.0, 0.5, {}, in).joint_terms == Approx(8.0 * 0.3 / M_E).epsilon(1e-14));

  // The simulator's rest angle is theta0: started at an equilibrium, the arm stays there
  // (were the spring about another angle, it would pull the arm away).
  auto mo = oscillator();
  const double th_star = equilibrium(mo, 1.1, 2.1);
  mo.effects["k_thix"] = 20.0;
  armfit::Simulator sim(tight());
  armfit::Trajectory tr;
  REQUIRE(sim.simulate(mo, th_star, grid(1.0, 200.0), tr).ok());
  for (double th : tr.theta) CHECK(std::fabs(th - th_star) < 1e-9);

  // The time is measured from the start of the simulation (the release): a grid starting at
  // 5 s gives the same motion as one starting at 0.
  const double th0 = armfit::nominal_theta0(m.experiment, m.limits.theta_lim1);
  armfit::Trajectory a, b;
  REQUIRE(sim.simulate(m, th0, grid(1.0, 200.0), a).ok());
  REQUIRE(sim.simulate(m, th0, grid(1.0, 200.0, 5.0), b).ok());
  CHECK(max_abs_diff(a.theta, b.theta) < 1e-7);
  // And it fades: long after the release the motion is the journal model's own, shifted.
  auto m_none = m;
  m_none.effects = {};
  armfit::Trajectory c;
  REQUIRE(sim.simulate(m_none, th0, grid(1.0, 200.0), c).ok());
  CHECK(max_abs_diff(a.theta, c.theta) > 1e-3);
}

TEST_CASE("effects: the stretch-reflex force at t is g_r max(0, v(t - delay) - threshold) of the trajectory") {
  // Experiment 1 (the forearm falls into extension, stretching the biceps fast). The force
  // the dynamics contain is recovered from the simulated output alone: J_eff theta''
  // (central differences of theta') minus every other torque, divided by the muscle's moment
  // arm; it must equal the reflex law applied to the output's own lengthening velocity one
  // delay earlier (a grid sample: the delay is 250 steps of the 5 kHz grid).
  auto m = armfit_test::model(1, p1_truth(), 1, 0.0);
  m.effects["g_r"] = 150.0;
  const double rate = 5000.0;
  const auto t = grid(1.5, rate);
  const long lag = std::lround(reflex_delay * rate);
  REQUIRE(std::fabs(static_cast<double>(lag) / rate - reflex_delay) < 1e-15);
  armfit::Simulator sim(tight());
  armfit::Trajectory tr;
  const double th0 = M_PI / 2;
  REQUIRE(sim.simulate(m, th0, t, tr).ok());
  const auto& events = sim.events();
  auto v = [&](int i, std::size_t k) {
    const auto p = armfit::muscle_path(i == 0 ? armfit::Muscle::biceps : armfit::Muscle::triceps, m.arm, tr.theta[k]);
    return p.dl * tr.omega[k];
  };
  int compared = 0, active = 0;
  double worst = 0, peak = 0;
  for (std::size_t k = 2; k + 2 < t.size(); k += 7) {
    const bool near_event = std::any_of(events.begin(), events.end(),
                                        [&](const auto& ev) { return std::fabs(ev.t - t[k]) < 4 / rate; });
    if (near_event) continue;
    const double theta = tr.theta[k], omega = tr.omega[k];
    armfit::EffectInputs<double> in;
    in.t = t[k];
    in.theta_rest = th0;
    for (int i = 0; i < 2; ++i) in.v_delayed[i] = k >= static_cast<std::size_t>(lag) ? v(i, k - lag) : 0.0;
    const Mode mode = armfit::mode_from_state(m, theta, omega, {}, nullptr, in);
    for (int i = 0; i < 2; ++i) {
      const double expected = m.effects["g_r"] * std::max(0.0, in.v_delayed[i] - reflex_threshold);
      if (expected == 0.0 || !mode.taut[i]) continue;
      // Only one muscle lengthens at a time (dl1 > 0 > dl2): the other's reflex is zero.
      CHECK(in.v_delayed[1 - i] <= reflex_threshold);
      // Fourth-order central difference (the limit damper makes theta''' large).
      const double acc_fd = (-tr.omega[k + 2] + 8 * tr.omega[k + 1] - 8 * tr.omega[k - 1] + tr.omega[k - 2]) * rate / 12;
      armfit::EffectInputs<double> none = in;
      none.v_delayed = {0.0, 0.0};
      const double other = armfit::torque_terms(m, mode, theta, omega, {}, none).total();
      const auto p = armfit::muscle_path(i == 0 ? armfit::Muscle::biceps : armfit::Muscle::triceps, m.arm, theta);
      const double per_newton = armfit::muscle_torque(m.sign, 1.0, p.dl);
      const double recovered = (armfit::effective_inertia(m) * acc_fd - other) / per_newton;
      INFO("t " << t[k] << " muscle " << i << ": recovered " << recovered << " N, law " << expected << " N");
      CHECK(recovered == Approx(expected).margin(0.01 + 1e-4 * expected));
      worst = std::max(worst, std::fabs(recovered - expected));
      peak = std::max(peak, expected);
      ++active;
    }
    ++compared;
  }
  CHECK(active >= 20);   // the reflex did fire, at many sampled times
  CHECK(peak > 5.0);     // with a force that matters (N)
  // Nothing before one delay has passed: the first 50 ms are the journal model's.
  auto m0 = m;
  m0.effects = {};
  armfit::Trajectory tr0;
  REQUIRE(sim.simulate(m0, th0, t, tr0).ok());
  for (std::size_t k = 0; k <= static_cast<std::size_t>(lag); ++k) CHECK(std::fabs(tr.theta[k] - tr0.theta[k]) < 1e-8);
  CHECK(max_abs_diff(tr.theta, tr0.theta) > 1e-2);
  std::cout << "effects: stretch reflex: " << active << " samples with the reflex on, peak " << peak
            << " N, worst |recovered - law| " << worst << " N\n";
}
