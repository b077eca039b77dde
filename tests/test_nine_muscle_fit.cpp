// The nine-muscle fit (src/nine_muscle/nine_fit.hpp): recovery of known group parameters from
// free falls simulated by the nine-muscle model itself (the truth hidden from the fitter: it
// sees only the trajectories and starts from the data file's defaults), independence of the
// thread count, the group expansion and the parameters file.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "io/input_error.hpp"
#include "io/subject_file.hpp"
#include "nine_muscle/nine_fit.hpp"
#include "nine_muscle/nine_params_file.hpp"
#include "file_text.hpp"

namespace {

using namespace armfit::nine_muscle;

const std::string data_file = ARMFIT_SOURCE_DIR "/data/elbow-nine-muscles.yaml";

const MuscleData& data() {
  static const MuscleData d = read_muscle_data(data_file);
  return d;
}

const armfit::Subject& subject() {
  static const armfit::Subject s = armfit::load_subject(ARMFIT_SOURCE_DIR "/data/P1.yaml").subject;
  return s;
}

// The hidden truth: every group away from the defaults.
GroupParams truth() {
  GroupParams g;
  g.log_kappa_flexors = 0.6;
  g.log_kappa_extensors = -0.4;
  g.log_eta = 0.9;
  g.b_arm = 0.08;
  g.K_lig = 0.8;
  g.b_lig = 0.3;
  return g;
}

// Targets as the recordings stage makes them (t from 0 at `rate`, equal weights), their mean
// the truth's own trajectory plus optional white noise of `noise_sd` rad: the two 0-kg
// configurations of experiments 2 and 3 (experiment 2 from the subject's theta_lim1, 3 from
// 45 deg) and experiment 2 with 1 kg.
std::vector<armfit::FitTarget> simulated_targets(const GroupParams& g, double noise_sd, double window_s = 1.0,
                                                 double rate = 100) {
  const std::vector<bool> flexor = flexor_mask(data());
  const NinePassiveParams p = expand(g, NinePassiveParams{}, flexor);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<armfit::FitTarget> targets;
  const std::pair<armfit::Experiment, double> configs[] = {{armfit::Experiment::flexion_horizontal, 0.0},
                                                           {armfit::Experiment::extension_leaned, 0.0},
                                                           {armfit::Experiment::flexion_horizontal, 1.0}};
  for (const auto& [e, load] : configs) {
    armfit::FitTarget t;
    t.experiment = e;
    t.load_kg = load;
    t.theta0 = armfit::nominal_theta0(e, subject().limits.theta_lim1);
    const auto n = static_cast<std::size_t>(std::lround(window_s * rate)) + 1;
    for (std::size_t k = 0; k < n; ++k) t.t.push_back(static_cast<double>(k) / rate);
    NineMuscleSimulator sim;
    const NineConfigurationFit r =
        simulate_free_fall(sim, make_nine_muscle_model(data(), subject(), e, load, p), t.theta0, t.t);
    REQUIRE(r.ok);
    t.mean = r.theta;
    if (noise_sd > 0)
      for (double& v : t.mean) v += noise_sd * noise(rng);
    t.sd.assign(n, noise_sd);
    t.weight.assign(n, 1.0 / static_cast<double>(n));
    t.n_trials = 1;
    targets.push_back(std::move(t));
  }
  return targets;
}

NineFitOptions quick_options(std::size_t evaluations) {
  NineFitOptions o;
  o.local.algorithm = armfit::FitAlgorithm::nelder_mead;
  o.local.max_evaluations = evaluations;
  o.local.ftol_rel = 1e-7;
  o.local.xtol_rel = 1e-7;
  o.max_restarts = 2;
  return o;
}

}  // namespace

