// The synthetic-recording generator: its default truths behave as the journal describes the
// measured arms (sec. 7.2-7.4), its output is deterministic and trial-independent, and the
// markers it writes give back the simulated angle through the journal's eqs. 13-18.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "armfit/model.hpp"
#include "io/input_error.hpp"
#include "io/subject_file.hpp"
#include "recordings/angle_csv.hpp"
#include "recordings/vicon_csv.hpp"
#include "simulate/simulator.hpp"
#include "synth/protocol.hpp"
#include "synth/random.hpp"
#include "synth/truth_file.hpp"

namespace {

constexpr double deg = M_PI / 180;

std::string source_path(const std::string& rel) { return std::string(ARMFIT_SOURCE_DIR) + "/" + rel; }

armfit::Subject subject(int n) {
  return armfit::load_subject(source_path("data/P" + std::to_string(n) + ".yaml")).subject;
}

armfit::SyntheticTruth default_truth(int n) {
  return armfit::load_truth(source_path("data/synthetic/P" + std::to_string(n) + ".truth.yaml"));
}

const armfit::ConfigurationObservation& find(const std::vector<armfit::ConfigurationObservation>& obs,
                                             int experiment, double load) {
  for (const auto& o : obs)
    if (armfit::number(o.experiment) == experiment && o.load_kg == load) return o;
  throw std::logic_error("configuration missing");
}

/// Elbow angle of one frame by the journal's eqs. 13-18.
double angle_from_markers(const armfit::MarkerData& m, std::size_t f) {
  auto at = [&](const char* name) { return m.xyz[*m.find(name)][f]; };
  armfit::Point3 sho{}, elb{}, wri{};
  for (int a = 0; a < 3; ++a) {
    sho[a] = (at("ShoTop")[a] + at("ShoFro")[a] + at("ShoRea")[a]) / 3;
    elb[a] = (at("ElbOut")[a] + at("ElbIn")[a]) / 2;
    wri[a] = (at("WriA")[a] + at("WriB")[a]) / 2;
  }
  double dot = 0, na = 0, nb = 0;
  for (int a = 0; a < 3; ++a) {
    const double A = sho[a] - elb[a], B = wri[a] - elb[a];
    dot += A * B;
    na += A * A;
    nb += B * B;
  }
  return std::acos(dot / std::sqrt(na * nb));
}

const char* minimal_truth =
    "synthetic: true\n"
    "subject: P1\n"
    "params: {b_arm: 0.1, k_m1: 300, b_m1: 1, k_m2: 40, b_m2: 2, k_lim: 80, b_lim: 1}\n"
    "noise: {marker_sd_mm: 0.3, drift_mm: 2.5, theta0_sd_deg: 1}\n"
    "not_relaxed: {experiment: 3, load: 0, trial: 2, muscle: biceps, force: 10}\n"
    "gaps: 3\n"
    "effects: []\n";

}  // namespace

TEST_CASE("synth: the default truths reproduce the journal's qualitative observations", "[synth]") {
  for (int n = 1; n <= 4; ++n) {
    const armfit::Subject s = subject(n);
    const armfit::SyntheticTruth t = default_truth(n);
    CHECK(t.subject == s.name);
    const auto obs = armfit::observe_configurations(s, t.params);
    const double lim1 = s.limits.theta_lim1;
    INFO("subject " << s.name);

    // Experiment 1: maximum extension at about 0.4 s, a little inside the limit zone, then a
    // rebound (sec. 7.2, 7.4) -- at every hand load.
    for (double load : {0.0, 1.0, 2.0}) {
      INFO("experiment 1, " << load << " kg");
      const auto& o = find(obs, 1, load);
      CHECK(o.first_turn_time >= 0.3);
      CHECK(o.first_turn_time <= 0.5);
      CHECK(o.first_turn_angle > lim1);
      CHECK(o.first_turn_angle < lim1 + 20 * deg);
      CHECK(o.first_turn_angle - o.second_turn_angle > 3 * deg);
    }

    // Experiment 2: a damped pendulum with at least two cycles in the fitted 2 s, still
    // moving at the end of them (sec. 4.3, 7.4).
    const auto& e2 = find(obs, 2, 0.0);
    CHECK(e2.cycles_2s >= 2.0);
    CHECK(e2.last_swing_amplitude > 2 * deg);

    // Experiment 3 (0 kg): swings up towards the extension limit without reaching it, still
    // moving at 2 s (sec. 7.2). P3's biceps is slack below ~129 deg and barely stretched at
    // 150 deg (x10 = 155 mm, d11 = 37.5 mm), so only b_arm <= 0.3 N m s/rad holds back its
    // heavy forearm, and a b_arm that keeps it below 148 deg leaves experiment 2 with fewer
    // than two cycles: P3 is held to "a few degrees inside the limit zone" (its truth file
    // says so). With a hand load no plausible passive values keep experiment 3 out of the
    // limit zone (gravity alone releases 4-8 J on the way down), so loads are not checked.
    const auto& e3 = find(obs, 3, 0.0);
    if (s.name == "P3") {
      CHECK(e3.first_turn_angle > 135 * deg);
      CHECK(e3.first_turn_angle < lim1 + 8 * deg);
    } else {
      CHECK(e3.first_turn_angle >= 135 * deg);
      CHECK(e3.first_turn_angle <= 148 * deg);
      CHECK(e3.max_angle_2s < lim1);
    }
    CHECK(e3.last_swing_amplitude > 2 * deg);
  }
}

