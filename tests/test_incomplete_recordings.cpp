// A trial is used only when its rest window and its analysis window are complete in frame
// numbers (recordings/trial.hpp, quality.hpp rules 2 and 4): a recording that starts after
// the release (first frames missing) and one with frame rows deleted are left out with their
// reason, for Vicon exports and t,theta files alike; missing frames outside the windows are
// harmless. Checked against synthetic trials whose release and deleted frames are known.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "recordings/angle_csv.hpp"
#include "recordings/quality.hpp"
#include "recordings/trial.hpp"
#include "synthetic_markers.hpp"
#include "table2.hpp"

namespace {

const armfit::PassiveParams<double> params{0.3, 150, 1, 150, 1, 10, 0.5};

/// The frames of `m` whose frame numbers lie in [first, last] removed (rows deleted).
armfit::MarkerData without_frames(armfit::MarkerData m, long first, long last) {
  armfit::MarkerData out = m;
  out.frame.clear();
  out.line.clear();
  for (auto& x : out.xyz) x.clear();
  for (std::size_t k = 0; k < m.frame.size(); ++k) {
    if (m.frame[k] >= first && m.frame[k] <= last) continue;
    out.frame.push_back(m.frame[k]);
    out.line.push_back(m.line.empty() ? 0 : m.line[k]);
    for (std::size_t i = 0; i < m.xyz.size(); ++i) out.xyz[i].push_back(m.xyz[i][k]);
  }
  return out;
}

armfit::ProcessedTrial checked(const armfit::MarkerData& m, armfit::Experiment e) {
  std::vector<armfit::ProcessedTrial> v{armfit::process_trial(m, {}, e, 0.0, 2.0)};
  armfit::apply_quality_control(v);
  return v[0];
}

armfit::ProcessedTrial checked_angle(const std::vector<double>& t, const std::vector<double>& th) {
  std::vector<armfit::ProcessedTrial> v{
      armfit::process_angle_trial(t, th, armfit::Experiment::flexion_horizontal, 0.0, 2.0, 200.0, "a.csv")};
  armfit::apply_quality_control(v);
  return v[0];
}

}  // namespace

TEST_CASE("incomplete recordings: Vicon trials missing their first frames or rows", "[recordings]") {
  armfit::Simulator sim;
  armfit_test::Rng rng(5);
  const auto model = armfit_test::model(1, params, 2, 0.0);
  armfit_test::TrialSpec s;
  s.experiment = model.experiment;
  s.theta0 = 2.55;
  s.release_s = 1.0;  // frame 201 (frames from 1, 200 Hz)
  s.duration_s = 3.5;
  s.noise_m = 0.0003;
  const armfit_test::SyntheticTrial trial = armfit_test::make_trial(model, s, rng, sim);

  const armfit::ProcessedTrial whole = checked(trial.data, model.experiment);
  REQUIRE(whole.used);
  CHECK(whole.rest_complete);
  CHECK(whole.missing_frames.empty());
  CHECK(whole.theta0 == Approx(s.theta0).margin(2e-3));

  SECTION("a start 0.3 s before the release keeps the 0.25 s rest window") {
    const armfit::ProcessedTrial p = checked(without_frames(trial.data, 1, 140), model.experiment);
    CHECK(p.rest_complete);
    CHECK(p.used);
  }
  SECTION("a start 0.1 s before the release misses part of the rest window") {
    const armfit::ProcessedTrial p = checked(without_frames(trial.data, 1, 180), model.experiment);
    CHECK(p.quality.check == armfit::QualityCheck::incomplete_rest);
    CHECK_FALSE(p.used);
    CHECK(p.recorded_before_release_s == Approx(0.1).margin(0.005));  // the release within a frame
    CHECK_THAT(p.reason, Catch::StartsWith("the recording starts only 0.") &&
                             Catch::Contains("s before the release, short of the 0.25 s rest window"));
  }
  SECTION("a start after the release: whatever the detector finds, the trial is not used") {
    for (long cut : {202L, 205L, 210L, 220L, 240L, 300L}) {
      const armfit::ProcessedTrial p = checked(without_frames(trial.data, 1, cut), model.experiment);
      INFO("first frame " << cut + 1 << ": " << p.reason);
      CHECK_FALSE(p.used);
      CHECK((p.quality.check == armfit::QualityCheck::incomplete_rest ||
             p.quality.check == armfit::QualityCheck::no_release));
    }
  }
  SECTION("0.3 s of rows deleted inside the analysis window") {
    const armfit::ProcessedTrial p = checked(without_frames(trial.data, 401, 460), model.experiment);
    CHECK(p.quality.check == armfit::QualityCheck::missing_frames);
    CHECK_FALSE(p.used);
    REQUIRE(p.missing_frames.size() == 1);
    CHECK(p.missing_frames[0] == std::make_pair(401L, 460L));
    // Frame 401 is 2.0 s after frame 1, 1.0 s after the release (detected within a frame).
    CHECK_THAT(p.reason, Catch::StartsWith("no rows for frames 401-460 (0.300 s of the recording missing, 0.99") ||
                             Catch::StartsWith("no rows for frames 401-460 (0.300 s of the recording missing, 1.00"));
  }
  SECTION("one deleted row inside the rest window") {
    const armfit::ProcessedTrial p = checked(without_frames(trial.data, 180, 180), model.experiment);
    CHECK(p.quality.check == armfit::QualityCheck::missing_frames);
    CHECK_THAT(p.reason, Catch::StartsWith("no rows for frame 180 (0.005 s"));
  }
  SECTION("rows deleted before the rest window or after the analysis window are harmless") {
    const armfit::ProcessedTrial before = checked(without_frames(trial.data, 20, 80), model.experiment);
    CHECK(before.used);
    CHECK(before.missing_frames.empty());
    const armfit::ProcessedTrial after = checked(without_frames(trial.data, 630, 660), model.experiment);
    CHECK(after.used);
    CHECK(after.missing_frames.empty());
  }
}

