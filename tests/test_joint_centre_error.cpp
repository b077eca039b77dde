// The joint-centre measurement term (armfit/terms/joint_centre_error.hpp): the angle eq. 18
// gives when the elbow centre of eq. 14 is off the rotation axis. Checked against the
// geometry itself (the exact angle at a displaced centre, computed by the recordings' own
// eq. 18 on the synthetic generator's joint centres; the term is its first-order expansion,
// so the difference shrinks as the square of the displacement), and for the maps the
// fit and inverse dynamics use: the true angle inverts the measured one, the derivatives
// agree with central differences, and inverse dynamics of a measured trajectory finds no
// missing torque when the model has the term.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

#include "armfit/effects.hpp"
#include "armfit/model.hpp"
#include "diagnose/inverse_dynamics.hpp"
#include "recordings/elbow_angle.hpp"
#include "simulate/simulator.hpp"
#include "synth/marker_kinematics.hpp"
#include "table2.hpp"

namespace {

using armfit::EffectParams;
using armfit::Experiment;
using armfit::Point3;

const armfit::EffectInfo& term() { return armfit::effect_catalogue()[armfit::find_effect("joint_centre_error")]; }

std::size_t index_of(std::string_view name) {
  for (const auto& p : term().all)
    if (p.name == name) return p.index;
  FAIL("no parameter " << name);
  return 0;
}

EffectParams<double> with_term(double c_u, double c_w, double r_ws) {
  EffectParams<double> e;
  e.v[index_of("c_u")] = c_u;
  e.v[index_of("c_w")] = c_w;
  e.v[index_of("r_ws")] = r_ws;
  return e;
}

Point3 add(const Point3& a, const Point3& b, double s = 1) { return {a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]}; }
double norm(const Point3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
Point3 unit(const Point3& a) {
  const double n = norm(a);
  return {a[0] / n, a[1] / n, a[2] / n};
}

/// Largest |eq. 18 at the displaced centre - (theta + term)| over the range of motion, for an
/// elbow-centre error of `mm` millimetres in direction `dir` (upper-arm frame) [rad].
double expansion_error(Experiment x, double mm, double dir) {
  const armfit::MarkerGeometry g;
  const auto c0 = armfit::joint_centres_at(x, g, 0.0);
  const Point3 u = unit(add(c0[0], c0[1], -1));                                      // elbow to shoulder
  const Point3 w = unit(add(armfit::joint_centres_at(x, g, M_PI / 2)[2], c0[1], -1));  // forearm at pi/2
  const double L_s = g.upper_arm, L_w = g.forearm;
  const double e_u = 1e-3 * mm * std::cos(dir), e_w = 1e-3 * mm * std::sin(dir);
  const EffectParams<double> e = with_term(e_u / L_w, e_w / L_w, L_w / L_s);
  double worst = 0;
  for (double th = 0.3; th <= 2.95; th += 0.05) {
    const auto c = armfit::joint_centres_at(x, g, th);
    const Point3 elb = add(add(c[1], u, e_u), w, e_w);
    const double measured = armfit::elbow_angle(c[0], elb, c[2]);
    REQUIRE(std::abs(armfit::elbow_angle(c[0], c[1], c[2]) - th) < 1e-12);
    worst = std::max(worst, std::abs(measured - (th + armfit::measurement_offset(e, x, th))));
  }
  return worst;
}

}  // namespace

TEST_CASE("joint_centre_error: the first-order expansion of eq. 18 at a displaced elbow centre", "[terms]") {
  for (Experiment x : {Experiment::flexion_horizontal, Experiment::extension_vertical, Experiment::extension_leaned}) {
    for (double dir : {0.0, 1.0, 2.2, 3.5, 5.0}) {
      INFO("experiment " << armfit::number(x) << ", direction " << dir);
      const double e10 = expansion_error(x, 10, dir), e5 = expansion_error(x, 5, dir);
      // The term itself is about e / L_w = 0.04 rad at 10 mm; what is left is (e/L)^2.
      CHECK(e10 < 3 * std::pow(10e-3 / 0.26, 2));
      // Second order: halving the error quarters what the expansion leaves out.
      CHECK(e5 / e10 == Approx(0.25).margin(0.05));
    }
  }
  // Without the term, the angle at a displaced centre errs by the term's size.
  const armfit::MarkerGeometry g;
  const auto c = armfit::joint_centres_at(Experiment::extension_leaned, g, 1.5);
  const Point3 u = unit(add(c[0], c[1], -1));
  const double plain = armfit::elbow_angle(c[0], add(c[1], u, 0.01), c[2]);
  CHECK(std::abs(plain - 1.5) == Approx(0.01 * std::sin(1.5) / g.forearm).epsilon(0.05));
}