TEST_CASE("nine-muscle groups: flexors by the data's moment arms, factors applied per group", "[nine_muscle][fit]") {
  const MuscleData& d = data();
  const std::vector<bool> flexor = flexor_mask(d);
  REQUIRE(flexor.size() == d.muscles.size());
  // Independent of path_state: the data file's own tabulated moment arm at 90 deg.
  for (std::size_t i = 0; i < d.muscles.size(); ++i) {
    const ComputedTable& c = d.computed[i];
    bool checked = false;
    for (std::size_t k = 0; k < c.flexion_deg.size(); ++k)
      if (std::fabs(c.flexion_deg[k] - 90) < 1e-9) {
        CHECK(flexor[i] == (c.moment_arm_m[k] > 0));
        checked = true;
      }
    CHECK(checked);
    CHECK(flexor[i] == (d.muscles[i].name.rfind("TRI", 0) != 0));  // the triceps heads extend
  }
  const GroupParams g = truth();
  const NinePassiveParams p = expand(g, NinePassiveParams{}, flexor);
  for (std::size_t i = 0; i < d.muscles.size(); ++i) {
    const double factor = std::exp(flexor[i] ? g.log_kappa_flexors : g.log_kappa_extensors);
    CHECK(p.kappa[i] == Approx(NinePassiveParams::default_kappa * factor).epsilon(1e-14));
    CHECK(p.eta[i] == Approx(NinePassiveParams::default_eta * std::exp(g.log_eta)).epsilon(1e-14));
  }
  CHECK(p.b_arm == g.b_arm);
  CHECK(p.K_lig == g.K_lig);
  CHECK(p.b_lig == g.b_lig);
  CHECK(p.w_lig == NinePassiveParams{}.w_lig);
  const std::string s = fitted_fixed_statement(d, flexor);
  CHECK(s.find("fitted: ") == 0);
  CHECK(s.find("fixed at the data file's defaults: ") != std::string::npos);
}

TEST_CASE("nine-muscle parameters file: written values read back bit for bit", "[nine_muscle][fit]") {
  const std::vector<bool> flexor = flexor_mask(data());
  const GroupParams g = truth();
  const NinePassiveParams p = expand(g, NinePassiveParams{}, flexor);
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("armfit_nine_params_" + std::to_string(::getpid()) + ".yaml");
  armfit_test::write(file, format_nine_params_yaml(p, g, data(), flexor, "P1", "fitted: x; fixed at y", "a test"));
  const NinePassiveParams q = load_nine_params(file, data());
  CHECK(q.kappa == p.kappa);
  CHECK(q.eta == p.eta);
  CHECK(q.b_arm == p.b_arm);
  CHECK(q.K_lig == p.K_lig);
  CHECK(q.w_lig == p.w_lig);
  CHECK(q.b_lig == p.b_lig);
  armfit_test::write(file, "model: two-muscle\n");
  CHECK_THROWS_WITH(load_nine_params(file, data()), Catch::Contains("model: nine-muscle"));
  // A two-muscle parameters file (no model key) is refused as such, naming the key.
  armfit_test::write(file, armfit_test::read(ARMFIT_SOURCE_DIR "/data/P1.table3.yaml"));
  CHECK_THROWS_AS(load_nine_params(file, data()), armfit::InputError);
  CHECK_THROWS_WITH(load_nine_params(file, data()), Catch::Contains("model: missing"));
  // A muscle left out is named.
  std::string text = format_nine_params_yaml(p, g, data(), flexor, "P1", "s", "n");
  text.erase(text.find("  BRA:"), text.find('\n', text.find("  BRA:")) - text.find("  BRA:") + 1);
  armfit_test::write(file, text);
  CHECK_THROWS_WITH(load_nine_params(file, data()), Catch::Contains("muscles.BRA: missing"));
  std::filesystem::remove(file);
}

