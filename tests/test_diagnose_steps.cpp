// The diagnosis's steps (src/diagnose/step_*.hpp) one by one, each against something
// independent of its code: tabulated F quantiles, hand-computed fold averages, a screen whose
// answer is built into its data, a refit back to the parameters that made the recordings,
// and the decision rules written out case by case.
#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "diagnose/configurations.hpp"
#include "diagnose/parameter_layout.hpp"
#include "diagnose/step_accept.hpp"
#include "diagnose/step_consistency.hpp"
#include "diagnose/step_refit.hpp"
#include "diagnose/step_screen.hpp"
#include "diagnose/step_test.hpp"
#include "diagnose/step_validate.hpp"
#include "fit/objective.hpp"
#include "report/diagnosis_report.hpp"
#include "simulate/simulator.hpp"
#include "table2.hpp"

using namespace armfit;

namespace {

const PassiveParams<double> truth{0.3, 150, 1, 150, 1, 10, 0.5};

/// A configuration of subject P1 whose `n` trials are the simulation of `truth`, each plus
/// its own deterministic wiggle of `wiggle` rad, on 0..1 s at 200 Hz.
FitTarget simulated_target(const Subject& s, Experiment e, double load, std::size_t n, double wiggle) {
  Simulator sim;
  FitTarget t;
  t.experiment = e;
  t.load_kg = load;
  t.theta0 = nominal_theta0(e, s.limits.theta_lim1) - 0.02;
  t.t = uniform_grid(1.0, 200);
  Trajectory tr;
  REQUIRE(sim.simulate(make_model(s, truth, e, load), t.theta0, t.t, tr).ok());
  t.mean.assign(t.t.size(), 0.0);
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<double> th(t.t.size());
    for (std::size_t k = 0; k < th.size(); ++k)
      th[k] = tr.theta[k] + wiggle * std::sin(0.37 * static_cast<double>(k) * static_cast<double>(j + 1) +
                                              static_cast<double>(j));
    for (std::size_t k = 0; k < th.size(); ++k) t.mean[k] += th[k] / static_cast<double>(n);
    t.trials.push_back(th);
    t.trial_theta0.push_back(t.theta0);
  }
  t.n_trials = n;
  t.sd.assign(t.t.size(), 0.0);
  t.weight.assign(t.t.size(), 1.0 / static_cast<double>(t.t.size()));
  return t;
}

/// The first catalogue term with exactly `n` parameters.
std::size_t term_with_parameters(std::size_t n) {
  for (std::size_t e = 0; e < effect_count; ++e)
    if (effect_catalogue()[e].n_params == n) return e;
  FAIL("no catalogue term with " << n << " parameters");
  return effect_count;
}

/// A value of parameter q of term e inside its bounds and not zero (a feasible estimate).
double inside(std::size_t e, std::size_t q) {
  const EffectParameterInfo& p = effect_catalogue()[e].params[q];
  return p.upper > 0 ? 0.3 * p.upper : 0.3 * p.lower;
}

/// A screening problem over `rows` samples whose dM is exactly `amplitude` times the first
/// column of term `target`'s signature; every other column (base and terms) random.
ScreeningProblem problem_explained_by(std::size_t target, double amplitude, Eigen::Index rows = 400) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n01;
  const auto random_matrix = [&](Eigen::Index cols) {
    Eigen::MatrixXd m(rows, cols);
    for (Eigen::Index i = 0; i < rows; ++i)
      for (Eigen::Index j = 0; j < cols; ++j) m(i, j) = n01(rng);
    return m;
  };
  ScreeningProblem p;
  p.base = random_matrix(static_cast<Eigen::Index>(PassiveParams<>::size));
  for (std::size_t e = 0; e < effect_count; ++e)
    p.effect_columns.push_back(random_matrix(static_cast<Eigen::Index>(effect_catalogue()[e].n_params)));
  p.design.y = amplitude * p.effect_columns[target].col(0);
  p.design.w_sqrt = Eigen::VectorXd::Constant(rows, 2.0);
  p.design.total = p.design.y.cwiseProduct(p.design.w_sqrt).squaredNorm();
  p.row_config.assign(static_cast<std::size_t>(rows), 0);
  p.row_sample.resize(static_cast<std::size_t>(rows));
  for (std::size_t k = 0; k < p.row_sample.size(); ++k) p.row_sample[k] = k;
  return p;
}

