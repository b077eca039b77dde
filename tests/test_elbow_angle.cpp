// Elbow angle from markers (journal eqs. 13-18), against known truths: noise-free markers
// from forward kinematics of a simulated trajectory, and the noise propagation of eq. 18.
#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <string>

#include "io/input_error.hpp"
#include "recordings/elbow_angle.hpp"
#include "synthetic_markers.hpp"
#include "table2.hpp"

namespace {

const armfit::PassiveParams<double> params{0.3, 150, 1, 150, 1, 10, 0.5};

double norm(const armfit::Point3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
armfit::Point3 sub(const armfit::Point3& a, const armfit::Point3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

/// Predicted SD of theta for white noise sigma on every coordinate of the seven markers.
/// Linearise eq. 18: d theta = gA.dA + gB.dB with |gA| = 1/|A|, |gB| = 1/|B|, both in the
/// plane of A and B, perpendicular to A and B, and gA.gB = -cos(theta)/(|A||B|). With
/// dA = dSHO - dELB, dB = dWRI - dELB and the centre noise variances sigma^2/3 (SHO, mean of
/// 3 markers) and sigma^2/2 (ELB, WRI, means of 2), per coordinate:
///   var(theta) = sigma^2 [ |gA|^2/3 + |gB|^2/2 + |gA + gB|^2/2 ]
///              = sigma^2 [ 1/(3|A|^2) + 1/(2|B|^2)
///                          + (1/2)(1/|A|^2 + 1/|B|^2 - 2 cos(theta)/(|A||B|)) ].
/// (The out-of-plane components change theta only to second order.)
double predicted_sd(double sigma, double a, double b, double theta) {
  const double v = 1 / (3 * a * a) + 1 / (2 * b * b) +
                   0.5 * (1 / (a * a) + 1 / (b * b) - 2 * std::cos(theta) / (a * b));
  return sigma * std::sqrt(v);
}

armfit_test::TrialSpec spec_for(int e, double theta0) {
  armfit_test::TrialSpec s;
  s.experiment = *armfit::experiment_from_number(e);
  s.theta0 = theta0;
  s.release_s = 1.2345;
  s.duration_s = 4.0;
  return s;
}

}  // namespace

TEST_CASE("elbow angle: noise-free markers reproduce the simulated angle to 1e-6 rad") {
  armfit::Simulator sim;
  armfit_test::Rng rng(1);
  for (int e = 1; e <= 3; ++e) {
    for (double load : {0.0, 1.0, 2.0}) {
      const auto m = armfit_test::model(1, params, e, load);
      auto spec = spec_for(e, armfit::nominal_theta0(m.experiment, m.limits.theta_lim1));
      const auto trial = armfit_test::make_trial(m, spec, rng, sim);
      const armfit::AngleTrace tr = armfit::elbow_angle_trace(trial.data, {});
      REQUIRE(tr.theta.size() == trial.theta.size());
      // Eq. 18 is an unsigned angle, 0..pi: an arm swung past straight (theta > pi, which
      // these parameters allow in experiment 1 with 2 kg) reads 2 pi - theta.
      double worst = 0, lo = 10, hi = -10;
      for (std::size_t k = 0; k < tr.theta.size(); ++k) {
        REQUIRE(tr.t[k] == Approx(static_cast<double>(k) / 200.0).margin(1e-12));
        const double th = trial.theta[k];
        const double expected = th > M_PI ? 2 * M_PI - th : th;
        worst = std::max(worst, std::fabs(tr.theta[k] - expected));
        lo = std::min(lo, th);
        hi = std::max(hi, th);
      }
      INFO("experiment " << e << ", " << load << " kg: angle range " << lo << ".." << hi
                         << " rad, max error " << worst);
      CHECK(hi - lo > 0.5);  // a real swing, not a rest
      CHECK(worst < 1e-6);
      if (e != 1 || load < 2) CHECK(hi < M_PI);
    }
  }
}

TEST_CASE("elbow angle: atan2 form is accurate at a straight and a folded arm") {
  const armfit::Point3 elb{0, 0, 1};
  for (double th : {1e-9, 1e-6, 0.5, M_PI / 2, M_PI - 1e-6, M_PI - 1e-9, M_PI}) {
    const armfit::Point3 sho{0, 0, 1.3};  // A straight up, |A| = 0.3
    const armfit::Point3 wri{0.26 * std::sin(th), 0, 1 + 0.26 * std::cos(th)};
    const double got = armfit::elbow_angle(sho, elb, wri);
    INFO("theta = " << th);
    CHECK(std::fabs(got - th) < 1e-15 + 4e-16 * th);
  }
  // Degenerate: a vector of length zero, and a gap.
  CHECK(std::isnan(armfit::elbow_angle(elb, elb, {0, 0, 0})));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(std::isnan(armfit::elbow_angle({nan, nan, nan}, elb, {0, 0, 0})));
}

TEST_CASE("elbow angle: joint centres are the marker means of eqs. 13-15") {
  const armfit::MarkerGeometry g;
  const auto mk = armfit::arm_markers_at(armfit::Experiment::extension_leaned, g, 1.1);
  std::array<armfit::Point3, 7> seven;
  for (std::size_t i = 0; i < 7; ++i) seven[i] = mk[i];
  const armfit::JointCentres c = armfit::joint_centres(seven);
  const auto truth = armfit::joint_centres_at(armfit::Experiment::extension_leaned, g, 1.1);
  for (int i = 0; i < 3; ++i) {
    CHECK(c.sho[i] == Approx(truth[0][i]).margin(1e-15));
    CHECK(c.elb[i] == Approx(truth[1][i]).margin(1e-15));
    CHECK(c.wri[i] == Approx(truth[2][i]).margin(1e-15));
  }
  CHECK(armfit::elbow_angle(c.sho, c.elb, c.wri) == Approx(1.1).epsilon(1e-14));
}

TEST_CASE("elbow angle: the noise on the angle is what marker noise implies") {
  // Monte Carlo at a fixed pose checks the propagation formula itself.
  {
    const armfit::MarkerGeometry g;
    armfit_test::Rng rng(7);
    for (double th : {0.9, M_PI / 2, 2.5}) {
      const auto mk = armfit::arm_markers_at(armfit::Experiment::flexion_horizontal, g, th);
      const double sigma = 0.001;
      double ss = 0;
      const int N = 20000;
      for (int r = 0; r < N; ++r) {
        std::array<armfit::Point3, 7> seven;
        for (std::size_t i = 0; i < 7; ++i)
          for (int c = 0; c < 3; ++c) seven[i][c] = mk[i][c] + sigma * rng.normal();
        const auto c = armfit::joint_centres(seven);
        const double err = armfit::elbow_angle(c.sho, c.elb, c.wri) - th;
        ss += err * err;
      }
      const double mc = std::sqrt(ss / N);
      const double pred = predicted_sd(sigma, g.upper_arm, g.forearm, th);
      std::cout << "angle noise, Monte Carlo at theta " << th << ": " << mc << " rad, formula "
                << pred << " rad (ratio " << mc / pred << ")\n";
      CHECK(mc / pred == Approx(1.0).margin(0.05));  // 20000 draws: SD of the ratio ~0.5 %
    }
  }
  // A whole noisy trial: error SD against the formula averaged over the trajectory.
  armfit::Simulator sim;
  for (int e = 1; e <= 3; ++e) {
    for (double sigma : {0.0003, 0.001}) {
      armfit_test::Rng rng(100 + static_cast<std::uint64_t>(e));
      const auto m = armfit_test::model(1, params, e, 1.0);
      auto spec = spec_for(e, armfit::nominal_theta0(m.experiment, m.limits.theta_lim1));
      spec.noise_m = sigma;
      const auto trial = armfit_test::make_trial(m, spec, rng, sim);
      const armfit::AngleTrace tr = armfit::elbow_angle_trace(trial.data, {});
      double ss = 0, sp = 0;
      for (std::size_t k = 0; k < tr.theta.size(); ++k) {
        const double err = tr.theta[k] - trial.theta[k];
        ss += err * err;
        const auto jc = armfit::joint_centres_at(spec.experiment, spec.geometry, trial.theta[k]);
        const double a = norm(sub(jc[0], jc[1])), b = norm(sub(jc[2], jc[1]));
        const double p = predicted_sd(sigma, a, b, trial.theta[k]);
        sp += p * p;
      }
      const double n = static_cast<double>(tr.theta.size());
      const double measured = std::sqrt(ss / n), predicted = std::sqrt(sp / n);
      std::cout << "angle noise, experiment " << e << ", sigma " << sigma * 1e3
                << " mm: measured " << measured << " rad, predicted " << predicted
                << " rad (ratio " << measured / predicted << ")\n";
      CHECK(measured / predicted > 0.7);
      CHECK(measured / predicted < 1.4);
    }
  }
}

TEST_CASE("elbow angle: gaps, renamed markers, missing columns") {
  armfit::Simulator sim;
  armfit_test::Rng rng(3);
  const auto m = armfit_test::model(1, params, 2, 0.0);
  auto spec = spec_for(2, 2.6);
  spec.duration_s = 2.0;
  spec.first_frame = 101;
  spec.gaps = {{"ElbIn", 50, 53}, {"ShoRea", 300, 300}};
  auto trial = armfit_test::make_trial(m, spec, rng, sim);

  SECTION("a gap in any needed marker is a NaN angle; the Hand marker is not needed") {
    const auto hand = trial.data.find("Hand");
    REQUIRE(hand);
    for (auto& p : trial.data.xyz[*hand]) p = {NAN, NAN, NAN};
    const armfit::AngleTrace tr = armfit::elbow_angle_trace(trial.data, {});
    CHECK(tr.t[0] == 0.0);
    CHECK(tr.frame[0] == 101);
    for (std::size_t k = 0; k < tr.theta.size(); ++k) {
      const bool gap = (k >= 50 && k <= 53) || k == 300;
      CHECK(std::isnan(tr.theta[k]) == gap);
    }
  }
  SECTION("the subject file's marker names are used") {
    const auto col = trial.data.find("ElbIn");
    trial.data.names[*col] = "MEDELB";
    CHECK_THROWS_AS(armfit::elbow_angle_trace(trial.data, {}), armfit::InputError);
    armfit::MarkerNameMap map;
    map.file_name_of["ElbIn"] = "MEDELB";
    const armfit::AngleTrace tr = armfit::elbow_angle_trace(trial.data, map);
    CHECK(tr.theta[10] == Approx(trial.theta[10]).margin(1e-6));
  }
  SECTION("a needed marker absent from the file is an InputError naming it") {
    const auto col = trial.data.find("ElbIn");
    trial.data.names.erase(trial.data.names.begin() + static_cast<std::ptrdiff_t>(*col));
    trial.data.xyz.erase(trial.data.xyz.begin() + static_cast<std::ptrdiff_t>(*col));
    try {
      armfit::elbow_angle_trace(trial.data, {});
      FAIL("no exception");
    } catch (const armfit::InputError& e) {
      const std::string what = e.what();
      INFO(what);
      CHECK(e.file() == "synthetic.csv");
      CHECK(e.line() == 0);
      CHECK(e.field() == "ElbIn");
      CHECK(what.find("missing marker column ElbIn (markers in the file: ShoTop, ShoFro, ShoRea, "
                      "ElbOut, WriA, WriB, Hand, TrigA, TrigB)") != std::string::npos);
    }
  }
}
