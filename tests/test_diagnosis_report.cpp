// The diagnosis's outputs: the "diagnosis" object of result.json, diagnosis.md and the three
// figures, from a Diagnosis built by hand.
#include <catch2/catch.hpp>

#include "recordings/opensim_storage.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "diagnose/diagnosis.hpp"
#include "io/subject_file.hpp"
#include "report/diagnosis_figures.hpp"
#include "report/diagnosis_report.hpp"
#include "report/fit_report.hpp"
#include "report/recordings_report.hpp"

using namespace armfit;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kDeg = M_PI / 180.0;

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    // ARMFIT_KEEP_FIGURES=1 keeps the PNGs for looking at them.
    const char* keep = std::getenv("ARMFIT_KEEP_FIGURES");
    if (!(keep && *keep == '1')) {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  }
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A complete PNG: the signature, non-trivial size and the IEND chunk at the end.
bool is_complete_png(const fs::path& p) {
  if (!fs::exists(p)) return false;
  const std::string s = read_file(p);
  return s.size() > 1000 && s.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)) == 0 &&
         s.compare(s.size() - 8, 4, "IEND") == 0;
}

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

double theta_of(Experiment e, double load, double t) {
  const double theta0 = (e == Experiment::extension_vertical ? 90 : e == Experiment::flexion_horizontal ? 40 : 45) * kDeg;
  const double eq = (e == Experiment::extension_vertical ? 150 : e == Experiment::flexion_horizontal ? 95 : 125) * kDeg;
  const double w = 2 * M_PI * (1.4 - 0.2 * load), tau = 0.45 + 0.1 * load;
  return eq + (theta0 - eq) * std::exp(-t / tau) * std::cos(w * t);
}

// A configuration with a systematic bump of 4 mrad around t = 0.45 s (scaled by `bump`) on a
// noise-like wiggle, the noise of the mean 1 mrad growing with time.
ConfigurationResidual residual_of(Experiment e, double load, bool held_out, double bump) {
  ConfigurationResidual r;
  r.experiment = e;
  r.load_kg = load;
  r.held_out = held_out;
  r.n_trials = 5;
  const double duration = e == Experiment::extension_vertical ? 0.4 : 2.0;
  for (int k = 0; k * 0.005 <= duration + 1e-9; ++k) {
    const double t = k * 0.005;
    const double res = bump * 4e-3 * std::exp(-std::pow((t - 0.45) / 0.1, 2)) +
                       6e-4 * std::sin(37 * t + load) * std::cos(11 * t);
    r.t.push_back(t);
    r.measured.push_back(theta_of(e, load, t));
    r.residual.push_back(res);
    r.simulated.push_back(theta_of(e, load, t) - res);
    r.noise.push_back(1e-3 * (1 + 0.5 * t));
    r.omega.push_back((theta_of(e, load, t + 1e-4) - theta_of(e, load, t - 1e-4)) / 2e-4);
    r.zone.push_back(t > 0.4 && t < 0.6 ? 1 : 0);
    r.taut.push_back(1);
  }
  double sum = 0, chi2 = 0;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    sum += std::fabs(r.residual[i]);
    chi2 += std::pow(r.residual[i] / r.noise[i], 2);
  }
  r.tau_int = 4;
  r.mae = sum / static_cast<double>(r.t.size());
  r.n_eff = static_cast<double>(r.t.size()) / r.tau_int;
  r.chi2 = chi2 / r.tau_int;
  r.p_value = bump > 0.5 ? 2e-9 : 0.4;
  return r;
}

// dM of a joint with Coulomb friction and a cubic damping, scaled by `size`.
MomentDeviation moment_of(const ConfigurationResidual& c, double size) {
  MomentDeviation m;
  m.experiment = c.experiment;
  m.load_kg = c.load_kg;
  m.held_out = c.held_out;
  m.t = c.t;
  m.theta = c.measured;
  m.omega = c.omega;
  for (std::size_t i = 0; i < c.t.size(); ++i) {
    const double w = c.omega[i];
    m.alpha.push_back(0);
    m.dM.push_back(size * (-0.031 * std::tanh(w / 0.05) + 0.004 * w * w * w / 100) +
                   0.004 * std::sin(53 * c.t[i]));
    m.dM_noise.push_back(0.006);
  }
  return m;
}

