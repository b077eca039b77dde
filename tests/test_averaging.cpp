// One trial to its resampled trajectory (trial.hpp), and the per-configuration average
// (averaging.hpp), against known truths.
#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

#include "recordings/averaging.hpp"
#include "recordings/quality.hpp"
#include "recordings/trial.hpp"
#include "synthetic_markers.hpp"
#include "table2.hpp"

namespace {

const armfit::PassiveParams<double> params{0.3, 150, 1, 150, 1, 10, 0.5};

}  // namespace

TEST_CASE("trial: the resampled trajectory follows the simulation from theta0 at the release") {
  armfit::Simulator sim;
  armfit_test::Rng rng(11);
  for (int e = 1; e <= 3; ++e) {
    const auto m = armfit_test::model(1, params, e, 1.0);
    armfit_test::TrialSpec s;
    s.experiment = m.experiment;
    s.theta0 = armfit::nominal_theta0(m.experiment, m.limits.theta_lim1) - 0.01;
    s.release_s = 1.23456;  // between frames
    s.duration_s = 4.0;
    const auto trial = armfit_test::make_trial(m, s, rng, sim);
    const auto p = armfit::process_trial(trial.data, {}, m.experiment, 1.0, 2.0);
    REQUIRE(p.release_found);
    CHECK(p.t_release == Approx(s.release_s).margin(1e-6));
    CHECK(p.release.frame == 246);  // t = 1.230 s, the last frame before 1.23456 s
    CHECK(p.theta0 == Approx(s.theta0).margin(1e-12));
    CHECK(p.rest_sd == Approx(0.0).margin(1e-12));
    CHECK(p.rest_samples == 50);  // frames 0.985 .. 1.230 s in [release - 0.25 s, release]
    REQUIRE(p.t.size() == 401);
    CHECK(p.t[400] == Approx(2.0).margin(1e-12));
    CHECK(p.theta[0] == p.theta0);
    CHECK(p.window_complete);
    CHECK_FALSE(p.gap_in_window);
    // Truth on the same grid, from the true release.
    armfit::Trajectory truth;
    REQUIRE(sim.simulate(m, s.theta0, p.t, truth).ok());
    double worst = 0;
    for (std::size_t k = 0; k < p.t.size(); ++k)
      worst = std::max(worst, std::fabs(p.theta[k] - truth.theta[k]));
    std::cout << "resampling, experiment " << e << ", 1 kg: max error " << worst << " rad\n";
    CHECK(worst < 5e-5);  // cubic interpolation of 200 Hz samples (measured: <= 1e-5 rad)
    CHECK(p.swing.valid);
    CHECK(p.swing.samples == 50);
  }
}

TEST_CASE("trial: theta0 and rest_sd with noisy markers") {
  armfit::Simulator sim;
  armfit_test::Rng rng(12);
  const auto m = armfit_test::model(1, params, 2, 0.0);
  armfit_test::TrialSpec s;
  s.experiment = m.experiment;
  s.theta0 = 2.6;
  s.release_s = 2.5;
  s.duration_s = 5.0;
  s.noise_m = 0.0003;
  double worst = 0;
  for (int r = 0; r < 20; ++r) {
    const auto trial = armfit_test::make_trial(m, s, rng, sim);
    const auto p = armfit::process_trial(trial.data, {}, m.experiment, 0.0, 2.0);
    // Angle noise ~1.6e-3 rad (test_elbow_angle); the median of 51 samples: ~2.8e-4 rad.
    CHECK(p.rest_sd == Approx(1.6e-3).epsilon(0.35));
    worst = std::max(worst, std::fabs(p.theta0 - s.theta0));
  }
  CHECK(worst < 1.2e-3);
}

