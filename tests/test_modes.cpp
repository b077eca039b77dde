// Physics tests of the discrete-mode logic and of the muscle-torque sign.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>

#include "armfit/model.hpp"
#include "table2.hpp"

using armfit::LimitZone;
using armfit::Mode;
using armfit::MuscleTorqueSign;

namespace {

armfit::PassiveParams<double> random_params(std::mt19937& rng) {
  std::uniform_real_distribution<double> spring(0.0, 400.0), damper(0.0, 3.0), klim(0.0, 20.0);
  return {damper(rng), spring(rng), damper(rng), spring(rng), damper(rng), klim(rng), damper(rng)};
}

void check_terms_equal(const armfit::TorqueTerms<double>& a, const armfit::TorqueTerms<double>& b) {
  const double tol = 1e-12;
  CHECK(a.gravity == Approx(b.gravity).margin(tol));
  CHECK(a.joint_damping == Approx(b.joint_damping).margin(tol));
  CHECK(a.biceps == Approx(b.biceps).margin(tol));
  CHECK(a.triceps == Approx(b.triceps).margin(tol));
  CHECK(a.lim1 == Approx(b.lim1).margin(tol));
  CHECK(a.lim2 == Approx(b.lim2).margin(tol));
  CHECK(a.F1 == Approx(b.F1).margin(tol));
  CHECK(a.F2 == Approx(b.F2).margin(tol));
}

}  // namespace

TEST_CASE("modes: torque_terms in mode_from_state's mode equals the paper's literal sign tests") {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> th(0.2, 3.1), om(-12.0, 12.0), u(0.0, 1.0);
  int tested = 0;
  std::array<int, 3> zones{};
  std::array<int, 2> slack{};
  int damped = 0;
  for (int n = 0; n < 20000 && tested < 4000; ++n) {
    const int p = 1 + static_cast<int>(u(rng) * 4) % 4;
    const int e = 1 + static_cast<int>(u(rng) * 3) % 3;
    const double load = std::floor(u(rng) * 3);
    const auto sign = u(rng) < 0.5 ? MuscleTorqueSign::consistent : MuscleTorqueSign::as_printed;
    const auto m = armfit_test::model(p, random_params(rng), e, load, sign);
    const double theta = th(rng), omega = om(rng);
    armfit::ActiveForces<double> fce{};
    if (u(rng) < 0.5) fce = {30.0 * u(rng), 30.0 * u(rng)};
    // Stay away from every switching surface.
    std::array<double, armfit::switch_count> g{};
    Mode probe;
    probe.zone = LimitZone::extension;  // so that g[switch_limit_rate] = omega
    armfit::switching_functions(m, probe, theta, omega, fce, g.data());
    bool near = false;
    for (double v : g) near = near || std::fabs(v) < 1e-3;
    if (near) continue;
    ++tested;
    const Mode mode = armfit::mode_from_state(m, theta, omega, fce);
    zones[static_cast<std::size_t>(mode.zone)]++;
    slack[0] += !mode.taut[0];
    slack[1] += !mode.taut[1];
    damped += mode.limit_damping;
    INFO("P" << p << " exp " << e << " load " << load << " theta " << theta << " omega " << omega);
    check_terms_equal(armfit::torque_terms(m, mode, theta, omega, fce),
                      armfit::torque_terms_from_state(m, theta, omega, fce));
    CHECK(armfit::acceleration(m, mode, theta, omega, fce) ==
          Approx(armfit::torque_terms_from_state(m, theta, omega, fce).total() / m.J).margin(1e-12));
  }
  REQUIRE(tested >= 4000);
  // The sample really covers every mode component.
  CHECK(zones[0] > 100);
  CHECK(zones[1] > 100);
  CHECK(zones[2] > 100);
  CHECK(slack[0] > 100);
  CHECK(slack[1] > 100);
  CHECK(damped > 100);
}

