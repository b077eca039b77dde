// Quality control across trials (journal sec. 4.5, 7.3, Fig. 9): no release, gaps inside the
// analysis window, muscles not relaxed, the subject file's override.
#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <string>

#include "recordings/quality.hpp"
#include "recordings/trial.hpp"
#include "synthetic_markers.hpp"
#include "table2.hpp"

namespace {

const armfit::PassiveParams<double> params{0.3, 150, 1, 150, 1, 10, 0.5};

/// A random trial of a configuration as the protocol records it: theta0 around the nominal
/// start (SD 0.02 rad), release after 0.5-5 s, a pull of 10-40 m/s^2, 0.3 mm marker noise.
/// `tense_N` > 0: a constant contractile force resisting the fall: in the biceps for the
/// extension experiments 1 and 3, in the triceps for the flexion experiment 2.
armfit_test::TrialSpec random_spec(const armfit::ArmModel<double>& m, armfit_test::Rng& rng,
                                   double tense_N = 0) {
  armfit_test::TrialSpec s;
  s.experiment = m.experiment;
  s.theta0 = armfit::nominal_theta0(m.experiment, m.limits.theta_lim1) + 0.02 * rng.normal();
  s.release_s = rng.uniform(0.5, 5.0);
  s.pull_accel = rng.uniform(10.0, 40.0);
  s.noise_m = 0.0003;
  s.duration_s = s.release_s + 2.3;  // the part of the 10 s record that matters
  if (m.experiment == armfit::Experiment::flexion_horizontal)
    s.active.F_CE2 = tense_N;
  else
    s.active.F_CE1 = tense_N;
  return s;
}

struct Rates {
  int tense = 0, tense_flagged = 0, clean = 0, clean_flagged = 0;
};

/// `seeds` configurations of n trials of (experiment e, load), one of them tense.
Rates relaxation_rates(int e, double load, int n, double tense_N, int seeds, std::uint64_t base) {
  armfit::Simulator sim;
  const auto m = armfit_test::model(1, params, e, load);
  Rates r;
  for (int seed = 0; seed < seeds; ++seed) {
    armfit_test::Rng rng(base + static_cast<std::uint64_t>(seed));
    const int tense = static_cast<int>(rng.uniform() * n);
    std::vector<armfit::ProcessedTrial> trials;
    for (int i = 0; i < n; ++i) {
      const auto s = random_spec(m, rng, i == tense ? tense_N : 0.0);
      const auto t = armfit_test::make_trial(m, s, rng, sim);
      trials.push_back(armfit::process_trial(t.data, {}, m.experiment, load, 2.0));
    }
    armfit::apply_quality_control(trials);
    for (int i = 0; i < n; ++i) {
      const auto& p = trials[static_cast<std::size_t>(i)];
      REQUIRE(p.release_found);
      REQUIRE(!p.gap_in_window);
      const bool flagged = p.quality.check == armfit::QualityCheck::not_relaxed;
      CHECK(flagged == !p.used);
      CHECK(!p.reason.empty());
      if (i == tense) {
        ++r.tense;
        r.tense_flagged += flagged;
      } else {
        ++r.clean;
        r.clean_flagged += flagged;
      }
    }
  }
  return r;
}

}  // namespace

TEST_CASE("quality: a trial with a resisting muscle tone is flagged, relaxed ones are kept") {
  // 0 kg, where a tone of 10-15 N is a large part of the net torque at the release
  // (quality.hpp): 50 seeds per case, configurations of 5 and of 3 trials.
  struct Case { int e; double F; };
  Rates total;
  for (const Case c : {Case{1, 10.0}, Case{2, 10.0}, Case{3, 15.0}}) {
    for (int n : {5, 3}) {
      const Rates r = relaxation_rates(c.e, 0.0, n, c.F, 50, 1000u * static_cast<unsigned>(c.e) + n);
      std::cout << "relaxation check, experiment " << c.e << ", 0 kg, " << n << " trials, tone "
                << c.F << " N: tense flagged " << r.tense_flagged << "/" << r.tense << " ("
                << 100.0 * r.tense_flagged / r.tense << " %), relaxed flagged " << r.clean_flagged
                << "/" << r.clean << " (" << 100.0 * r.clean_flagged / r.clean << " %)\n";
      CHECK(r.tense_flagged >= 0.95 * r.tense);
      CHECK(r.clean_flagged <= 0.02 * r.clean);
      total.tense += r.tense;
      total.tense_flagged += r.tense_flagged;
      total.clean += r.clean;
      total.clean_flagged += r.clean_flagged;
    }
  }
  std::cout << "relaxation check, all 0 kg cases: tense flagged "
            << 100.0 * total.tense_flagged / total.tense << " %, relaxed flagged "
            << 100.0 * total.clean_flagged / total.clean << " % of " << total.clean << "\n";
  CHECK(total.tense_flagged >= 0.95 * total.tense);
  CHECK(total.clean_flagged <= 0.02 * total.clean);
}

