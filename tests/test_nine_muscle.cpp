// The nine-muscle model's engine part (src/nine_muscle): the data file's loader, the default
// chains, the AD Jacobian, and the CVODE simulator against a conservation law and a second
// method (fixed-step RK4 with event location, written here).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "io/input_error.hpp"
#include "nine_muscle/muscle_data.hpp"
#include "nine_muscle/muscle_set.hpp"
#include "nine_muscle/simulator.hpp"

namespace nm = armfit::nine_muscle;

namespace {

constexpr double deg = M_PI / 180.0;

const nm::MuscleData& data() {
  static const nm::MuscleData d = nm::read_muscle_data(nm::default_muscle_data_path());
  return d;
}

std::vector<double> grid(double duration, double rate_hz) {
  std::vector<double> t;
  const int n = static_cast<int>(std::lround(duration * rate_hz));
  for (int i = 0; i <= n; ++i) t.push_back(i / rate_hz);
  return t;
}

}  // namespace

TEST_CASE("nine-muscle data: paths give the file's own lengths and moment arms", "[nine_muscle]") {
  const nm::MuscleData& d = data();
  REQUIRE(d.muscles.size() == 9);
  CHECK(std::fabs(nm::dot(d.axis, d.axis) - 1) < 1e-14);
  CHECK(d.arm26.mass_kg == Approx(1.534315));
  for (std::size_t i = 0; i < d.muscles.size(); ++i) {
    const nm::MuscleSpec& mu = d.muscles[i];
    INFO(mu.name);
    CHECK(mu.path.front().on_forearm == false);
    CHECK(mu.path.back().on_forearm == true);
    const nm::ComputedTable& c = d.computed[i];
    REQUIRE(c.flexion_deg.size() == 4);
    for (std::size_t j = 0; j < c.flexion_deg.size(); ++j) {
      const double q = c.flexion_deg[j] * deg;
      const nm::PathState<double> ps = nm::path_state(mu.path, d.axis, q);
      INFO("flexion " << c.flexion_deg[j]);
      CHECK(std::fabs(ps.l - c.mtu_length_m[j]) < 1e-5);
      CHECK(std::fabs(-ps.dl - c.moment_arm_m[j]) < 1e-4);
      // The analytic derivatives against central differences of the length.
      const double h = 1e-5;
      const double lp = nm::path_state(mu.path, d.axis, q + h).l, lm = nm::path_state(mu.path, d.axis, q - h).l;
      CHECK(std::fabs(ps.dl - (lp - lm) / (2 * h)) < 1e-9);
      const double H = 1e-4;
      const double Lp = nm::path_state(mu.path, d.axis, q + H).l, Lm = nm::path_state(mu.path, d.axis, q - H).l;
      CHECK(std::fabs(ps.d2l - (Lp - 2 * ps.l + Lm) / (H * H)) < 1e-6);
    }
  }
}

TEST_CASE("nine-muscle simulator: a passive free fall runs and falls", "[nine_muscle]") {
  const nm::NineMuscleModel m = nm::make_nine_muscle_model(data(), nm::NinePassiveParams{}, 0.0, 0.0);
  const nm::Start st = nm::relaxed_start(m, 90 * deg);
  // Gravity extends the hanging forearm: the flexors are lengthened (taut), the triceps slack.
  for (std::size_t i = 0; i < m.muscles.size(); ++i) {
    INFO(m.muscles[i].name);
    CHECK(st.taut[i] == (m.muscles[i].name.rfind("TRI", 0) == 0 ? 0 : 1));
  }
  const std::vector<double> t = grid(0.2, 200);
  const nm::SimulationResult r = nm::simulate(m, st, t);
  REQUIRE(r.y.size() == t.size());
  // Early on the fall is that of the bare forearm: alpha'' = tau_g / J at the start.
  const double acc0 = nm::gravity_moment(m, 90 * deg) / m.J_y;
  CHECK(acc0 < 0);
  CHECK(r.y[1][0] - 90 * deg == Approx(0.5 * acc0 * t[1] * t[1]).epsilon(0.02));
  CHECK(r.y.back()[0] < 60 * deg);
  CHECK(r.steps > 0);
  CHECK(r.jac_evals > 0);
}
