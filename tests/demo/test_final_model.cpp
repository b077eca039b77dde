// The diagnosed model can be used: on the thixotropy demo (data/demo) the diagnosis accepts
// the term and writes params.final.yaml and the final model's trajectories
// (final_<config>.csv). Simulating from the written file the way `armfit_cli simulate` does
// (load_model_params, make_model with the terms, one Simulator) reproduces those
// trajectories; the base-only params.yaml does not. A later fit takes the file as its
// earlier_fit and seeds with its passive part.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "armfit/model.hpp"
#include "io/subject_file.hpp"
#include "pipeline/subject_fit.hpp"
#include "simulate/simulator.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct FinalCsv {
  std::vector<double> t, theta_final;
};

FinalCsv read_final_csv(const fs::path& p) {
  std::istringstream in(read_text(p));
  std::string line;
  std::getline(in, line);
  REQUIRE(line == "t,theta_mean,theta_final");
  FinalCsv c;
  while (std::getline(in, line)) {
    const auto a = line.find(','), b = line.rfind(',');
    c.t.push_back(std::stod(line.substr(0, a)));
    c.theta_final.push_back(std::stod(line.substr(b + 1)));
  }
  return c;
}

/// Largest |simulated - final| over a configuration, simulating from `params` as `simulate`
/// does.
double max_difference(const armfit::Subject& subject, const armfit::ModelParams& params, int experiment,
                      double load, double theta0, const FinalCsv& c) {
  const auto e = armfit::experiment_from_number(experiment);
  REQUIRE(e);
  // The two lines of armfit_cli simulate: the file's values, the model with its terms.
  const armfit::ArmModel<double> model = armfit::make_model(subject, params.passive, *e, load, params.effects);
  REQUIRE_FALSE(armfit::measurement_active(params.effects));  // simulate writes the joint's angle
  armfit::Simulator sim;
  armfit::Trajectory traj;
  REQUIRE(sim.simulate(model, theta0, c.t, traj).ok());
  REQUIRE(traj.theta.size() == c.theta_final.size());
  double worst = 0;
  for (std::size_t k = 0; k < c.t.size(); ++k) worst = std::max(worst, std::abs(traj.theta[k] - c.theta_final[k]));
  return worst;
}

}  // namespace

TEST_CASE("demo thixotropy: params.final.yaml reproduces the diagnosis's final trajectories", "[demo][final_model]") {
  const fs::path demo = fs::path(ARMFIT_SOURCE_DIR) / "data" / "demo";
  const fs::path work = fs::temp_directory_path() / ("armfit_final_model_test_" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  armfit::SubjectRunOptions o;
  o.subject_file = demo / "thixotropy.yaml";
  o.out_dir = work / "results";
  o.surfaces = false;
  o.threads = 2;
  armfit::run_subject_fit(o);

  const json r = json::parse(read_text(o.out_dir / "result.json"));
  const json& d = r.at("diagnosis");
  INFO(d.at("summary").dump(1));
  REQUIRE(!d.at("effects").empty());
  CHECK(d.at("effects").at(0).at("name") == "thixotropy");
  const json& fm = d.at("final_model");
  REQUIRE(fm.is_object());
  REQUIRE(fm.at("params") == "params.final.yaml");
  CHECK(fm.at("terms") == json::array({"thixotropy"}));

  const armfit::LoadedSubject loaded = armfit::load_subject(o.subject_file);
  const armfit::ModelParams final_model = armfit::load_model_params(o.out_dir / "params.final.yaml");
  CHECK(final_model.terms == std::vector<std::string>{"thixotropy"});
  CHECK(final_model.effects["k_thix"] > 0);
  // The base-only fit beside it, unchanged in format: no term keys, all terms off.
  const armfit::ModelParams base = armfit::load_model_params(o.out_dir / "params.yaml");
  CHECK(base.terms.empty());
  CHECK(base.passive.as_array() == armfit::load_params(o.out_dir / "params.yaml").as_array());

  REQUIRE(fm.at("configs").size() == 9);  // experiments 1-3 at 0, 1, 2 kg, held-out ones included
  double worst_final = 0, least_base = 1e300;
  for (const json& c : fm.at("configs")) {
    const FinalCsv csv = read_final_csv(o.out_dir / c.at("csv").get<std::string>());
    REQUIRE(csv.t.size() > 100);
    const int experiment = c.at("experiment").get<int>();
    const double load = c.at("load_kg").get<double>(), theta0 = c.at("theta0").get<double>();
    // `simulate --duration 2 --rate 200` has the same grid.
    const std::vector<double> grid = armfit::uniform_grid(csv.t.back(), 200.0);
    REQUIRE(grid.size() == csv.t.size());
    for (std::size_t k = 0; k < grid.size(); ++k) REQUIRE(grid[k] == Approx(csv.t[k]).margin(1e-12));
    const double df = max_difference(loaded.subject, final_model, experiment, load, theta0, csv);
    const double db = max_difference(loaded.subject, base, experiment, load, theta0, csv);
    INFO("experiment " << experiment << ", " << load << " kg: final " << df << " rad, base-only " << db << " rad");
    CHECK(df <= 1e-12);
    worst_final = std::max(worst_final, df);
    least_base = std::min(least_base, db);
  }
  // The check can fail: without the term the trajectories differ visibly.
  CHECK(least_base > 1e-4);
  WARN("final model reproduced to " << worst_final << " rad; base-only differs by at least " << least_base << " rad");

  // A later fit with the final model as its earlier_fit: the passive part is its first seed,
  // and a warning says that the terms are not carried into the fit.
  std::string subject_text = read_text(o.subject_file);
  const std::string seed_key = "earlier_fit: ../P2.table3.yaml";
  REQUIRE(subject_text.find(seed_key) != std::string::npos);
  subject_text.replace(subject_text.find(seed_key), seed_key.size(),
                       "earlier_fit: \"" + (o.out_dir / "params.final.yaml").string() + "\"");
  for (std::size_t at = 0; (at = subject_text.find("file: thixotropy/", at)) != std::string::npos;)
    subject_text.replace(at, 6, "file: " + demo.string() + "/"), at += 6;
  const fs::path again = work / "again.yaml";
  std::ofstream(again, std::ios::binary) << subject_text;
  armfit::SubjectRunOptions o2 = o;
  o2.subject_file = again;
  o2.out_dir = work / "again";
  o2.diagnose = false;
  armfit::run_subject_fit(o2);
  const json r2 = json::parse(read_text(o2.out_dir / "result.json"));
  const json& seed = r2.at("seeds").at(0);
  REQUIRE(seed.at("name") == "earlier fit");
  const auto p = final_model.passive.as_array();
  for (std::size_t k = 0; k < p.size(); ++k)
    CHECK(seed.at("start").at(std::string(armfit::PassiveParams<>::names[k])).get<double>() == p[k]);
  bool warned = false;
  for (const json& w : r2.at("warnings"))
    if (w.get<std::string>().find("holds candidate terms (thixotropy)") != std::string::npos) warned = true;
  CHECK(warned);
  fs::remove_all(work);
}
