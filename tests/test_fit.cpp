// The fit against known truths: synthetic protocols generated from a truth file (no hidden
// effects), taken through the recordings path and fitted by the journal's two-stage protocol.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "fit/fit_procedure.hpp"
#include "fit/mae_surfaces.hpp"
#include "fit/objective.hpp"
#include "fit/thread_pool.hpp"
#include "fit/uncertainty.hpp"
#include "pipeline/pipeline.hpp"
#include "synthetic_protocol.hpp"

namespace {

using armfit::PassiveParams;

std::vector<armfit::FitTarget> journal_targets(const armfit_test::ProcessedProtocol& p) {
  const armfit::FitSettings fs;  // the journal's: experiments 2 and 3 at 0, 1, 2 kg, 2 s
  return armfit::make_targets(p.averages, fs.experiments, fs.loads, fs.window_s, false, &p.trials);
}

std::vector<armfit::Seed> journal_seeds() {
  return {{"physiological", armfit::physiological_seed()}, {"zeros", PassiveParams<double>{}}};
}

// Through the pipeline's stages, as `armfit_cli fit` runs them (without an earlier fit).
void check_recovery(const std::string& name, std::uint64_t seed) {
  const auto p = armfit_test::processed_protocol(name, seed);
  armfit::Recordings recordings;
  recordings.result.trials = p.trials;
  recordings.result.averages = p.averages;
  armfit::FitProblem problem(p.subject.subject, armfit::make_target_set(recordings, p.subject), 2);
  armfit::Objective& objective = problem.objective;
  REQUIRE(objective.targets().size() == 6);
  const double floor = objective(p.truth.params);
  const armfit::FitOutcome fit =
      armfit::run_fit(problem, armfit::fit_seeds(std::nullopt), armfit::fit_procedure_options(p.subject.fit)).outcome;
  const armfit::ParameterUncertainty u = armfit::assess_fit(problem, fit.params, {}).uncertainty;
  std::cout << name << " seed " << seed << ": MAE at the truth " << floor << " rad, fitted " << fit.mae
            << " rad after " << objective.counters().evaluations << " evaluations; residual SD "
            << u.residual_sd << ", lag-1 correlation " << u.lag1_correlation << "\n";
  const auto truth = p.truth.params.as_array(), fitted = fit.params.as_array();
  int determined = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    std::cout << "  " << PassiveParams<>::names[i] << ": truth " << truth[i] << ", fitted " << fitted[i]
              << " +- " << u.se[i] << (u.determined[i] ? "" : "  (not determined by the data)") << "\n";
    if (!u.determined[i]) continue;
    ++determined;
    // A determined parameter lies within 4 standard errors of the truth (the SE carries the
    // noise of the averaged recordings, corrected for correlated samples).
    CHECK(std::abs(fitted[i] - truth[i]) <= 4 * u.se[i]);
  }
  // The fit reaches the noise floor: no worse than the truth itself on these data.
  CHECK(fit.mae <= floor * 1.002);
  // The data determine at least the joint-limit spring and a muscle spring.
  CHECK(determined >= 3);
  CHECK(u.determined[5]);  // k_lim: experiments 1-3 all reach a limit zone
}

}  // namespace

TEST_CASE("fit: recovers P1's truth from a synthetic protocol down to the noise floor", "[fit]") {
  check_recovery("P1", 11);
}

TEST_CASE("fit: recovers P4's truth from a synthetic protocol down to the noise floor", "[fit]") {
  check_recovery("P4", 12);
}

