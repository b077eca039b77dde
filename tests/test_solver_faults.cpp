// Solver faults inside a fit (docs/hardening.md): parameter sets on which CVODE takes too
// many steps, meets too many switching events or cannot evaluate the model are caught,
// counted in ObjectiveCounters::failures and charged failed_simulation_mae per
// configuration; nothing throws, and the optimiser started next to such a region finishes on
// a finite point where every simulation succeeds.
//
// The targets are noise-free simulations of a known truth (P1's subject, experiments 2 and 3
// at 0, 1 and 2 kg, 2 s at 200 Hz). A large joint damping b_arm makes the motion stiff for
// CVODE's non-stiff Adams method: at b_arm = 100 (the upper bound) a 2-s fall takes about
// 9500 steps at 0 kg and 1300 at 2 kg, against 170-260 at the truth. With a step budget of
// 1000 (SolverOptions::max_steps), the region b_arm >~ 10 fails at 0 kg and higher b_arm
// at every load.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "fit/objective.hpp"
#include "fit/optimizer.hpp"
#include "fit/thread_pool.hpp"
#include "io/subject_file.hpp"

namespace {

using armfit::PassiveParams;

const PassiveParams<double> truth{0.08, 380, 3.6, 40, 4.0, 50, 2.8};

armfit::Subject p1() { return armfit::load_subject(ARMFIT_SOURCE_DIR "/data/P1.yaml").subject; }

/// Noise-free targets: the truth's simulated trajectories, weighted equally.
std::vector<armfit::FitTarget> synthetic_targets(const armfit::Subject& s) {
  std::vector<armfit::FitTarget> targets;
  armfit::Simulator sim;
  for (const armfit::Experiment e : {armfit::Experiment::flexion_horizontal, armfit::Experiment::extension_leaned}) {
    for (const double load : {0.0, 1.0, 2.0}) {
      armfit::FitTarget t;
      t.experiment = e;
      t.load_kg = load;
      t.theta0 = armfit::nominal_theta0(e, s.limits.theta_lim1);
      t.t = armfit::uniform_grid(2.0, 200);
      armfit::Trajectory tr;
      const armfit::SimResult r = sim.simulate(armfit::make_model(s, truth, e, load), t.theta0, t.t, tr);
      REQUIRE(r.ok());
      t.mean = tr.theta;
      t.sd.assign(t.t.size(), 0.0);
      t.weight.assign(t.t.size(), 1.0 / static_cast<double>(t.t.size()));
      t.n_trials = 1;
      targets.push_back(std::move(t));
    }
  }
  return targets;
}

armfit::SolverOptions step_budget(long steps) {
  armfit::SolverOptions o;
  o.max_steps = steps;
  return o;
}

}  // namespace

TEST_CASE("solver faults: too many steps are counted and penalised per configuration", "[fit][faults]") {
  const armfit::Subject s = p1();
  armfit::ThreadPool pool(2);
  armfit::Objective objective(s, synthetic_targets(s), pool, step_budget(1000));

  std::vector<armfit::ConfigurationFit> fits;
  const double at_truth = objective.evaluate(truth, fits);
  CHECK(at_truth < 1e-9);  // the targets are the truth's own trajectories
  CHECK(objective.counters().failures == 0);

  PassiveParams<double> stiff = truth;
  stiff.b_arm = 100;  // the upper bound
  double value = 0;
  REQUIRE_NOTHROW(value = objective.evaluate(stiff, fits));
  std::size_t failed = 0;
  double expected = 0;
  for (const armfit::ConfigurationFit& f : fits) {
    if (!f.sim.ok()) {
      ++failed;
      CHECK(f.sim.status == armfit::SimStatus::too_much_work);
      CHECK(f.mae == armfit::failed_simulation_mae);
    }
    expected += f.mae;
  }
  CHECK(failed == 6);  // every configuration exceeds 1000 steps at b_arm = 100
  CHECK(objective.counters().failures == failed);
  CHECK(value == Approx(expected / 6));
  CHECK(value == Approx(armfit::failed_simulation_mae));

  // Half-way: only the light configurations fail; the value mixes penalties and real MAEs.
  PassiveParams<double> half = truth;
  half.b_arm = 20;
  REQUIRE_NOTHROW(value = objective.evaluate(half, fits));
  std::size_t failed_half = 0;
  for (const armfit::ConfigurationFit& f : fits) failed_half += f.sim.ok() ? 0 : 1;
  CHECK(failed_half > 0);
  CHECK(failed_half < 6);
  CHECK(objective.counters().failures == failed + failed_half);
  CHECK(std::isfinite(value));
  CHECK(value < armfit::failed_simulation_mae);
  CHECK(value > static_cast<double>(failed_half) / 6 * armfit::failed_simulation_mae);
  CHECK(objective.counters().evaluations == 3);
  CHECK(objective.counters().simulations == 18);
}