TEST_CASE("synth: the protocol has 48 trials in the journal's order", "[synth]") {
  const auto plan = armfit::protocol_plan();
  REQUIRE(plan.size() == 48);
  const std::array<double, 16> loads{0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 2, 2, 2, 0, 0, 0};
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const int e = static_cast<int>(i / 16) + 1;
    const int t = static_cast<int>(i % 16) + 1;
    CHECK(armfit::number(plan[i].experiment) == e);
    CHECK(plan[i].trial == t);
    CHECK(plan[i].load_kg == loads[i % 16]);
  }
  CHECK(plan[0].file_name == "exp1_0kg_t01.csv");
  CHECK(plan[18].file_name == "exp2_0kg_t03.csv");
  CHECK(plan[23].file_name == "exp2_1kg_t08.csv");
  CHECK(plan[47].file_name == "exp3_0kg_t16.csv");
}

TEST_CASE("synth: the seeded random numbers are fixed", "[synth]") {
  armfit::Rng a(armfit::derive_seed(1, {2, 3}));
  armfit::Rng b(armfit::derive_seed(1, {2, 3}));
  armfit::Rng c(armfit::derive_seed(1, {3, 2}));
  double sum = 0, sum2 = 0;
  bool differs = false;
  for (int i = 0; i < 20000; ++i) {
    const double x = a.normal();
    CHECK(x == b.normal());
    differs = differs || x != c.normal();
    sum += x;
    sum2 += x * x;
  }
  CHECK(differs);
  CHECK(std::abs(sum / 20000) < 0.03);
  CHECK(std::abs(sum2 / 20000 - 1) < 0.05);
  for (int i = 0; i < 1000; ++i) {
    const long k = a.integer(3, 15);
    CHECK(k >= 3);
    CHECK(k <= 15);
    const double u = a.uniform(0.5, 5.0);
    CHECK(u >= 0.5);
    CHECK(u < 5.0);
  }
}

