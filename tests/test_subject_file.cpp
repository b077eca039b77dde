// Subject and parameters files: the shipped data equal the journal's tables, written
// parameters read back bit-exactly, and every kind of bad input gets its own clear message.
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "armfit/inertia.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/subject_file.hpp"
#include "fit/optimizer.hpp"

namespace fs = std::filesystem;
using armfit::InputError;
using armfit::MuscleTorqueSign;
using armfit::PassiveParams;
using armfit::Experiment;
using armfit::RecordingEntry;

namespace {

const fs::path source_dir = ARMFIT_SOURCE_DIR;
const fs::path bad_dir = fs::path(ARMFIT_TEST_DATA) / "bad";
const fs::path good_dir = fs::path(ARMFIT_TEST_DATA) / "good";

/// A fresh directory, removed with everything in it at scope exit.
struct ScratchDir {
  fs::path path;
  ScratchDir() {
    std::random_device rd;
    path = fs::temp_directory_path() / ("armfit_io_test_" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void spit(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

std::vector<std::string> directory_names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

/// Table 2 of the journal, lengths converted from mm to m here by hand (independently of the
/// data files).
struct Table2 {
  const char* name;
  double height, mass, m_arm, d11, d12, d21, d22, x1t, x2t, x10, x20, l_arm, d_arm, d_load, r_arm;
  std::array<double, 3> J;  // at 0, 1, 2 kg
};

const std::array<Table2, 4> table2 = {{
    {"P1", 1.65, 55, 0.92, 0.045, 0.269, 0.045, 0.240, 0.100, 0.123, 0.146, 0.155, 0.340, 0.150,
     0.330, 0.035, {0.0279, 0.133, 0.246}},
    {"P2", 1.75, 74, 1.28, 0.050, 0.285, 0.050, 0.255, 0.116, 0.130, 0.150, 0.161, 0.370, 0.163,
     0.360, 0.039, {0.0589, 0.168, 0.277}},
    {"P3", 1.80, 75, 1.88, 0.0375, 0.250, 0.055, 0.248, 0.120, 0.135, 0.155, 0.140, 0.380, 0.168,
     0.330, 0.040, {0.0912, 0.200, 0.309}},
    {"P4", 1.70, 54, 0.96, 0.045, 0.275, 0.050, 0.248, 0.112, 0.126, 0.145, 0.156, 0.340, 0.152,
     0.292, 0.035, {0.0373, 0.137, 0.235}},
}};

/// Table 3 of the journal, order b_arm k_m1 b_m1 k_m2 b_m2 k_lim b_lim.
const std::map<std::string, std::array<double, 7>> table3 = {
    {"P1", {0.221, 207, 0.0395, 126, 1.99, 0.0361, 6.00e-3}},
    {"P2", {0.285, 218, 0.188, 148, 0.192, 0.0436, 0.306}},
    {"P3", {0.114, 21.4, 0.920, 389, 5.88, 2.33, 0.0733}},
    {"P4", {0.126, 41.4, 0.110, 0.419, 4.57, 1.13e-6, 0.0106}},
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

const char* valid_subject_text =
    "subject: T\n"
    "body: {height: 1.7, mass: 60}\n"
    "arm: {m_arm: 1.0, d11: 0.04, d12: 0.27, d21: 0.05, d22: 0.25, x1t: 0.1, x2t: 0.12,\n"
    "      x10: 0.15, x20: 0.15, l_arm: 0.35, d_arm: 0.15, d_load: 0.33, r_arm: 0.04}\n"
    "limits: {theta_lim1: 2.618, theta_lim2: 0.873}\n";

}  // namespace

TEST_CASE("subject file: the shipped subjects equal Table 2", "[io]") {
  for (const Table2& t : table2) {
    INFO(t.name);
    const auto loaded = armfit::load_subject(source_dir / "data" / (std::string(t.name) + ".yaml"));
    const armfit::Subject& s = loaded.subject;
    CHECK(s.name == t.name);
    CHECK(s.height == t.height);
    CHECK(s.body_mass == t.mass);
    CHECK(s.arm.m_arm == t.m_arm);
    CHECK(s.arm.d11 == t.d11);
    CHECK(s.arm.d12 == t.d12);
    CHECK(s.arm.d21 == t.d21);
    CHECK(s.arm.d22 == t.d22);
    CHECK(s.arm.x1t == t.x1t);
    CHECK(s.arm.x2t == t.x2t);
    CHECK(s.arm.x10 == t.x10);
    CHECK(s.arm.x20 == t.x20);
    CHECK(s.arm.l_arm == t.l_arm);
    CHECK(s.arm.d_arm == t.d_arm);
    CHECK(s.arm.d_load == t.d_load);
    CHECK(s.arm.r_arm == t.r_arm);
    CHECK(s.limits.theta_lim1 == 2.618);
    CHECK(s.limits.theta_lim2 == 0.873);
    CHECK(s.J_listed == std::map<double, double>{{0.0, t.J[0]}, {1.0, t.J[1]}, {2.0, t.J[2]}});
    CHECK(s.J(1.0) == t.J[1]);
    CHECK(s.sign == MuscleTorqueSign::consistent);
    CHECK(s.gravity == 9.81);
  }
}

TEST_CASE("subject file: J warnings exactly where Table 2 disagrees with eq. 12", "[io]") {
  // Which listed J are more than 5 % off eq. 12, worked out by hand from Table 2; P1 at 2 kg
  // is -3.0 % and must stay silent.
  const std::map<std::string, std::vector<std::string>> expected = {
      {"P1",
       {"subject P1, load 0 kg: listed J = 0.0279 kg m^2 differs from eq. 12 (0.0357 kg m^2) by "
        "-22 %; using the listed value",
        "subject P1, load 1 kg: listed J = 0.133 kg m^2 differs from eq. 12 (0.145 kg m^2) by -8 %"}},
      {"P2",
       {"subject P2, load 1 kg: listed J = 0.168 kg m^2 differs from eq. 12 (0.188 kg m^2) by -11 %",
        "subject P2, load 2 kg: listed J = 0.277 kg m^2 differs from eq. 12 (0.318 kg m^2) by -13 %"}},
      {"P3", {}},
      {"P4",
       {"subject P4, load 1 kg: listed J = 0.137 kg m^2 differs from eq. 12 (0.123 kg m^2) by +12 %",
        "subject P4, load 2 kg: listed J = 0.235 kg m^2 differs from eq. 12 (0.208 kg m^2) by +13 %"}},
  };
  for (const auto& [name, fragments] : expected) {
    INFO(name);
    const fs::path file = source_dir / "data" / (name + ".yaml");
    const auto loaded = armfit::load_subject(file);
    REQUIRE(loaded.warnings.size() == fragments.size());
    for (std::size_t i = 0; i < fragments.size(); ++i) {
      CHECK_THAT(loaded.warnings[i], Catch::Contains(fragments[i]));
      CHECK_THAT(loaded.warnings[i], Catch::StartsWith(file.string() + ": "));
      CHECK(loaded.warnings[i].find('\n') == std::string::npos);
    }
  }
  // The borderline case, checked with the numbers rather than trusted to the table above.
  const armfit::ArmGeometry<double> p1{0.92, 0.045, 0.269, 0.045, 0.240, 0.100, 0.123,
                                       0.146, 0.155, 0.340, 0.150, 0.330, 0.035};
  const double rel = (0.246 - armfit::inertia_eq12(p1, 2.0)) / armfit::inertia_eq12(p1, 2.0);
  CHECK(std::abs(rel) < 0.05);
  CHECK(std::abs(rel) > 0.02);
}

TEST_CASE("subject file: optional sections and eq. 12 fallback", "[io]") {
  ScratchDir dir;
  const fs::path file = dir.path / "t.yaml";
  spit(file, std::string(valid_subject_text) +
                 "model: {muscle_torque_sign: as_printed, gravity: 9.80665}\n"
                 "recordings: [{file: a.csv, experiment: 2, load: 0}]\n"
                 "fit: {window: 1}\n");
  const auto loaded = armfit::load_subject(file);
  const armfit::Subject& s = loaded.subject;
  CHECK(loaded.warnings.empty());
  CHECK(loaded.file == file);
  REQUIRE(loaded.recordings.size() == 1);
  CHECK(loaded.recordings[0].file == dir.path / "a.csv");
  CHECK(loaded.markers.file_name_of.empty());
  CHECK(s.sign == MuscleTorqueSign::as_printed);
  CHECK(s.gravity == 9.80665);
  CHECK(s.J_listed.empty());
  CHECK(s.J(2.0) == armfit::inertia_eq12(s.arm, 2.0));
  CHECK(loaded.fit.window_s == 1.0);
  CHECK_FALSE(loaded.fit.muscle_torque_sign.has_value());  // model's sign is not copied here

  SECTION("an empty model section keeps the defaults; J keys are numbers") {
    spit(file, std::string(valid_subject_text) + "model: {}\n");
    std::string text = slurp(file);
    text.replace(text.find("r_arm: 0.04}"), 12, "r_arm: 0.04, J: {0.5: 0.07, 1.0: 0.11}}");
    spit(file, text);
    const auto l2 = armfit::load_subject(file);
    CHECK(l2.subject.sign == MuscleTorqueSign::consistent);
    CHECK(l2.subject.gravity == armfit::standard_gravity);
    CHECK(l2.subject.J_listed == std::map<double, double>{{0.5, 0.07}, {1.0, 0.11}});
    CHECK(l2.subject.J(1) == 0.11);
  }
}

TEST_CASE("subject file: recordings and markers of a good file", "[io]") {
  const fs::path file = good_dir / "P9_recordings.yaml";
  const auto loaded = armfit::load_subject(file);
  CHECK(loaded.file == file);
  CHECK(loaded.subject.name == "P9");
  CHECK(loaded.warnings.empty());

  const std::map<std::string, std::string> markers = {
      {"WriA", "RadStyl"}, {"WriB", "UlnStyl"}, {"ElbOut", "ElbIn"}, {"ElbIn", "ElbOut"},
      {"TrigA", "Block 1"}};
  CHECK(loaded.markers.file_name_of == markers);
  CHECK(loaded.markers.in_file("ElbOut") == "ElbIn");
  CHECK(loaded.markers.in_file("ShoTop") == "ShoTop");

  struct Expected {
    fs::path file;
    std::string as_written;
    Experiment experiment;
    double load;
    std::optional<bool> exclude;
    std::string note;
    int line;
  };
  const std::vector<Expected> expected = {
      {good_dir / "trials" / "exp2_0kg_1.csv", "trials/exp2_0kg_1.csv",
       Experiment::flexion_horizontal, 0.0, std::nullopt, "", 15},
      {good_dir / "trials" / "exp2_0kg_2.csv", "trials/../trials/exp2_0kg_2.csv",
       Experiment::flexion_horizontal, 0.0, true, "biceps not relaxed (EMG)", 16},
      {good_dir / "exp3" / "1kg.csv", "./exp3/1kg.csv", Experiment::extension_leaned, 1.0, false,
       "kept despite a gap", 21},
      {"/data/armfit/P9/exp1 2kg.csv", "/data/armfit/P9/exp1 2kg.csv",
       Experiment::extension_vertical, 2.0, std::nullopt, "", 23},
  };
  REQUIRE(loaded.recordings.size() == expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    INFO("recordings[" << i + 1 << "]");
    const RecordingEntry& r = loaded.recordings[i];
    const Expected& e = expected[i];
    CHECK(r.file == e.file);
    CHECK(r.file.is_absolute());
    CHECK(r.file_as_written == e.as_written);
    CHECK(r.experiment == e.experiment);
    CHECK(r.load_kg == e.load);
    CHECK(r.exclude == e.exclude);
    CHECK(r.note == e.note);
    CHECK(r.line == e.line);
  }
}

TEST_CASE("subject file: recording paths, booleans and empty sections", "[io]") {
  ScratchDir dir;
  fs::create_directories(dir.path / "sub");
  const fs::path file = dir.path / "sub" / "t.yaml";

  SECTION("relative to the subject file's folder, absolute as written") {
    const fs::path abs = dir.path / "elsewhere" / "x.csv";
    spit(file, std::string(valid_subject_text) + "recordings:\n  - {file: ../up.csv, experiment: 1, load: 0}\n" +
                   "  - {file: \"" + abs.string() + "\", experiment: 3, load: 2}\n");
    const auto loaded = armfit::load_subject(file);
    REQUIRE(loaded.recordings.size() == 2);
    CHECK(loaded.recordings[0].file == dir.path / "up.csv");
    CHECK(loaded.recordings[0].file_as_written == "../up.csv");
    CHECK(loaded.recordings[1].file == abs);
    // The folder comes from the path as given, so a relative subject path gives relative
    // recording paths (relative to the same working directory).
    const fs::path rel = fs::relative(file);
    if (!rel.empty() && rel.is_relative()) {
      const auto l2 = armfit::load_subject(rel);
      CHECK(l2.file == rel);
      CHECK(l2.recordings[0].file == (rel.parent_path() / "../up.csv").lexically_normal());
      CHECK(l2.recordings[1].file == abs);
    }
  }
  SECTION("YAML 1.2 spellings of true and false; -0 kg is 0 kg") {
    spit(file, std::string(valid_subject_text) +
                   "recordings:\n"
                   "  - {file: a.csv, experiment: 1, load: -0, exclude: True}\n"
                   "  - {file: b.csv, experiment: 2, load: 1.0, exclude: FALSE}\n"
                   "  - {file: c.csv, experiment: 3.0, load: \"2\", exclude: false, note: 42}\n");
    const auto loaded = armfit::load_subject(file);
    REQUIRE(loaded.recordings.size() == 3);
    CHECK(loaded.recordings[0].exclude == true);
    CHECK(loaded.recordings[0].load_kg == 0.0);
    CHECK_FALSE(std::signbit(loaded.recordings[0].load_kg));
    CHECK(loaded.recordings[1].exclude == false);
    CHECK(loaded.recordings[2].experiment == Experiment::extension_leaned);
    CHECK(loaded.recordings[2].load_kg == 2.0);
    CHECK(loaded.recordings[2].note == "42");
  }
  SECTION("empty list and map; a swap of two markers; a mapping onto a mapped marker's name") {
    spit(file, std::string(valid_subject_text) + "recordings: []\nmarkers: {}\n");
    const auto loaded = armfit::load_subject(file);
    CHECK(loaded.recordings.empty());
    CHECK(loaded.markers.file_name_of.empty());
    spit(file, std::string(valid_subject_text) + "markers: {WriA: WriB, WriB: WriA, Hand: Hand}\n");
    const auto l2 = armfit::load_subject(file);
    CHECK(l2.markers.in_file("WriA") == "WriB");
    CHECK(l2.markers.in_file("WriB") == "WriA");
    CHECK(l2.markers.in_file("Hand") == "Hand");
    spit(file, std::string(valid_subject_text) + "markers: {WriA: WriB, WriB: W2}\n");
    CHECK(armfit::load_subject(file).markers.in_file("WriA") == "WriB");
  }
  SECTION("the same file under two spellings, and distinct files of similar names") {
    spit(file, std::string(valid_subject_text) +
                   "recordings:\n"
                   "  - {file: a.csv, experiment: 2, load: 0}\n"
                   "  - {file: A.csv, experiment: 2, load: 0}\n"
                   "  - {file: x/a.csv, experiment: 2, load: 0}\n");
    CHECK(armfit::load_subject(file).recordings.size() == 3);
    spit(file, std::string(valid_subject_text) +
                   "recordings:\n"
                   "  - {file: a.csv, experiment: 2, load: 0}\n"
                   "  - {file: x/../a.csv, experiment: 3, load: 1}\n");
    CHECK_THROWS_WITH(armfit::load_subject(file),
                      Catch::Contains(":8: recordings[2].file: \"x/../a.csv\" listed twice (also "
                                      "recordings[1] on line 7, written \"a.csv\")"));
  }
}

TEST_CASE("subject file: a fit section with every key", "[io]") {
  const fs::path file = good_dir / "P9_fit.yaml";
  const auto loaded = armfit::load_subject(file);
  const armfit::FitSettings& f = loaded.fit;
  CHECK(f.experiments == std::vector<Experiment>{Experiment::extension_leaned, Experiment::extension_vertical});
  CHECK(f.loads == std::vector<double>{2.0, 0.5, 0.0});
  CHECK_FALSE(std::signbit(f.loads[2]));
  CHECK(f.window_s == 1.5);
  CHECK(f.weight_by_spread == true);
  CHECK(f.validation_experiments == std::vector<Experiment>{Experiment::flexion_horizontal});
  CHECK(f.validation_window_s == 0.25);
  REQUIRE(f.earlier_fit.has_value());
  CHECK(*f.earlier_fit == (good_dir.parent_path() / "fits" / "P9.table3.yaml").lexically_normal());
  CHECK(f.earlier_fit->is_absolute());
  CHECK(f.algorithm == armfit::FitAlgorithm::subplex);
  CHECK(f.muscle_torque_sign == MuscleTorqueSign::as_printed);
  // The fit's sign overrides the model's only in the fit; the subject keeps its own.
  CHECK(loaded.subject.sign == MuscleTorqueSign::consistent);
  CHECK(loaded.warnings.empty());
}

TEST_CASE("subject file: fit defaults, and the keys one at a time", "[io]") {
  const auto check_journal_defaults = [](const armfit::FitSettings& f) {
    CHECK(f.experiments == std::vector<Experiment>{Experiment::flexion_horizontal, Experiment::extension_leaned});
    CHECK(f.loads == std::vector<double>{0.0, 1.0, 2.0});
    CHECK(f.window_s == 2.0);
    CHECK(f.weight_by_spread == false);
    CHECK(f.validation_experiments == std::vector<Experiment>{Experiment::extension_vertical});
    CHECK(f.validation_window_s == 0.4);
    CHECK_FALSE(f.earlier_fit.has_value());
    CHECK(f.algorithm == armfit::FitAlgorithm::nelder_mead);
    CHECK_FALSE(f.muscle_torque_sign.has_value());
  };
  ScratchDir dir;
  fs::create_directories(dir.path / "sub");
  const fs::path file = dir.path / "sub" / "t.yaml";

  SECTION("no fit section, and an empty one") {
    spit(file, valid_subject_text);
    check_journal_defaults(armfit::load_subject(file).fit);
    spit(file, std::string(valid_subject_text) + "fit: {}\n");
    check_journal_defaults(armfit::load_subject(file).fit);
    spit(file, std::string(valid_subject_text) + "fit: {validation: {}}\n");
    check_journal_defaults(armfit::load_subject(file).fit);
    // The shipped subjects without a fit section, and the recordings file with an empty one.
    check_journal_defaults(armfit::load_subject(good_dir / "P9_recordings.yaml").fit);
  }
  SECTION("a key given leaves the others at their defaults") {
    spit(file, std::string(valid_subject_text) + "fit: {loads: [1]}\n");
    armfit::FitSettings f = armfit::load_subject(file).fit;
    CHECK(f.loads == std::vector<double>{1.0});
    f.loads = armfit::FitSettings{}.loads;
    check_journal_defaults(f);

    spit(file, std::string(valid_subject_text) + "fit: {validation: {window: 1.2}}\n");
    f = armfit::load_subject(file).fit;
    CHECK(f.validation_window_s == 1.2);
    CHECK(f.validation_experiments == std::vector<Experiment>{Experiment::extension_vertical});

    spit(file, std::string(valid_subject_text) + "fit: {algorithm: nelder_mead, weight_by_spread: FALSE}\n");
    check_journal_defaults(armfit::load_subject(file).fit);

    spit(file, std::string(valid_subject_text) + "fit: {muscle_torque_sign: consistent, window: 10}\n");
    f = armfit::load_subject(file).fit;
    CHECK(f.muscle_torque_sign == MuscleTorqueSign::consistent);
    CHECK(f.window_s == 10.0);
  }
  SECTION("every experiment fitted, none held out; numbers written as text") {
    spit(file, std::string(valid_subject_text) +
                   "fit: {experiments: [1, \"2\", 3.0], validation: {experiments: []}}\n");
    const armfit::FitSettings f = armfit::load_subject(file).fit;
    CHECK(f.experiments == std::vector<Experiment>{Experiment::extension_vertical,
                                                   Experiment::flexion_horizontal,
                                                   Experiment::extension_leaned});
    CHECK(f.validation_experiments.empty());
    // Held-out 2 and 3 while fitting 1 only.
    spit(file, std::string(valid_subject_text) +
                   "fit: {experiments: [1], validation: {experiments: [3, 2]}}\n");
    CHECK(armfit::load_subject(file).fit.validation_experiments ==
          std::vector<Experiment>{Experiment::extension_leaned, Experiment::flexion_horizontal});
  }
  SECTION("earlier_fit: relative to the subject file's folder, or absolute") {
    spit(file, std::string(valid_subject_text) + "fit: {earlier_fit: ../P1.table3.yaml}\n");
    CHECK(armfit::load_subject(file).fit.earlier_fit == dir.path / "P1.table3.yaml");
    spit(file, std::string(valid_subject_text) + "fit: {earlier_fit: P1.table3.yaml}\n");
    CHECK(armfit::load_subject(file).fit.earlier_fit == dir.path / "sub" / "P1.table3.yaml");
    const fs::path abs = dir.path / "elsewhere" / "p.yaml";
    spit(file, std::string(valid_subject_text) + "fit: {earlier_fit: \"" + abs.string() + "\"}\n");
    CHECK(armfit::load_subject(file).fit.earlier_fit == abs);
    // A relative subject path gives an earlier_fit relative to the same working directory.
    spit(file, std::string(valid_subject_text) + "fit: {earlier_fit: P1.table3.yaml}\n");
    const fs::path rel = fs::relative(file);
    if (!rel.empty() && rel.is_relative()) {
      CHECK(armfit::load_subject(rel).fit.earlier_fit ==
            (rel.parent_path() / "P1.table3.yaml").lexically_normal());
    }
  }
  SECTION("the lines of list entries are their own") {
    spit(file, std::string(valid_subject_text) + "fit:\n  loads:\n    - 0\n    - 1\n    - .nan\n");
    CHECK_THROWS_WITH(armfit::load_subject(file),
                      Catch::Contains("t.yaml:10: fit.loads[3]: must be a finite number, got .nan"));
  }
}

TEST_CASE("subject file: muscle_torque_sign names", "[io]") {
  CHECK(armfit::parse_muscle_torque_sign("consistent") == MuscleTorqueSign::consistent);
  CHECK(armfit::parse_muscle_torque_sign("as_printed") == MuscleTorqueSign::as_printed);
  CHECK(armfit::to_string(MuscleTorqueSign::consistent) == "consistent");
  CHECK(armfit::to_string(MuscleTorqueSign::as_printed) == "as_printed");
  CHECK_THROWS_WITH(armfit::parse_muscle_torque_sign("Consistent"),
                    Catch::Contains("consistent|as_printed"));
  CHECK_THROWS_AS(armfit::parse_muscle_torque_sign(""), std::invalid_argument);
}

TEST_CASE("subject file: InputError message layout", "[io]") {
  CHECK(std::string(InputError("a.yaml", 5, "arm.d22", "too small").what()) ==
        "a.yaml:5: arm.d22: too small");
  CHECK(std::string(InputError("a.yaml", 0, "arm.d22", "too small").what()) ==
        "a.yaml: arm.d22: too small");
  CHECK(std::string(InputError("a.yaml", 3, "", "invalid YAML").what()) == "a.yaml:3: invalid YAML");
  CHECK(std::string(InputError("a.yaml", -1, "", "file not found").what()) == "a.yaml: file not found");
  const InputError e("f", 7, "x", "r");
  CHECK(e.file() == "f");
  CHECK(e.line() == 7);
  CHECK(e.field() == "x");
  CHECK(e.reason() == "r");
}

TEST_CASE("params file: the shipped Table 3 files", "[io]") {
  for (const auto& [name, v] : table3) {
    INFO(name);
    const fs::path file = source_dir / "data" / (name + ".table3.yaml");
    const PassiveParams<double> p = armfit::load_params(file);
    CHECK(p.as_array() == v);
    const YAML::Node doc = YAML::LoadFile(file.string());
    CHECK(doc["subject"].as<std::string>() == name);
    CHECK_THAT(doc["note"].as<std::string>(), Catch::Contains("Table 3"));
  }
}

TEST_CASE("params file: format_params_yaml round-trips bit-exactly", "[io]") {
  ScratchDir dir;
  const fs::path file = dir.path / "p.yaml";
  std::vector<PassiveParams<double>> cases;
  for (const auto& [name, v] : table3) cases.push_back(PassiveParams<double>::from_array(v));
  const double tiny = std::numeric_limits<double>::denorm_min();
  cases.push_back({0.0, 1000.0, 100.0, std::nextafter(1000.0, 0.0), 1.0 / 3.0, tiny, 100.0});
  cases.push_back({0.1 + 0.2, 2.0 / 3.0, 1e-300, 123.456789123456789, 5e-324 * 3, 999.999999999, M_PI});
  // Random bit patterns of non-negative finite doubles within the valid ranges cover what an
  // optimiser may produce.
  std::mt19937_64 rng(20240611);
  for (int i = 0; i < 200; ++i) {
    std::array<double, 7> v{};
    for (std::size_t k = 0; k < v.size(); ++k) {
      double& x = v[k];
      do {
        const std::uint64_t bits = rng() & ~(std::uint64_t{1} << 63);
        std::memcpy(&x, &bits, sizeof x);
      } while (!std::isfinite(x) || x > armfit::passive_parameters[k].upper);
    }
    cases.push_back(PassiveParams<double>::from_array(v));
  }
  for (const auto& p : cases) {
    const std::string text = armfit::format_params_yaml(p, "P1", "fit of 2024-06-11");
    spit(file, text);
    const auto back = armfit::load_params(file).as_array();
    const auto orig = p.as_array();
    for (std::size_t i = 0; i < orig.size(); ++i) {
      INFO(text);
      CHECK(same_bits(back[i], orig[i]));
    }
  }

  SECTION("layout, and subject and note survive any characters") {
    const std::string note = "seed \"zeros\": MAE 0.19 rad # not a comment\nsecond line\\";
    const std::string text = armfit::format_params_yaml(cases[0], "P 1: x", note);
    CHECK(text.rfind("# ", 0) == 0);
    CHECK_THAT(text, Catch::Contains("\nb_lim: 0.006"));
    spit(file, text);
    const YAML::Node doc = YAML::LoadFile(file.string());
    CHECK(doc["subject"].as<std::string>() == "P 1: x");
    CHECK(doc["note"].as<std::string>() == note);
    CHECK(armfit::load_params(file).as_array() == cases[0].as_array());
  }
  SECTION("empty subject and note are left out") {
    const std::string text = armfit::format_params_yaml(cases[0], "", "");
    CHECK(text.find("subject") == std::string::npos);
    CHECK(text.find("note") == std::string::npos);
    spit(file, text);
    CHECK(armfit::load_params(file).as_array() == cases[0].as_array());
  }
  SECTION("values outside the one valid range are refused, at both ends") {
    // The range is the fit's bounds: whatever the fit could write, load_params reads back.
    const auto lo = armfit::lower_bounds(), hi = armfit::upper_bounds();
    for (std::size_t k = 0; k < 7; ++k) {
      const armfit::ParamSpec& r = armfit::passive_parameters[k];
      CHECK(lo[k] == r.lower);
      CHECK(hi[k] == r.upper);
      std::array<double, 7> v = cases[0].as_array();
      v[k] = r.upper;
      spit(file, armfit::format_params_yaml(PassiveParams<double>::from_array(v), "", ""));
      CHECK(armfit::load_params(file).as_array()[k] == r.upper);
      v[k] = std::nextafter(r.upper, 2 * r.upper);
      spit(file, armfit::format_params_yaml(PassiveParams<double>::from_array(v), "", ""));
      CHECK_THROWS_WITH(armfit::load_params(file),
                        Catch::Contains(fmt::format("{}: must be <= {} (valid range [{}, {}] {}), got", r.name,
                                                    r.upper, r.lower, r.upper, r.unit)));
    }
    spit(file, armfit::format_params_yaml({80, 5000, 0, 0, 0, 0, 1}, "", ""));
    CHECK_THROWS_WITH(armfit::load_params(file),
                      Catch::Contains("k_m1: must be <= 1000 (valid range [0, 1000] N/m), got 5000"));
    spit(file, armfit::format_params_yaml({150, 1, 0, 0, 0, 0, 1}, "", ""));
    CHECK_THROWS_WITH(armfit::load_params(file),
                      Catch::Contains("b_arm: must be <= 100 (valid range [0, 100] N m s/rad), got 150"));
  }
}

TEST_CASE("params file: write_file_atomically replaces the file and leaves no temporary", "[io]") {
  ScratchDir dir;
  const fs::path file = dir.path / "x.yaml";
  armfit::write_file_atomically(file, "first\n");
  CHECK(slurp(file) == "first\n");
  armfit::write_file_atomically(file, "second, longer than the first\n");
  CHECK(slurp(file) == "second, longer than the first\n");
  armfit::write_file_atomically(file, "");
  CHECK(slurp(file).empty());
  CHECK(directory_names(dir.path) == std::vector<std::string>{"x.yaml"});

  SECTION("a path under a regular file fails with the file name and the OS reason") {
    const fs::path blocker = dir.path / "some_file";
    spit(blocker, "not a directory");
    const fs::path target = blocker / "x.yaml";
    CHECK_THROWS_AS(armfit::write_file_atomically(target, "data"), std::runtime_error);
    CHECK_THROWS_WITH(armfit::write_file_atomically(target, "data"),
                      Catch::Contains(target.string()) && Catch::Contains("Not a directory"));
  }
  SECTION("a failed rename removes the temporary") {
    fs::create_directory(dir.path / "a_dir");
    fs::create_directory(dir.path / "a_dir" / "inside");  // non-empty: rename(2) cannot replace it
    CHECK_THROWS_WITH(armfit::write_file_atomically(dir.path / "a_dir", "data"),
                      Catch::Contains("a_dir") && Catch::Contains("rename"));
    auto names = directory_names(dir.path);
    std::sort(names.begin(), names.end());
    CHECK(names == std::vector<std::string>{"a_dir", "x.yaml"});
  }
}

TEST_CASE("subject file: every bad input is rejected with its own message", "[io]") {
  enum Kind { subject, params };
  struct Case {
    const char* file;
    Kind kind;
    const char* fragment;
  };
  // The fragment includes "name:LINE:" where the line number matters to the user.
  const std::vector<Case> cases = {
      {"empty.yaml", subject, "empty.yaml: file is empty"},
      {"comments_only.yaml", subject, "comments_only.yaml: file is empty (only comments)"},
      {"invalid_yaml.yaml", subject, "invalid_yaml.yaml:4: invalid YAML: end of map flow not found"},
      {"top_level_list.yaml", subject, "top_level_list.yaml:2: expected a map of keys at the top level, got a list"},
      {"two_documents.yaml", subject, "two_documents.yaml:8: more than one YAML document"},
      {"missing_d12.yaml", subject, "missing_d12.yaml:4: arm.d12: missing key"},
      {"missing_limits.yaml", subject, ": limits: missing key"},
      {"missing_subject.yaml", subject, ": subject: missing key"},
      {"empty_subject.yaml", subject, "empty_subject.yaml:2: subject: must be a non-empty name"},
      {"misspelt_body_key.yaml", subject, "misspelt_body_key.yaml:3: body.hieght: unknown key (did you mean height?)"},
      {"misspelt_top_key.yaml", subject, "misspelt_top_key.yaml:6: limit: unknown key (did you mean limits?)"},
      {"ambiguous_key.yaml", subject, "arm.d23: unknown key (did you mean d21 or d22?)"},
      {"unknown_key.yaml", subject, "unknown_key.yaml:7: colour: unknown key (known keys: subject, body, arm, limits, model, markers, joint_centres, release, recordings, fit)"},
      {"duplicate_key.yaml", subject, "duplicate_key.yaml:6: arm.d11: duplicated key (first given on line 5)"},
      {"not_a_number.yaml", subject, "arm.d12: expected a number, got \"abc\""},
      {"number_is_list.yaml", subject, "arm.d12: expected a number, got a list"},
      {"number_is_map.yaml", subject, "body.mass: expected a number, got a map"},
      {"number_missing.yaml", subject, "number_missing.yaml:6: body.mass: expected a number, got no value"},
      {"out_of_range.yaml", subject, "arm.d12: number \"1e400\" is out of range"},
      {"nan_length.yaml", subject, "nan_length.yaml:5: arm.x10: must be a finite number, got .nan"},
      {"negative_length.yaml", subject, "arm.r_arm: must be > 0 (a length in m), got -0.035"},
      {"zero_mass.yaml", subject, "arm.m_arm: must be > 0 (a mass in kg), got 0"},
      {"zero_height.yaml", subject, "body.height: must be > 0 (a length in m), got 0"},
      {"bad_d22.yaml", subject, "bad_d22.yaml:5: arm.d22: must be greater than d21 = 0.045 m"},
      {"limits_swapped.yaml", subject, "limits.theta_lim2: must be less than theta_lim1 (0.873 rad), got 2.618"},
      {"limit_above_pi.yaml", subject, "limits.theta_lim1: must be <= pi"},
      {"limit_negative.yaml", subject, "limits.theta_lim2: must be >= 0 rad, got -0.1"},
      {"section_not_map.yaml", subject, "section_not_map.yaml:3: body: expected a map, got \"1.65\""},
      {"J_not_map.yaml", subject, "arm.J: expected a map of hand load [kg] to J [kg m^2], got a list"},
      {"J_bad_key.yaml", subject, "arm.J: load key \"none\" is not a hand load"},
      {"J_negative_key.yaml", subject, "arm.J: load key -1 must be >= 0 kg"},
      {"J_absurd_key.yaml", subject, "J_absurd_key.yaml:6: arm.J: load key 1000 is not a plausible hand load (kg, at most 10; g or lb instead of kg?)"},
      {"J_duplicate_load.yaml", subject, "J_duplicate_load.yaml:7: arm.J: load 1 kg listed twice (first on line 6)"},
      {"J_zero_value.yaml", subject, "arm.J.0: must be > 0 (a moment of inertia in kg m^2), got 0"},
      {"sign_unknown.yaml", subject, "model.muscle_torque_sign: unknown value \"printed\" (expected consistent|as_printed)"},
      {"gravity_zero.yaml", subject, "model.gravity: must be > 0 (m/s^2), got 0"},
      {"gravity_inf.yaml", subject, "model.gravity: must be a finite number, got .inf"},
      {"model_misspelt.yaml", subject, "model.graviti: unknown key (did you mean gravity?)"},
      {"params_negative_spring.yaml", params, "params_negative_spring.yaml:4: k_m1: must be >= 0 (valid range [0, 1000] N/m), got -1"},
      {"params_spring_above_range.yaml", params, "params_spring_above_range.yaml:4: k_m1: must be <= 1000 (valid range [0, 1000] N/m), got 1e4"},
      {"params_damper_above_range.yaml", params, "params_damper_above_range.yaml:9: b_lim: must be <= 100 (valid range [0, 100] N m s/rad), got 100.5"},
      {"params_negative_damper.yaml", params, "b_m2: must be >= 0 (valid range [0, 100] N s/m), got -0.5"},
      {"params_missing.yaml", params, ": b_lim: missing key"},
      {"params_misspelt.yaml", params, "params_misspelt.yaml:8: k_lin: unknown key (did you mean k_lim?)"},
      {"params_nan.yaml", params, "b_arm: must be a finite number, got .NaN"},
      {"params_text.yaml", params, "b_arm: expected a number, got \"fast\""},
      {"params_duplicate.yaml", params, "params_duplicate.yaml:10: k_m2: duplicated key (first given on line 6)"},
      {"params_top_scalar.yaml", params, "expected a map of keys at the top level, got \"just some text\""},
      {"params_note_list.yaml", params, "note: expected text, got a list"},
      {"recordings_not_list.yaml", subject, "recordings_not_list.yaml:7: recordings: expected a list of entries {file: PATH, experiment: 1|2|3, load: KG}, got a map"},
      {"recordings_null.yaml", subject, "recordings_null.yaml:8: recordings: expected a list of entries {file: PATH, experiment: 1|2|3, load: KG}, got no value (leave the key out, or write [], for none)"},
      {"recordings_entry_not_map.yaml", subject, "recordings_entry_not_map.yaml:9: recordings[2]: expected a map {file: PATH, experiment: 1|2|3, load: KG}, got \"trials/e2_0kg_2.csv\""},
      {"recordings_missing_file.yaml", subject, "recordings_missing_file.yaml:8: recordings[1].file: missing key"},
      {"recordings_missing_experiment.yaml", subject, "recordings_missing_experiment.yaml:9: recordings[2].experiment: missing key"},
      {"recordings_missing_load.yaml", subject, "recordings_missing_load.yaml:8: recordings[1].load: missing key"},
      {"recordings_misspelt_key.yaml", subject, "recordings_misspelt_key.yaml:9: recordings[2].exlude: unknown key (did you mean exclude?)"},
      {"recordings_unknown_key.yaml", subject, "recordings[1].trial: unknown key (known keys: file, experiment, load, exclude, note, release, columns)"},
      {"recordings_duplicate_key.yaml", subject, "recordings_duplicate_key.yaml:11: recordings[1].load: duplicated key (first given on line 10)"},
      {"recordings_file_empty.yaml", subject, "recordings_file_empty.yaml:8: recordings[1].file: must be a non-empty file path"},
      {"recordings_file_list.yaml", subject, "recordings[1].file: expected a file path, got a list"},
      {"recordings_experiment_4.yaml", subject, "recordings_experiment_4.yaml:10: recordings[3].experiment: unknown experiment 4 (expected 1, 2 or 3)"},
      {"recordings_experiment_fraction.yaml", subject, "recordings[1].experiment: unknown experiment 2.5 (expected 1, 2 or 3)"},
      {"recordings_experiment_text.yaml", subject, "recordings[1].experiment: expected the experiment number 1, 2 or 3, got \"flexion\""},
      {"recordings_load_negative.yaml", subject, "recordings_load_negative.yaml:8: recordings[1].load: must be >= 0 (a hand load in kg), got -1"},
      {"recordings_load_absurd.yaml", subject, "recordings_load_absurd.yaml:8: recordings[1].load: 50 is not a plausible value (a hand load in kg, at most 10; g or lb instead of kg?)"},
      {"recordings_load_nan.yaml", subject, "recordings[1].load: must be a finite number, got .nan"},
      {"recordings_load_unit.yaml", subject, "recordings[1].load: expected a number, got \"1kg\""},
      {"recordings_exclude_yes.yaml", subject, "recordings[1].exclude: expected true or false, got \"yes\" (yes/no/on/off are not accepted as booleans; write true or false)"},
      {"recordings_exclude_text.yaml", subject, "recordings[1].exclude: expected true or false, got \"maybe\""},
      {"recordings_note_list.yaml", subject, "recordings[1].note: expected text, got a list"},
      {"recordings_duplicate_file.yaml", subject, "recordings_duplicate_file.yaml:10: recordings[3].file: \"./trials/e2_0kg_1.csv\" listed twice (also recordings[1] on line 8, written \"trials/e2_0kg_1.csv\")"},
      {"recordings_duplicate_same_text.yaml", subject, "recordings_duplicate_same_text.yaml:11: recordings[2].file: \"trials/e3_2kg_1.csv\" listed twice (also recordings[1] on line 8)"},
      {"markers_not_map.yaml", subject, "markers_not_map.yaml:7: markers: expected a map of marker name (ShoTop, ..., TrigB) to the name in the recording files, got a list"},
      {"markers_unknown.yaml", subject, "markers_unknown.yaml:9: markers.ElbowOut: unknown key (did you mean ElbOut?)"},
      {"markers_case.yaml", subject, "markers.wria: unknown key (did you mean WriA?)"},
      {"markers_empty_name.yaml", subject, "markers_empty_name.yaml:8: markers.Hand: must be a non-empty marker name"},
      {"markers_name_list.yaml", subject, "markers.Hand: expected the marker's name in the recording files, got a list"},
      {"markers_prefix.yaml", subject, "markers.Hand: \"P1:Knuckle\" contains ':'; give the name without the subject prefix (e.g. \"Knuckle\")"},
      {"markers_same_name.yaml", subject, "markers_same_name.yaml:9: markers.WriB: \"Wrist\" is already the file name of WriA (line 8); two markers cannot share one name"},
      {"markers_onto_unlisted.yaml", subject, "markers_onto_unlisted.yaml:8: markers.WriA: \"WriB\" is the file name of marker WriB too, which is not listed and so keeps its own name; map WriB as well (e.g. WriB: WriA for a swap)"},
      {"fit_not_map.yaml", subject, "fit_not_map.yaml:7: fit: expected a map of fit settings, got a list"},
      {"fit_null.yaml", subject, "fit: expected a map of fit settings, got no value (leave the key out, or write {}, for the defaults)"},
      {"fit_misspelt_key.yaml", subject, "fit_misspelt_key.yaml:9: fit.experiment: unknown key (did you mean experiments?)"},
      {"fit_duplicate_key.yaml", subject, "fit_duplicate_key.yaml:10: fit.window: duplicated key (first given on line 8)"},
      {"fit_experiment_4.yaml", subject, "fit_experiment_4.yaml:8: fit.experiments[2]: unknown experiment 4 (expected 1, 2 or 3)"},
      {"fit_experiments_scalar.yaml", subject, "fit.experiments: expected a list of experiment numbers 1, 2 or 3, e.g. [2, 3], got \"2\""},
      {"fit_experiments_empty.yaml", subject, "fit_experiments_empty.yaml:8: fit.experiments: must list at least one entry (experiment numbers 1, 2 or 3, e.g. [2, 3])"},
      {"fit_experiments_duplicate.yaml", subject, "fit_experiments_duplicate.yaml:11: fit.experiments[3]: experiment 2 listed twice (also fit.experiments[1])"},
      {"fit_held_out_fitted.yaml", subject, "fit_held_out_fitted.yaml:8: fit.validation.experiments[2]: experiment 2 is both fitted and held out (fit.experiments is [2, 3] by default)"},
      {"fit_fitted_held_out_default.yaml", subject, "fit_fitted_held_out_default.yaml:9: fit.experiments[1]: experiment 1 is both fitted and held out (fit.validation.experiments is [1] by default; write validation: {experiments: []} to hold none out)"},
      {"fit_loads_empty.yaml", subject, "fit.loads: must list at least one entry (hand loads in kg, e.g. [0, 1, 2])"},
      {"fit_loads_duplicate.yaml", subject, "fit_loads_duplicate.yaml:11: fit.loads[3]: load 1 kg listed twice (also fit.loads[2])"},
      {"fit_load_negative.yaml", subject, "fit.loads[2]: must be >= 0 (a hand load in kg), got -1"},
      {"fit_load_absurd.yaml", subject, "fit.loads[2]: 2000 is not a plausible value (a hand load in kg, at most 10; g or lb instead of kg?)"},
      {"fit_load_unit.yaml", subject, "fit.loads[2]: expected a number, got \"1kg\""},
      {"fit_window_zero.yaml", subject, "fit_window_zero.yaml:8: fit.window: must be > 0 and <= 10 (a time window in s), got 0"},
      {"fit_window_ms.yaml", subject, "fit.window: must be > 0 and <= 10 (a time window in s), got 2000"},
      {"fit_window_inf.yaml", subject, "fit.window: must be a finite number, got .inf"},
      {"fit_weight_yes.yaml", subject, "fit.weight_by_spread: expected true or false, got \"yes\" (yes/no/on/off are not accepted as booleans; write true or false)"},
      {"fit_weight_number.yaml", subject, "fit.weight_by_spread: expected true or false, got \"1\""},
      {"fit_validation_not_map.yaml", subject, "fit.validation: expected a map {experiments: [1], window: S}, got a list"},
      {"fit_validation_misspelt.yaml", subject, "fit_validation_misspelt.yaml:10: fit.validation.experiment: unknown key (did you mean experiments?)"},
      {"fit_validation_window_negative.yaml", subject, "fit.validation.window: must be > 0 (a time window in s), got -0.4"},
      {"fit_validation_duplicate.yaml", subject, "fit.validation.experiments[2]: experiment 1 listed twice (also fit.validation.experiments[1])"},
      {"fit_earlier_fit_empty.yaml", subject, "fit_earlier_fit_empty.yaml:8: fit.earlier_fit: must be a non-empty file path (leave the key out for no earlier fit)"},
      {"fit_earlier_fit_list.yaml", subject, "fit.earlier_fit: expected the path of a parameters file, got a list"},
      {"fit_algorithm_unknown.yaml", subject, "fit_algorithm_unknown.yaml:8: fit.algorithm: unknown algorithm \"bobyqa\" (expected subplex|nelder_mead)"},
      {"fit_sign_unknown.yaml", subject, "fit.muscle_torque_sign: unknown value \"printed\" (expected consistent|as_printed)"},
      // Not files of their own: a path that does not exist, and the directory itself.
      {"does_not_exist.yaml", subject, "does_not_exist.yaml: file not found"},
      {"does_not_exist.yaml", params, "does_not_exist.yaml: file not found"},
      {"", subject, "bad: is a directory"},
  };

  std::set<std::string> covered;
  for (const Case& c : cases) {
    const fs::path file = c.file[0] ? bad_dir / c.file : bad_dir;
    INFO(file.string());
    covered.insert(c.file);
    try {
      if (c.kind == subject) {
        armfit::load_subject(file);
      } else {
        armfit::load_params(file);
      }
      FAIL("accepted a bad file");
    } catch (const InputError& e) {
      const std::string what = e.what();
      CHECK_THAT(what, Catch::Contains(c.fragment));
      CHECK_THAT(what, Catch::StartsWith(file.string()));
      CHECK(what.find('\n') == std::string::npos);
      CHECK(e.file() == file.string());
    }
  }
  // Every file in bad/ is in the table, so none sits there untested.
  for (const std::string& name : directory_names(bad_dir)) {
    INFO(name);
    CHECK(covered.count(name) == 1);
  }
}