Mismatch mismatch_of(const ConfigurationResidual& c) {
  Mismatch m;
  m.experiment = c.experiment;
  m.load_kg = c.load_kg;
  m.held_out = c.held_out;
  m.t_start = 0.3;
  m.t_end = 0.6;
  m.theta_min = 80 * kDeg;
  m.theta_max = 120 * kDeg;
  m.direction = MotionDirection::extending;
  m.zone = LimitPosition::extension_limit;
  m.taut = TautMuscles::biceps;
  m.size_rad = 0.0032;
  m.peak_rad = 0.0041;
  m.size_noise = 3.1;
  m.z = 7.5;
  m.p_value = 3e-12;
  return m;
}

AcceptedEffect friction_effect() {
  AcceptedEffect e;
  e.name = "joint_coulomb_friction";
  e.physics = "the joint has dry (Coulomb) friction";
  e.params = {{"tau_c", "N m", 0.031, 0.004, 0.023, 0.039}, {"extra", "N m", 0.5, kNaN, kNaN, kNaN}};
  e.mae_before = 0.0081;
  e.mae_after = 0.0065;
  e.validation_mae_before = 0.005;
  e.validation_mae_after = 0.0042;
  e.evidence.screening_score = 0.62;
  e.evidence.chi2_before = 1234;
  e.evidence.chi2_after = 456;
  e.evidence.n_eff = 300;
  e.evidence.added_parameters = 1;
  e.evidence.f_statistic = 12.5;
  e.evidence.p_value = 1.2e-6;
  e.evidence.alpha = 0.0167;
  e.evidence.exp1_mae_before = 0.005;
  e.evidence.exp1_mae_after = 0.0042;
  e.evidence.cv_folds = 9;
  e.evidence.cv_folds_improved = 7;
  e.evidence.cv_mae_before = 0.0061;
  e.evidence.cv_mae_after = 0.0052;
  e.passive_after = {0.07, 376, 11.9, 35.6, 1.01, 51.3, 2.79};
  return e;
}