TEST_CASE("fit: seeds, stages and restarts follow the journal's protocol", "[fit]") {
  const auto p = armfit_test::processed_protocol("P1", 3);
  armfit::ThreadPool pool(2);
  armfit::Objective objective(p.subject.subject, journal_targets(p), pool);
  armfit::FitProcedureOptions o;
  o.local.max_evaluations = 400;  // short runs: the logic, not the optimum, is under test
  const std::vector<armfit::Seed> seeds = {
      {"earlier fit", p.truth.params}, {"physiological", armfit::physiological_seed()}, {"zeros", {}}};
  const armfit::FitOutcome f = armfit::fit_parameters(objective, seeds, o);
  REQUIRE(f.seeds.size() == 3);
  double best = f.seeds[0].run.mae;
  for (const auto& s : f.seeds) best = std::min(best, s.run.mae);
  for (const auto& s : f.seeds) {
    CHECK(s.run.evaluations <= 400);
    CHECK(s.local_minimum == (s.run.mae > best * 1.01));
  }
  // Started at the truth, the first seed ends best; stage 2 starts from it and never loses.
  CHECK(f.seeds[0].run.mae == best);
  REQUIRE_FALSE(f.restarts.empty());
  CHECK(f.restarts.front().start.as_array() == f.seeds[0].run.params.as_array());
  CHECK(f.mae <= best);
  for (const auto& r : f.restarts) CHECK(f.mae <= r.mae);
  CHECK(f.journal_rule_restart >= 1);
  CHECK_FALSE(f.interrupted);

  // A stop request ends the fit at once with what was reached.
  std::atomic<bool> stop{true};
  const armfit::FitOutcome s = armfit::fit_parameters(objective, seeds, o, &stop);
  CHECK(s.interrupted);
  CHECK(s.seeds.size() == 1);
  CHECK(s.restarts.empty());
}

TEST_CASE("fit: the result does not depend on the number of threads", "[fit][no_asan]") {
  const auto p = armfit_test::processed_protocol("P4", 5);
  armfit::FitProcedureOptions o;
  o.local.max_evaluations = 300;
  o.max_restarts = 2;
  auto run = [&](unsigned threads) {
    armfit::ThreadPool pool(threads);
    armfit::Objective objective(p.subject.subject, journal_targets(p), pool);
    return armfit::fit_parameters(objective, journal_seeds(), o);
  };
  const armfit::FitOutcome one = run(1), two = run(2);
  CHECK(one.params.as_array() == two.params.as_array());  // bit-identical
  CHECK(one.mae == two.mae);
  CHECK(one.seeds.size() == two.seeds.size());
}

TEST_CASE("fit: a parameter set the solver cannot simulate is penalised and counted", "[fit]") {
  const auto p = armfit_test::processed_protocol("P1", 4);
  armfit::ThreadPool pool(2);
  armfit::SolverOptions tight;
  tight.max_steps = 20;  // far too few for a 2-s swing: every simulation fails
  armfit::Objective objective(p.subject.subject, journal_targets(p), pool, tight);
  const double f = objective(p.truth.params);
  CHECK(f == Approx(armfit::failed_simulation_mae));
  CHECK(objective.counters().failures == 6);
  CHECK(objective.counters().simulations == 6);
  // The optimiser goes on regardless.
  armfit::LocalRunOptions lo;
  lo.max_evaluations = 30;
  const armfit::LocalRunResult r = armfit::minimise(objective, p.truth.params, lo);
  CHECK(r.evaluations == 30);
  CHECK(objective.counters().failures > 6);
}

TEST_CASE("fit: MAE surfaces hold the optimum and stay ordered at the bounds", "[fit]") {
  const auto p = armfit_test::processed_protocol("P1", 6);
  armfit::ThreadPool pool(2);
  armfit::Objective objective(p.subject.subject, journal_targets(p), pool);
  PassiveParams<double> at = p.truth.params;
  at.b_m1 = 0;     // on the lower bound
  at.k_m2 = 1000;  // on the upper bound
  const auto grids = armfit::mae_surfaces(objective, at, 3);
  REQUIRE(grids.size() == 21);
  const double centre = objective(at);
  const auto x0 = at.as_array();
  for (const auto& g : grids) {
    for (const auto* axis : {&g.xs, &g.ys}) {
      REQUIRE(axis->size() == 3);
      for (std::size_t k = 1; k < axis->size(); ++k) CHECK((*axis)[k] > (*axis)[k - 1]);
    }
    // The optimum is a grid point, and its MAE is the objective there.
    const auto ix = std::find(g.xs.begin(), g.xs.end(), x0[g.x_param]) - g.xs.begin();
    const auto iy = std::find(g.ys.begin(), g.ys.end(), x0[g.y_param]) - g.ys.begin();
    REQUIRE(ix < 3);
    REQUIRE(iy < 3);
    CHECK(g.values[static_cast<std::size_t>(iy)][static_cast<std::size_t>(ix)] == centre);
  }
}
