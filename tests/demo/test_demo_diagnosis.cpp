// The diagnosis on the demo datasets (data/demo): each hides one catalogue term, or none.
// For each: the right name comes first (or the verdict is "none"), the fitted magnitude's
// 95 % interval holds the hidden truth, and the MAE improves. The truths are read here, by
// the test, never by the diagnosis.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include <unistd.h>

#include "armfit/effects.hpp"
#include "io/subject_file.hpp"
#include "pipeline/subject_fit.hpp"
#include "synth/truth_file.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The results folders of this process, removed when it exits (a failing check's message
// carries the verdict and the summary; `armfit_cli diagnose` rewrites the folder).
struct RemovedAtExit {
  std::vector<fs::path> dirs;
  ~RemovedAtExit() {
    for (const fs::path& d : dirs) {
      std::error_code ec;
      fs::remove_all(d, ec);
    }
  }
};

fs::path demo_out_dir(const std::string& name, const std::vector<std::string>& excluded = {}) {
  static RemovedAtExit removed;
  // Per process: two test runs at once (a release and a sanitizer build) must not share it.
  const fs::path dir = fs::temp_directory_path() / ("armfit_demo_test_" + std::to_string(::getpid()) + "_" + name +
                                                    (excluded.empty() ? "" : "_excluded"));
  if (std::find(removed.dirs.begin(), removed.dirs.end(), dir) == removed.dirs.end()) removed.dirs.push_back(dir);
  return dir;
}

json run_subject(const fs::path& subject_file, const fs::path& out_dir, const std::vector<std::string>& excluded,
                 std::size_t quick_evaluations = armfit::DiagnosisOptions{}.quick_evaluations) {
  armfit::SubjectRunOptions o;
  o.diagnosis.excluded_terms = excluded;
  o.diagnosis.quick_evaluations = quick_evaluations;
  o.subject_file = subject_file;
  o.out_dir = out_dir;
  o.surfaces = false;
  o.threads = 2;
  armfit::run_subject_fit(o);
  std::ifstream in(o.out_dir / "result.json");
  std::stringstream ss;
  ss << in.rdbuf();
  return json::parse(ss.str());
}

json run_demo(const std::string& name, const std::vector<std::string>& excluded = {}) {
  return run_subject(fs::path(ARMFIT_SOURCE_DIR) / "data" / "demo" / (name + ".yaml"), demo_out_dir(name, excluded),
                     excluded);
}

json check_demo(const std::string& name) {
  const armfit::SyntheticTruth truth = armfit::load_truth(fs::path(ARMFIT_SOURCE_DIR) / "data" / "demo" / "truth" /
                                                          (name + ".truth.yaml"));
  const json r = run_demo(name);
  const json& d = r.at("diagnosis");
  INFO(name << ": verdict " << d.at("verdict") << ", summary " << d.at("summary").dump(1));
  if (truth.effect_names.empty()) {
    CHECK(d.at("verdict") == "none");
    CHECK(d.at("effects").empty());
    CHECK(d.at("mismatches").empty());
    return r;
  }
  REQUIRE(truth.effect_names.size() == 1);
  REQUIRE(!d.at("effects").empty());
  const json& e = d.at("effects").at(0);
  CHECK(e.at("name") == truth.effect_names[0]);
  CHECK(d.at("verdict") == "explained");
  CHECK(e.at("mae_after").get<double>() < e.at("mae_before").get<double>());
  CHECK(e.at("validation_mae_after").get<double>() < e.at("validation_mae_before").get<double>());
  if (e.at("name") != truth.effect_names[0]) return r;
  // Every parameter of the term whose truth is non-zero: the truth inside the 95 % interval.
  const auto values = truth.effects.as_array();
  const armfit::EffectInfo& info = armfit::effect_catalogue()[armfit::find_effect(truth.effect_names[0])];
  for (const json& p : e.at("parameters")) {
    std::size_t index = armfit::EffectParams<>::size;
    for (std::size_t q = 0; q < info.n_params; ++q)
      if (p.at("name") == std::string(info.params[q].name)) index = info.params[q].index;
    REQUIRE(index < armfit::EffectParams<>::size);
    if (p.contains("held")) continue;  // an experiment not fitted: no estimate (checked by its own test)
    const double truth_value = values[index];
    const double lo = p.at("ci95").at(0).get<double>(), hi = p.at("ci95").at(1).get<double>();
    INFO(p.at("name") << " = " << p.at("value") << " [" << lo << ", " << hi << "], truth " << truth_value);
    if (truth_value != 0) {
      CHECK(lo <= truth_value);
      CHECK(truth_value <= hi);
    }
  }
  return r;
}

}  // namespace