// Configurations `configs`, the first with the mismatch; `with_effect`: one term accepted
// (residuals and dM shrink), one mismatch left unexplained with a sparse description.
Diagnosis make_diagnosis(const std::vector<std::pair<Experiment, double>>& configs, bool with_effect) {
  Diagnosis d;
  for (std::size_t k = 0; k < configs.size(); ++k) {
    const auto [e, load] = configs[k];
    const bool held_out = e == Experiment::extension_vertical;
    const ConfigurationResidual before = residual_of(e, load, held_out, k == 0 ? 1.0 : 0.2);
    d.residuals_before.push_back(before);
    d.moment_before.push_back(moment_of(before, 1.0));
    d.simulated_before.push_back(before.simulated);
    if (with_effect) {
      const ConfigurationResidual after = residual_of(e, load, held_out, k == 0 ? 0.3 : 0.05);
      d.residuals_after.push_back(after);
      d.moment_after.push_back(moment_of(after, 0.15));
      d.simulated_after.push_back(after.simulated);
    }
  }
  d.mismatches.push_back(mismatch_of(d.residuals_before.front()));
  DiagnosisRound round;
  round.mismatches = d.mismatches;
  CandidateResult best;
  best.name = "joint_coulomb_friction";
  best.screening_score = 0.62;
  best.refitted = true;
  best.mae = 0.0065;
  best.chi2 = 456;
  best.f_statistic = 12.5;
  best.p_value = 1.2e-6;
  best.validation_mae = 0.0042;
  best.cv_folds = 9;
  best.cv_folds_improved = 7;
  best.cv_mae_base = 0.0061;
  best.cv_mae = 0.0052;
  best.alpha = 0.05 / 3;
  best.accepted = with_effect;
  best.outcome = with_effect ? CandidateOutcome::accepted : CandidateOutcome::cv_not_improved;
  CandidateResult second;
  second.name = "quadratic_damping";
  second.screening_score = 0.11;
  second.refitted = true;
  second.mae = 0.0079;
  second.chi2 = 1100;
  second.f_statistic = 1.1;
  second.p_value = std::numeric_limits<double>::infinity();  // non-finite: null
  second.validation_mae = 0.0051;
  second.alpha = 0.05 / 3;
  second.outcome = CandidateOutcome::not_significant;
  CandidateResult third;
  third.name = "inertia_error";
  third.screening_score = 0.02;
  round.candidates = {best, second, third};
  d.rounds.push_back(round);
  if (with_effect) {
    d.verdict = Verdict::unexplained;
    d.effects.push_back(friction_effect());
    d.passive_after = d.effects.back().passive_after;
    d.effects_after["tau_c"] = 0.031;
    UnexplainedMismatch u;
    u.where = d.mismatches.front();
    u.description = {{"sign(theta')", -0.031, 0.5}, {"theta'^3", 0.004, 0.12}};
    u.explained_fraction = 0.62;
    d.unexplained.push_back(u);
  } else {
    d.verdict = Verdict::none;
  }
  // Parameters fitted per load disagree (an absorbed effect).
  PartitionTest load;
  load.partition = "load";
  load.groups = {{"0 kg", {376, 3.6}, {4, 1}, 8}, {"2 kg", {420, 3.1}, {5, 1}, 4}};
  d.consistency_before.partitions = {load};
  d.consistency_before.done = true;
  d.consistency_before.comparisons = 2;
  d.consistency_before.min_p = 2.5e-5;
  ParameterDisagreement g;
  g.parameter = "k_m1";
  g.group_a = "0 kg";
  g.group_b = "2 kg";
  g.value_a = 376;
  g.se_a = 4;
  g.value_b = 420;
  g.se_b = 5;
  g.z = -6.9;
  g.dof = 10.5;
  g.p_value = 2.5e-5;
  d.consistency_before.disagreements = {g};
  ImplausibleParameter imp;
  imp.parameter = "k_m2";
  imp.unit = "N/m";
  imp.value = 850;
  imp.ci_low = 800;
  imp.ci_high = 900;
  imp.range_low = 0;
  imp.range_high = 500;
  d.consistency_before.implausible = {imp};
  d.seconds = 12.5;
  return d;
}

const std::vector<std::pair<Experiment, double>> kTwoConfigs = {{Experiment::flexion_horizontal, 1.0},
                                                                {Experiment::extension_vertical, 0.0}};

}  // namespace

TEST_CASE("diagnosis report: to_string of the verdicts", "[report][diagnosis]") {
  CHECK(std::string(to_string(Verdict::none)) == "none");
  CHECK(std::string(to_string(Verdict::explained)) == "explained");
  CHECK(std::string(to_string(Verdict::unexplained)) == "unexplained");
}

