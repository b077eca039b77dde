// The per-experiment orientation term (armfit/terms/orientation_per_experiment.hpp): one
// offset per experiment, G(theta) -> G(theta + phi_e). Checked against the shared offset it
// contains (the same model when the three values are equal: bit-identical gravity angle and
// simulation), each value acting in its own experiment only, and its catalogue entry: one
// fitted parameter per experiment (phi_exp1..3) at consecutive slots. The generic tests
// (test_effects.cpp, test_terms.cpp) cover it too.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "armfit/effects.hpp"
#include "armfit/model.hpp"
#include "simulate/simulator.hpp"
#include "table2.hpp"

namespace {

const armfit::EffectInfo& term() {
  return armfit::effect_catalogue()[armfit::find_effect("orientation_per_experiment")];
}

}  // namespace

TEST_CASE("orientation_per_experiment: one fitted parameter per experiment, containing the shared offset",
          "[terms]") {
  const armfit::EffectInfo& info = term();
  REQUIRE(info.n_params == 3);
  for (std::size_t j = 0; j < 3; ++j) {
    CHECK(info.params[j].name == "phi_exp" + std::to_string(j + 1));
    CHECK(info.params[j].experiment == static_cast<int>(j + 1));
    CHECK(info.params[j].index == info.all.at(0).index + j);
    CHECK(info.params[j].fitted);
  }
  CHECK(info.all.size() == 1);
  CHECK(info.all[0].per_experiment);
  // It contains the shared offset, phi_e = phi.
  REQUIRE(info.contains == armfit::find_effect("orientation_offset"));
  CHECK(info.contains_from == armfit::effect_catalogue()[info.contains].params.at(0).index);
  CHECK(info.contains_into == info.all[0].index);
  // One experiment's value by its own name.
  armfit::EffectParams<double> e;
  e["phi_exp3"] = 0.04;
  CHECK(e.as_array()[info.all[0].index + 2] == 0.04);
  CHECK(e["phi_exp1"] == 0.0);
  CHECK_THROWS_AS(e["phi_exp4"], std::out_of_range);
}

TEST_CASE("orientation_per_experiment: each experiment's value acts in that experiment only", "[terms]") {
  const double theta = 1.3;
  const double phi[3] = {0.03, -0.05, 0.011};
  for (int ex = 1; ex <= 3; ++ex) {
    auto m = armfit_test::model(2, armfit_test::table3(2), ex, 1.0);
    for (int j = 1; j <= 3; ++j) m.effects["phi_exp" + std::to_string(j)] = phi[j - 1];
    CHECK(armfit::gravity_angle(m, theta) == theta + phi[ex - 1]);
    // The shared offset at this experiment's value: the same gravity angle, bit for bit.
    auto shared = armfit_test::model(2, armfit_test::table3(2), ex, 1.0);
    shared.effects["phi"] = phi[ex - 1];
    CHECK(armfit::gravity_angle(shared, theta) == armfit::gravity_angle(m, theta));
  }
}

TEST_CASE("orientation_per_experiment: simulated like the shared offset at each experiment's value", "[terms]") {
  armfit::Simulator sim{armfit::SolverOptions{}};
  std::vector<double> t;
  for (int k = 0; k <= 400; ++k) t.push_back(k / 200.0);
  const double phi[3] = {0.04, -0.03, 0.02};
  double change = 0;
  for (int ex = 1; ex <= 3; ++ex) {
    const auto base = armfit_test::model(4, armfit_test::table3(4), ex, 2.0);
    auto per = base, shared = base;
    for (int j = 1; j <= 3; ++j) per.effects["phi_exp" + std::to_string(j)] = phi[j - 1];
    shared.effects["phi"] = phi[ex - 1];
    const double th0 = armfit::nominal_theta0(base.experiment, base.limits.theta_lim1);
    armfit::Trajectory a, b, c;
    REQUIRE(sim.simulate(per, th0, t, a).ok());
    REQUIRE(sim.simulate(shared, th0, t, b).ok());
    REQUIRE(sim.simulate(base, th0, t, c).ok());
    for (std::size_t k = 0; k < t.size(); ++k) {
      CHECK(a.theta[k] == b.theta[k]);
      change = std::max(change, std::fabs(a.theta[k] - c.theta[k]));
    }
  }
  CHECK(change > 1e-3);
}