CandidateResult refitted(double p, double alpha, int folds, double cv_base, double cv_term) {
  CandidateResult c;
  c.refitted = true;
  c.p_value = p;
  c.alpha = alpha;
  c.cv_folds = folds;
  c.cv_mae_base = cv_base;
  c.cv_mae = cv_term;
  return c;
}

Mismatch window(Experiment e, double load, double t0, double t1) {
  Mismatch m;
  m.experiment = e;
  m.load_kg = load;
  m.t_start = t0;
  m.t_end = t1;
  return m;
}

}  // namespace

// --- test -------------------------------------------------------------------------------------

TEST_CASE("step test: the nested F statistic and its p at a tabulated quantile", "[diagnose][steps]") {
  // q = 2 added parameters, nu = 69 - (7 + 2) = 60, chi2_term / nu = 1: F = (66.3 - 60) / 2
  // = 3.15, the tabulated 95 % quantile of F(2, 60) (3.150), so p = 0.05.
  const NestedFTest t = nested_f_test(66.3, 60.0, 69.0, 7, 2);
  CHECK(t.testable());
  CHECK(t.nu == 60.0);
  CHECK(t.F == Approx(3.15).epsilon(1e-12));
  CHECK(t.p == Approx(0.05).margin(5e-4));
  // One parameter, nu = 120: the 99 % quantile of F(1, 120) is 6.851.
  const NestedFTest u = nested_f_test(120 + 6.851, 120.0, 128.0, 7, 1);
  CHECK(u.F == Approx(6.851).epsilon(1e-12));
  CHECK(u.p == Approx(0.01).margin(1e-4));
  // A worse refit: F < 0, never significant.
  CHECK(nested_f_test(100, 110, 200, 7, 1).p == Approx(1.0));
}

TEST_CASE("step test: too few effective samples, or a perfect refit, is not tested", "[diagnose][steps]") {
  const NestedFTest few = nested_f_test(50, 10, 9.5, 7, 2);  // nu = 0.5
  CHECK_FALSE(few.testable());
  CHECK(few.F == 0);
  CHECK(few.p == 1);
  const NestedFTest perfect = nested_f_test(50, 0, 100, 7, 1);  // chi2 0: no denominator
  CHECK(perfect.testable());
  CHECK(perfect.p == 1);
  CHECK(per_candidate_alpha(0.05, 3) == Approx(0.05 / 3));
  CHECK(per_candidate_alpha(0.05, 0) == 0.05);
}

// --- validate ----------------------------------------------------------------------------------

TEST_CASE("step validate: folds compared, averaged by hand", "[diagnose][steps]") {
  const CrossValidation cv = compare_folds({0.010, 0.020, 0.030}, {0.008, 0.025, 0.020});
  CHECK(cv.folds == 3);
  CHECK(cv.folds_improved == 2);
  CHECK(cv.mae_base == Approx(0.020));
  CHECK(cv.mae_term == Approx(0.053 / 3));
  for (const CrossValidation& none : {compare_folds({}, {}), compare_folds({0.01, 0.02}, {0.01}),
                                      compare_folds({0.01}, {})}) {
    CHECK(none.folds == 0);
    CHECK(none.mae_base == -1);
    CHECK(none.mae_term == -1);
  }
}

TEST_CASE("step validate: at the parameters that made noise-free recordings every fold predicts its "
          "configuration", "[diagnose][steps]") {
  const Subject s = armfit_test::subject(1);
  ThreadPool pool(1);
  std::vector<FitTarget> all = {simulated_target(s, Experiment::flexion_horizontal, 0.0, 2, 0.0),
                                simulated_target(s, Experiment::flexion_horizontal, 1.0, 2, 0.0),
                                simulated_target(s, Experiment::extension_leaned, 0.0, 2, 0.0)};
  const ConfigurationSet set(s, all, {false, false, false}, pool, {}, nullptr);
  const std::vector<double> folds = cross_validate(set, {truth, {}}, {}, {0, 1, 2});
  REQUIRE(folds.size() == 3);
  for (double f : folds) CHECK(f < 1e-6);
  // With a wrong stiffness the left-out configurations are predicted worse.
  auto a = truth.as_array();
  a[1] *= 1.5;
  const std::vector<double> wrong = cross_validate(set, {PassiveParams<double>::from_array(a), {}}, {}, {0, 1, 2});
  REQUIRE(wrong.size() == 3);
  CHECK(compare_folds(wrong, folds).folds_improved == 3);
}