TEST_CASE("diagnosis report: the diagnosis object of result.json", "[report][diagnosis]") {
  const Diagnosis d = make_diagnosis(kTwoConfigs, true);
  const json j = diagnosis_json(d);
  CHECK(j["verdict"] == "unexplained");
  CHECK(j["seconds"] == 12.5);
  CHECK(j["interrupted"] == false);
  CHECK(j["summary"] == json(diagnosis_summary(d)));

  REQUIRE(j["mismatches"].size() == 1);
  const json& m = j["mismatches"][0];
  CHECK(m["experiment"] == 2);
  CHECK(m["load_kg"] == 1.0);
  CHECK(m["held_out"] == false);
  CHECK(m["t_start"] == 0.3);
  CHECK(m["t_end"] == 0.6);
  CHECK(m["theta_min"].get<double>() == Approx(80 * kDeg));
  CHECK(m["theta_min_deg"].get<double>() == Approx(80));
  CHECK(m["theta_max_deg"].get<double>() == Approx(120));
  CHECK(m["direction"] == "extending");
  CHECK(m["zone"] == "extension limit");
  CHECK(m["taut"] == "biceps");
  CHECK(m["size_rad"] == 0.0032);
  CHECK(m["peak_rad"] == 0.0041);
  CHECK(m["size_noise"] == 3.1);
  CHECK(m["z"] == 7.5);
  CHECK(m["p_value"] == 3e-12);
  CHECK(m["explained_by"].is_null());

  REQUIRE(j["effects"].size() == 1);
  const json& e = j["effects"][0];
  CHECK(e["name"] == "joint_coulomb_friction");
  CHECK(e["physics"] == "the joint has dry (Coulomb) friction");
  REQUIRE(e["parameters"].size() == 2);
  CHECK(e["parameters"][0] == json({{"name", "tau_c"}, {"unit", "N m"}, {"value", 0.031}, {"se", 0.004},
                                    {"ci95", {0.023, 0.039}}}));
  CHECK(e["parameters"][1]["se"].is_null());
  CHECK(e["parameters"][1]["ci95"] == json::array({nullptr, nullptr}));
  CHECK(e["mae_before"] == 0.0081);
  CHECK(e["mae_after"] == 0.0065);
  CHECK(e["validation_mae_before"] == 0.005);
  CHECK(e["validation_mae_after"] == 0.0042);
  CHECK(e["fitted_with_exp1"] == false);
  CHECK(e["passive_after"]["k_m1"] == 376.0);
  CHECK(e["passive_after"].size() == 7);
  const json& v = e["evidence"];
  CHECK(v["screening_score"] == 0.62);
  CHECK(v["chi2_before"] == 1234.0);
  CHECK(v["chi2_after"] == 456.0);
  CHECK(v["n_eff"] == 300.0);
  CHECK(v["added_parameters"] == 1);
  CHECK(v["f_statistic"] == 12.5);
  CHECK(v["p_value"] == 1.2e-6);
  CHECK(v["alpha"] == 0.0167);
  CHECK(v["exp1_mae_before"] == 0.005);
  CHECK(v["exp1_mae_after"] == 0.0042);
  CHECK(v["cv_folds"] == 9);
  CHECK(v["cv_folds_improved"] == 7);
  CHECK(v["cv_mae_before"] == 0.0061);
  CHECK(v["cv_mae_after"] == 0.0052);

  REQUIRE(j["unexplained"].size() == 1);
  const json& u = j["unexplained"][0];
  CHECK(u["where"] == m);
  CHECK(u["explained_fraction"] == 0.62);
  CHECK(u["description"] == json::array({{{"term", "sign(theta')"}, {"coefficient", -0.031}, {"share", 0.5}},
                                         {{"term", "theta'^3"}, {"coefficient", 0.004}, {"share", 0.12}}}));

  REQUIRE(j["rounds"].size() == 1);
  CHECK(j["rounds"][0]["mismatches"] == 1);
  const json& c = j["rounds"][0]["candidates"];
  REQUIRE(c.size() == 3);
  CHECK(c[0]["name"] == "joint_coulomb_friction");
  CHECK(c[0]["accepted"] == true);
  CHECK(c[0]["refitted"] == true);
  CHECK(c[0]["mae"] == 0.0065);
  CHECK(c[0]["chi2"] == 456.0);
  CHECK(c[0]["f_statistic"] == 12.5);
  CHECK(c[0]["validation_mae"] == 0.0042);
  CHECK(c[0]["cv_folds"] == 9);
  CHECK(c[0]["cv_folds_improved"] == 7);
  CHECK(c[0]["cv_mae_base"] == 0.0061);
  CHECK(c[0]["cv_mae"] == 0.0052);
  CHECK(c[2]["cv_mae"].is_null());  // not cross-validated
  const json& k = j["consistency_before"];
  CHECK(k["done"] == true);
  CHECK(k["consistent"] == false);
  CHECK(k["comparisons"] == 2);
  REQUIRE(k["disagreements"].size() == 1);
  CHECK(k["disagreements"][0]["parameter"] == "k_m1");
  CHECK(k["disagreements"][0]["z"] == -6.9);
  CHECK(k["disagreements"][0]["dof"] == 10.5);
  REQUIRE(k["implausible"].size() == 1);
  CHECK(k["implausible"][0]["physiological_range"][1] == 500.0);
  CHECK(k["partitions"][0]["groups"][1]["label"] == "2 kg");
  CHECK(k["partitions"][0]["groups"][1]["values"][0] == 420.0);
  CHECK(j["consistency_after"]["done"] == false);
  CHECK(c[0]["reason"] == "significant (F = 12.5, p = 1.2e-06 < 0.017) and improves the cross-validated "
                         "prediction (0.0061 -> 0.0052 rad, better in 7 of 9 configurations left out)");
  CHECK(c[2]["reason"] == "");  // screened only
  CHECK(c[1]["p_value"].is_null());  // infinite
  CHECK(c[2]["refitted"] == false);
  CHECK(c[2]["mae"].is_null());  // not refitted: no numbers
  CHECK(c[2]["screening_score"] == 0.02);

  REQUIRE(j["configurations"].size() == 2);
  const json& c0 = j["configurations"][0];
  CHECK(c0["experiment"] == 2);
  CHECK(c0["load_kg"] == 1.0);
  CHECK(c0["held_out"] == false);
  CHECK(c0["n_trials"] == 5);
  CHECK(c0["tau_int"] == 4.0);
  CHECK(c0["n_eff"].get<double>() == Approx(d.residuals_before[0].n_eff));
  CHECK(c0["chi2_before"].get<double>() == Approx(d.residuals_before[0].chi2));
  CHECK(c0["p_value_before"] == 2e-9);
  CHECK(c0["mae_before"].get<double>() == Approx(d.residuals_before[0].mae));
  CHECK(c0["mae_after"].get<double>() == Approx(d.residuals_after[0].mae));
  CHECK(c0["chi2_after"].get<double>() < c0["chi2_before"].get<double>());
  CHECK(j["configurations"][1]["held_out"] == true);
  CHECK(j["configurations"][1]["experiment"] == 1);

  // Written as text, non-finite numbers are null too (never NaN or Infinity).
  Diagnosis bad = d;
  bad.mismatches[0].z = kNaN;
  bad.seconds = std::numeric_limits<double>::infinity();
  const std::string text = diagnosis_json(bad).dump();
  CHECK_FALSE(contains(text, "NaN"));
  CHECK_FALSE(contains(text, "nfinity"));
  CHECK(json::parse(text)["mismatches"][0]["z"].is_null());
  CHECK(json::parse(text)["seconds"].is_null());
}

