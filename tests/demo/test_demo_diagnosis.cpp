// The diagnosis on the demo datasets (data/demo): each hides one catalogue term, or none.
// For each: the right name comes first (or the verdict is "none"), the fitted magnitude's
// 95 % interval holds the hidden truth, and the MAE improves. The truths are read here, by
// the test, never by the diagnosis.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "armfit/effects.hpp"
#include "io/subject_file.hpp"
#include "pipeline/subject_fit.hpp"
#include "synth/truth_file.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

fs::path demo_out_dir(const std::string& name, const std::vector<std::string>& excluded = {}) {
  // Per process: two test runs at once (a release and a sanitizer build) must not share it.
  return fs::temp_directory_path() / ("armfit_demo_test_" + std::to_string(::getpid()) + "_" + name +
                                      (excluded.empty() ? "" : "_excluded"));
}

json run_demo(const std::string& name, const std::vector<std::string>& excluded = {}) {
  armfit::SubjectRunOptions o;
  o.diagnosis.excluded_terms = excluded;
  o.subject_file = fs::path(ARMFIT_SOURCE_DIR) / "data" / "demo" / (name + ".yaml");
  o.out_dir = demo_out_dir(name, excluded);
  o.surfaces = false;
  o.threads = 2;
  armfit::run_subject_fit(o);
  std::ifstream in(o.out_dir / "result.json");
  std::stringstream ss;
  ss << in.rdbuf();
  return json::parse(ss.str());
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

#define DEMO_CASE(name) \
  TEST_CASE("demo " #name, "[demo]") { check_demo(#name); }

DEMO_CASE(none_P1)
DEMO_CASE(none_P2)
DEMO_CASE(none_P3)
DEMO_CASE(none_P4)
DEMO_CASE(joint_coulomb_friction)
DEMO_CASE(joint_limit_stiffening)
DEMO_CASE(muscle_passive_nonlinear)
DEMO_CASE(residual_muscle_tone)
DEMO_CASE(inertia_error)
DEMO_CASE(gravity_moment_error)
DEMO_CASE(orientation_offset)
DEMO_CASE(stretch_reflex)
DEMO_CASE(quadratic_damping)
DEMO_CASE(angle_offset)
DEMO_CASE(thixotropy)
DEMO_CASE(fading_muscle_tone)

// Orientation errors differing per experiment: besides the checks of every demo (named first,
// each of the three values' interval holding its truth), one fitted parameter per experiment
// fitted, counted so by the F-test, and the final-model file reading back bit-exactly as the
// values of result.json.
TEST_CASE("demo orientation_per_experiment", "[demo]") {
  const json r = check_demo("orientation_per_experiment");
  const json& d = r.at("diagnosis");
  REQUIRE(!d.at("effects").empty());
  const json& e = d.at("effects").at(0);
  REQUIRE(e.at("name") == "orientation_per_experiment");
  const bool all_three = e.at("fitted_with_exp1").get<bool>();
  CHECK(all_three);  // the truth's experiment-1 offset is mispredicted: experiment 1 joins the fit
  std::size_t fitted = 0;
  for (const json& p : e.at("parameters")) {
    INFO(p.dump());
    if (!p.contains("held")) ++fitted;
  }
  CHECK(e.at("parameters").size() == 3);
  CHECK(fitted == (all_three ? 3u : 2u));
  CHECK(e.at("evidence").at("added_parameters").get<std::size_t>() == fitted);
  // The final model as written reads back with the reported values, bit for bit.
  REQUIRE(d.at("effects").size() == 1);  // then result.json's values are the final model's
  const fs::path file = demo_out_dir("orientation_per_experiment") / "params.final.yaml";
  const armfit::ModelParams back = armfit::load_model_params(file);
  CHECK(back.terms == std::vector<std::string>{"orientation_per_experiment"});
  for (const json& p : e.at("parameters")) {
    const double reported = p.at("value").get<double>();
    INFO(p.at("name") << ": reported " << reported << ", read back " << back.effects[p.at("name").get<std::string>()]);
    CHECK(std::memcmp(&reported, &back.effects[p.at("name").get<std::string>()], sizeof(double)) == 0);
  }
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
