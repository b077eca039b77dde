// Tests of the term registry (armfit/terms/): every term's declaration is consistent, its
// partial derivatives (declared, or by the model's dual numbers) agree with Eigen's
// AutoDiffScalar through its own templated value(), the whole model's Jacobian agrees with
// AutoDiffScalar through the templated model with each term on, and the declared shape and
// per-experiment parameters act (a changed reflex delay moves the simulation, as the
// independent RK4 reference with the same delay says).
#include <catch2/catch.hpp>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <random>
#include <set>
#include <string>

#include "armfit/model.hpp"
#include "reference_rk4.hpp"
#include "simulate/simulator.hpp"
#include "table2.hpp"

using armfit::EffectParams;

namespace {

using AD = Eigen::AutoDiffScalar<Eigen::Vector2d>;

/// Every fitted amplitude of a term at a random value inside its physiological range (either
/// sign if two-sided); the other terms off.
EffectParams<double> term_on_randomly(const armfit::EffectInfo& info, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  EffectParams<double> e;
  for (const auto& p : info.params) {
    double v = p.phys_low * std::pow(p.phys_high / p.phys_low, u(rng));
    if (p.two_sided && u(rng) < 0.5) v = -v;
    e.v[p.index] = v;
  }
  return e;
}

/// Random arguments of a term's place; the block is the term's slice of e.
template <typename T>
armfit::TermArgs<T> random_args(std::mt19937& rng, const T* block, const armfit::EffectInputs<T>* in) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  armfit::TermArgs<T> a;
  a.p = block;
  a.experiment = static_cast<armfit::Experiment>(1 + static_cast<int>(u(rng) * 3) % 3);
  a.in = in;
  a.side = u(rng) < 0.5 ? 0 : 1;
  a.theta = T(0.2 + 2.9 * u(rng));
  a.omega = T(u(rng) < 0.3 ? 0.2 * (u(rng) - 0.5) : 16 * (u(rng) - 0.5));
  a.x0 = T(0.12 + 0.05 * u(rng));
  a.stretch = T(0.04 * (u(rng) - 0.3));
  a.velocity = T(0.6 * (u(rng) - 0.4));
  a.depth = T(0.6 * (u(rng) - 0.5));
  return a;
}

}  // namespace

TEST_CASE("terms: every registered term declares its parameters consistently", "[terms]") {
  const auto& cat = armfit::effect_catalogue();
  REQUIRE(cat.size() == armfit::effect_count);
  std::set<std::string> term_names, param_names;
  std::size_t slots = 0;
  const EffectParams<double> defaults;
  CHECK_FALSE(defaults.any());
  for (std::size_t i = 0; i < cat.size(); ++i) {
    const armfit::EffectInfo& info = cat[i];
    INFO(info.name);
    CHECK(term_names.insert(std::string(info.name)).second);
    CHECK(armfit::find_effect(info.name) == i);
    CHECK(info.offset == slots);
    CHECK(info.n_params == info.params.size());
    CHECK(info.n_params >= 1);  // something to fit
    CHECK(!info.physics.empty());
    CHECK(!info.equation.empty());
    CHECK(!info.signature.empty());
    std::size_t width = 0;
    for (const armfit::EffectParameterInfo& p : info.all) {
      INFO(p.name);
      CHECK(param_names.insert(std::string(p.name)).second);  // names unique over the catalogue
      CHECK(p.index == info.offset + width);
      width += p.per_experiment ? armfit::experiment_slots : 1;
      CHECK(p.lower < p.upper);
      CHECK(p.scale > 0);
      CHECK(p.lower <= p.value);
      CHECK(p.value <= p.upper);
      CHECK(defaults.v[p.index] == p.value);
      CHECK(defaults[p.name] == p.value);
      if (p.kind == armfit::ParamKind::amplitude) CHECK(p.value == 0);  // off by default
      if (p.kind == armfit::ParamKind::shape) CHECK_FALSE(p.fitted);  // today's shapes are fixed
      // The physiological range lies inside the bounds (for |value| if two-sided).
      CHECK(0 <= p.phys_low);
      if (p.kind == armfit::ParamKind::amplitude) CHECK(0 < p.phys_low);  // drawn log-uniformly
      CHECK(p.phys_low < p.phys_high);
      CHECK(p.phys_high <= p.upper);
      if (p.two_sided) CHECK(-p.phys_high >= p.lower);
      if (info.acts == armfit::Acts::muscle_activation || info.acts == armfit::Acts::muscle_passive ||
          info.acts == armfit::Acts::limit_torque)
        CHECK(p.side >= -1);
    }
    CHECK(info.width == width);
    slots += width;
    // Turning the term on is what any() and effect_active see.
    EffectParams<double> e;
    e.v[info.params[0].index] = info.params[0].phys_high;
    CHECK(e.any());
    CHECK(armfit::effect_active(e, i));
    for (std::size_t j = 0; j < cat.size(); ++j)
      if (j != i) CHECK_FALSE(armfit::effect_active(e, j));
  }
  CHECK(slots == EffectParams<>::size);
  CHECK_THROWS_AS(defaults["no_such_parameter"], std::out_of_range);
}