TEST_CASE("synth: generation is deterministic and trials are independent", "[synth]") {
  const armfit::Subject s = subject(1);
  const armfit::SyntheticTruth t = armfit::parse_truth(minimal_truth, "memory.truth.yaml");
  const armfit::ProtocolOptions opt = armfit::protocol_options_for(s);
  const auto a = armfit::generate_trial(s, t, 7, armfit::Experiment::flexion_horizontal, 8, opt);
  const auto b = armfit::generate_trial(s, t, 7, armfit::Experiment::flexion_horizontal, 8, opt);
  CHECK(a.csv == b.csv);
  CHECK(a.record.plan.file_name == "exp2_1kg_t08.csv");
  const auto c = armfit::generate_trial(s, t, 8, armfit::Experiment::flexion_horizontal, 8, opt);
  CHECK(a.csv != c.csv);
  // Header as Nexus writes it, CRLF, subject prefix, one decimal of mm.
  CHECK(a.csv.rfind("Trajectories\r\n200\r\n,,P1:ShoTop,,,P1:ShoFro,,,", 0) == 0);
  CHECK(a.csv.find("P1:TrigB") != std::string::npos);
  const auto line3 = a.csv.find("\r\n1,0,");
  REQUIRE(line3 != std::string::npos);
  const std::string first_row = a.csv.substr(line3 + 2, a.csv.find("\r\n", line3 + 2) - line3 - 2);
  std::size_t cells = 0, pos = 0;
  while ((pos = first_row.find(',', pos)) != std::string::npos) {
    ++cells;
    const std::size_t end = std::min(first_row.find(',', pos + 1), first_row.size());
    const std::string cell = first_row.substr(pos + 1, end - pos - 1);
    if (cells >= 2) {
      const auto dot = cell.find('.');
      REQUIRE(dot != std::string::npos);
      CHECK(cell.size() - dot - 1 == 1);  // 0.1 mm
    }
    ++pos;
  }
  CHECK(cells == 1 + 30);

  // The whole protocol: 48 trials in order, each trial's text the same as made alone.
  armfit::GeneratorRun run;
  run.seed = 7;
  const armfit::GeneratedProtocol p = armfit::generate_protocol(s, t, run, opt);
  REQUIRE(p.trials.size() == 48);
  REQUIRE(p.files.size() == 50);
  const auto plan = armfit::protocol_plan();
  for (std::size_t i = 0; i < 48; ++i) {
    CHECK(p.files[i].name == plan[i].file_name);
    CHECK(p.trials[i].plan.load_kg == plan[i].load_kg);
    CHECK(p.trials[i].release_time >= 0.5);
    CHECK(p.trials[i].release_time < 5.0);
  }
  CHECK(p.files[16 + 7].text == a.csv);
  CHECK(p.files[48].name == "generated.yaml");
  CHECK(p.files[49].name == "recordings.yaml");
  CHECK(p.files[49].text.find("  - {file: synthetic/P1/exp2_1kg_t08.csv, experiment: 2, load: 1, note: synthetic}") !=
        std::string::npos);

  // Faults: exactly the truth's not-relaxed trial; three gaps, two of them in the QC window.
  int not_relaxed = 0, gaps = 0, inside = 0;
  for (const auto& r : p.trials) {
    if (r.not_relaxed) {
      ++not_relaxed;
      CHECK(armfit::number(r.plan.experiment) == 3);
      CHECK(r.plan.trial == 2);
      CHECK(r.gaps.empty());
    }
    for (const auto& g : r.gaps) {
      ++gaps;
      inside += g.in_qc_window ? 1 : 0;
      CHECK(g.frames >= 3);
      CHECK(g.frames <= 15);
      CHECK(g.in_qc_window == (g.end_after_release >= -0.25 - 0.005 && g.start_after_release <= 2.0 + 0.005));
    }
  }
  CHECK(not_relaxed == 1);
  CHECK(gaps == 3);
  CHECK(inside == 2);
}

TEST_CASE("synth: noise-free markers give back the simulated angle through eqs. 13-18", "[synth]") {
  const armfit::Subject s = subject(1);
  armfit::SyntheticTruth t = armfit::parse_truth(minimal_truth, "memory.truth.yaml");
  t.marker_sd = 0;
  t.drift = 0;
  t.gap_count = 0;
  t.not_relaxed.reset();
  const armfit::ProtocolOptions opt = armfit::protocol_options_for(s);
  armfit::SolverOptions so;
  so.rtol = 1e-8;
  so.atol = 1e-10;
  armfit::Simulator sim(so);
  for (int e = 1; e <= 3; ++e) {
    const auto ex = static_cast<armfit::Experiment>(e);
    const auto g = armfit::generate_trial(s, t, 3, ex, 11, opt);  // a 2 kg trial
    const armfit::MarkerData m = armfit::parse_vicon_csv(g.csv, g.record.plan.file_name);
    REQUIRE(m.frames() == 2000);
    REQUIRE(m.rate_hz == 200);
    CHECK(m.subject_prefix == "P1");
    const double t_r = g.record.release_time;
    // Independent simulation from rest at theta0 on the frame times after the release.
    std::vector<double> grid{0.0};
    std::vector<std::size_t> frames;
    for (std::size_t f = 0; f < m.frames(); ++f) {
      const double tf = static_cast<double>(m.frame[f] - 1) / m.rate_hz;
      if (tf > t_r) {
        grid.push_back(tf - t_r);
        frames.push_back(f);
      }
    }
    armfit::Trajectory traj;
    REQUIRE(sim.simulate(armfit::make_model(s, t.params, ex, 2.0), g.record.theta0, grid, traj).ok());
    double worst = 0;
    for (std::size_t f = 0; f < frames.front(); ++f)
      worst = std::max(worst, std::abs(angle_from_markers(m, f) - g.record.theta0));
    for (std::size_t i = 0; i < frames.size(); ++i)
      worst = std::max(worst, std::abs(angle_from_markers(m, frames[i]) - traj.theta[i + 1]));
    INFO("experiment " << e);
    CHECK(worst < 1e-3);  // 0.1 mm rounding on a 0.26 m forearm: a few 1e-4 rad

    // The trigger block rests until the release, falls, and stops 40 cm lower.
    const std::size_t trig = *m.find("TrigA");
    const double z0 = m.xyz[trig][0][2];
    CHECK(m.xyz[trig][frames.front() - 1][2] == Approx(z0).margin(1e-9));
    CHECK(m.xyz[trig][frames.front() + 10][2] < z0 - 0.001);
    CHECK(m.xyz[trig][1999][2] == Approx(z0 - 0.40).margin(2e-4));
    const double a = g.record.trigger_accel;
    CHECK(a >= 15);
    CHECK(a <= 25);
    const std::size_t f20 = frames.front() + 20;
    const double dt = static_cast<double>(m.frame[f20] - 1) / 200 - t_r;
    CHECK(m.xyz[trig][f20][2] == Approx(z0 - a / 2 * dt * dt).margin(2e-4));
  }
}

