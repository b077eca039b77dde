// Fitted per-experiment parameters (ParamSpec::per_experiment with fitted): the catalogue
// lists one parameter per experiment (phi_exp1..3), the refit's layout frees those of the
// experiments among the configurations fitted and holds the others at zero, a term that
// contains another (terms/registry.hpp, Containments) replaces it instead of being fitted
// beside it, and the screen neither proposes the contained term next to its container nor
// loses its value when proposing the container.
#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "armfit/effects.hpp"
#include "diagnose/parameter_layout.hpp"
#include "diagnose/screening.hpp"
#include "diagnose/step_test.hpp"

using namespace armfit;

namespace {

std::size_t per_experiment_term() { return find_effect("orientation_per_experiment"); }
std::size_t shared_term() { return find_effect("orientation_offset"); }
std::size_t slot(int experiment) { return effect_catalogue()[per_experiment_term()].all.at(0).index + experiment - 1; }

const PassiveParams<double> passive{0.3, 150, 1, 150, 1, 10, 0.5};

}  // namespace

TEST_CASE("per-experiment parameters: the layout frees one per fitted experiment and holds the rest at 0",
          "[diagnose][per_experiment]") {
  const std::size_t e = per_experiment_term();
  REQUIRE(e < effect_count);
  const std::size_t n7 = PassiveParams<>::size;

  // All three experiments fitted: three free parameters, nothing held.
  const ParameterLayout all({e});
  REQUIRE(all.size() == n7 + 3);
  CHECK(all.names[n7] == "phi_exp1");
  CHECK(all.names[n7 + 2] == "phi_exp3");
  CHECK(all.held.empty());
  ModelPoint m{passive, {}};
  std::vector<double> x = all.pack(m);
  x[n7] = 0.031;
  x[n7 + 1] = -0.017;
  x[n7 + 2] = 0.0049;
  const ModelPoint back = all.unpack(x, m);
  CHECK(all.pack(back) == x);  // bit-exact round trip
  CHECK(back.effects.as_array()[slot(1)] == 0.031);
  CHECK(back.effects.as_array()[slot(2)] == -0.017);
  CHECK(back.effects.as_array()[slot(3)] == 0.0049);
  CHECK(back.effects["phi_exp2"] == -0.017);

  // Experiment 1 held out: its value is not a parameter of the fit and is held at 0, even
  // when the start (a screen's estimate from every configuration) had a value there.
  const ParameterLayout two_three({e}, {Experiment::flexion_horizontal, Experiment::extension_leaned});
  REQUIRE(two_three.size() == n7 + 2);
  CHECK(two_three.names[n7] == "phi_exp2");
  CHECK(two_three.names[n7 + 1] == "phi_exp3");
  REQUIRE(two_three.held == std::vector<std::size_t>{slot(1)});
  CHECK(two_three.held_names == std::vector<std::string>{"phi_exp1"});
  ModelPoint start = back;  // phi_exp1 = 0.031 in the start
  std::vector<double> y = two_three.pack(start);
  REQUIRE(y.size() == n7 + 2);
  CHECK(y[n7] == -0.017);
  y[n7 + 1] = 0.02;
  const ModelPoint held = two_three.unpack(y, start);
  CHECK(held.effects.as_array()[slot(1)] == 0.0);
  CHECK(held.effects.as_array()[slot(2)] == -0.017);
  CHECK(held.effects.as_array()[slot(3)] == 0.02);
  CHECK(two_three.pack(held) == y);

  // The experiments of some configurations, each once.
  FitTarget a, b, c;
  a.experiment = Experiment::extension_leaned;
  b.experiment = Experiment::flexion_horizontal;
  c.experiment = Experiment::extension_leaned;
  CHECK(experiments_of({a, b, c}) ==
        std::vector<Experiment>{Experiment::flexion_horizontal, Experiment::extension_leaned});
  // A shared parameter is free whatever the experiments.
  CHECK(ParameterLayout({shared_term()}, {Experiment::extension_leaned}).size() == n7 + 1);
}