TEST_CASE("terms: partials (declared and dual-number) agree with AutoDiffScalar through value()", "[terms]") {
  std::mt19937 rng(2026);
  double worst = 0;
  armfit::for_each_term([&](auto slot) {
    using Term = typename decltype(slot)::type;
    const armfit::EffectInfo& info = armfit::effect_catalogue()[slot.index];
    INFO(info.name);
    constexpr armfit::Acts place = Term::info.acts;
    if constexpr (place == armfit::Acts::inertia || place == armfit::Acts::gravity_moment ||
                  place == armfit::Acts::gravity_angle || place == armfit::Acts::measurement) {
      return;  // no state: nothing to differentiate
    } else {
      for (int n = 0; n < 400; ++n) {
        const EffectParams<double> e = term_on_randomly(info, rng);
        const double* block = e.v.data() + slot.offset;
        std::uniform_real_distribution<double> u(0.0, 1.0);
        armfit::EffectInputs<double> in;
        in.t = u(rng);
        in.theta_rest = 0.2 + 2.9 * u(rng);
        in.v_delayed = {0.6 * (u(rng) - 0.3), 0.6 * (u(rng) - 0.3)};
        const armfit::TermArgs<double> a = random_args(rng, block, &in);

        // AutoDiffScalar through the term's own value(), the place's two variables seeded.
        std::array<AD, decltype(slot)::width> p_ad;
        for (std::size_t i = 0; i < decltype(slot)::width; ++i) p_ad[i] = AD(block[i]);
        armfit::EffectInputs<AD> in_ad;
        in_ad.t = AD(in.t);
        in_ad.theta_rest = AD(in.theta_rest);
        in_ad.v_delayed = {AD(in.v_delayed[0]), AD(in.v_delayed[1])};
        armfit::TermArgs<AD> b;
        b.p = p_ad.data();
        b.experiment = a.experiment;
        b.in = &in_ad;
        b.side = a.side;
        b.theta = AD(a.theta);
        b.omega = AD(a.omega);
        b.stretch = AD(a.stretch);
        b.velocity = AD(a.velocity);
        b.x0 = AD(a.x0);
        b.depth = AD(a.depth);
        if constexpr (place == armfit::Acts::muscle_activation || place == armfit::Acts::muscle_passive) {
          b.stretch = AD(a.stretch, 2, 0);
          b.velocity = AD(a.velocity, 2, 1);
        } else if constexpr (place == armfit::Acts::limit_torque) {
          b.depth = AD(a.depth, 2, 0);
          b.omega = AD(a.omega, 2, 1);
        } else {
          b.theta = AD(a.theta, 2, 0);
          b.omega = AD(a.omega, 2, 1);
        }
        const AD v = Term::value(b);
        CHECK(v.value() == Term::value(a));
        const double r0 = v.derivatives()(0), r1 = v.derivatives()(1);
        const double s0 = std::max(1.0, std::fabs(r0)), s1 = std::max(1.0, std::fabs(r1));
        const armfit::TermPartials<double> dual = armfit::detail::term_partials_ad<Term>(a);
        const armfit::TermPartials<double> used = armfit::detail::term_partials<Term>(a);
        INFO("theta " << a.theta << " omega " << a.omega << " stretch " << a.stretch << " depth " << a.depth);
        CHECK(dual.d1 == Approx(r0).epsilon(1e-13).margin(1e-13 * s0));
        CHECK(dual.d2 == Approx(r1).epsilon(1e-13).margin(1e-13 * s1));
        CHECK(used.d1 == Approx(r0).epsilon(1e-12).margin(1e-12 * s0));
        CHECK(used.d2 == Approx(r1).epsilon(1e-12).margin(1e-12 * s1));
        worst = std::max({worst, std::fabs(used.d1 - r0) / s0, std::fabs(used.d2 - r1) / s1});
      }
    }
  });
  std::cout << "terms: worst term partial vs AutoDiffScalar (relative) " << worst << "\n";
}