TEST_CASE("diagnosis report: no effect, no configurations after", "[report][diagnosis]") {
  const Diagnosis d = make_diagnosis(kTwoConfigs, false);
  const json j = diagnosis_json(d);
  CHECK(j["verdict"] == "none");
  CHECK(j["effects"].empty());
  CHECK(j["unexplained"].empty());
  CHECK(j["configurations"][0]["mae_after"].is_null());
  CHECK(j["configurations"][0]["chi2_after"].is_null());
  CHECK(j["rounds"][0]["candidates"][0]["accepted"] == false);

  const json empty = diagnosis_json(Diagnosis{});
  CHECK(empty["verdict"] == "none");
  for (const char* key : {"mismatches", "effects", "unexplained", "rounds", "configurations", "summary"}) {
    INFO(key);
    CHECK(empty[key].is_array());
    CHECK(empty[key].empty());
  }
}

TEST_CASE("diagnosis report: diagnosis.md", "[report][diagnosis]") {
  const Diagnosis d = make_diagnosis(kTwoConfigs, true);
  const std::string md = format_diagnosis_text(d, "P1");
  INFO(md);
  CHECK(md.rfind("# P1: diagnosis of the model mismatch\n", 0) == 0);
  CHECK(contains(md, "**Verdict: unexplained**"));
  CHECK(contains(md, "| exp 2, 1 kg | 5 | 100 | 0.715 | 2.0e-09 | 0.55 | 0.107 | 0.32 |\n"));
  const std::vector<std::string> summary = diagnosis_summary(d);
  REQUIRE_FALSE(summary.empty());
  for (const std::string& s : summary) CHECK(contains(md, "- " + s + "\n"));
  // The mismatch row: configuration, window, angles, direction, zone, taut, size in mrad and noise units, p.
  CHECK(contains(md, "| exp 2, 1 kg | 0.30-0.60 | 80.0-120.0 | extending | extension limit | biceps | 3.20 | 3.1 "
                     "| 4.10 | 7.5 | 3.0e-12 | not explained |"));
  // The accepted term with its parameters, MAE, validation and evidence.
  CHECK(contains(md, "### 1. joint_coulomb_friction: the joint has dry (Coulomb) friction"));
  CHECK(contains(md, "| tau_c [N m] | 0.031 | 0.004 | [0.023, 0.039] |"));
  CHECK(contains(md, "| extra [N m] | 0.5 | n/a | [n/a, n/a] |"));
  CHECK(contains(md, "MAE on the fitted configurations: 8.10 -> 6.50 mrad"));
  CHECK(contains(md, "cross-validation, each of 9 configurations predicted from a fit without it: mean MAE "
                     "6.10 -> 5.20 mrad (better in 7 of 9)"));
  CHECK(contains(md, "experiment 1, held out: MAE 5.00 -> 4.20 mrad"));
  CHECK(contains(md, "chi2 1234 -> 456 over 300 effective samples"));
  CHECK(contains(md, "F = 12.5 for 1 added parameter, p = 1.2e-06 (alpha 0.0167"));
  CHECK(contains(md, "k_m1 = 376"));
  // The candidates of the round.
  CHECK(contains(md, "Round 1 (1 mismatch):"));
  // Do the parameters agree: the disagreement and the implausible value.
  CHECK(contains(md, "With the fitted model: 2 pairwise comparisons of parameters that both groups determine; 1 differs:"));
  CHECK(contains(md, "| k_m1 | 0 kg | 376 +- 4 | 2 kg | 420 +- 5 | -6.9 | 2.5e-05 |"));
  CHECK(contains(md, "- k_m2 = 850 N/m (95 % interval 800 to 900) lies outside its physiological range 0-500."));
  CHECK(contains(md, "With the accepted terms: not tested (too few configurations to split)."));
  CHECK(contains(md, "| joint_coulomb_friction | 0.62 | 6.50 | 12.5 | 1.2e-06 | 4.20 | 6.10 -> 5.20 mrad | yes | significant (F = 12.5, p = 1.2e-06 < 0.017) and improves the cross-validated prediction "
                     "(0.0061 -> 0.0052 rad, better in 7 of 9 configurations left out) |"));
  CHECK(contains(md, "| quadratic_damping | 0.11 | 7.90 | 1.1 | n/a | 5.10 | - | no | improvement not significant (F = 1.10, p = inf >= 0.017) |"));
  CHECK(contains(md, "| inertia_error | 0.02 | - | - | - | - | - | no | - |"));
  // The unexplained mismatch as a formula.
  CHECK(contains(md, "dM(t) ~ -0.031 sign(theta') + 0.004 theta'^3 (explains 62 %)"));
  CHECK(contains(md, "Share of each term: sign(theta') 50 %, theta'^3 12 %."));
  CHECK(sparse_formula(d.unexplained[0]) == "dM(t) ~ -0.031 sign(theta') + 0.004 theta'^3 (explains 62 %)");
  CHECK(md.back() == '\n');
  // No wall time: the report is the same between runs.
  Diagnosis slower = d;
  slower.seconds = 99;
  CHECK(format_diagnosis_text(slower, "P1") == md);

  Diagnosis none = make_diagnosis(kTwoConfigs, false);
  none.rounds[0].candidates[2].name = "inertia|error";
  const std::string md_none = format_diagnosis_text(none, "P1");
  INFO(md_none);
  CHECK(contains(md_none, "**Verdict: none** - no term of the catalogue improves the fit significantly."));
  CHECK(contains(md_none, "| configuration | trials | n_eff | chi2/n_eff | p | MAE [mrad] |\n"));
  CHECK(contains(md_none, "| exp 2, 1 kg | 5 | 100 | 0.715 | 2.0e-09 | 0.55 |\n"));
  CHECK(contains(md_none, "## Accepted terms\n\nNone."));
  CHECK(contains(md_none, "| inertia\\|error |"));  // '|' escaped in a table cell
  CHECK(contains(md_none, "| no | significant (p = 1.2e-06) but does not improve the cross-validated prediction "
                          "(0.0061 -> 0.0052 rad, better in 7 of 9 configurations left out) |"));
  CHECK_FALSE(contains(md_none, "dM(t) ~"));
  UnexplainedMismatch bare;
  CHECK(sparse_formula(bare) == "dM(t): no term of the library describes it");
  CHECK_NOTHROW(format_diagnosis_text(Diagnosis{}, "empty"));
}