// --- screen ------------------------------------------------------------------------------------

TEST_CASE("step screen: the term whose signature is exactly dM ranks first", "[diagnose][steps]") {
  for (std::size_t target : {term_with_parameters(1), term_with_parameters(2)}) {
    INFO(effect_catalogue()[target].name);
    // The columns are dM's change per unit of the parameters: the estimate is the amplitude.
    const double value = inside(target, 0);
    const ScreeningProblem p = problem_explained_by(target, value);
    DiagnosisOptions o;
    const ScreenResult r = screen_step(p, {}, o);
    REQUIRE(r.ranked.size() == effect_count);
    CHECK(r.ranked[0].effect == target);
    CHECK(r.ranked[0].score > 0.95);  // random base columns absorb a little
    CHECK(r.ranked[0].estimate.as_array()[effect_catalogue()[target].params[0].index] ==
          Approx(value).epsilon(0.1));
    CHECK(r.ranked[1].score < 0.1);
    // The others explain random fractions, below 0.2 of the best: only the target is refitted.
    CHECK(r.n_refit == 1);
    // Without the ratio cut: the best refit_candidates of those scoring above 1e-3.
    o.refit_score_ratio = 0;
    std::size_t scoring = 0;
    for (const CandidateScore& c : r.ranked) scoring += c.score > 1e-3 ? 1 : 0;
    REQUIRE(scoring >= 3);
    CHECK(screen_step(p, {}, o).n_refit == std::min(scoring, static_cast<std::size_t>(o.refit_candidates)));

    // Excluded by name, the target is not ranked at all.
    o.excluded_terms = {std::string(effect_catalogue()[target].name)};
    const ScreenResult without = screen_step(p, {}, o);
    CHECK(without.ranked.size() == effect_count - 1);
    for (const CandidateScore& c : without.ranked) CHECK(c.effect != target);
  }
}

TEST_CASE("step screen: a term already in the model is not a candidate", "[diagnose][steps]") {
  const std::size_t target = term_with_parameters(1);
  ModelPoint point;
  auto e = point.effects.as_array();
  e[effect_catalogue()[target].params[0].index] = inside(target, 0);
  point.effects = EffectParams<double>::from_array(e);
  const ScreenResult r = screen_step(problem_explained_by(target, 1.0), point, {});
  for (const CandidateScore& c : r.ranked) CHECK(c.effect != target);
}

// --- refit -------------------------------------------------------------------------------------

TEST_CASE("step refit: from a wrong start back to the parameters that made the recordings", "[diagnose][steps]") {
  const Subject s = armfit_test::subject(1);
  ThreadPool pool(1);
  std::vector<FitTarget> all = {simulated_target(s, Experiment::flexion_horizontal, 0.0, 2, 0.0),
                                simulated_target(s, Experiment::flexion_horizontal, 1.0, 2, 0.0),
                                simulated_target(s, Experiment::extension_leaned, 1.0, 2, 0.0)};
  ConfigurationSet set(s, all, {false, false, false}, pool, {}, nullptr);
  auto a = truth.as_array();
  a[0] *= 1.4;  // b_arm
  a[1] *= 0.8;  // k_m1
  const ModelPoint start{PassiveParams<double>::from_array(a), {}};
  LocalRunOptions local = refit_run_options();
  local.max_evaluations = 1500;
  const RefitResult r = refit_step(set, start, {}, {0, 1, 2}, local, 1);
  CHECK_FALSE(r.interrupted);
  CHECK(r.evaluations > 0);
  // The refit's MAE is the configurations' mean MAE at its point, and near zero.
  Analysis after = set.analyse(r.point, false);
  CHECK(mean_mae_on(after.residuals, {0, 1, 2}) == Approx(r.mae).margin(1e-9));
  Analysis before = set.analyse(start, false);
  CHECK(r.mae < 0.05 * mean_mae_on(before.residuals, {0, 1, 2}));
  CHECK(r.point.passive.b_arm == Approx(truth.b_arm).epsilon(0.05));
  // No term was free: none is switched on.
  CHECK(active_effects(r.point.effects).empty());
}