TEST_CASE("terms: acceleration_jacobian matches AutoDiffScalar through the templated model with each term on",
          "[terms]") {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> th(0.2, 3.1), om(-8.0, 8.0), u(0.0, 1.0);
  double worst = 0;
  for (const armfit::EffectInfo& info : armfit::effect_catalogue()) {
    for (int n = 0; n < 300; ++n) {
      const int p = 1 + n % 4;
      const int ex = 1 + (n / 4) % 3;
      const auto sign = n % 2 == 0 ? armfit::MuscleTorqueSign::consistent : armfit::MuscleTorqueSign::as_printed;
      auto m = armfit_test::model(p, armfit_test::table3(p), ex, std::floor(u(rng) * 3), sign);
      m.effects = term_on_randomly(info, rng);
      armfit::Mode mode;
      mode.zone = static_cast<armfit::LimitZone>(static_cast<int>(u(rng) * 3) % 3);
      mode.limit_damping = u(rng) < 0.5;
      mode.taut = {u(rng) < 0.7, u(rng) < 0.7};
      const double theta = th(rng);
      const double omega = n % 3 == 0 ? 0.2 * (u(rng) - 0.5) : om(rng);
      armfit::EffectInputs<double> in;
      in.t = u(rng);
      in.theta_rest = th(rng);
      in.v_delayed = {0.6 * (u(rng) - 0.3), 0.6 * (u(rng) - 0.3)};
      const armfit::ActiveForces<double> fce{n % 5 == 0 ? 20 * u(rng) : 0.0, 0.0};

      const armfit::ArmModel<AD> mad = m.cast<AD>();
      armfit::EffectInputs<AD> in_ad;
      in_ad.t = AD(in.t);
      in_ad.theta_rest = AD(in.theta_rest);
      in_ad.v_delayed = {AD(in.v_delayed[0]), AD(in.v_delayed[1])};
      const AD acc = armfit::acceleration(mad, mode, AD(theta, 2, 0), AD(omega, 2, 1),
                                          armfit::ActiveForces<AD>{AD(fce.F_CE1), AD(fce.F_CE2)}, in_ad);
      const auto jac = armfit::acceleration_jacobian(m, mode, theta, omega, fce, in);
      INFO(info.name << ": P" << p << " exp " << ex << " theta " << theta << " omega " << omega);
      CHECK(acc.value() == Approx(armfit::acceleration(m, mode, theta, omega, fce, in)).epsilon(1e-13));
      const double s0 = std::max(1.0, std::fabs(jac.dtheta)), s1 = std::max(1.0, std::fabs(jac.domega));
      CHECK(acc.derivatives()(0) == Approx(jac.dtheta).epsilon(1e-10).margin(1e-10 * s0));
      CHECK(acc.derivatives()(1) == Approx(jac.domega).epsilon(1e-10).margin(1e-10 * s1));
      worst = std::max({worst, std::fabs(acc.derivatives()(0) - jac.dtheta) / s0,
                        std::fabs(acc.derivatives()(1) - jac.domega) / s1});
    }
  }
  std::cout << "terms: worst Jacobian vs AutoDiffScalar with a term on (relative) " << worst << "\n";
}

TEST_CASE("terms: a term's shape parameter acts (the delay of the delayed state)", "[terms]") {
  EffectParams<double> e;
  CHECK(armfit::delayed_state_lag(e) == 0);  // no term reads the delayed state
  e["g_r"] = 200;
  const double delay = e["reflex_delay"];
  CHECK(armfit::delayed_state_lag(e) == delay);
  armfit::SolverOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  armfit::Simulator sim(o);
  std::vector<double> t;
  for (int k = 0; k <= 400; ++k) t.push_back(k / 200.0);
  auto m = armfit_test::model(1, {0.08, 380, 3.6, 40, 4.0, 50, 2.8}, 1, 0.0);
  const double th0 = armfit::nominal_theta0(m.experiment, m.limits.theta_lim1);
  m.effects = e;
  armfit::Trajectory a, b;
  REQUIRE(sim.simulate(m, th0, t, a).ok());
  m.effects["reflex_delay"] = 1.6 * delay;
  CHECK(armfit::delayed_state_lag(m.effects) == 1.6 * delay);
  REQUIRE(sim.simulate(m, th0, t, b).ok());
  double change = 0, err = 0;
  const auto ref = armfit_test::rk4_reference(m, th0, t);  // reads the same delay, its own way
  REQUIRE(ref.ok);
  for (std::size_t k = 0; k < t.size(); ++k) {
    change = std::max(change, std::fabs(a.theta[k] - b.theta[k]));
    err = std::max(err, std::fabs(b.theta[k] - ref.theta[k]));
  }
  CHECK(change > 1e-3);
  CHECK(err < 1e-6);
  std::cout << "terms: reflex delay x1.6 moves theta by up to " << change << " rad; vs RK4 " << err << " rad\n";
}

TEST_CASE("terms: a per-experiment parameter acts in its experiment only", "[terms]") {
  const double theta = 1.3;
  for (int ex = 1; ex <= 3; ++ex) {
    auto m = armfit_test::model(1, armfit_test::table3(1), ex, 0.0);
    const double g0 = armfit::gravity_angle(m, theta);
    CHECK(g0 == theta);
    m.effects["phi_exp"] = 0.1;  // the first experiment's slot
    CHECK(m.effects.any());
    CHECK(armfit::gravity_angle(m, theta) == (ex == 1 ? theta + 0.1 : theta));
    auto m2 = m;
    m2.effects = {};
    m2.effects["phi"] = 0.1;  // the shared offset, in every experiment
    CHECK(armfit::gravity_angle(m2, theta) == theta + 0.1);
  }
}