TEST_CASE("quality: with a hand load the same tone is weaker, relaxed trials are still kept") {
  // The limit of the check: 15 N against the torque of a 1 or 2 kg load changes the initial
  // swing by only 3-14 %. Rates printed; only the false-flag rate is asserted.
  for (int e = 1; e <= 3; ++e)
    for (double load : {1.0, 2.0}) {
      const Rates r = relaxation_rates(e, load, 5, 15.0, 20, 5000u + 10u * static_cast<unsigned>(e) +
                                                                 static_cast<unsigned>(load));
      std::cout << "relaxation check, experiment " << e << ", " << load << " kg, 5 trials, tone "
                << "15 N: tense flagged " << 100.0 * r.tense_flagged / r.tense
                << " %, relaxed flagged " << 100.0 * r.clean_flagged / r.clean << " %\n";
      CHECK(r.clean_flagged <= 0.02 * r.clean);
    }
}

TEST_CASE("quality: reasons, single trials, gaps, incomplete windows, overrides") {
  armfit::Simulator sim;
  const auto m = armfit_test::model(1, params, 2, 0.0);
  armfit_test::Rng rng(77);
  auto spec = [&]() {
    auto s = random_spec(m, rng);
    s.release_s = 3.0;
    s.duration_s = 6.0;
    return s;
  };
  auto process = [&](const armfit_test::TrialSpec& s) {
    const auto t = armfit_test::make_trial(m, s, rng, sim);
    return armfit::process_trial(t.data, {}, m.experiment, 0.0, 2.0);
  };

  SECTION("a gap inside the analysis window takes the trial out, naming marker and frames") {
    auto s = spec();
    s.gaps = {{"ElbIn", 811, 814}};  // frames 812-815 (numbered from 1), t = 4.055 s
    std::vector<armfit::ProcessedTrial> v{process(s), process(spec()), process(spec())};
    REQUIRE(v[0].gap_in_window);
    CHECK(v[0].gap_frames == std::vector<long>{812, 813, 814, 815});
    armfit::apply_quality_control(v);
    CHECK_FALSE(v[0].used);
    CHECK(v[0].quality.check == armfit::QualityCheck::gap_in_window);
    CHECK(v[0].reason == "missing samples of ElbIn in frames 812-815, inside the analysis window");
    CHECK(v[1].used);
    CHECK(v[2].used);
    // Two trials left: each is compared with the other one.
    CHECK(v[1].quality.n_compared == 1);
    CHECK(v[1].reason.rfind("ok (", 0) == 0);
  }
  SECTION("a gap in the 0.25 s rest period before the release is inside the window too") {
    auto s = spec();
    s.gaps = {{"WriB", 560, 560}, {"ShoTop", 570, 571}};  // t = 2.80, 2.85 s; release 3.0 s
    std::vector<armfit::ProcessedTrial> v{process(s)};
    armfit::apply_quality_control(v);
    CHECK_FALSE(v[0].used);
    CHECK(v[0].reason ==
          "missing samples of WriB in frame 561; ShoTop in frames 571-572, inside the analysis window");
  }
  SECTION("gaps outside the window are harmless: the trajectory is the same") {
    auto s = spec();
    armfit_test::Rng rng_a(5), rng_b(5);
    const auto clean = armfit_test::make_trial(m, s, rng_a, sim);
    s.gaps = {{"ElbIn", 100, 140}, {"WriA", 540, 548}, {"ShoFro", 1003, 1100}};  // t < 2.75 s, t > 5.01 s
    const auto gappy = armfit_test::make_trial(m, s, rng_b, sim);
    std::vector<armfit::ProcessedTrial> v{
        armfit::process_trial(gappy.data, {}, m.experiment, 0.0, 2.0),
        armfit::process_trial(clean.data, {}, m.experiment, 0.0, 2.0)};
    CHECK_FALSE(v[0].gap_in_window);
    CHECK(v[0].gap_frames.empty());
    CHECK(v[0].theta == v[1].theta);
    CHECK(v[0].theta0 == v[1].theta0);
    armfit::apply_quality_control(v);
    CHECK(v[0].used);
    CHECK(v[0].quality.swing_deficit == Approx(0.0).margin(1e-12));
  }
  SECTION("no release: out, with the detector's reason") {
    auto s = spec();
    s.release_s = 100;  // the block never moves within the record
    std::vector<armfit::ProcessedTrial> v{process(s), process(spec())};
    armfit::apply_quality_control(v);
    CHECK_FALSE(v[0].used);
    CHECK(v[0].quality.check == armfit::QualityCheck::no_release);
    CHECK(v[0].reason.rfind("no release detected: trigger block never moved down more than 5 mm", 0) == 0);
    // The other trial is now alone in its configuration: kept, not judged.
    CHECK(v[1].used);
    CHECK(v[1].quality.check == armfit::QualityCheck::not_checked);
    CHECK(v[1].reason.find("relaxation not checked") != std::string::npos);
    CHECK(v[1].reason.find("nothing to compare it with") != std::string::npos);
  }
  SECTION("a recording that ends inside the window is out") {
    auto s = spec();
    s.duration_s = 4.0;  // 1 s after the release
    std::vector<armfit::ProcessedTrial> v{process(s)};
    CHECK_FALSE(v[0].window_complete);
    CHECK(std::isnan(v[0].theta.back()));
    armfit::apply_quality_control(v);
    CHECK_FALSE(v[0].used);
    CHECK(v[0].quality.check == armfit::QualityCheck::incomplete_window);
    CHECK(v[0].reason.find("before the end of the 2 s analysis window") != std::string::npos);
  }
  SECTION("configurations are judged separately") {
    // A tense trial at 0 kg does not make a 1 kg configuration look fast or slow.
    const auto m1 = armfit_test::model(1, params, 2, 1.0);
    std::vector<armfit::ProcessedTrial> v;
    for (int i = 0; i < 3; ++i) {
      const auto t = armfit_test::make_trial(m1, random_spec(m1, rng), rng, sim);
      v.push_back(armfit::process_trial(t.data, {}, m1.experiment, 1.0, 2.0));
    }
    v.push_back(process(spec()));
    armfit::apply_quality_control(v);
    for (int i = 0; i < 3; ++i) CHECK(v[static_cast<std::size_t>(i)].quality.n_compared == 2);
    CHECK(v[3].quality.check == armfit::QualityCheck::not_checked);
  }
  SECTION("the subject file's flag is applied last and keeps the automatic verdict") {
    auto tense = random_spec(m, rng, 15.0);
    tense.release_s = 3.0;
    tense.duration_s = 6.0;
    auto nore = spec();
    nore.release_s = 100;
    std::vector<armfit::ProcessedTrial> v{process(tense), process(spec()), process(spec()),
                                          process(spec()), process(nore)};
    armfit::apply_quality_control(v);
    REQUIRE(v[0].quality.check == armfit::QualityCheck::not_relaxed);
    CHECK(v[0].reason.rfind("not relaxed: first swing", 0) == 0);
    CHECK(v[0].quality.swing_deficit > 0.12);
    CHECK(v[0].quality.n_compared == 3);
    v[0].exclude = false;  // forced in
    v[1].exclude = true;   // forced out
    v[4].exclude = false;  // cannot be forced in without a release
    armfit::apply_quality_control(v);
    CHECK(v[0].used);
    CHECK(v[0].quality.forced);
    CHECK(v[0].reason.rfind("forced in by the subject file (automatic check: not relaxed: ", 0) == 0);
    CHECK_FALSE(v[1].used);
    CHECK(v[1].reason.rfind("forced out by the subject file (automatic check: ok (", 0) == 0);
    CHECK_FALSE(v[4].used);
    CHECK(v[4].reason.rfind("cannot be forced in by the subject file (automatic check: no release", 0) == 0);
    CHECK(v[2].used);
    CHECK(v[2].reason.rfind("ok (", 0) == 0);
    for (const auto& p : v) CHECK(!p.reason.empty());
  }
}