TEST_CASE("diagnosis figures: three complete PNGs, with and without an accepted term",
          "[report][diagnosis]") {
  TempDir dir("armfit_diagnosis_figures");
  const std::set<std::string> expected(std::begin(diagnosis_figure_names), std::end(diagnosis_figure_names));
  REQUIRE(expected.size() == 3);
  for (bool with_effect : {true, false}) {
    const fs::path out = dir.path / (with_effect ? "effect" : "none");
    fs::create_directories(out);
    REQUIRE_NOTHROW(write_diagnosis_figures(out, make_diagnosis(kTwoConfigs, with_effect), "P1"));
    CHECK(names_in(out) == expected);  // and no temporary left behind
    for (const std::string& f : expected) {
      INFO(out / f);
      CHECK(is_complete_png(out / f));
    }
  }
  // The whole protocol: three rows of experiments, three loads, one configuration missing.
  const fs::path full = dir.path / "full";
  fs::create_directories(full);
  std::vector<std::pair<Experiment, double>> all;
  for (Experiment e : {Experiment::flexion_horizontal, Experiment::extension_leaned, Experiment::extension_vertical})
    for (double load : {0.0, 1.0, 2.0})
      if (!(e == Experiment::extension_vertical && load == 2.0)) all.emplace_back(e, load);
  REQUIRE_NOTHROW(write_diagnosis_figures(full, make_diagnosis(all, true), "P1"));
  for (const std::string& f : expected) {
    INFO(full / f);
    CHECK(is_complete_png(full / f));
  }
  // Interrupted before anything was computed: the files still say so.
  const fs::path empty = dir.path / "empty";
  fs::create_directories(empty);
  Diagnosis nothing;
  nothing.interrupted = true;
  REQUIRE_NOTHROW(write_diagnosis_figures(empty, nothing, "P1"));
  CHECK(names_in(empty) == expected);
  for (const std::string& f : expected) CHECK(is_complete_png(empty / f));
}