TEST_CASE("trial: a recorded angle with the release at t = 0") {
  armfit::Simulator sim;
  const auto m = armfit_test::model(1, params, 3, 0.0);
  const double th0 = M_PI / 4;
  std::vector<double> grid = armfit::uniform_grid(2.5, 200);
  armfit::Trajectory tr;
  REQUIRE(sim.simulate(m, th0, grid, tr).ok());

  SECTION("samples on the grid, with rest before t = 0") {
    std::vector<double> t, th;
    for (int k = -100; k < 0; ++k) {
      t.push_back(k / 200.0);
      th.push_back(th0 + (k % 2 ? 1e-3 : -1e-3));
    }
    t.insert(t.end(), tr.t.begin(), tr.t.end());
    th.insert(th.end(), tr.theta.begin(), tr.theta.end());
    const auto p = armfit::process_angle_trial(t, th, m.experiment, 0.0, 2.0);
    CHECK(p.rate_hz == Approx(200.0));
    CHECK(p.rest_samples == 51);  // -0.25 .. 0
    CHECK(p.theta0 == Approx(th0).margin(1e-12));  // the median of +-1e-3 around th0 and th0
    REQUIRE(p.t.size() == 401);
    for (std::size_t k = 1; k < p.t.size(); ++k) CHECK(p.theta[k] == Approx(tr.theta[k]).margin(1e-12));
  }
  SECTION("no rest samples, samples between the grid points") {
    std::vector<double> t, th;
    const auto off = armfit::uniform_grid(2.5, 200);
    std::vector<double> shifted;
    for (double v : off) shifted.push_back(v + 0.0021);
    armfit::Trajectory tr2;
    std::vector<double> g2{0.0};
    g2.insert(g2.end(), shifted.begin(), shifted.end());
    REQUIRE(sim.simulate(m, th0, g2, tr2).ok());
    const auto p = armfit::process_angle_trial(shifted, std::vector<double>(tr2.theta.begin() + 1, tr2.theta.end()),
                                               m.experiment, 0.0, 2.0, 200.0, "angle.csv");
    CHECK(p.rest_samples == 0);
    CHECK(p.theta0 == Approx(tr2.theta[1]).margin(1e-12));  // the first sample
    double worst = 0;
    for (std::size_t k = 0; k < p.t.size(); ++k) worst = std::max(worst, std::fabs(p.theta[k] - tr.theta[k]));
    CHECK(worst < 3e-4);
  }
  SECTION("a gap in the window is reported by sample index") {
    std::vector<double> t(tr.t), th(tr.theta);
    th[50] = th[51] = NAN;
    std::vector<armfit::ProcessedTrial> v{armfit::process_angle_trial(t, th, m.experiment, 0.0, 2.0)};
    CHECK(v[0].gap_in_window);
    armfit::apply_quality_control(v);
    CHECK(v[0].reason == "missing samples of theta in frames 50-51, inside the analysis window");
  }
}

TEST_CASE("cubic_resample: reproduces a parabola on non-uniform knots, NaN outside them") {
  // The 3-point slopes are exact for a parabola, so the Hermite interpolant reproduces one.
  std::vector<double> x{0.0, 0.001, 0.006, 0.011, 0.016, 0.021}, y;
  for (double v : x) y.push_back(3 + 2 * v - 40 * v * v);
  std::vector<double> q{0.0, 0.0005, 0.003, 0.0105, 0.02, 0.021, 0.03, -0.001};
  const auto out = armfit::cubic_resample(x, y, q);
  for (std::size_t i = 0; i + 2 < q.size(); ++i)
    CHECK(out[i] == Approx(3 + 2 * q[i] - 40 * q[i] * q[i]).margin(1e-13));
  CHECK(std::isnan(out[6]));
  CHECK(std::isnan(out[7]));
}

namespace {

/// A trial built by hand: trajectory values given, everything else minimal.
armfit::ProcessedTrial hand_trial(armfit::Experiment e, double load, double theta0,
                                  const std::vector<double>& theta, bool used = true) {
  armfit::ProcessedTrial p;
  p.experiment = e;
  p.load_kg = load;
  p.rate_hz = 200;
  p.window_s = 0.01;
  p.release_found = true;
  p.theta0 = theta0;
  p.t = {0.0, 0.005, 0.01};
  p.theta = theta;
  p.used = used;
  return p;
}

}  // namespace