TEST_CASE("nine-muscle objective: 1 and 2 threads give bit-identical MAEs and trajectories", "[nine_muscle][fit]") {
  const auto targets = simulated_targets(truth(), 0.0, 0.5);
  armfit::ThreadPool one(1), two(2);
  NineObjective a(data(), subject(), targets, one), b(data(), subject(), targets, two);
  GroupParams g;  // the defaults: not the truth, so every MAE is > 0
  std::vector<NineConfigurationFit> ra, rb;
  const double ma = a.evaluate(g, ra), mb = b.evaluate(g, rb);
  CHECK(ma > 1e-4);
  CHECK(ma == mb);
  REQUIRE(ra.size() == rb.size());
  for (std::size_t i = 0; i < ra.size(); ++i) {
    CHECK(ra[i].mae == rb[i].mae);
    CHECK(ra[i].theta == rb[i].theta);
  }
  // A short fit takes the same path on either pool.
  const NineFitResult fa = fit_nine_muscle(a, quick_options(25)), fb = fit_nine_muscle(b, quick_options(25));
  CHECK(fa.mae == fb.mae);
  CHECK(fa.params.as_array() == fb.params.as_array());
  CHECK(fa.evaluations == fb.evaluations);
}

TEST_CASE("nine-muscle fit recovers hidden group parameters from its own free falls", "[nine_muscle][fit][no_asan]") {
  const GroupParams hidden = truth();
  armfit::ThreadPool pool(2);
  SECTION("noise-free") {
    NineObjective objective(data(), subject(), simulated_targets(hidden, 0.0), pool);
    CHECK(objective(GroupParams{}) > 1e-3);  // the defaults do not fit
    const NineFitResult fit = fit_nine_muscle(objective, quick_options(600));
    INFO("fitted " << fit.params.log_kappa_flexors << " " << fit.params.log_kappa_extensors << " "
                   << fit.params.log_eta << " " << fit.params.b_arm << " " << fit.params.K_lig << " " << fit.params.b_lig << ", MAE " << fit.mae
                   << " after " << fit.evaluations);
    // Measured 2026-12-18: MAE 1.8e-9 rad, every group within 1e-5 of the truth.
    CHECK(fit.mae < 2e-5);
    CHECK(fit.params.log_kappa_flexors == Approx(hidden.log_kappa_flexors).margin(0.005));
    CHECK(fit.params.log_kappa_extensors == Approx(hidden.log_kappa_extensors).margin(0.01));
    CHECK(fit.params.log_eta == Approx(hidden.log_eta).margin(0.005));
    CHECK(fit.params.b_arm == Approx(hidden.b_arm).margin(0.0005));
    CHECK(fit.params.K_lig == Approx(hidden.K_lig).margin(0.005));
    CHECK(fit.params.b_lig == Approx(hidden.b_lig).margin(0.005));
  }
  SECTION("with noise of 0.3 deg") {
    const double sd = 0.3 * M_PI / 180;
    NineObjective objective(data(), subject(), simulated_targets(hidden, sd), pool);
    const double at_truth = objective(hidden);
    const NineFitResult fit = fit_nine_muscle(objective, quick_options(600));
    INFO("fitted " << fit.params.log_kappa_flexors << " " << fit.params.log_kappa_extensors << " "
                   << fit.params.log_eta << " " << fit.params.b_arm << " " << fit.params.K_lig << " " << fit.params.b_lig << ", MAE " << fit.mae
                   << ", at the truth " << at_truth);
    // The noise's own MAE is sd sqrt(2/pi); the fit reaches it (not much below: it cannot fit noise).
    CHECK(at_truth == Approx(sd * std::sqrt(2 / M_PI)).epsilon(0.15));
    CHECK(fit.mae <= at_truth * 1.0001);
    CHECK(fit.mae > 0.9 * at_truth);
    // Measured 2026-12-18: 0.599, -0.425, 0.905, 0.0801, 0.806 against 0.6, -0.4, 0.9, 0.08, 0.8.
    CHECK(fit.params.log_kappa_flexors == Approx(hidden.log_kappa_flexors).margin(0.08));
    CHECK(fit.params.log_kappa_extensors == Approx(hidden.log_kappa_extensors).margin(0.15));
    CHECK(fit.params.log_eta == Approx(hidden.log_eta).margin(0.08));
    CHECK(fit.params.b_arm == Approx(hidden.b_arm).margin(0.008));
    CHECK(fit.params.K_lig == Approx(hidden.K_lig).margin(0.08));
    CHECK(fit.params.b_lig == Approx(hidden.b_lig).margin(0.1));
  }
}