TEST_CASE("incomplete recordings: t,theta files with a hole in t or a late start", "[recordings]") {
  // Rest at 2.5 rad for 0.5 s, then a smooth fall, at 200 Hz.
  std::vector<double> t, th;
  for (int k = -100; k <= 500; ++k) {
    t.push_back(k / 200.0);
    th.push_back(k <= 0 ? 2.5 : 2.5 - 0.5 * (1 - std::cos(3.0 * k / 200.0)));
  }
  const auto cut = [&](double from, double to) {  // samples with from <= t < to removed
    std::vector<double> a, b;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (!(t[k] >= from - 1e-9 && t[k] < to - 1e-9)) a.push_back(t[k]), b.push_back(th[k]);
    return std::make_pair(a, b);
  };
  CHECK(checked_angle(t, th).used);

  SECTION("a hole inside the analysis window") {
    const auto [a, b] = cut(0.8, 1.1);
    const armfit::ProcessedTrial p = checked_angle(a, b);
    CHECK(p.quality.check == armfit::QualityCheck::missing_frames);
    REQUIRE(p.missing_frames.size() == 1);
    CHECK(p.missing_frames[0] == std::make_pair(260L, 319L));  // samples numbered from t = -0.5 s
    CHECK(p.reason ==
          "no rows for frames 260-319 (0.300 s of the recording missing, 0.800-1.095 s after the release), inside "
          "the analysis window");
  }
  SECTION("a hole after the window is harmless") {
    const auto [a, b] = cut(2.2, 2.3);
    CHECK(checked_angle(a, b).used);
  }
  SECTION("the first sample after t = 0: no rest, left out") {
    const auto [a, b] = cut(-1, 0.05);
    const armfit::ProcessedTrial p = checked_angle(a, b);
    CHECK(p.quality.check == armfit::QualityCheck::incomplete_rest);
    CHECK(p.reason ==
          "the recording starts 0.050 s after the release (its first frames missing?): no rest before the release, "
          "theta0 cannot be measured");
  }
  SECTION("the first sample at t = 0 exactly: theta0 is that sample") {
    const auto [a, b] = cut(-1, 0.0);
    const armfit::ProcessedTrial p = checked_angle(a, b);
    CHECK(p.rest_complete);
    CHECK(p.used);
    CHECK(p.theta0 == 2.5);
  }
  SECTION("the reader keeps a hole of whole steps and refuses a step off the grid") {
    std::string text = "t,theta\n";
    for (int k = -60; k <= 420; ++k)
      if (k < 100 || k >= 160) text += std::to_string(k / 200.0) + ",1.5\n";
    const armfit::AngleRecording r = armfit::parse_angle_csv(text, "hole.csv");
    CHECK(r.rate_hz == Approx(200.0).epsilon(1e-9));
    CHECK(r.t.size() == 481 - 60);
    CHECK_THROWS_WITH(armfit::parse_angle_csv("t,theta\n0,1\n0.005,1\n0.010,1\n0.0175,1\n0.0225,1\n", "x.csv"),
                      Catch::StartsWith("x.csv:5: t: non-uniform spacing"));
  }
}