TEST_CASE("synth: the not-relaxed trial is slower than a relaxed one", "[synth]") {
  const armfit::Subject s = subject(1);
  armfit::SyntheticTruth t = armfit::parse_truth(minimal_truth, "memory.truth.yaml");
  t.theta0_sd = 0;
  const armfit::ProtocolOptions opt = armfit::protocol_options_for(s);
  const auto tense = armfit::generate_trial(s, t, 1, armfit::Experiment::extension_leaned, 2, opt);
  const auto relaxed = armfit::generate_trial(s, t, 1, armfit::Experiment::extension_leaned, 3, opt);
  REQUIRE(tense.record.not_relaxed);
  REQUIRE_FALSE(relaxed.record.not_relaxed);
  auto angle_after = [](const armfit::GeneratedTrial& g, double dt) {
    const auto f = static_cast<std::size_t>(std::ceil((g.record.release_time + dt) * 200));
    return g.theta[f];
  };
  // 0.2 s after the release the resisting biceps has held the forearm back by degrees.
  CHECK(angle_after(relaxed, 0.2) - angle_after(tense, 0.2) > 5 * deg);
}

TEST_CASE("synth: truth files are checked with file, line and key", "[synth]") {
  auto error_of = [](const std::string& text) -> std::string {
    try {
      armfit::parse_truth(text, "t.yaml");
    } catch (const armfit::InputError& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string base = minimal_truth;
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = base;
    const auto p = s.find(from);
    REQUIRE(p != std::string::npos);
    return s.replace(p, from.size(), to);
  };
  CHECK(error_of(base) == "no error");
  CHECK(error_of(replace("synthetic: true", "synthetic: false")).find("t.yaml:1: synthetic: must be true") == 0);
  CHECK(error_of(replace("k_lim: 80", "k_lim: -1")).find("t.yaml:3: params.k_lim: must be >= 0") == 0);
  CHECK(error_of(replace("k_lim: 80", "k_lin: 80")).find("t.yaml:3: params.k_lin: unknown key") == 0);
  CHECK(error_of(replace("load: 0, trial: 2", "load: 1, trial: 2")).find("t.yaml:5: not_relaxed.load: trial 2 of") == 0);
  CHECK(error_of(replace("trial: 2,", "trial: 17,")).find("t.yaml:5: not_relaxed.trial: must be in 1-16") == 0);
  CHECK(error_of(replace("muscle: biceps", "muscle: deltoid")).find("not_relaxed.muscle: expected biceps or triceps") !=
        std::string::npos);
  CHECK(error_of(replace("gaps: 3", "gaps: [{experiment: 2, trial: 4, marker: Wrist, start: 0.5, frames: 5}]"))
            .find("t.yaml:6: gaps[0].marker: expected one of") == 0);
  CHECK(error_of(replace("gaps: 3", "gaps: many")).find("t.yaml:6: gaps: expected a whole number") == 0);
  CHECK(error_of(replace("effects: []\n", "")).find("t.yaml:1: effects: missing key") == 0);
  // The one valid range of a passive parameter (armfit/parameters.hpp), as in parameters files.
  CHECK(error_of(replace("k_lim: 80", "k_lim: 5000")) ==
        "t.yaml:3: params.k_lim: must be <= 1000 (valid range [0, 1000] N m/rad), got 5000");
  CHECK(error_of(replace("b_arm: 0.1", "b_arm: 150")) ==
        "t.yaml:3: params.b_arm: must be <= 100 (valid range [0, 100] N m s/rad), got 150");
  // Read like every YAML input (io/yaml_document.hpp): a document that begins with ',' (on
  // which yaml-cpp's LoadAll never returns), a second document, binary and UTF-16 text.
  CHECK(error_of(",") == "t.yaml:1: invalid YAML: unexpected ',' (a separator outside a [...] list or {...} map)");
  CHECK(error_of(", " + base).find("t.yaml:1: invalid YAML: unexpected ','") == 0);
  CHECK(error_of("--- ,\n").find("invalid YAML: unexpected ','") != std::string::npos);
  CHECK(error_of(base + "---\nsynthetic: true\n").find("more than one YAML document") != std::string::npos);
  CHECK(error_of(std::string("synthetic: true\n\x01\x02")).find("t.yaml:2: not a text file") == 0);
  CHECK(error_of(std::string("\xff\xfes\0y\0", 6)).find("t.yaml:1: UTF-16 text") == 0);

  const armfit::SyntheticTruth nr_null = armfit::parse_truth(
      replace("not_relaxed: {experiment: 3, load: 0, trial: 2, muscle: biceps, force: 10}", "not_relaxed: null"),
      "t.yaml");
  CHECK_FALSE(nr_null.not_relaxed);
  const armfit::SyntheticTruth listed = armfit::parse_truth(
      replace("gaps: 3", "gaps: [{experiment: 2, trial: 4, marker: WriA, start: 0.5, frames: 5}]"), "t.yaml");
  REQUIRE(listed.gaps_explicit);
  REQUIRE(listed.gap_list.size() == 1);
  CHECK(listed.gap_list[0].marker == "WriA");

  // An explicit gap lands where it says, relative to the release.
  const armfit::Subject s = subject(1);
  const auto g = armfit::generate_trial(s, listed, 5, armfit::Experiment::flexion_horizontal, 4,
                                        armfit::protocol_options_for(s));
  REQUIRE(g.record.gaps.size() == 1);
  CHECK(g.record.gaps[0].frames == 5);
  CHECK(g.record.gaps[0].start_after_release >= 0.5);
  CHECK(g.record.gaps[0].start_after_release < 0.5 + 1.0 / 200);
  CHECK(g.record.gaps[0].in_qc_window);
  const armfit::MarkerData m = armfit::parse_vicon_csv(g.csv, "x.csv");
  const auto f = static_cast<std::size_t>(g.record.gaps[0].first_frame - 1);
  CHECK(std::isnan(m.xyz[*m.find("WriA")][f][0]));
  CHECK(std::isnan(m.xyz[*m.find("WriA")][f + 4][2]));
  CHECK_FALSE(std::isnan(m.xyz[*m.find("WriA")][f + 5][0]));
  CHECK_FALSE(std::isnan(m.xyz[*m.find("WriB")][f][0]));
}

TEST_CASE("synth: hidden effects in the truth file", "[synth]") {
  const std::string base = minimal_truth;
  auto with = [&](const std::string& effects) {
    std::string s = base;
    const auto p = s.find("effects: []");
    REQUIRE(p != std::string::npos);
    return s.replace(p, std::string("effects: []").size(), effects);
  };
  auto error_of = [&](const std::string& effects) -> std::string {
    try {
      armfit::parse_truth(with(effects), "t.yaml");
    } catch (const armfit::InputError& e) {
      return e.what();
    }
    return "no error";
  };

  // None: every parameter zero.
  const armfit::SyntheticTruth none = armfit::parse_truth(base, "t.yaml");
  CHECK_FALSE(none.effects.any());
  CHECK(none.effect_names.empty());

  // Two effects, in file order; a term's parameters not given stay zero.
  const armfit::SyntheticTruth t = armfit::parse_truth(
      with("effects:\n  - {name: joint_limit_stiffening, k_lim_exp1: 150}\n"
           "  - {name: joint_coulomb_friction, tau_c: 0.05}"),
      "t.yaml");
  CHECK(t.effects["k_lim_exp1"] == 150);
  CHECK(t.effects["k_lim_exp2"] == 0);
  CHECK(t.effects["tau_c"] == 0.05);
  CHECK(t.effect_names == std::vector<std::string>{"joint_limit_stiffening", "joint_coulomb_friction"});
  {  // every other value at its default (amplitudes zero, shape parameters fixed)
    armfit::EffectParams<double> expected;
    expected["k_lim_exp1"] = 150;
    expected["tau_c"] = 0.05;
    CHECK(t.effects.as_array() == expected.as_array());
  }
  // Every catalogue term with every parameter at its upper bound is accepted.
  for (const auto& info : armfit::effect_catalogue()) {
    std::string e = fmt::format("effects: [{{name: {}", info.name);
    for (std::size_t k = 0; k < info.n_params; ++k) e += fmt::format(", {}: {}", info.params[k].name, info.params[k].upper);
    e += "}]";
    const armfit::SyntheticTruth ti = armfit::parse_truth(with(e), "t.yaml");
    INFO(e);
    REQUIRE(ti.effect_names.size() == 1);
    CHECK(ti.effect_names[0] == info.name);
    const auto a = ti.effects.as_array();
    for (std::size_t k = 0; k < info.n_params; ++k) CHECK(a[info.params[k].index] == info.params[k].upper);
  }

  CHECK(error_of("effects: {name: thixotropy}").find("t.yaml:7: effects: expected a list of effects") == 0);
  CHECK(error_of("effects: [thixotropy]") ==
        "t.yaml:7: effects[0]: expected a map {name: EFFECT, PARAMETER: value}, got \"thixotropy\"");
  CHECK(error_of("effects: [{k_thix: 1}]") == "t.yaml:7: effects[0].name: missing key");
  CHECK(error_of("effects: [{name: joint_coulomb_fricton, tau_c: 0.05}]") ==
        "t.yaml:7: effects[0].name: unknown effect \"joint_coulomb_fricton\" (did you mean joint_coulomb_friction?)");
  CHECK(error_of("effects: [{name: tremor, amplitude: 1}]")
            .find("t.yaml:7: effects[0].name: unknown effect \"tremor\" (known effects: joint_coulomb_friction, ") == 0);
  CHECK(error_of("effects: [{name: joint_coulomb_friction, tau: 0.05}]") ==
        "t.yaml:7: effects[0].tau: unknown key (did you mean tau_c?)");
  CHECK(error_of("effects: [{name: joint_coulomb_friction, b_q: 0.05}]") ==
        "t.yaml:7: effects[0].b_q: unknown key (keys of joint_coulomb_friction: name, tau_c); b_q is a "
        "parameter of quadratic_damping");
  CHECK(error_of("effects: [{name: joint_coulomb_friction}]") ==
        "t.yaml:7: effects[0]: no parameter value given for joint_coulomb_friction (expected tau_c)");
  CHECK(error_of("effects: [{name: joint_coulomb_friction, tau_c: 3}]") ==
        "t.yaml:7: effects[0].tau_c: must be within [0, 2] (N m), got 3");
  CHECK(error_of("effects: [{name: inertia_error, c_J_forearm: -0.6}]") ==
        "t.yaml:7: effects[0].c_J_forearm: must be within [-0.5, 1] (1), got -0.6");
  CHECK(error_of("effects: [{name: thixotropy, k_thix: .nan}]") ==
        "t.yaml:7: effects[0].k_thix: expected a finite number, got \".nan\"");
  CHECK(error_of("effects: [{name: thixotropy, k_thix: lots}]") ==
        "t.yaml:7: effects[0].k_thix: expected a finite number, got \"lots\"");
  CHECK(error_of("effects: [{name: thixotropy, k_thix: 1, k_thix: 2}]") ==
        "t.yaml:7: effects[0].k_thix: duplicated key (first given on line 7)");
  CHECK(error_of("effects:\n  - {name: thixotropy, k_thix: 1}\n  - {name: thixotropy, k_thix: 2}") ==
        "t.yaml:9: effects[1].name: effect thixotropy listed twice (first on line 8)");
}

TEST_CASE("synth: the generator simulates the hidden effects; angle_offset biases the markers", "[synth]") {
  const armfit::Subject s = subject(1);
  const auto opt = armfit::protocol_options_for(s);
  armfit::SyntheticTruth clean = default_truth(1);
  clean.marker_sd = 0;
  clean.drift = 0;
  clean.gap_count = 0;
  clean.not_relaxed.reset();
  const auto e = armfit::Experiment::extension_vertical;
  const armfit::GeneratedTrial g0 = armfit::generate_trial(s, clean, 3, e, 2, opt);

  // Thixotropy and the reflex: the true angle is the simulation with the effects, from the
  // trial's own rest angle, with the time measured from its release.
  armfit::SyntheticTruth fx = clean;
  fx.effects["k_thix"] = 5;
  fx.effects["g_r"] = 100;
  const armfit::GeneratedTrial g1 = armfit::generate_trial(s, fx, 3, e, 2, opt);
  REQUIRE(g1.record.release_time == g0.record.release_time);
  REQUIRE(g1.record.theta0 == g0.record.theta0);
  std::vector<double> grid{0.0};
  std::vector<std::size_t> frames;
  for (std::size_t i = 0; i < g1.time.size(); ++i)
    if (g1.time[i] - g1.record.release_time > 1e-9) {
      grid.push_back(g1.time[i] - g1.record.release_time);
      frames.push_back(i);
    }
  armfit::Simulator sim(armfit::ProtocolOptions::default_solver());
  armfit::Trajectory tr;
  REQUIRE(sim.simulate(armfit::make_model(s, clean.params, e, 0.0, fx.effects), g1.record.theta0, grid, tr).ok());
  double worst = 0, change = 0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    worst = std::max(worst, std::fabs(g1.theta[frames[k]] - tr.theta[k + 1]));
    change = std::max(change, std::fabs(g1.theta[frames[k]] - g0.theta[frames[k]]));
  }
  CHECK(worst < 1e-12);
  CHECK(change > 0.05);

  // angle_offset: the same dynamics, the markers at the true angle + delta.
  armfit::SyntheticTruth off = clean;
  off.effects["delta"] = 0.1;
  const armfit::GeneratedTrial g2 = armfit::generate_trial(s, off, 3, e, 2, opt);
  CHECK(g2.theta == g0.theta);
  for (std::size_t f = 0; f < g2.time.size(); f += 37) {
    INFO("frame " << f);
    // 0.1 mm rounding of the markers: ~1e-3 rad at most.
    CHECK(angle_from_markers(g2.markers, f) == Approx(g0.theta[f] + 0.1).margin(1.5e-3));
    CHECK(angle_from_markers(g0.markers, f) == Approx(g0.theta[f]).margin(1.5e-3));
  }
}