TEST_CASE("modes: a start exactly on a limit surface enters the mode the motion goes into") {
  const auto lim = armfit_test::journal_limits();
  auto params = armfit_test::table3(1);
  params.k_lim = 5.0;

  SECTION("experiment 2 at theta_lim1 at rest: gravity flexes, so no limit zone") {
    const auto m = armfit_test::model(1, params, 2, 0.0);
    const Mode mode = armfit::mode_from_state(m, lim.theta_lim1, 0.0);
    CHECK(mode.zone == LimitZone::none);
    CHECK_FALSE(mode.limit_damping);
    CHECK(armfit::acceleration(m, mode, lim.theta_lim1, 0.0) < 0.0);
  }
  SECTION("experiment 1 at theta_lim1 at rest: theta'' > 0, so the extension zone, damper on") {
    for (double load : {0.0, 1.0, 2.0}) {
      const auto m = armfit_test::model(1, params, 1, load);
      const Mode mode = armfit::mode_from_state(m, lim.theta_lim1, 0.0);
      const double acc = armfit::acceleration(m, mode, lim.theta_lim1, 0.0);
      INFO("load " << load << " acc " << acc);
      CHECK(acc > 0.0);
      CHECK(mode.zone == LimitZone::extension);
      CHECK(mode.limit_damping);  // theta' becomes positive: moving further into the zone
    }
  }
  SECTION("experiment 1 at theta_lim2 at rest: gravity extends, so out of the flexion zone") {
    const auto m = armfit_test::model(1, params, 1, 0.0);
    const Mode mode = armfit::mode_from_state(m, lim.theta_lim2, 0.0);
    CHECK(mode.zone == LimitZone::none);
  }
  SECTION("experiment 3 start (45 deg, inside the flexion zone) at rest: zone flexion, damper off") {
    const auto m = armfit_test::model(1, params, 3, 0.0);
    const double th0 = armfit::nominal_theta0(armfit::Experiment::extension_leaned, lim.theta_lim1);
    REQUIRE(th0 < lim.theta_lim2);
    const Mode mode = armfit::mode_from_state(m, th0, 0.0);
    CHECK(mode.zone == LimitZone::flexion);
    CHECK_FALSE(mode.limit_damping);  // theta' becomes positive: leaving the zone
    CHECK(armfit::acceleration(m, mode, th0, 0.0) > 0.0);
  }
  SECTION("a reported crossing direction overrides the tie") {
    const auto m = armfit_test::model(1, params, 2, 0.0);
    std::array<int, armfit::switch_count> crossing{};
    crossing[armfit::switch_lim1] = +1;
    const Mode mode = armfit::mode_from_state(m, lim.theta_lim1, 0.0, {}, crossing.data());
    CHECK(mode.zone == LimitZone::extension);
  }
}

TEST_CASE("modes: a muscle exactly at its natural length goes taut only if it is being stretched") {
  auto params = armfit_test::table3(1);
  params.b_m1 = 0.0;  // then the tie is decided by the sign of dl1/dtheta * theta''
  for (int e : {1, 2}) {
    // Experiment 1 at 90 deg: gravity extends, the biceps lengthens -> taut.
    // Experiment 2 at 2.0 rad: gravity flexes, the biceps shortens -> slack.
    const double theta = e == 1 ? M_PI / 2 : 2.0;
    auto m = armfit_test::model(1, params, e, 0.0);
    m.arm.x10 = armfit::bulk_length(armfit::Muscle::biceps, m.arm, armfit::biceps_path(m.arm, theta).l);
    std::array<double, armfit::switch_count> g{};
    armfit::switching_functions(m, Mode{}, theta, 0.0, {}, g.data());
    REQUIRE(g[armfit::switch_biceps] == 0.0);
    const Mode mode = armfit::mode_from_state(m, theta, 0.0);
    const double acc = armfit::acceleration(m, mode, theta, 0.0);
    INFO("experiment " << e << " acc " << acc);
    CHECK(mode.taut[0] == (e == 1));
    CHECK((acc > 0) == (e == 1));
  }
}