// refit_steps runs independent refits side by side: each result is bit-identical to the same
// refit run alone on the set's own (two-thread) pool, in job order.
TEST_CASE("step refit: refits side by side give the results of one after the other", "[diagnose][steps]") {
  const Subject s = armfit_test::subject(1);
  ThreadPool pool(2);
  std::vector<FitTarget> all = {simulated_target(s, Experiment::flexion_horizontal, 0.0, 2, 0.001),
                                simulated_target(s, Experiment::extension_leaned, 1.0, 2, 0.001)};
  ConfigurationSet set(s, all, {false, false}, pool, {}, nullptr);
  std::vector<RefitJob> jobs;
  for (double f : {1.3, 0.8, 1.1}) {
    auto a = truth.as_array();
    a[1] *= f;  // k_m1
    jobs.push_back({ModelPoint{PassiveParams<double>::from_array(a), {}}, {}});
  }
  jobs.push_back({ModelPoint{truth, {}}, {term_with_parameters(1)}});
  LocalRunOptions local = refit_run_options();
  local.max_evaluations = 300;
  const std::vector<RefitResult> side = refit_steps(set, jobs, {0, 1}, local, 1);
  REQUIRE(side.size() == jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const RefitResult alone = refit_step(set, jobs[i].start, jobs[i].free_effects, {0, 1}, local, 1);
    CHECK(side[i].evaluations == alone.evaluations);
    CHECK(side[i].mae == alone.mae);
    const auto x = side[i].point.passive.as_array(), y = alone.point.passive.as_array();
    for (std::size_t k = 0; k < x.size(); ++k) CHECK(x[k] == y[k]);
    const auto e = side[i].point.effects.as_array(), f = alone.point.effects.as_array();
    for (std::size_t k = 0; k < e.size(); ++k) CHECK(e[k] == f[k]);
  }
}

// The refits simulate from the trials' mean rest angle; the residuals from each trial's own.
// Trials resting on both sides of the extension limit (experiment 2 rests at theta_lim1):
// the mean of their simulations is not the simulation from their mean angle. With the
// spread correction the refits' target at the parameters that made the trials is met
// exactly, so the refit stays there; without it the same point misses by more than noise.
TEST_CASE("spread correction: trials on both sides of a joint limit, the refit fits what the residuals test",
          "[diagnose][steps]") {
  const Subject s = armfit_test::subject(1);
  ThreadPool pool(1);
  FitTarget t;
  t.experiment = Experiment::flexion_horizontal;
  t.load_kg = 0;
  t.t = uniform_grid(1.0, 200);
  Simulator sim;
  const double lim = s.limits.theta_lim1;
  t.trial_theta0 = {lim - 0.06, lim - 0.01, lim + 0.04};
  t.mean.assign(t.t.size(), 0.0);
  t.theta0 = 0;
  for (double th0 : t.trial_theta0) {
    Trajectory tr;
    REQUIRE(sim.simulate(make_model(s, truth, t.experiment, t.load_kg), th0, t.t, tr).ok());
    for (std::size_t k = 0; k < tr.theta.size(); ++k) t.mean[k] += tr.theta[k] / 3.0;
    t.trials.push_back(tr.theta);
    t.theta0 += th0 / 3.0;
  }
  t.n_trials = 3;
  t.sd.assign(t.t.size(), 0.0);
  t.weight.assign(t.t.size(), 1.0 / static_cast<double>(t.t.size()));
  ConfigurationSet set(s, {t}, {false}, pool, {}, nullptr);
  const ModelPoint made{truth, {}};
  Objective uncorrected(s, set.subset({0}), pool);
  const double miss = uncorrected(truth);
  CHECK(miss > 2e-3);  // the limit bends the mean of the three starts away from the mean start
  // The residuals (each trial from its own angle) are zero at the same point.
  const Analysis a = set.analyse(made, false);
  for (double r : a.residuals[0].residual) REQUIRE(std::fabs(r) < 1e-7);
  set.set_spread_correction(a);
  Objective corrected(s, set.subset({0}), pool);
  CHECK(corrected(truth) < 1e-7);
  // A refit from there stays there.
  LocalRunOptions local = refit_run_options();
  local.max_evaluations = 600;
  const RefitResult r = refit_step(set, made, {}, {0}, local, 0);
  CHECK(r.mae < 1e-6);
  CHECK(r.point.passive.k_m1 == Approx(truth.k_m1).epsilon(1e-3));
}