TEST_CASE("solver faults: chattering and non-finite parameters are penalised, not thrown", "[fit][faults]") {
  const armfit::Subject s = p1();
  armfit::ThreadPool pool(2);
  {
    armfit::SolverOptions few_events;
    few_events.max_events = 2;  // the truth's swings switch 4-14 times
    armfit::Objective objective(s, synthetic_targets(s), pool, few_events);
    std::vector<armfit::ConfigurationFit> fits;
    double value = 0;
    REQUIRE_NOTHROW(value = objective.evaluate(truth, fits));
    std::size_t failed = 0;
    for (const armfit::ConfigurationFit& f : fits) {
      if (f.sim.ok()) continue;
      ++failed;
      CHECK(f.sim.status == armfit::SimStatus::too_many_events);
      CHECK(f.mae == armfit::failed_simulation_mae);
    }
    CHECK(failed >= 4);
    CHECK(objective.counters().failures == failed);
    CHECK(std::isfinite(value));
  }
  armfit::Objective objective(s, synthetic_targets(s), pool);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::size_t expected_failures = 0;
  for (const auto& [index, v] : std::vector<std::pair<int, double>>{{0, nan}, {1, inf}, {6, -inf}, {3, 1e300}}) {
    PassiveParams<double> p = truth;
    auto a = p.as_array();
    a[static_cast<std::size_t>(index)] = v;
    p = PassiveParams<double>::from_array(a);
    std::vector<armfit::ConfigurationFit> fits;
    double value = 0;
    INFO(PassiveParams<>::names[static_cast<std::size_t>(index)] << " = " << v);
    REQUIRE_NOTHROW(value = objective.evaluate(p, fits));
    CHECK(std::isfinite(value));  // a failed simulation is charged, never NaN
    CHECK(value <= armfit::failed_simulation_mae);
    for (const armfit::ConfigurationFit& f : fits) {
      if (f.sim.ok()) {
        CHECK(std::isfinite(f.mae));
      } else {
        ++expected_failures;
        CHECK(f.mae == armfit::failed_simulation_mae);
      }
    }
  }
  CHECK(expected_failures >= 12);  // NaN and infinite parameters fail everywhere
  CHECK(objective.counters().failures == expected_failures);
}

TEST_CASE("solver faults: the optimiser leaves a failing region and ends on a point that simulates", "[fit][faults]") {
  const armfit::Subject s = p1();
  armfit::ThreadPool pool(2);
  armfit::Objective objective(s, synthetic_targets(s), pool, step_budget(1000));
  PassiveParams<double> start = truth;
  start.b_arm = 40;  // the light configurations fail here and all around the initial simplex
  std::vector<armfit::ConfigurationFit> fits;
  REQUIRE(objective.evaluate(start, fits) > armfit::failed_simulation_mae / 6);
  const std::size_t failures_at_start = objective.counters().failures;
  REQUIRE(failures_at_start > 0);

  for (const armfit::FitAlgorithm algorithm : {armfit::FitAlgorithm::nelder_mead, armfit::FitAlgorithm::subplex}) {
    armfit::LocalRunOptions lo;
    lo.algorithm = algorithm;
    lo.max_evaluations = 1500;
    armfit::LocalRunResult r;
    REQUIRE_NOTHROW(r = armfit::minimise(objective, start, lo));
    INFO((algorithm == armfit::FitAlgorithm::subplex ? "subplex" : "nelder_mead")
         << ": MAE " << r.mae << " after " << r.evaluations << " evaluations, b_arm " << r.params.b_arm << ", "
         << r.stop_reason);
    CHECK(r.evaluations > 10);
    CHECK(r.evaluations <= 1500);
    CHECK_FALSE(r.interrupted);
    for (const double v : r.params.as_array()) CHECK(std::isfinite(v));
    CHECK(std::isfinite(r.mae));
    // The end point simulates in every configuration, and is far below any penalty.
    const double at_end = objective.evaluate(r.params, fits);
    for (const armfit::ConfigurationFit& f : fits) CHECK(f.sim.ok());
    CHECK(at_end == r.mae);
    CHECK(r.mae < 0.01 * armfit::failed_simulation_mae);
    CHECK(r.params.b_arm < 10);
  }
  // The runs went through the failing region: more failures were counted on the way.
  CHECK(objective.counters().failures > failures_at_start);
}