TEST_CASE("modes: the consistent muscle torque opposes stretch and as_printed flips it") {
  auto params = armfit_test::table3(1);
  params.b_m1 = params.b_m2 = 0.0;
  const auto mc = armfit_test::model(1, params, 2, 0.0, MuscleTorqueSign::consistent);
  const auto mp = armfit_test::model(1, params, 2, 0.0, MuscleTorqueSign::as_printed);
  Mode taut;
  taut.taut = {true, true};

  // Biceps stretched at 2.5 rad (x1 > x10): it must pull toward flexion (negative torque).
  const double th_b = 2.5;
  const double x1 = armfit::bulk_length(armfit::Muscle::biceps, mc.arm, armfit::biceps_path(mc.arm, th_b).l);
  REQUIRE(x1 > mc.arm.x10);
  const auto tc = armfit::torque_terms(mc, taut, th_b, 0.0);
  const auto tp = armfit::torque_terms(mp, taut, th_b, 0.0);
  CHECK(tc.F1 > 0);
  CHECK(tc.biceps < 0);
  CHECK(tp.biceps > 0);
  CHECK(tp.biceps == Approx(-tc.biceps));

  // Triceps stretched at 1.0 rad (x2 > x20): it must pull toward extension (positive torque).
  const double th_t = 1.0;
  const double x2 = armfit::bulk_length(armfit::Muscle::triceps, mc.arm, armfit::triceps_path(mc.arm, th_t).l);
  REQUIRE(x2 > mc.arm.x20);
  const auto uc = armfit::torque_terms(mc, taut, th_t, 0.0);
  const auto up = armfit::torque_terms(mp, taut, th_t, 0.0);
  CHECK(uc.F2 > 0);
  CHECK(uc.triceps > 0);
  CHECK(up.triceps < 0);
  CHECK(up.triceps == Approx(-uc.triceps));

  // Virtual work, independently: a spring muscle's torque is -dV/dtheta of its elastic energy.
  for (double th : {1.0, 1.4, 1.8, 2.1}) {
    const double d = 1e-6;
    const auto Vb = [&](double x) { return armfit::energy_terms(mc, x, 0.0).biceps; };
    const auto Vt = [&](double x) { return armfit::energy_terms(mc, x, 0.0).triceps; };
    const auto t = armfit::torque_terms(mc, armfit::mode_from_state(mc, th, 0.0), th, 0.0);
    INFO("theta " << th);
    CHECK(t.biceps == Approx(-(Vb(th + d) - Vb(th - d)) / (2 * d)).epsilon(1e-7).margin(1e-9));
    CHECK(t.triceps == Approx(-(Vt(th + d) - Vt(th - d)) / (2 * d)).epsilon(1e-7).margin(1e-9));
    const auto tq = armfit::torque_terms(mp, armfit::mode_from_state(mp, th, 0.0), th, 0.0);
    CHECK(tq.biceps == Approx((Vb(th + d) - Vb(th - d)) / (2 * d)).epsilon(1e-7).margin(1e-9));
  }
}

TEST_CASE("modes: the journal-model fast path (TermSet::none) gives the catalogue path's values bit for bit") {
  // The simulator evaluates a model whose candidate terms are all off with TermSet::none; the
  // values must be the same doubles as the general path's, in every mode, experiment, sign
  // and posture, so that the choice never changes a result.
  std::mt19937 rng(2718);
  std::uniform_real_distribution<double> th(0.05, 3.1), om(-15.0, 15.0), u(0.0, 1.0);
  using armfit::TermSet;
  int cases = 0;
  for (int n = 0; n < 3000; ++n) {
    const int p = 1 + static_cast<int>(u(rng) * 4) % 4;
    const int e = 1 + static_cast<int>(u(rng) * 3) % 3;
    const auto sign = u(rng) < 0.5 ? MuscleTorqueSign::consistent : MuscleTorqueSign::as_printed;
    auto m = armfit_test::model(p, random_params(rng), e, std::floor(u(rng) * 3), sign);
    if (u(rng) < 0.2) m.upper_arm_angle = 2.0 * u(rng) - 0.5;
    REQUIRE_FALSE(m.effects.any());
    Mode mode;
    mode.zone = static_cast<LimitZone>(static_cast<int>(u(rng) * 3) % 3);
    mode.limit_damping = u(rng) < 0.5;
    mode.taut = {u(rng) < 0.7, u(rng) < 0.7};
    armfit::ActiveForces<double> fce{};
    if (u(rng) < 0.3) fce = {20.0 * u(rng), 20.0 * u(rng)};
    const double theta = th(rng), omega = om(rng);
    const auto a = armfit::torque_terms(m, mode, theta, omega, fce);
    const auto b = armfit::torque_terms<TermSet::none>(m, mode, theta, omega, fce);
    INFO("P" << p << " exp " << e << " theta " << theta << " omega " << omega);
    CHECK(a.gravity == b.gravity);
    CHECK(a.F1 == b.F1);
    CHECK(a.F2 == b.F2);
    CHECK(a.biceps == b.biceps);
    CHECK(a.triceps == b.triceps);
    CHECK(a.total() == b.total());
    CHECK(armfit::acceleration(m, mode, theta, omega, fce) ==
          armfit::acceleration<TermSet::none>(m, mode, theta, omega, fce));
    std::array<double, armfit::switch_count> ga{}, gb{};
    armfit::switching_functions(m, mode, theta, omega, fce, ga.data());
    armfit::switching_functions<TermSet::none>(m, mode, theta, omega, fce, gb.data());
    CHECK(ga == gb);
    // The gravity factor the fast path reuses from the biceps path's cos and sin is eq. 2's,
    // 10's or 11's own, computed independently here.
    if (!m.upper_arm_angle) {
      const double G = e == 1 ? std::sin(theta) : e == 2 ? std::cos(theta) : std::sin(theta + M_PI / 4);
      CHECK(b.gravity == armfit::gravity_moment(m) * m.g * G);
    }
    ++cases;
  }
  CHECK(cases == 3000);
}