TEST_CASE("per-experiment parameters: a containing term replaces the contained one, counted by its net parameters",
          "[diagnose][per_experiment]") {
  const std::size_t wide = per_experiment_term(), narrow = shared_term();
  REQUIRE(effect_catalogue()[wide].contains == narrow);
  // Adding the per-experiment term to a model with the shared one drops the shared one.
  CHECK(with_effect({0, narrow}, wide) == std::vector<std::size_t>{0, wide});
  // The other way round nothing is dropped (the screen does not propose it, below).
  CHECK(with_effect({wide}, narrow) == std::vector<std::size_t>{narrow, wide});
  // The F-test's added parameters as the diagnosis counts them: the fit's free parameters
  // with the term minus those without it. Shared offset in the base, experiments 2 and 3
  // fitted: 2 - 1 = 1 added; all three fitted: 3 - 1 = 2; from the journal's model: 3.
  const std::vector<Experiment> two_three{Experiment::flexion_horizontal, Experiment::extension_leaned};
  CHECK(ParameterLayout(with_effect({narrow}, wide), two_three).size() - ParameterLayout({narrow}, two_three).size() ==
        1);
  CHECK(ParameterLayout(with_effect({narrow}, wide)).size() - ParameterLayout({narrow}).size() == 2);
  CHECK(ParameterLayout(with_effect({}, wide)).size() - ParameterLayout({}).size() == 3);
  // Nothing added, nothing tested (no division by q = 0).
  CHECK_FALSE(nested_f_test(10.0, 9.0, 100.0, 8, 0).testable());
}

TEST_CASE("per-experiment parameters: the screen keeps the contained term out and folds its value in",
          "[diagnose][per_experiment]") {
  const std::size_t wide = per_experiment_term(), narrow = shared_term();
  const Eigen::Index rows = 300;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n01;
  const auto random_matrix = [&](Eigen::Index cols) {
    Eigen::MatrixXd m(rows, cols);
    for (Eigen::Index i = 0; i < rows; ++i)
      for (Eigen::Index j = 0; j < cols; ++j) m(i, j) = n01(rng);
    return m;
  };
  ScreeningProblem p;
  p.base = random_matrix(static_cast<Eigen::Index>(PassiveParams<>::size + 1));  // + the shared offset's column
  for (std::size_t e = 0; e < effect_count; ++e)
    p.effect_columns.push_back(random_matrix(static_cast<Eigen::Index>(effect_catalogue()[e].n_params)));
  // dM: 0.01 rad more in experiment 2, 0.02 in experiment 3 than the model's.
  p.design.y = 0.01 * p.effect_columns[wide].col(1) + 0.02 * p.effect_columns[wide].col(2);
  p.design.w_sqrt = Eigen::VectorXd::Constant(rows, 1.0);
  p.design.total = p.design.y.squaredNorm();
  p.row_config.assign(static_cast<std::size_t>(rows), 0);
  p.row_sample.assign(static_cast<std::size_t>(rows), 0);

  ModelPoint shared_on{passive, {}};
  shared_on.effects["phi"] = 0.005;
  const std::vector<CandidateScore> ranked = screen_candidates(p, shared_on);
  REQUIRE(!ranked.empty());
  REQUIRE(ranked[0].effect == wide);
  const auto est = ranked[0].estimate.as_array();
  // The shared value moved into every experiment's slot; the shared term off.
  CHECK(ranked[0].estimate["phi"] == 0.0);
  CHECK(est[slot(1)] == Approx(0.005).margin(1e-9));
  CHECK(est[slot(2)] == Approx(0.015).margin(1e-9));
  CHECK(est[slot(3)] == Approx(0.025).margin(1e-9));

  // With the per-experiment term in the model the shared one is no candidate.
  ModelPoint wide_on{passive, {}};
  wide_on.effects["phi_exp2"] = 0.01;
  for (const CandidateScore& c : screen_candidates(p, wide_on)) {
    CHECK(c.effect != narrow);
    CHECK(c.effect != wide);
  }
}