#define DEMO_CASE(name, tags) \
  TEST_CASE("demo " #name, "[demo]" tags) { check_demo(#name); }

// [sanitized]: the demos that also run under the sanitizers; between them they take every
// path of the diagnosis (no term, a profiled shape, a per-experiment parameter) at a third of
// the cost of all of them.
DEMO_CASE(none_P1, "[sanitized]")
DEMO_CASE(none_P2, "")
DEMO_CASE(none_P3, "")
DEMO_CASE(none_P4, "")
DEMO_CASE(joint_coulomb_friction, "[sanitized]")
DEMO_CASE(joint_limit_stiffening, "")
DEMO_CASE(muscle_passive_nonlinear, "")
DEMO_CASE(residual_muscle_tone, "")
DEMO_CASE(inertia_error, "")
DEMO_CASE(gravity_moment_error, "")
DEMO_CASE(orientation_offset, "")
DEMO_CASE(stretch_reflex, "")
DEMO_CASE(quadratic_damping, "")
DEMO_CASE(angle_offset, "")
DEMO_CASE(thixotropy, "")
DEMO_CASE(fading_muscle_tone, "")
DEMO_CASE(joint_centre_error, "")

// Orientation errors differing per experiment, with the journal's protocol (experiment 1 held
// out): besides the checks of every demo (named first, the fitted values' intervals holding
// their truth), experiment 1's value is held at 0 and says so, the F-test counted the two
// fitted values, and the final-model file reads back bit-exactly as the values of result.json.
TEST_CASE("demo orientation_per_experiment", "[demo][sanitized]") {
  const json r = check_demo("orientation_per_experiment");
  const json& d = r.at("diagnosis");
  REQUIRE(d.at("effects").size() == 1);  // then result.json's values are the final model's
  const json& e = d.at("effects").at(0);
  REQUIRE(e.at("name") == "orientation_per_experiment");
  REQUIRE(e.at("parameters").size() == 3);
  const bool exp1 = e.at("fitted_with_exp1").get<bool>();
  for (const json& p : e.at("parameters")) {
    INFO(p.dump());
    const bool held = p.contains("held");
    CHECK(held == (p.at("name") == "phi_exp1" && !exp1));
    if (held) {
      CHECK(p.at("value").get<double>() == 0.0);
      CHECK(p.at("ci95").at(0).is_null());
    }
  }
  CHECK(e.at("evidence").at("added_parameters").get<int>() == (exp1 ? 3 : 2));
  const fs::path file = demo_out_dir("orientation_per_experiment") / "params.final.yaml";
  const armfit::ModelParams back = armfit::load_model_params(file);
  CHECK(back.terms == std::vector<std::string>{"orientation_per_experiment"});
  for (const json& p : e.at("parameters")) {
    const double reported = p.at("value").get<double>();
    const double read = back.effects[p.at("name").get<std::string>()];
    INFO(p.at("name") << ": reported " << reported << ", read back " << read);
    CHECK(std::memcmp(&reported, &read, sizeof(double)) == 0);
  }
}

// The same recordings with all three experiments fitted (validation: {experiments: []}): the
// three offsets are fitted, the F-test counts three parameters, and each interval holds its
// truth (+0.03, -0.02, +0.015 rad).
TEST_CASE("demo orientation_per_experiment, all three experiments fitted", "[demo]") {
  const fs::path demo = fs::path(ARMFIT_SOURCE_DIR) / "data" / "demo";
  std::ifstream in(demo / "orientation_per_experiment.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const auto replace_all = [&](const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
  };
  const std::string fit = "fit: {earlier_fit: ../P4.table3.yaml}";
  REQUIRE(text.find(fit) != std::string::npos);
  replace_all(fit, "fit: {earlier_fit: " + (demo.parent_path() / "P4.table3.yaml").string() +
                       ", experiments: [1, 2, 3], validation: {experiments: []}}");
  replace_all("{file: orientation_per_experiment/", "{file: " + (demo / "orientation_per_experiment").string() + "/");
  const fs::path dir = demo_out_dir("orientation_per_experiment_all");
  fs::create_directories(dir);
  const fs::path subject = dir.parent_path() / (dir.filename().string() + ".yaml");
  {
    std::ofstream out(subject);
    out << text;
  }
  const json r = run_subject(subject, dir, {});
  const json& d = r.at("diagnosis");
  INFO(d.at("summary").dump(1));
  REQUIRE(!d.at("effects").empty());
  const json& e = d.at("effects").at(0);
  REQUIRE(e.at("name") == "orientation_per_experiment");
  CHECK(d.at("verdict") == "explained");
  CHECK(e.at("evidence").at("added_parameters").get<int>() == 3);
  const double truth[3] = {0.03, -0.02, 0.015};
  REQUIRE(e.at("parameters").size() == 3);
  for (std::size_t j = 0; j < 3; ++j) {
    const json& p = e.at("parameters").at(j);
    INFO(p.dump());
    CHECK(p.at("name") == "phi_exp" + std::to_string(j + 1));
    CHECK(!p.contains("held"));
    CHECK(p.at("ci95").at(0).get<double>() <= truth[j]);
    CHECK(truth[j] <= p.at("ci95").at(1).get<double>());
  }
  fs::remove(subject);
}

// An effect outside the catalogue: the Coulomb-friction demo diagnosed with that term ruled
// out. The mismatch is still located; no other term may take its name; what remains is
// reported as unexplained, its dM described by the generic library, whose first term is the
// friction's own signature, a torque against the motion: sign(theta') with a negative
// coefficient.
TEST_CASE("demo joint_coulomb_friction with friction outside the catalogue", "[demo]") {
  const json r = run_demo("joint_coulomb_friction", {"joint_coulomb_friction"});
  const json& d = r.at("diagnosis");
  INFO(d.at("summary").dump(1));
  REQUIRE(d.at("verdict") == "unexplained");
  REQUIRE(!d.at("unexplained").empty());
  CHECK(!d.at("mismatches").empty());
  bool friction_like = false;
  for (const json& u : d.at("unexplained"))
    for (const json& t : u.at("description"))
      if (t.at("term") == "sign(theta')" && t.at("coefficient").get<double>() < 0) friction_like = true;
  CHECK(friction_like);
}

// The second pass by successive halving (short runs for all, convergence for the best three)
// against refitting every candidate to convergence, on a demo whose term the second pass
// finds (the screen ranks a measurement term low): the same term, each value inside the
// other's 95 % interval, and the candidates not continued marked as judged from a short run.
TEST_CASE("demo joint_centre_error: successive halving accepts what full refits of every candidate accept", "[demo]") {
  const fs::path subject = fs::path(ARMFIT_SOURCE_DIR) / "data" / "demo" / "joint_centre_error.yaml";
  const json halving = run_subject(subject, demo_out_dir("joint_centre_error_halving"), {});
  const json full = run_subject(subject, demo_out_dir("joint_centre_error_full"), {}, 0);
  const json& a = halving.at("diagnosis");
  const json& b = full.at("diagnosis");
  INFO(a.at("summary").dump(1) << "\n" << b.at("summary").dump(1));
  REQUIRE(!a.at("effects").empty());
  REQUIRE(!b.at("effects").empty());
  CHECK(a.at("effects").at(0).at("name") == "joint_centre_error");
  CHECK(b.at("effects").at(0).at("name") == "joint_centre_error");
  const json& pa = a.at("effects").at(0).at("parameters");
  const json& pb = b.at("effects").at(0).at("parameters");
  REQUIRE(pa.size() == pb.size());
  for (std::size_t j = 0; j < pa.size(); ++j) {
    INFO(pa.at(j).dump() << " vs " << pb.at(j).dump());
    CHECK(pa.at(j).at("ci95").at(0).get<double>() <= pb.at(j).at("value").get<double>());
    CHECK(pb.at(j).at("value").get<double>() <= pa.at(j).at("ci95").at(1).get<double>());
    CHECK(pb.at(j).at("ci95").at(0).get<double>() <= pa.at(j).at("value").get<double>());
    CHECK(pa.at(j).at("value").get<double>() <= pb.at(j).at("ci95").at(1).get<double>());
  }
  int quick_a = 0, quick_b = 0, beyond = 0;
  for (const json& c : a.at("rounds").at(0).at("candidates")) {
    quick_a += c.at("quick_refit").get<bool>();
    beyond += c.at("beyond_screen").get<bool>();
  }
  for (const json& c : b.at("rounds").at(0).at("candidates")) quick_b += c.at("quick_refit").get<bool>();
  CHECK(beyond > 3);
  CHECK(quick_a == beyond - 3);  // all but the three continued
  CHECK(quick_b == 0);
}