// --- consistency: the range refit behind "implausible" ----------------------------------------

namespace {

/// Six configurations of P1 made with `made` (three trials each, 2 mrad wiggles: a noise estimate).
ConfigurationSet* six_configurations(const Subject& s, ThreadPool& pool, const PassiveParams<double>& made,
                                     std::vector<FitTarget>& all) {
  all.clear();
  for (Experiment e : {Experiment::flexion_horizontal, Experiment::extension_leaned})
    for (double load : {0.0, 1.0, 2.0}) {
      FitTarget t = simulated_target(s, e, load, 3, 0.002);
      Simulator sim;
      Trajectory tr;
      REQUIRE(sim.simulate(make_model(s, made, e, load), t.theta0, t.t, tr).ok());
      // Re-centre the trials on `made`'s trajectory (simulated_target uses `truth`).
      for (std::size_t j = 0; j < t.trials.size(); ++j)
        for (std::size_t k = 0; k < t.t.size(); ++k) t.trials[j][k] += tr.theta[k] - t.mean[k];
      for (std::size_t k = 0; k < t.t.size(); ++k) {
        double m = 0;
        for (const auto& th : t.trials) m += th[k] / static_cast<double>(t.trials.size());
        t.mean[k] = m;
      }
      all.push_back(t);
    }
  return new ConfigurationSet(s, all, std::vector<bool>(all.size(), false), pool, {}, nullptr);
}

}  // namespace

TEST_CASE("step consistency: a spring beyond its range that the recordings require stays implausible",
          "[diagnose][steps][consistency]") {
  const Subject s = armfit_test::subject(1);
  ThreadPool pool(1);
  PassiveParams<double> made = truth;
  made.k_m1 = 900;  // physiological range 0-500
  std::vector<FitTarget> all;
  std::unique_ptr<ConfigurationSet> set(six_configurations(s, pool, made, all));
  LocalRunOptions local = refit_run_options();
  local.max_evaluations = 1500;
  const ConsistencyCheck c = consistency_step(*set, {made, {}}, {}, {0, 1, 2, 3, 4, 5}, 0.05, local, 1);
  REQUIRE(c.range_refit.done);
  CHECK(c.range_refit.parameters == std::vector<std::string>{"k_m1"});
  CHECK(c.range_refit.chi2_in_range > c.range_refit.chi2_free);
  CHECK(c.range_refit.p_value < c.range_refit.alpha);
  REQUIRE(c.implausible.size() == 1);
  CHECK(c.implausible[0].parameter == "k_m1");
  CHECK(c.outside_range_compatible.empty());
  CHECK_FALSE(c.consistent());
}

TEST_CASE("step consistency: held inside a range that holds the optimum the fit loses nothing, held out of it "
          "it loses significantly", "[diagnose][steps][consistency]") {
  // The range refit behind "implausible" on its own: recordings made with `truth`, judged at
  // `truth`. A range around b_m1's value costs nothing (p = 1: compatible); a range for k_m1
  // that excludes the 150 N/m that made the recordings costs a significant loss.
  const Subject s = armfit_test::subject(1);
  ThreadPool pool(1);
  std::vector<FitTarget> all;
  std::unique_ptr<ConfigurationSet> set(six_configurations(s, pool, truth, all));
  LocalRunOptions local = refit_run_options();
  local.max_evaluations = 1500;
  const ParameterLayout layout({});
  ImplausibleParameter b_m1;
  b_m1.parameter = "b_m1";
  b_m1.range_low = 0;
  b_m1.range_high = 15;
  const RangeRefit inside = range_refit(*set, {truth, {}}, layout, {0, 1, 2, 3, 4, 5}, {b_m1}, 0.025, local, 1);
  REQUIRE(inside.done);
  CHECK(inside.chi2_in_range <= inside.chi2_free * (1 + 1e-6));
  CHECK(inside.p_value > 0.5);
  ImplausibleParameter k_m1;
  k_m1.parameter = "k_m1";
  k_m1.range_low = 300;
  k_m1.range_high = 500;
  const RangeRefit outside = range_refit(*set, {truth, {}}, layout, {0, 1, 2, 3, 4, 5}, {k_m1}, 0.025, local, 1);
  REQUIRE(outside.done);
  CHECK(outside.parameters == std::vector<std::string>{"k_m1"});
  CHECK(outside.chi2_in_range > outside.chi2_free);
  CHECK(outside.p_value < 0.025);
}