TEST_CASE("synth: the angle format writes t,theta from the processed markers", "[synth]") {
  const armfit::Subject s = subject(2);
  armfit::ProtocolOptions opt = armfit::protocol_options_for(s);
  opt.format = armfit::OutputFormat::angle;
  armfit::SyntheticTruth t = default_truth(2);
  // Gaps cannot be written in this format.
  CHECK_THROWS_AS(armfit::generate_trial(s, t, 1, armfit::Experiment::flexion_horizontal, 1, opt),
                  std::invalid_argument);
  t.gap_count = 0;
  for (int trial : {1, 12}) {
    const auto g = armfit::generate_trial(s, t, 1, armfit::Experiment::flexion_horizontal, trial, opt);
    const armfit::AngleRecording a = armfit::parse_angle_csv(g.csv, "x.csv");
    CHECK(a.rate_hz == Approx(200).epsilon(1e-6));
    CHECK(a.t.front() >= -opt.angle_rest_s);
    CHECK(a.t.front() < -opt.angle_rest_s + 0.005);
    CHECK(a.t.back() <= opt.angle_after_s);
    CHECK(a.t.back() > opt.angle_after_s - 0.005);
    // t from the detected release: within a frame of the true one; theta = the markers'
    // angle of the same frame (to the 1e-5 rad of the file), i.e. the true angle plus noise.
    const double t_true = g.record.release_time;
    const auto first = static_cast<std::size_t>(std::lround((a.t.front() + t_true) * 200));
    const double t_detected = g.time[first] - a.t.front();
    CHECK(std::fabs(t_detected - t_true) < 2e-3);
    double err = 0;
    for (std::size_t k = 0; k < a.t.size(); ++k) err = std::max(err, std::fabs(a.theta[k] - g.theta[first + k]));
    INFO("trial " << trial << ": max |file theta - true theta| " << err);
    CHECK(err < 0.05);  // marker noise and soft-tissue drift (up to ~1.5 deg), not a misplaced sample
    CHECK(err > 1e-4);  // and they are there
  }
}
