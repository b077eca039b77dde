// Final-model parameters files (io/subject_file.hpp, load_model_params and
// format_model_params_yaml): the seven passive parameters plus candidate terms' parameters
// under their catalogue names. Bit-exact round trip, a base-only file read exactly as
// load_params reads it, and every bad term key or value refused with file, line and key.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "armfit/effects.hpp"
#include "file_text.hpp"
#include "io/input_error.hpp"
#include "fit/optimizer.hpp"
#include "io/subject_file.hpp"

namespace fs = std::filesystem;

namespace {

struct Scratch {
  fs::path path;
  Scratch() {
    std::random_device rd;
    path = fs::temp_directory_path() / ("armfit_model_params_" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
};

/// A value within [lo, hi]: uniform, or (one time in four) a random bit pattern in range,
/// which covers what an optimiser may produce.
double draw(std::mt19937_64& rng, double lo, double hi) {
  if (rng() % 4 == 0) {
    double x = 0;
    do {
      std::uint64_t bits = rng();
      std::memcpy(&x, &bits, sizeof x);
    } while (!std::isfinite(x) || x < lo || x > hi);
    return x;
  }
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

const char* const base_text =
    "b_arm: 0.08\nk_m1: 380\nb_m1: 3.6\nk_m2: 40\nb_m2: 4.0\nk_lim: 50\nb_lim: 2.8\n";

/// The message load_model_params (or load_params) throws for `text`.
std::string refusal(const fs::path& file, const std::string& text, bool passive_only = false) {
  armfit_test::write(file, text);
  try {
    if (passive_only)
      armfit::load_params(file);
    else
      armfit::load_model_params(file);
  } catch (const armfit::InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST_CASE("final-model file: format_model_params_yaml round-trips bit-exactly", "[io][final_model]") {
  Scratch dir;
  const fs::path file = dir.path / "params.final.yaml";
  const auto& catalogue = armfit::effect_catalogue();
  std::mt19937_64 rng(20261217);
  for (int round = 0; round < 300; ++round) {
    armfit::ModelParams m;
    std::array<double, 7> p{};
    for (std::size_t k = 0; k < p.size(); ++k)
      p[k] = draw(rng, armfit::passive_parameters[k].lower, armfit::passive_parameters[k].upper);
    m.passive = armfit::PassiveParams<double>::from_array(p);
    auto v = m.effects.as_array();
    std::vector<std::string> on;
    for (const armfit::EffectInfo& e : catalogue) {
      if (rng() % 3 != 0) continue;  // about a third of the terms on, every term some time
      for (const armfit::EffectParameterInfo& q : e.all)
        for (std::size_t j = 0; j < (q.per_experiment ? armfit::experiment_slots : 1); ++j)
          v[q.index + j] = draw(rng, q.lower, q.upper);
      on.emplace_back(e.name);
    }
    m.effects = armfit::EffectParams<double>::from_array(v);
    // A term whose drawn amplitudes are all zero is off, and is not written (not the case
    // for uniform draws, but stated so the check below stays true).
    for (std::size_t t = 0; t < catalogue.size(); ++t)
      if (!armfit::effect_active(m.effects, t)) on.erase(std::remove(on.begin(), on.end(), catalogue[t].name), on.end());
    armfit_test::write(file, armfit::format_model_params_yaml(m, "P1", "round trip"));
    INFO(armfit_test::read(file));
    const armfit::ModelParams back = armfit::load_model_params(file);
    const auto a = m.passive.as_array(), b = back.passive.as_array();
    for (std::size_t k = 0; k < a.size(); ++k) CHECK(same_bits(a[k], b[k]));
    const auto& ea = m.effects.as_array();
    const auto& eb = back.effects.as_array();
    for (std::size_t k = 0; k < ea.size(); ++k) CHECK(same_bits(ea[k], eb[k]));
    CHECK(back.terms == on);
  }
}

TEST_CASE("final-model file: a parameters file without term keys loads as load_params reads it", "[io][final_model]") {
  Scratch dir;
  const fs::path file = dir.path / "params.yaml";
  const armfit::PassiveParams<double> p{0.2, 357.6, 4.95, 27.6, 1.89, 63.3, 2.95};
  armfit_test::write(file, armfit::format_params_yaml(p, "P2", "base only"));
  const armfit::ModelParams m = armfit::load_model_params(file);
  CHECK(m.passive.as_array() == armfit::load_params(file).as_array());
  CHECK(m.passive.as_array() == p.as_array());
  CHECK(m.effects.as_array() == armfit::EffectParams<double>{}.as_array());  // every term off
  CHECK_FALSE(m.effects.any());
  CHECK(m.terms.empty());
  // The base part of a final-model file is format_params_yaml's, line for line.
  armfit::ModelParams f;
  f.passive = p;
  f.effects["tau_c"] = 0.05;
  const std::string base = armfit::format_params_yaml(p, "P2", "x");
  const std::string final_text = armfit::format_model_params_yaml(f, "P2", "x");
  CHECK(final_text.find(base.substr(base.find('\n') + 1)) != std::string::npos);
  CHECK(final_text.find("\ntau_c:") != std::string::npos);
  CHECK(final_text.find("\nomega_c:") != std::string::npos);  // its fixed shape too
}

TEST_CASE("final-model file: bad term keys and values are refused with file, line and key", "[io][final_model]") {
  Scratch dir;
  const fs::path file = dir.path / "f.yaml";
  const std::string at = file.string() + ":8: ";
  CHECK(refusal(file, std::string(base_text) + "tau_cc: 0.05\n") == at + "tau_cc: unknown key (did you mean tau_c?)");
  CHECK(refusal(file, std::string(base_text) + "tau_c: 5\n") ==
        at + "tau_c: must be <= 2 (valid range [0, 2] N m), got 5");
  CHECK(refusal(file, std::string(base_text) + "k_thix: -1\n") ==
        at + "k_thix: must be >= 0 (valid range [0, 50] N m/rad), got -1");
  CHECK(refusal(file, std::string(base_text) + "tau_c: 0.05 N m\n") == at + "tau_c: expected a number, got \"0.05 N m\"");
  CHECK(refusal(file, std::string(base_text) + "tau_c: .nan\n") == at + "tau_c: must be a finite number, got .nan");
  CHECK(refusal(file, std::string(base_text) + "tau_c: 0.05\ntau_c: 0.06\n") ==
        file.string() + ":9: tau_c: duplicated key (first given on line 8)");
  // A fixed shape parameter is read within its bounds too.
  CHECK(refusal(file, std::string(base_text) + "tau_thix: 0\n") ==
        at + "tau_thix: must be >= 0.02 (valid range [0.02, 2] s), got 0");
  // A per-experiment parameter: three numbers, each checked, named by experiment.
  CHECK(refusal(file, std::string(base_text) + "phi_exp: 0.1\n") ==
        at + "phi_exp: expected a list of 3 numbers, one per experiment (1, 2, 3), got \"0.1\"");
  CHECK(refusal(file, std::string(base_text) + "phi_exp: [0, 0.01, 9]\n") ==
        at + "phi_exp[3]: must be <= 0.35 (valid range [-0.35, 0.35] rad), got 9");
  // The passive part is as strict as ever: a final model still needs all seven.
  CHECK(refusal(file, "b_arm: 0.08\nk_m1: 380\ntau_c: 0.05\n").find("b_m1: missing key") != std::string::npos);
  // load_params (the seven only) names the term instead of calling the key unknown.
  CHECK(refusal(file, std::string(base_text) + "tau_c: 0.05\n", true) ==
        at + "tau_c: is a parameter of the candidate term joint_coulomb_friction (a final-model file); this "
             "reader takes the seven passive parameters only (load_model_params reads both)");
  // Accepted: the same term value within range.
  armfit_test::write(file, std::string(base_text) + "tau_c: 0.05\nphi_exp: [0.01, 0, -0.02]\n");
  const armfit::ModelParams m = armfit::load_model_params(file);
  CHECK(m.effects["tau_c"] == 0.05);
  CHECK(m.effects["omega_c"] == 0.05);  // its fixed default
  const std::size_t phi_exp = armfit::effect_catalogue()[armfit::find_effect("orientation_per_experiment")].all[0].index;
  CHECK(m.effects.as_array()[phi_exp + 2] == -0.02);
  CHECK(m.terms == std::vector<std::string>{"joint_coulomb_friction", "orientation_per_experiment"});
}

TEST_CASE("parameter set: one description of the passive and the terms' parameters", "[io][final_model]") {
  const std::vector<armfit::ParamSpec>& all = armfit::model_parameters();
  REQUIRE(all.size() == 7 + [] {
    std::size_t n = 0;
    for (const armfit::EffectInfo& e : armfit::effect_catalogue()) n += e.all.size();
    return n;
  }());
  // Unique names over the whole set: a flat parameters file keys each value by its name.
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = i + 1; j < all.size(); ++j) CHECK(all[i].name != all[j].name);
  // The struct's names and units, the optimiser's bounds and scales are the table's columns.
  const auto lo = armfit::lower_bounds(), hi = armfit::upper_bounds(), sc = armfit::typical_scale();
  for (std::size_t k = 0; k < 7; ++k) {
    const armfit::ParamSpec& p = armfit::passive_parameters[k];
    CHECK(all[k].name == p.name);
    CHECK(armfit::PassiveParams<>::names[k] == p.name);
    CHECK(armfit::PassiveParams<>::units[k] == p.unit);
    CHECK(lo[k] == p.lower);
    CHECK(hi[k] == p.upper);
    CHECK(sc[k] == p.scale);
    CHECK(p.kind == armfit::ParamKind::passive);
    CHECK(p.lower <= p.phys_low);
    CHECK(p.phys_low < p.phys_high);
    CHECK(p.phys_high <= p.upper);
    CHECK(!p.doc.empty());
  }
}