TEST_CASE("step refit: the free parameters' layout packs and unpacks a model point", "[diagnose][steps]") {
  const std::size_t two = term_with_parameters(2), one = term_with_parameters(1);
  const ParameterLayout layout(with_effect({two}, one));
  REQUIRE(layout.names.size() == PassiveParams<>::size + 3);
  ModelPoint m{truth, {}};
  std::vector<double> x = layout.pack(m);
  for (std::size_t k = PassiveParams<>::size; k < x.size(); ++k) x[k] = 0.5 * layout.hi[k];
  const ModelPoint back = layout.unpack(x, m);
  CHECK(layout.pack(back) == x);
  CHECK(back.passive.k_m1 == truth.k_m1);
  CHECK(active_effects(back.effects) == with_effect({two}, one));
  CHECK(with_effect({5, 1}, 3) == std::vector<std::size_t>{1, 3, 5});
}

// --- accept ------------------------------------------------------------------------------------

TEST_CASE("step accept: a tiny p never overrides a worse cross-validated prediction", "[diagnose][steps]") {
  CHECK(accept_decision(refitted(1e-30, 0.05, 9, 0.0050, 0.0051)) == CandidateOutcome::cv_not_improved);
  CHECK(accept_decision(refitted(1e-30, 0.05, 9, 0.0050, 0.0050)) == CandidateOutcome::cv_not_improved);
  CHECK(accept_decision(refitted(1e-30, 0.05, 0, -1, -1)) == CandidateOutcome::not_cross_validated);
  CHECK(accept_decision(refitted(0.01, 0.05, 9, 0.0050, 0.0049)) == CandidateOutcome::accepted);
}

TEST_CASE("step accept: the F-test's outcome", "[diagnose][steps]") {
  CHECK(test_outcome(nested_f_test(66.3, 60.0, 69.0, 7, 2), 0.06) == CandidateOutcome::significant);
  CHECK(test_outcome(nested_f_test(66.3, 60.0, 69.0, 7, 2), 0.04) == CandidateOutcome::not_significant);
  CHECK(test_outcome(nested_f_test(66.3, 60.0, 9.0, 7, 2), 0.99) == CandidateOutcome::too_few_samples);
}

TEST_CASE("step accept: significant candidates examined most significant first", "[diagnose][steps]") {
  std::vector<CandidateResult> c = {refitted(0.2, 0.0167, 9, 1, 0.5), refitted(1e-4, 0.0167, 9, 1, 0.5),
                                    refitted(1e-6, 0.0167, 9, 1, 0.5), refitted(0.01, 0.0167, 9, 1, 0.5),
                                    refitted(1e-4, 0.0167, 9, 1, 0.5), CandidateResult{}};
  c.back().p_value = 0;  // screened only: never examined, whatever its numbers
  CHECK(significance_order(c) == std::vector<std::size_t>{2, 1, 4, 3});
}

TEST_CASE("step accept: the verdict and whether to search on", "[diagnose][steps]") {
  CHECK(final_verdict(true, true, true) == Verdict::unexplained);
  CHECK(final_verdict(false, false, true) == Verdict::unexplained);
  CHECK(final_verdict(false, true, true) == Verdict::explained);
  CHECK(final_verdict(false, true, false) == Verdict::none);
  DiagnosisOptions o;
  o.max_effects = 2;
  const std::vector<Mismatch> one = {window(Experiment::flexion_horizontal, 1, 0.2, 0.4)};
  ConsistencyCheck consistent, inconsistent;
  inconsistent.implausible.push_back({});
  CHECK(keep_searching(0, o, one, consistent, false));
  CHECK(keep_searching(1, o, {}, inconsistent, false));
  CHECK_FALSE(keep_searching(0, o, {}, consistent, false));
  CHECK_FALSE(keep_searching(2, o, one, consistent, false));
  CHECK_FALSE(keep_searching(0, o, one, consistent, true));
}