TEST_CASE("averaging: mean and sample SD per sample, by configuration") {
  using armfit::Experiment;
  std::vector<armfit::ProcessedTrial> v{
      hand_trial(Experiment::extension_leaned, 0, 0.80, {0.80, 0.90, 1.10}),
      hand_trial(Experiment::flexion_horizontal, 1, 2.60, {2.60, 2.50, 2.30}),
      hand_trial(Experiment::extension_leaned, 0, 0.78, {0.78, 0.86, 1.02}),
      hand_trial(Experiment::extension_leaned, 0, 0.70, {9, 9, 9}, false),  // not used
      hand_trial(Experiment::extension_leaned, 0, 0.79, {0.79, 0.88, 1.12}),
      hand_trial(Experiment::extension_vertical, 2, 1.57, {1.57, 1.60, 1.70}),
      hand_trial(Experiment::extension_leaned, 1, 0.79, {0.79, 0.85, 1.00}),
  };
  const auto avg = armfit::average_configurations(v);
  REQUIRE(avg.size() == 4);
  // Ordered by experiment, then load; experiment 1 included.
  CHECK(avg[0].experiment == Experiment::extension_vertical);
  CHECK(avg[1].experiment == Experiment::flexion_horizontal);
  CHECK(avg[2].experiment == Experiment::extension_leaned);
  CHECK(avg[2].load_kg == 0);
  CHECK(avg[3].experiment == Experiment::extension_leaned);
  CHECK(avg[3].load_kg == 1);

  const auto& c = avg[2];
  CHECK(c.n_trials == 3);
  CHECK(c.trials == std::vector<std::size_t>{0, 2, 4});
  CHECK(c.t == std::vector<double>{0.0, 0.005, 0.01});
  // Hand computation: sample 1: (0.90 + 0.86 + 0.88)/3 = 0.88, SD sqrt((0.02^2 + 0.02^2 + 0)/2)
  // = 0.02; sample 2: (1.10 + 1.02 + 1.12)/3 = 1.08, SD sqrt((0.02^2 + 0.06^2 + 0.04^2)/2)
  // = sqrt(0.0028) = 0.052915.
  CHECK(c.mean[0] == Approx(0.79).margin(1e-15));
  CHECK(c.sd[0] == Approx(0.01).margin(1e-15));
  CHECK(c.mean[1] == Approx(0.88).margin(1e-15));
  CHECK(c.sd[1] == Approx(0.02).margin(1e-15));
  CHECK(c.mean[2] == Approx(1.08).margin(1e-15));
  CHECK(c.sd[2] == Approx(std::sqrt(0.0028)).margin(1e-15));
  CHECK(c.n == std::vector<std::size_t>{3, 3, 3});
  CHECK(c.theta0_mean == Approx(0.79).margin(1e-15));
  CHECK(c.theta0_sd == Approx(0.01).margin(1e-15));
  // One trial: SD 0, n kept.
  CHECK(avg[0].n_trials == 1);
  CHECK(avg[0].sd == std::vector<double>{0, 0, 0});
  CHECK(avg[0].mean == std::vector<double>{1.57, 1.60, 1.70});
  CHECK(avg[0].theta0_sd == 0);
  // A trial that ends early (forced in): per-sample n.
  v[1].theta[2] = NAN;
  v.push_back(hand_trial(Experiment::flexion_horizontal, 1, 2.62, {2.62, 2.54, 2.36}));
  const auto avg2 = armfit::average_configurations(v);
  CHECK(avg2[1].n == std::vector<std::size_t>{2, 2, 1});
  CHECK(avg2[1].mean[2] == Approx(2.36));
  CHECK(avg2[1].sd[2] == 0);
  CHECK(avg2[1].mean[1] == Approx(2.52));
}

TEST_CASE("averaging: the whole path is deterministic") {
  auto run = []() {
    armfit::Simulator sim;
    armfit_test::Rng rng(2024);
    std::vector<armfit::ProcessedTrial> trials;
    for (int e = 1; e <= 3; ++e) {
      const auto m = armfit_test::model(1, params, e, 0.0);
      for (int i = 0; i < 3; ++i) {
        armfit_test::TrialSpec s;
        s.experiment = m.experiment;
        s.theta0 = armfit::nominal_theta0(m.experiment, m.limits.theta_lim1) + 0.02 * rng.normal();
        s.release_s = rng.uniform(0.5, 5.0);
        s.duration_s = s.release_s + 2.5;
        s.noise_m = 0.0003;
        const auto t = armfit_test::make_trial(m, s, rng, sim);
        trials.push_back(armfit::process_trial(t.data, {}, m.experiment, 0.0, 2.0));
      }
    }
    armfit::apply_quality_control(trials);
    return std::make_pair(trials, armfit::average_configurations(trials));
  };
  const auto a = run(), b = run();
  REQUIRE(a.second.size() == 3);
  REQUIRE(b.second.size() == 3);
  for (std::size_t i = 0; i < a.first.size(); ++i) {
    CHECK(a.first[i].reason == b.first[i].reason);
    CHECK(a.first[i].theta == b.first[i].theta);
    CHECK(a.first[i].t_release == b.first[i].t_release);
  }
  for (std::size_t c = 0; c < 3; ++c) {
    CHECK(a.second[c].n_trials == 3);
    CHECK(a.second[c].mean == b.second[c].mean);  // bit-identical
    CHECK(a.second[c].sd == b.second[c].sd);
    CHECK(a.second[c].theta0_mean == b.second[c].theta0_mean);
    CHECK(a.second[c].trials == b.second[c].trials);
  }
}