TEST_CASE("diagnosis report: result.json and the results folder", "[report][diagnosis]") {
  FitReport r;
  r.subject = "P1";
  r.subject_file = "P1.yaml";
  const json without = json::parse(format_result_json(r));
  CHECK(without.contains("diagnosis"));
  CHECK(without["diagnosis"].is_null());
  CHECK_FALSE(without["timing"].contains("diagnosis_wall_s"));

  const Diagnosis d = make_diagnosis(kTwoConfigs, true);
  r.diagnosis = &d;
  json with = json::parse(format_result_json(r));
  // A term was accepted: the final model's file and, per configuration, its rest angle
  // (null here: no recordings in this report) and trajectory CSV.
  const json final_model = with["diagnosis"]["final_model"];
  REQUIRE(final_model.is_object());
  CHECK(final_model["params"] == "params.final.yaml");
  CHECK(final_model["terms"] == json::array({"joint_coulomb_friction"}));
  REQUIRE(final_model["configs"].size() == d.residuals_after.size());
  CHECK(final_model["configs"][0]["theta0"].is_null());
  with["diagnosis"].erase("final_model");
  json expected = diagnosis_json(d);
  expected.erase("seconds");  // a wall time: in "timing", so the rest is reproducible
  CHECK(with["diagnosis"] == expected);
  CHECK(with["timing"]["diagnosis_wall_s"] == 12.5);
  json a = with, b = without;
  a.erase("diagnosis");
  b.erase("diagnosis");
  a["timing"].erase("diagnosis_wall_s");
  // The steps' wall times (none recorded in this hand-made diagnosis): an object.
  CHECK(a["timing"]["diagnosis_steps_s"] == json::object());
  a["timing"].erase("diagnosis_steps_s");
  CHECK(a == b);  // nothing else changes

  // write_fit_report with one fitted configuration writes the diagnosis's files.
  TempDir dir("armfit_diagnosis_results");
  const ConfigurationResidual& c = d.residuals_before[0];
  FitTarget t;
  t.experiment = c.experiment;
  t.load_kg = c.load_kg;
  t.t = c.t;
  t.mean = c.measured;
  t.sd.assign(c.t.size(), 0.01);
  t.n_trials = c.n_trials;
  ConfigurationFit f;
  f.trajectory.theta = c.simulated;
  f.mae = c.mae;
  r.fitted.targets = {t};
  r.fitted.fits = {f};
  r.fitted.mae = c.mae;
  r.validation.mae = kNaN;
  REQUIRE_NOTHROW(write_fit_report(dir.path, r));
  const std::set<std::string> names = names_in(dir.path);
  for (const char* f_name : {"params.yaml", "result.json", "fit.png", "fit_exp2_1kg.csv", "fit_exp2_1kg.sto",
                             "diagnosis.md", "diagnosis_residuals.png", "diagnosis_moment.png", "diagnosis_fit.png"}) {
    INFO(f_name);
    CHECK(names.count(f_name) == 1);
  }
  // The final model (a term was accepted): its parameters file and one CSV per configuration.
  CHECK(names.count("params.final.yaml") == 1);
  for (const ConfigurationResidual& rc : d.residuals_after) {
    const std::string csv = "final_" + armfit::configuration_stem(rc.experiment, rc.load_kg) + ".csv";
    INFO(csv);
    CHECK(names.count(csv) == 1);
  }
  CHECK(names.size() == 10 + d.residuals_after.size());
  // The STO holds the fitted motion as OpenSim's elbow_flex coordinate, readable as an angle recording.
  const armfit::StorageTable sto = armfit::read_storage(dir.path / "fit_exp2_1kg.sto");
  CHECK(sto.labels == std::vector<std::string>{"time", "elbow_flex", "measured_elbow_flex", "measured_elbow_flex_sd"});
  CHECK_FALSE(sto.in_degrees);
  const armfit::AngleRecording fitted = armfit::storage_angle(sto);
  CHECK(fitted.angle_column == "elbow_flex");
  const armfit::ModelParams m = armfit::load_model_params(dir.path / "params.final.yaml");
  CHECK(m.passive.as_array() == d.passive_after.as_array());
  CHECK(m.effects.as_array() == d.effects_after.as_array());
  CHECK(m.terms == std::vector<std::string>{"joint_coulomb_friction"});
  CHECK(read_file(dir.path / "diagnosis.md") == format_diagnosis_text(d, "P1"));
  CHECK(json::parse(read_file(dir.path / "result.json"))["diagnosis"]["verdict"] == "unexplained");
}