TEST_CASE("step accept: a mismatch is explained when no window of the new model overlaps it", "[diagnose][steps]") {
  std::vector<Mismatch> first = {window(Experiment::flexion_horizontal, 1, 0.2, 0.4),
                                 window(Experiment::flexion_horizontal, 1, 0.8, 1.0),
                                 window(Experiment::extension_leaned, 0, 0.2, 0.4),
                                 window(Experiment::flexion_horizontal, 2, 0.2, 0.4)};
  first[3].explained_by = "earlier";
  const std::vector<Mismatch> now = {window(Experiment::flexion_horizontal, 1, 0.35, 0.5),
                                     window(Experiment::flexion_horizontal, 2, 0.2, 0.4)};
  mark_explained(first, now, "term");
  CHECK(first[0].explained_by.empty());   // overlapped by 0.35-0.5
  CHECK(first[1].explained_by == "term");  // same configuration, no overlap
  CHECK(first[2].explained_by == "term");  // other configuration
  CHECK(first[3].explained_by == "earlier");
}

// --- the report's sentences from the recorded facts ----------------------------------------------

TEST_CASE("report: a candidate's reason from its outcome and numbers", "[diagnose][steps][report]") {
  CandidateResult c = refitted(1.2e-5, 0.05 / 3, 9, 0.006123, 0.005234);
  c.f_statistic = 12.345;
  c.cv_folds_improved = 7;
  c.outcome = CandidateOutcome::accepted;
  CHECK(candidate_reason(c) ==
        "significant (F = 12.3, p = 1.2e-05 < 0.017) and improves the cross-validated prediction "
        "(0.0061 -> 0.0052 rad, better in 7 of 9 configurations left out)");
  c.outcome = CandidateOutcome::cv_not_improved;
  CHECK(candidate_reason(c) ==
        "significant (p = 1.2e-05) but does not improve the cross-validated prediction "
        "(0.0061 -> 0.0052 rad, better in 7 of 9 configurations left out)");
  c.outcome = CandidateOutcome::not_cross_validated;
  CHECK(candidate_reason(c) == "significant (p = 1.2e-05) but not cross-validated: a simulation failed");
  c.outcome = CandidateOutcome::not_significant;
  c.p_value = 0.31;
  c.f_statistic = 1.2;
  CHECK(candidate_reason(c) == "improvement not significant (F = 1.20, p = 0.31 >= 0.017)");
  c.outcome = CandidateOutcome::too_few_samples;
  CHECK(candidate_reason(c) == "too few effective samples to test");
  c.outcome = CandidateOutcome::significant;
  CHECK(candidate_reason(c).empty());
  c.outcome = CandidateOutcome::not_refitted;
  CHECK(candidate_reason(c).empty());
}

TEST_CASE("report: the summary says what the search recorded, in order", "[diagnose][steps][report]") {
  Diagnosis d;
  ConfigurationResidual r;
  r.experiment = Experiment::flexion_horizontal;
  r.load_kg = 1;
  r.n_trials = 4;
  r.n_eff = 50;
  r.noise_dof = 30;
  r.p_value = 0.2;
  d.residuals_before = {r};
  CHECK(diagnosis_summary(d) ==
        std::vector<std::string>{"No missing physics found: the residuals of all 1 configurations are consistent "
                                 "with the trial-to-trial noise (smallest chi-square p = 0.2, before correction for "
                                 "1 tests)."});
  // The held-out experiment absorbed by the refit comes first; an interruption last.
  d.held_out_absorbed = true;
  d.interrupted = true;
  const std::vector<std::string> s = diagnosis_summary(d);
  REQUIRE(s.size() == 3);
  CHECK_THAT(s[0], Catch::StartsWith("Fitted together with the held-out configurations, the journal's model follows"));
  CHECK(s[2] == "The diagnosis was interrupted; what it reached is reported.");
  // A configuration without a noise estimate is named; with none judged, only that is said.
  r.n_trials = 1;
  d.residuals_before.push_back(r);
  CHECK(diagnosis_summary(d)[2] ==
        "Not judged: experiment 2 at 1 kg (fewer than two usable trials, so no noise estimate).");
  d.residuals_before = {r};
  d.verdict = Verdict::cannot_judge;
  REQUIRE(diagnosis_summary(d).size() == 1);
  CHECK_THAT(diagnosis_summary(d)[0],
             Catch::StartsWith("Cannot judge: no configuration has two or more usable trials (experiment 2 at 1 kg)"));
  CHECK(diagnosis_summary(Diagnosis{}).empty());
}
