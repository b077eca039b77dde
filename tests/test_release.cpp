// Release detection from the trigger-block markers (journal sec. 4.5), against the known
// release time of synthetic trials.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "recordings/release.hpp"
#include "synthetic_markers.hpp"
#include "table2.hpp"

namespace {

const armfit::PassiveParams<double> params{0.3, 150, 1, 150, 1, 10, 0.5};

/// A trial with the arm at rest throughout: release detection sees only the trigger block.
armfit_test::SyntheticTrial block_only(const armfit_test::TrialSpec& s, armfit_test::Rng& rng) {
  armfit_test::SyntheticTrial out;
  const std::size_t n = static_cast<std::size_t>(std::llround(s.duration_s * s.rate_hz));
  out.t.resize(n);
  for (std::size_t k = 0; k < n; ++k) out.t[k] = static_cast<double>(k) / s.rate_hz;
  out.theta.assign(n, s.theta0);
  armfit_test::fill_markers(out, s, rng);
  return out;
}

}  // namespace

TEST_CASE("release: within one frame over 400 random delays with 0.3 mm noise") {
  armfit::Simulator sim;
  armfit_test::Rng rng(20240611);
  const int N = 400;
  int within = 0, within_half = 0;
  double worst = 0, sum2 = 0, min_clarity = 1e300;
  for (int i = 0; i < N; ++i) {
    const int e = 1 + i % 3;
    const auto m = armfit_test::model(1, params, e, static_cast<double>(i % 5 % 3));
    armfit_test::TrialSpec s;
    s.experiment = m.experiment;
    s.theta0 = armfit::nominal_theta0(m.experiment, m.limits.theta_lim1) + 0.02 * rng.normal();
    s.release_s = rng.uniform(0.5, 5.0);
    s.pull_accel = rng.uniform(5.0, 40.0);
    s.noise_m = 0.0003;
    // Every 4th trial: random one-frame dropouts of either trigger marker (10 % of frames).
    if (i % 4 == 3)
      for (std::size_t k = 0; k < 2000; ++k)
        if (rng.uniform() < 0.1) s.gaps.push_back({rng.uniform() < 0.5 ? "TrigA" : "TrigB", k, k});
    const auto trial = armfit_test::make_trial(m, s, rng, sim);
    const armfit::Release r = armfit::detect_release(trial.data, {});
    INFO("case " << i << ": true " << s.release_s << " s, pull " << s.pull_accel << " m/s^2");
    REQUIRE(r.found);
    const double err = r.t - s.release_s;
    worst = std::max(worst, std::fabs(err));
    sum2 += err * err;
    min_clarity = std::min(min_clarity, r.clarity);
    if (std::fabs(err) <= 1.0 / 200) ++within;
    if (std::fabs(err) <= 0.5 / 200) ++within_half;
    // frame: the last frame at or before the release.
    CHECK(trial.t[r.frame] <= r.t);
    CHECK(trial.t[r.frame + 1] > r.t);
    CHECK(r.noise_sd == Approx(0.0003 / std::sqrt(2.0)).epsilon(0.35));  // mean of 2 markers
    CHECK(r.accel == Approx(s.pull_accel).epsilon(0.3));
  }
  std::cout << "release: " << within << "/" << N << " within one frame (5 ms), " << within_half
            << "/" << N << " within half a frame; RMS error " << std::sqrt(sum2 / N) * 1e3
            << " ms, max error " << worst * 1e3 << " ms; smallest clarity " << min_clarity << "\n";
  CHECK(within == N);
  CHECK(worst < 1.0 / 200);
}

TEST_CASE("release: noise-free data give the release to a small fraction of a frame") {
  armfit_test::Rng rng(5);
  for (double tr : {0.5, 1.0012, 2.3456, 4.9999}) {
    armfit_test::TrialSpec s;
    s.theta0 = 2.6;
    s.release_s = tr;
    s.pull_accel = 15;
    const auto trial = block_only(s, rng);
    const armfit::Release r = armfit::detect_release(trial.data, {});
    REQUIRE(r.found);
    CHECK(r.t == Approx(tr).margin(1e-6));
    CHECK(r.accel == Approx(15).epsilon(1e-4));
  }
}

TEST_CASE("release: not found, with a reason") {
  armfit_test::Rng rng(9);
  armfit_test::TrialSpec s;
  s.theta0 = 2.6;
  s.release_s = 2.0;
  s.noise_m = 0.0003;

  SECTION("the block never moves") {
    s.release_s = 20.0;  // after the end of the recording
    const auto trial = block_only(s, rng);
    const armfit::Release r = armfit::detect_release(trial.data, {});
    CHECK_FALSE(r.found);
    CHECK(r.reason.find("trigger block never moved down more than 5 mm") != std::string::npos);
  }
  SECTION("a small bump of 3 mm is not a release") {
    auto trial = block_only(s, rng);
    for (std::size_t k = 0; k < trial.t.size(); ++k) {
      const double u = trial.t[k] - 1.0;
      const double bump = u > 0 && u < 0.2 ? 0.003 * std::sin(M_PI * u / 0.2) : 0.0;
      for (std::size_t m : {std::size_t{8}, std::size_t{9}}) {
        trial.data.xyz[m][k] = {trial.data.xyz[m][k][0], trial.data.xyz[m][k][1],
                                trial.data.xyz[m][k][2] - bump};
      }
    }
    // The real pull at 2 s is still found, the bump at 1 s is not taken for it.
    const armfit::Release r = armfit::detect_release(trial.data, {});
    REQUIRE(r.found);
    CHECK(r.t == Approx(2.0).margin(0.005));
  }
  SECTION("trigger markers absent from the file") {
    auto trial = block_only(s, rng);
    trial.data.names[8] = "X1";
    trial.data.names[9] = "X2";
    const armfit::Release r = armfit::detect_release(trial.data, {});
    CHECK_FALSE(r.found);
    CHECK(r.reason.find("trigger markers missing") != std::string::npos);
    // ... unless the subject file names them.
    armfit::MarkerNameMap map;
    map.file_name_of["TrigA"] = "X1";
    map.file_name_of["TrigB"] = "X2";
    CHECK(armfit::detect_release(trial.data, map).found);
  }
  SECTION("one trigger marker is enough") {
    auto trial = block_only(s, rng);
    trial.data.names[9] = "X2";
    const armfit::Release r = armfit::detect_release(trial.data, {});
    REQUIRE(r.found);
    CHECK(r.t == Approx(2.0).margin(0.005));
  }
  SECTION("trigger markers never seen") {
    auto trial = block_only(s, rng);
    for (std::size_t m : {std::size_t{8}, std::size_t{9}})
      for (auto& p : trial.data.xyz[m]) p = {NAN, NAN, NAN};
    const armfit::Release r = armfit::detect_release(trial.data, {});
    CHECK_FALSE(r.found);
    CHECK(r.reason.find("trigger markers missing") != std::string::npos);
  }
  SECTION("trigger markers lost right at the release") {
    s.gaps = {{"TrigA", 399, 2000}, {"TrigB", 399, 2000}};
    const auto trial = block_only(s, rng);
    const armfit::Release r = armfit::detect_release(trial.data, {});
    CHECK_FALSE(r.found);
    INFO(r.reason);
    CHECK(!r.reason.empty());
  }
}