TEST_CASE("joint_centre_error: the true angle inverts the measured one, its derivatives match central differences",
          "[terms]") {
  const EffectParams<double> e = with_term(0.07, -0.05, 0.8);
  REQUIRE(armfit::measurement_active(e));
  for (double th = 0.2; th < 3.0; th += 0.1) {
    const double measured = th + armfit::measurement_offset(e, Experiment::flexion_horizontal, th);
    CHECK(armfit::true_angle(e, Experiment::flexion_horizontal, measured) == Approx(th).margin(1e-13));
    const armfit::MeasurementMap m = armfit::measurement_map(e, Experiment::flexion_horizontal, th);
    const auto f = [&](double a) { return armfit::measurement_offset(e, Experiment::flexion_horizontal, a); };
    const double h = 1e-4;
    CHECK(m.m == f(th));
    CHECK(m.dm == Approx((f(th + h) - f(th - h)) / (2 * h)).margin(1e-9));
    CHECK(m.d2m == Approx((f(th + h) - 2 * f(th) + f(th - h)) / (h * h)).margin(1e-6));
    // Analytically: m' = c_u cos + c_w sin, m'' = -c_u sin + c_w cos.
    CHECK(m.dm == Approx(0.07 * std::cos(th) - 0.05 * std::sin(th)).margin(1e-15));
  }
  // A constant offset maps in one step, exactly as theta_m - delta.
  EffectParams<double> offset;
  offset.v[armfit::effect_catalogue()[armfit::find_effect("angle_offset")].params.at(0).index] = 0.0123;
  CHECK(armfit::true_angle(offset, Experiment::extension_vertical, 1.7) == 1.7 - 0.0123);
  CHECK(armfit::measurement_map(offset, Experiment::extension_vertical, 1.7).dm == 0);
}

TEST_CASE("joint_centre_error: inverse dynamics of the measured angle finds no missing torque with the term",
          "[terms]") {
  const armfit::Subject s = armfit_test::subject(1);
  const armfit::PassiveParams<double> p = armfit_test::table3(1);
  const EffectParams<double> e = with_term(0.06, 0.04, 0.8);
  const Experiment x = Experiment::extension_vertical;
  const armfit::ArmModel<double> model = armfit::make_model(s, p, x, 1.0, e);
  std::vector<double> t;
  for (int k = 0; k <= 400; ++k) t.push_back(0.005 * k);
  const double theta0 = M_PI / 2;
  armfit::Simulator sim;
  armfit::Trajectory traj;
  REQUIRE(sim.simulate(model, theta0, t, traj).ok());
  // The measured state, exactly: theta_m = theta + m, theta_m' = theta' (1 + m'),
  // theta_m'' = theta'' (1 + m') + theta'^2 m''.
  armfit::SmoothedTrajectory meas;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const armfit::MeasurementMap m = armfit::measurement_map(e, x, traj.theta[k]);
    const double alpha = armfit::torque_terms_from_state(model, traj.theta[k], traj.omega[k]).total() /
                         armfit::effective_inertia(model);
    meas.theta.push_back(traj.theta[k] + m.m);
    meas.omega.push_back(traj.omega[k] * (1 + m.dm));
    meas.alpha.push_back(alpha * (1 + m.dm) + traj.omega[k] * traj.omega[k] * m.d2m);
  }
  const double rest = theta0 + armfit::measurement_offset(e, x, theta0);
  const std::vector<double> g = armfit::missing_torque(model, rest, t, meas);
  double worst = 0, swing = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    worst = std::max(worst, std::abs(g[k]));
    swing = std::max(swing, std::abs(traj.theta[k] - theta0));
  }
  REQUIRE(swing > 0.5);
  CHECK(worst < 1e-9);
  // The model without the term reads the same recording as a missing torque.
  const armfit::ArmModel<double> plain = armfit::make_model(s, p, x, 1.0, EffectParams<double>{});
  const std::vector<double> g0 = armfit::missing_torque(plain, rest, t, meas);
  double worst0 = 0;
  for (double v : g0) worst0 = std::max(worst0, std::abs(v));
  CHECK(worst0 > 0.05);
}
