// The stepper built from a subject file and a parameters file: a final-model file's terms act
// in the stepped plant exactly as when the same model is given as structs, and a base-only
// file gives the journal's model.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "file_text.hpp"
#include "io/subject_file.hpp"
#include "pipeline/stepper_from_files.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path subject_file = fs::path(ARMFIT_SOURCE_DIR) / "data" / "P1.yaml";

// One second of passive fall from 100 deg, the upper arm hanging, stepped at 1 ms.
std::vector<double> fall(armfit::Stepper& s) {
  s.set_state({0.0, 100 * M_PI / 180, 0.0, {0.0, 0.0}});
  std::vector<double> theta;
  for (int k = 0; k < 1000; ++k) theta.push_back(s.step(1e-3, armfit::MuscleCommand::forces(0, 0)).state.theta);
  return theta;
}

}  // namespace

TEST_CASE("stepper from files: a final model's terms act as the same model given as structs", "[stepper]") {
  const fs::path dir = fs::temp_directory_path() / "armfit_stepper_from_files";
  fs::create_directories(dir);
  armfit::ModelParams m;
  m.passive = armfit::load_params(fs::path(ARMFIT_SOURCE_DIR) / "data" / "P1.table3.yaml");
  m.effects["tau_c"] = 0.05;  // joint Coulomb friction, as a diagnosis accepts it
  m.effects["k_thix"] = 1.0;  // thixotropy
  armfit_test::write(dir / "final.yaml", armfit::format_model_params_yaml(m, "P1", "test"));
  armfit_test::write(dir / "base.yaml", armfit::format_params_yaml(m.passive, "P1", "test"));

  const auto from_file = armfit::stepper_from_files(subject_file, dir / "final.yaml", 0.0);
  armfit::StepperOptions o;
  o.effects = m.effects;
  armfit::Stepper from_structs(armfit::load_subject(subject_file).subject, m.passive, 0.0, o);
  const auto a = fall(*from_file);
  const auto b = fall(from_structs);
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(a[i] == b[i]);  // the same model, bit for bit

  // The base-only file is the journal's model: the terms' absence must show.
  const auto base = armfit::stepper_from_files(subject_file, dir / "base.yaml", 0.0);
  const auto c = fall(*base);
  double largest = 0;
  for (std::size_t i = 0; i < a.size(); ++i) largest = std::max(largest, std::fabs(a[i] - c[i]));
  CHECK(largest > 1e-3);
  fs::remove_all(dir);
}

TEST_CASE("stepper from files: a bad parameters file is refused naming it", "[stepper]") {
  const fs::path dir = fs::temp_directory_path() / "armfit_stepper_from_files_bad";
  fs::create_directories(dir);
  armfit_test::write(dir / "bad.yaml", "b_arm: 0.2\nk_m1: 200\nb_m1: 1\nk_m2: 100\nb_m2: 1\nk_lim: 50\nb_lim: 2\ntau_q: 1\n");
  try {
    (void)armfit::stepper_from_files(subject_file, dir / "bad.yaml", 0.0);
    FAIL("a misspelt key was accepted");
  } catch (const std::exception& e) {
    CHECK(std::string(e.what()).find("bad.yaml") != std::string::npos);
    CHECK(std::string(e.what()).find("tau_q") != std::string::npos);
  }
  fs::remove_all(dir);
}
