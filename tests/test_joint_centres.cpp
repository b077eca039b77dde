// Joint centres from the lab's own marker set (recordings/joint_centres.hpp), against known
// truths: calibration trials generated here with a known elbow hinge (axis and centre in the
// upper-arm cluster's frame) and a known ball joint (a shoulder centre in the thorax
// cluster's frame), the proximal cluster moving by a random rotation and translation, 200 Hz,
// Gaussian noise per coordinate. Checked: the centre against the truth, convergence as the
// noise falls, invariance under a rigid transform, a second method (hinge: the helical axis
// from the relative rotations, computed here independently; ball: algebraic vs.
// Gauss-Newton), the error messages, the simple kinds and gaps, and the journal's angle
// reproduced bit for bit.
#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "io/input_error.hpp"
#include "recordings/elbow_angle.hpp"
#include "recordings/joint_centres.hpp"
#include "synthetic_markers.hpp"
#include "table2.hpp"

namespace {

using armfit::JointCentreSpec;
using armfit::Point3;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

Vec3 vec(const Point3& p) { return {p[0], p[1], p[2]}; }
Point3 point(const Vec3& v) { return {v[0], v[1], v[2]}; }
Mat3 rot(const Vec3& axis_angle) {
  const double a = axis_angle.norm();
  if (a == 0) return Mat3::Identity();
  return Eigen::AngleAxisd(a, axis_angle / a).toRotationMatrix();
}
constexpr double deg = M_PI / 180;

/// A generated calibration trial and its truth, in the proximal segment's body frame B
/// (lab = R(t) * B + T(t)).
struct Calibration {
  armfit::MarkerData data;
  std::vector<std::string> reference, moving, axis_markers;
  Vec3 centre_b;            ///< the joint centre in B
  Vec3 axis_b{0, 0, 0};     ///< hinge axis in B (unit)
  std::vector<Mat3> r;      ///< proximal segment rotation per frame
  std::vector<Vec3> t;      ///< its translation per frame
  std::vector<Vec3> ref_b;  ///< the reference markers in B, noise-free
  /// B -> the library's local frame (JointCentreSpec::reference_shape): origin at the mean
  /// of the reference markers, x from the first towards the second, z normal to the first
  /// three, y = z x x. Computed here from the noise-free cluster.
  Mat3 axes() const {
    const Vec3 x = (ref_b[1] - ref_b[0]).normalized();
    const Vec3 z = x.cross(ref_b[2] - ref_b[0]).normalized();
    Mat3 e;
    e << x, z.cross(x), z;
    return e;
  }
  Vec3 local_of(const Vec3& b) const {
    Vec3 o = Vec3::Zero();
    for (const auto& p : ref_b) o += p;
    o /= static_cast<double>(ref_b.size());
    return axes().transpose() * (b - o);
  }
  Vec3 lab_centre(std::size_t k) const { return r[k] * centre_b + t[k]; }
};

struct Motion {
  double noise_m = 0.3e-3;
  double rate_hz = 200;
  double duration_s = 6;
  double flex_lo = 20 * deg, flex_hi = 140 * deg;  ///< hinge flexion range
  double cone_deg = 30;                           ///< ball: largest elevation
  std::uint64_t seed = 7;
};

void add_marker(armfit::MarkerData& d, const std::string& name, std::size_t frames) {
  d.names.push_back(name);
  d.xyz.emplace_back(frames, Point3{0, 0, 0});
}

/// The proximal segment's pose: a smooth random rotation (each rotation-vector component a
/// sum of two sines, amplitude up to ~0.6 rad) and translation (up to ~0.15 m).
void proximal_motion(Calibration& c, std::size_t n, double rate, armfit_test::Rng& rng) {
  Vec3 w0, t0, aw1, aw2, at, fw1, fw2, ft, pw;
  for (int i = 0; i < 3; ++i) {
    w0[i] = rng.uniform(-1, 1);
    t0[i] = rng.uniform(-0.5, 0.5);
    aw1[i] = rng.uniform(-0.4, 0.4);
    aw2[i] = rng.uniform(-0.2, 0.2);
    at[i] = rng.uniform(-0.15, 0.15);
    fw1[i] = rng.uniform(0.1, 0.4);
    fw2[i] = rng.uniform(0.5, 0.9);
    ft[i] = rng.uniform(0.1, 0.5);
    pw[i] = rng.uniform(0, 2 * M_PI);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const double tt = static_cast<double>(k) / rate;
    Vec3 w, x;
    for (int i = 0; i < 3; ++i) {
      w[i] = w0[i] + aw1[i] * std::sin(2 * M_PI * fw1[i] * tt + pw[i]) +
             aw2[i] * std::sin(2 * M_PI * fw2[i] * tt);
      x[i] = t0[i] + at[i] * std::sin(2 * M_PI * ft[i] * tt + pw[i]);
    }
    c.r.push_back(rot(w));
    c.t.push_back(x);
  }
}

void add_noise(armfit::MarkerData& d, double sigma, armfit_test::Rng& rng) {
  if (sigma <= 0) return;
  for (auto& m : d.xyz)
    for (auto& p : m)
      for (int c = 0; c < 3; ++c) p[c] += sigma * rng.normal();
}

armfit::MarkerData empty_data(std::size_t n, double rate) {
  armfit::MarkerData d;
  d.file = "calibration.csv";
  d.rate_hz = rate;
  for (std::size_t k = 0; k < n; ++k) d.frame.push_back(static_cast<long>(k) + 1);
  d.line.assign(n, 0);
  return d;
}

/// Upper arm (cluster UA1-UA4) and forearm (FA1-FA3, WriA, WriB) about an elbow hinge; the
/// epicondyle markers ElbOut/ElbIn sit on the upper arm near the axis.
Calibration hinge_trial(const Motion& mo) {
  armfit_test::Rng rng(mo.seed);
  const auto n = static_cast<std::size_t>(mo.duration_s * mo.rate_hz);
  Calibration c;
  c.data = empty_data(n, mo.rate_hz);
  c.centre_b = Vec3(0.01, -0.02, 0.03);
  c.axis_b = Vec3(1, 0.15, -0.1).normalized();
  // Forearm direction at zero flexion: perpendicular to the axis, pointing away from the
  // shoulder (the upper arm runs along +z from the elbow).
  const Vec3 down = (Vec3(0, 0, -1) - Vec3(0, 0, -1).dot(c.axis_b) * c.axis_b).normalized();
  const Vec3 side = c.axis_b.cross(down);
  const std::vector<std::pair<std::string, Vec3>> ua = {{"UA1", {0.05, 0.02, 0.12}},
                                                        {"UA2", {0.06, -0.03, 0.15}},
                                                        {"UA3", {0.04, 0.035, 0.19}},
                                                        {"UA4", {0.07, 0.0, 0.22}}};
  // Forearm markers: (along the forearm, sideways, along the axis) from the centre.
  const std::vector<std::pair<std::string, Vec3>> fa = {{"FA1", {0.10, 0.03, 0.03}},
                                                        {"FA2", {0.14, 0.035, -0.02}},
                                                        {"FA3", {0.18, 0.03, 0.025}},
                                                        {"WriA", {0.25, 0.0, 0.028}},
                                                        {"WriB", {0.25, 0.01, -0.025}}};
  const std::vector<std::pair<std::string, Vec3>> elb = {
      {"ElbOut", c.centre_b + 0.04 * c.axis_b + 0.008 * side},
      {"ElbIn", c.centre_b - 0.035 * c.axis_b + 0.005 * down}};
  for (const auto& m : ua) {
    add_marker(c.data, m.first, n);
    c.reference.push_back(m.first);
    c.ref_b.push_back(m.second);
  }
  for (const auto& m : fa) add_marker(c.data, m.first, n), c.moving.push_back(m.first);
  for (const auto& m : elb) add_marker(c.data, m.first, n), c.axis_markers.push_back(m.first);
  proximal_motion(c, n, mo.rate_hz, rng);
  for (std::size_t k = 0; k < n; ++k) {
    const double tt = static_cast<double>(k) / mo.rate_hz;
    const double flex = 0.5 * (mo.flex_lo + mo.flex_hi) -
                        0.5 * (mo.flex_hi - mo.flex_lo) * std::cos(2 * M_PI * tt / 3.0);
    const Mat3 f = rot(flex * c.axis_b);
    std::size_t col = 0;
    for (const auto& m : ua) c.data.xyz[col++][k] = point(c.r[k] * m.second + c.t[k]);
    for (const auto& m : fa) {
      const Vec3 at0 = c.centre_b + m.second[0] * down + m.second[1] * side + m.second[2] * c.axis_b;
      const Vec3 b = c.centre_b + f * (at0 - c.centre_b);
      c.data.xyz[col++][k] = point(c.r[k] * b + c.t[k]);
    }
    for (const auto& m : elb) c.data.xyz[col++][k] = point(c.r[k] * m.second + c.t[k]);
  }
  add_noise(c.data, mo.noise_m, rng);
  return c;
}

/// Thorax cluster (TH1-TH4) and upper arm (UA1-UA3) about a shoulder ball joint, the upper
/// arm circling a cone (elevation 0..cone_deg, azimuth turning) with some axial rotation.
Calibration ball_trial(const Motion& mo) {
  armfit_test::Rng rng(mo.seed + 100);
  const auto n = static_cast<std::size_t>(mo.duration_s * mo.rate_hz);
  Calibration c;
  c.data = empty_data(n, mo.rate_hz);
  c.centre_b = Vec3(0.18, 0.02, -0.05);
  const std::vector<std::pair<std::string, Vec3>> th = {{"TH1", {0.0, 0.08, 0.0}},
                                                        {"TH2", {0.05, 0.1, 0.06}},
                                                        {"TH3", {-0.06, 0.09, 0.1}},
                                                        {"TH4", {0.02, 0.07, 0.15}}};
  const std::vector<std::pair<std::string, Vec3>> ua = {{"UA1", {0.04, 0.01, -0.12}},
                                                        {"UA2", {0.03, 0.04, -0.18}},
                                                        {"UA3", {0.045, -0.02, -0.25}}};
  for (const auto& m : th) {
    add_marker(c.data, m.first, n);
    c.reference.push_back(m.first);
    c.ref_b.push_back(m.second);
  }
  for (const auto& m : ua) add_marker(c.data, m.first, n), c.moving.push_back(m.first);
  proximal_motion(c, n, mo.rate_hz, rng);
  for (std::size_t k = 0; k < n; ++k) {
    const double tt = static_cast<double>(k) / mo.rate_hz;
    const double elev = mo.cone_deg * deg * (0.55 + 0.45 * std::sin(2 * M_PI * tt / 2.3));
    const double azim = 2 * M_PI * tt / 1.7;
    const Mat3 q = rot(azim * Vec3(0, 0, 1)) * rot(elev * Vec3(1, 0, 0)) *
                   rot(-azim * Vec3(0, 0, 1)) * rot(0.3 * std::sin(tt) * Vec3(0, 0, 1));
    std::size_t col = 0;
    for (const auto& m : th) c.data.xyz[col++][k] = point(c.r[k] * m.second + c.t[k]);
    for (const auto& m : ua)
      c.data.xyz[col++][k] = point(c.r[k] * (c.centre_b + q * m.second) + c.t[k]);
  }
  add_noise(c.data, mo.noise_m, rng);
  return c;
}

JointCentreSpec functional(const Calibration& c, bool with_axis_markers) {
  JointCentreSpec s;
  s.kind = JointCentreSpec::Kind::functional;
  s.reference = c.reference;
  s.moving = c.moving;
  if (with_axis_markers) s.axis_markers = c.axis_markers;
  s.calibration_file = "cal.csv";
  return s;
}

/// The estimated centre in the lab, every frame, against the truth: the largest error [m].
double worst_lab_error(const Calibration& c, const std::vector<Point3>& lab) {
  double worst = 0;
  for (std::size_t k = 0; k < lab.size(); ++k)
    worst = std::max(worst, (vec(lab[k]) - c.lab_centre(k)).norm());
  return worst;
}

/// The lab-frame centre in frame 0 and, for a hinge, the lab-frame axis, through
/// centre_trajectory (the library's own pose of the reference cluster).
struct LabResult {
  std::vector<Point3> centre;
  Vec3 axis0;
};
LabResult in_lab(const armfit::MarkerData& d, const JointCentreSpec& spec,
                 const armfit::FunctionalCentreFit& fit) {
  LabResult r;
  const JointCentreSpec s = armfit::with_fit(spec, fit);
  r.centre = armfit::centre_trajectory(d, s);
  JointCentreSpec tip = s;
  tip.local = point(vec(fit.local) + vec(fit.axis));
  r.axis0 = vec(armfit::centre_trajectory(d, tip)[0]) - vec(r.centre[0]);
  return r;
}

/// The estimate against the truth in the local frame: the centre's error along and across
/// the true axis, and the axis direction's error [rad].
struct AxisError {
  double along, across, angle;
};
AxisError hinge_error(const Calibration& c, const armfit::FunctionalCentreFit& fit,
                      const Vec3& true_point_b) {
  const Vec3 a = c.axes().transpose() * c.axis_b;
  const Vec3 d = vec(fit.local) - c.local_of(true_point_b);
  AxisError e;
  e.along = std::fabs(d.dot(a));
  e.across = (d - d.dot(a) * a).norm();
  e.angle = std::acos(std::min(1.0, std::fabs(vec(fit.axis).dot(a))));
  return e;
}

/// The true centre under the default rule: the axis point nearest to the moving markers'
/// centroid; all forearm markers keep their axial coordinate, so it is their mean.
Vec3 default_rule_truth(const Calibration& c) {
  double s = 0;
  std::size_t n = 0;
  for (const auto& name : c.moving) {
    const std::size_t col = *c.data.find(name);
    for (std::size_t k = 0; k < c.data.frames(); ++k) {
      const Vec3 b = c.r[k].transpose() * (vec(c.data.xyz[col][k]) - c.t[k]);
      s += (b - c.centre_b).dot(c.axis_b);
      ++n;
    }
  }
  return c.centre_b + (s / static_cast<double>(n)) * c.axis_b;
}

Vec3 axis_rule_truth(const Calibration& c, const std::vector<Vec3>& markers_b) {
  Vec3 m = Vec3::Zero();
  for (const auto& p : markers_b) m += p;
  m /= static_cast<double>(markers_b.size());
  return c.centre_b + (m - c.centre_b).dot(c.axis_b) * c.axis_b;
}

/// Kabsch, implemented here independently of the library: R with R a_j + t ~ b_j.
void rigid_fit(const std::vector<Vec3>& a, const std::vector<Vec3>& b, Mat3& r, Vec3& t) {
  Vec3 ma = Vec3::Zero(), mb = Vec3::Zero();
  for (std::size_t j = 0; j < a.size(); ++j) ma += a[j], mb += b[j];
  ma /= static_cast<double>(a.size());
  mb /= static_cast<double>(b.size());
  Mat3 h = Mat3::Zero();
  for (std::size_t j = 0; j < a.size(); ++j) h += (a[j] - ma) * (b[j] - mb).transpose();
  Eigen::JacobiSVD<Mat3> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 dm = Mat3::Identity();
  dm(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
  r = svd.matrixV() * dm * svd.matrixU().transpose();
  t = mb - r * ma;
}

std::vector<Vec3> markers_at(const armfit::MarkerData& d, const std::vector<std::string>& names,
                             std::size_t k) {
  std::vector<Vec3> p;
  for (const auto& n : names) p.push_back(vec(d.xyz[*d.find(n)][k]));
  return p;
}

double norm_of(const Point3& p) { return vec(p).norm(); }

}  // namespace

TEST_CASE("joint centres: hinge (elbow) against the known axis and centre", "[joint_centres]") {
  const Calibration c = hinge_trial(Motion{});
  SECTION("axis-marker rule: the axis point nearest to the mean of ElbOut, ElbIn") {
    const JointCentreSpec spec = functional(c, true);
    const auto fit = armfit::estimate_functional_centre(c.data, spec);
    INFO(fit.method << "; planarity " << fit.planarity << ", rms " << fit.rms_m);
    CHECK(fit.hinge);
    CHECK(fit.frames_used == c.data.frames());
    CHECK(fit.range_of_motion_rad == Approx(120 * deg).margin(1.5 * deg));
    // The moving markers' residual includes the cluster's pose noise times the lever arm.
    CHECK(fit.rms_m < 2e-3);
    CHECK(fit.reference_rms_m < 0.4e-3);
    CHECK(fit.warnings.empty());
    CHECK(fit.method.find("ElbOut") != std::string::npos);
    const Vec3 out_b = c.centre_b + 0.04 * c.axis_b, in_b = c.centre_b - 0.035 * c.axis_b;
    const Vec3 truth = axis_rule_truth(c, {out_b, in_b});  // the perpendicular offsets drop out
    const LabResult lab = in_lab(c.data, spec, fit);
    const AxisError e = hinge_error(c, fit, truth);
    std::cout << "[joint_centres] hinge 0.3 mm, 120 deg, axis markers: along " << e.along * 1e3
              << " mm, across " << e.across * 1e3 << " mm, axis " << e.angle / deg << " deg, se "
              << fit.centre_se_m * 1e3 << " mm\n";
    CHECK(e.along < 2e-3);
    CHECK(e.across < 1e-3);
    CHECK(e.angle < 0.5 * deg);
    // Every frame of the trajectory: the pose noise of 4 markers adds little.
    double worst = 0;
    for (std::size_t k = 0; k < lab.centre.size(); ++k)
      worst = std::max(worst, (vec(lab.centre[k]) - (c.r[k] * truth + c.t[k])).norm());
    CHECK(worst < 3e-3);
  }
  SECTION("default rule: the axis point nearest to the moving markers' centroid") {
    const JointCentreSpec spec = functional(c, false);
    const auto fit = armfit::estimate_functional_centre(c.data, spec);
    CHECK(fit.hinge);
    CHECK(fit.method.find("centroid") != std::string::npos);
    const LabResult lab = in_lab(c.data, spec, fit);
    const AxisError e = hinge_error(c, fit, default_rule_truth(c));
    std::cout << "[joint_centres] hinge 0.3 mm, 120 deg, centroid rule: along " << e.along * 1e3
              << " mm, across " << e.across * 1e3 << " mm\n";
    CHECK(e.along < 2e-3);
    CHECK(e.across < 1e-3);
    // The algebraic circle fit lands close to the refined one at this noise.
    CHECK((vec(fit.algebraic_local) - vec(fit.local)).norm() < 1e-3);
  }
  SECTION("second method: the helical axis from the relative rotations") {
    // Independent of the library: each frame's upper-arm pose relative to frame 0 (Kabsch on
    // the cluster) carries the forearm markers into frame 0's upper arm; then the forearm's
    // rotation R and translation t from frame k to frame k + 100 (0.5 s later; pairs, not
    // all against frame 0, so that no one frame's noise enters every equation). On a pure
    // hinge (R - I) a = 0 for every pair: the axis is the smallest right singular vector of
    // the stacked (R - I); the axis points x solve (R - I) x = -t, least squares with the
    // gauge a.x = a.x_lib (the point along the axis is the rule's, not the data's).
    const JointCentreSpec spec = functional(c, true);
    const auto fit = armfit::estimate_functional_centre(c.data, spec);
    const LabResult lab = in_lab(c.data, spec, fit);
    const auto ref0 = markers_at(c.data, c.reference, 0);
    const std::size_t n = c.data.frames(), lag = 100;
    std::vector<std::vector<Vec3>> fore(n);
    for (std::size_t k = 0; k < n; ++k) {
      Mat3 ru;
      Vec3 tu;
      rigid_fit(markers_at(c.data, c.reference, k), ref0, ru, tu);  // frame k -> frame 0
      fore[k] = markers_at(c.data, c.moving, k);
      for (auto& p : fore[k]) p = ru * p + tu;
    }
    // Pairs turned by less than 30 deg are left out: their (R - I) is small against the
    // noise of R, which biases the least squares (errors in the variables).
    std::vector<Mat3> rs;
    std::vector<Vec3> ts;
    for (std::size_t k = 0; k + lag < n; ++k) {
      Mat3 rf;
      Vec3 tf;
      rigid_fit(fore[k], fore[k + lag], rf, tf);
      if (Eigen::AngleAxisd(rf).angle() < 30 * deg) continue;
      rs.push_back(rf);
      ts.push_back(tf);
    }
    REQUIRE(rs.size() > 200);
    Eigen::MatrixXd stack(static_cast<Eigen::Index>(3 * rs.size()), 3);
    Eigen::VectorXd rhs(static_cast<Eigen::Index>(3 * rs.size()));
    for (std::size_t k = 0; k < rs.size(); ++k) {
      const auto row = static_cast<Eigen::Index>(3 * k);
      stack.block<3, 3>(row, 0) = rs[k] - Mat3::Identity();
      rhs.segment<3>(row) = -ts[k];
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(stack, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Vec3 a = svd.matrixV().col(2);
    const Vec3 x_lib = vec(lab.centre[0]);
    // x = g a + B y with B spanning the plane normal to a, g fixed by the gauge.
    const double g = a.dot(x_lib);
    Eigen::Matrix<double, 3, 2> basis;
    basis.col(0) = a.unitOrthogonal();
    basis.col(1) = a.cross(basis.col(0));
    const Eigen::MatrixXd sb = stack * basis;
    const Eigen::VectorXd rb = rhs - stack * (g * a);
    const Eigen::Vector2d y = sb.colPivHouseholderQr().solve(rb);
    const Vec3 x_helical = g * a + basis * y;
    const double angle = std::acos(std::min(1.0, std::fabs(a.dot(lab.axis0.normalized()))));
    const double apart = (x_helical - x_lib).norm();
    std::cout << "[joint_centres] hinge: helical axis vs circle axis " << angle / deg
              << " deg, centres " << apart * 1e3 << " mm apart\n";
    CHECK(angle < 0.5 * deg);
    CHECK(apart < 1e-3);
    CHECK(std::acos(std::min(1.0, std::fabs(a.dot(c.r[0] * c.axis_b)))) < 0.5 * deg);
  }
}

TEST_CASE("joint centres: ball joint (shoulder) against the known centre", "[joint_centres]") {
  const Calibration c = ball_trial(Motion{});
  const JointCentreSpec spec = functional(c, false);
  const auto fit = armfit::estimate_functional_centre(c.data, spec);
  INFO(fit.method << "; planarity " << fit.planarity);
  CHECK_FALSE(fit.hinge);
  CHECK(norm_of(fit.axis) == 0.0);
  CHECK(fit.range_of_motion_rad > 40 * deg);
  CHECK(fit.range_of_motion_rad < 60.5 * deg);  // the cone's apex angle, 2 x 30 deg at most
  CHECK(fit.rms_m < 1e-3);
  const auto lab = armfit::centre_trajectory(c.data, armfit::with_fit(spec, fit));
  const double err0 = (vec(fit.local) - c.local_of(c.centre_b)).norm();
  std::cout << "[joint_centres] ball 0.3 mm, cone 30 deg: error " << err0 * 1e3
            << " mm, worst frame in the lab " << worst_lab_error(c, lab) * 1e3 << " mm, se "
            << fit.centre_se_m * 1e3 << " mm, algebraic vs geometric "
            << (vec(fit.algebraic_local) - vec(fit.local)).norm() * 1e3 << " mm\n";
  CHECK(err0 < 2e-3);
  CHECK(worst_lab_error(c, lab) < 3e-3);
  // Second method: the linear (algebraic) sphere fit and the geometric one agree.
  CHECK((vec(fit.algebraic_local) - vec(fit.local)).norm() < 1e-3);
  // The reported standard error is of the order of the actual error.
  CHECK(fit.centre_se_m > 0);
  CHECK(fit.centre_se_m < 2e-3);
}

TEST_CASE("joint centres: the error vanishes with the noise", "[joint_centres]") {
  double prev_hinge = 1, prev_ball = 1;
  for (const double sigma : {1e-3, 0.3e-3, 0.1e-3, 0.0}) {
    Motion mo;
    mo.noise_m = sigma;
    const Calibration h = hinge_trial(mo);
    const JointCentreSpec hs = functional(h, true);
    const auto hf = armfit::estimate_functional_centre(h.data, hs);
    REQUIRE(hf.hinge);
    const Vec3 truth = axis_rule_truth(h, {h.centre_b + 0.04 * h.axis_b, h.centre_b - 0.035 * h.axis_b});
    const double eh = (vec(hf.local) - h.local_of(truth)).norm();
    const Calibration b = ball_trial(mo);
    const JointCentreSpec bs = functional(b, false);
    const auto bf = armfit::estimate_functional_centre(b.data, bs);
    REQUIRE_FALSE(bf.hinge);
    const double eb = (vec(bf.local) - b.local_of(b.centre_b)).norm();
    std::cout << "[joint_centres] noise " << sigma * 1e3 << " mm: hinge error " << eh * 1e3
              << " mm, ball error " << eb * 1e3 << " mm\n";
    if (sigma == 0) {
      CHECK(eh < 1e-6);
      CHECK(eb < 1e-6);
      CHECK((vec(bf.algebraic_local) - vec(bf.local)).norm() < 1e-6);
    } else {
      CHECK(eh < std::max(2.0, sigma / 0.3e-3) * 1e-3);  // 2 mm at 0.3 mm noise
      CHECK(eb < std::max(2.0, sigma / 0.3e-3) * 1e-3);
      CHECK(eh < prev_hinge + 0.1e-3);
      CHECK(eb < prev_ball + 0.1e-3);
    }
    prev_hinge = eh;
    prev_ball = eb;
  }
}

TEST_CASE("joint centres: accuracy against the range of motion (hinge)", "[joint_centres]") {
  for (const double range : {25.0, 40.0, 60.0, 120.0}) {
    Motion mo;
    mo.flex_lo = 20 * deg;
    mo.flex_hi = (20 + range) * deg;
    const Calibration h = hinge_trial(mo);
    const JointCentreSpec hs = functional(h, true);
    const auto hf = armfit::estimate_functional_centre(h.data, hs);
    REQUIRE(hf.hinge);
    const Vec3 truth = axis_rule_truth(h, {h.centre_b + 0.04 * h.axis_b, h.centre_b - 0.035 * h.axis_b});
    const AxisError e = hinge_error(h, hf, truth);
    std::cout << "[joint_centres] hinge 0.3 mm, range " << range << " deg: along "
              << e.along * 1e3 << " mm, across " << e.across * 1e3 << " mm, axis "
              << e.angle / deg << " deg, se " << hf.centre_se_m * 1e3 << " mm\n";
    CHECK(hf.range_of_motion_rad == Approx(range * deg).margin(1.5 * deg));
    CHECK(e.across < 1e-3);
    CHECK(e.along < 2e-3);
  }
}

TEST_CASE("joint centres: invariant under a rigid transform of all data", "[joint_centres]") {
  for (const bool hinge : {true, false}) {
    const Calibration c = hinge ? hinge_trial(Motion{}) : ball_trial(Motion{});
    const JointCentreSpec spec = functional(c, hinge);
    const auto fit = armfit::estimate_functional_centre(c.data, spec);
    const Mat3 q = rot(Vec3(0.7, -1.9, 0.4));
    const Vec3 t(3.0, -1.5, 0.8);
    armfit::MarkerData moved = c.data;
    for (auto& m : moved.xyz)
      for (auto& p : m) p = point(q * vec(p) + t);
    const auto fit2 = armfit::estimate_functional_centre(moved, spec);
    CHECK(fit2.hinge == fit.hinge);
    CHECK((vec(fit2.local) - vec(fit.local)).norm() < 1e-9);
    CHECK((vec(fit2.axis) - vec(fit.axis)).norm() < 1e-9);
    CHECK(fit2.rms_m == Approx(fit.rms_m).epsilon(1e-6));
    const auto lab = armfit::centre_trajectory(c.data, armfit::with_fit(spec, fit));
    const auto lab2 = armfit::centre_trajectory(moved, armfit::with_fit(spec, fit2));
    double worst = 0;
    for (std::size_t k = 0; k < lab.size(); ++k)
      worst = std::max(worst, (vec(lab2[k]) - (q * vec(lab[k]) + t)).norm());
    CHECK(worst < 1e-9);
    // Without the stored shape, the trial's own mean shape gives the same frame.
    JointCentreSpec own = armfit::with_fit(spec, fit);
    own.reference_shape.clear();
    const auto lab3 = armfit::centre_trajectory(c.data, own);
    CHECK((vec(lab3[100]) - vec(lab[100])).norm() < 1e-5);
  }
}

TEST_CASE("joint centres: functional errors name the reason", "[joint_centres]") {
  Motion mo;
  mo.duration_s = 3;
  Calibration c = hinge_trial(mo);
  JointCentreSpec spec = functional(c, false);
  using Catch::Matchers::Contains;
  SECTION("fewer than 3 reference markers") {
    spec.reference = {"UA1", "UA2"};
    CHECK_THROWS_WITH(armfit::estimate_functional_centre(c.data, spec, "joint_centres.elbow"),
                      Contains("cal.csv: joint_centres.elbow: a functional centre needs at least "
                               "3 reference markers") && Contains("got 2 (UA1, UA2)"));
  }
  SECTION("no moving marker") {
    spec.moving.clear();
    CHECK_THROWS_WITH(armfit::estimate_functional_centre(c.data, spec),
                      Contains("at least 1 moving marker"));
  }
  SECTION("a marker named twice") {
    spec.moving.push_back("UA1");
    CHECK_THROWS_WITH(armfit::estimate_functional_centre(c.data, spec),
                      Contains("marker UA1 named twice (both reference and moving)"));
  }
  SECTION("a marker not in the file lists the file's markers") {
    spec.reference[1] = "RUPA";
    CHECK_THROWS_WITH(armfit::estimate_functional_centre(c.data, spec),
                      Contains("marker RUPA is not in the file (markers in the file: UA1, UA2, "
                               "UA3, UA4, FA1,"));
  }
  SECTION("collinear reference markers") {
    const std::size_t a = *c.data.find("UA1"), b = *c.data.find("UA2");
    for (const char* name : {"UA3", "UA4"}) {
      const std::size_t m = *c.data.find(name);
      const double f = name[2] == '3' ? 0.5 : 1.7;
      for (std::size_t k = 0; k < c.data.frames(); ++k)
        c.data.xyz[m][k] = point(vec(c.data.xyz[a][k]) + f * (vec(c.data.xyz[b][k]) - vec(c.data.xyz[a][k])));
    }
    CHECK_THROWS_WITH(armfit::estimate_functional_centre(c.data, spec),
                      Contains("reference markers (UA1, UA2, UA3, UA4) are collinear"));
  }
  SECTION("the first three collinear, the fourth not") {
    const std::size_t a = *c.data.find("UA1"), b = *c.data.find("UA2"), m = *c.data.find("UA3");
    for (std::size_t k = 0; k < c.data.frames(); ++k)
      c.data.xyz[m][k] = point(0.5 * (vec(c.data.xyz[a][k]) + vec(c.data.xyz[b][k])));
    CHECK_THROWS_WITH(armfit::estimate_functional_centre(c.data, spec),
                      Contains("first three reference markers (UA1, UA2, UA3) are collinear"));
    std::swap(spec.reference[2], spec.reference[3]);  // a non-collinear triple first: fine
    CHECK_NOTHROW(armfit::estimate_functional_centre(c.data, spec));
  }
  SECTION("range of motion too small") {
    mo.flex_lo = 60 * deg;
    mo.flex_hi = 75 * deg;
    const Calibration small = hinge_trial(mo);
    CHECK_THROWS_WITH(armfit::estimate_functional_centre(small.data, spec),
                      Contains("range of motion 1") &&
                          Contains("deg too small for a determined centre, at least 20.0 deg "
                                   "needed"));
  }
  SECTION("a forearm that does not move") {
    mo.flex_lo = mo.flex_hi = 90 * deg;
    const Calibration still = hinge_trial(mo);  // noise alone: about 2 deg
    CHECK_THROWS_WITH(armfit::estimate_functional_centre(still.data, spec),
                      Contains("too small for a determined centre"));
    mo.noise_m = 0;
    const Calibration rigid = hinge_trial(mo);
    CHECK_THROWS_WITH(armfit::estimate_functional_centre(rigid.data, spec),
                      Contains("the moving markers hardly move relative to the reference markers"));
  }
  SECTION("too few gap-free frames") {
    const std::size_t fa = *c.data.find("FA2"), ua = *c.data.find("UA3");
    for (std::size_t k = 0; k < c.data.frames(); ++k) {
      if (k % 20 != 0) c.data.xyz[k % 2 ? fa : ua][k] = {NAN, NAN, NAN};
      if (k % 20 == 0 && k > 500) c.data.xyz[fa][k] = {NAN, NAN, NAN};
    }
    CHECK_THROWS_WITH(armfit::estimate_functional_centre(c.data, spec),
                      Contains("only 26 of 600 frames have every reference and moving marker "
                               "present, at least 50 needed"));
  }
  SECTION("not a functional spec; a trajectory before the estimate") {
    JointCentreSpec mean;
    mean.markers = {"UA1"};
    CHECK_THROWS_WITH(armfit::estimate_functional_centre(c.data, mean), Contains("not a functional"));
    CHECK_THROWS_WITH(armfit::centre_trajectory(c.data, spec, "joint_centres.elbow"),
                      Contains("calibration.csv: joint_centres.elbow: functional centre not "
                               "estimated") && Contains("cal.csv"));
  }
  SECTION("gaps in the calibration leave fewer frames but the same centre") {
    const auto full = armfit::estimate_functional_centre(c.data, spec);
    for (std::size_t k = 100; k < 160; ++k) c.data.xyz[*c.data.find("WriB")][k] = {NAN, NAN, NAN};
    const auto gappy = armfit::estimate_functional_centre(c.data, spec);
    CHECK(gappy.frames_used == full.frames_used - 60);
    CHECK((vec(gappy.local) - vec(full.local)).norm() < 1e-3);
  }
}

TEST_CASE("joint centres: mean of markers, one marker, gaps", "[joint_centres]") {
  armfit::MarkerData d = empty_data(4, 100);
  d.file = "trial.csv";
  d.names = {"RSHO", "RUPA", "RELB"};
  d.xyz = {{{1, 2, 3}, {1, 2, 3}, {NAN, NAN, NAN}, {0, 0, 0}},
           {{3, 4, 5}, {2, 2, 2}, {1, 1, 1}, {0, 0, 1}},
           {{0.5, 0, 0}, {0, 0, 0}, {0, 0, 0}, {NAN, NAN, NAN}}};
  JointCentreSpec mean;
  mean.markers = {"RSHO", "RUPA"};
  const auto m = armfit::centre_trajectory(d, mean);
  CHECK(m[0] == Point3{2, 3, 4});
  CHECK(m[1] == Point3{1.5, 2, 2.5});
  CHECK(std::isnan(m[2][0]));
  CHECK(std::isnan(m[2][1]));
  CHECK(std::isnan(m[2][2]));
  CHECK(m[3] == Point3{0, 0, 0.5});
  JointCentreSpec one;
  one.kind = JointCentreSpec::Kind::marker;
  one.markers = {"RELB"};
  const auto e = armfit::centre_trajectory(d, one);
  CHECK(e[0] == Point3{0.5, 0, 0});
  CHECK(std::isnan(e[3][1]));
  using Catch::Matchers::Contains;
  one.markers = {"RELB", "RSHO"};
  CHECK_THROWS_WITH(armfit::centre_trajectory(d, one, "joint_centres.elbow"),
                    Contains("trial.csv: joint_centres.elbow: a marker centre names exactly 1 "
                             "marker, got 2 (RELB, RSHO)"));
  mean.markers.clear();
  CHECK_THROWS_WITH(armfit::centre_trajectory(d, mean), Contains("at least 1 marker"));
  mean.markers = {"RSHO", "LSHO"};
  CHECK_THROWS_WITH(armfit::centre_trajectory(d, mean),
                    Contains("marker LSHO is not in the file (markers in the file: RSHO, RUPA, "
                             "RELB)"));
  // A Plug-in Gait style spec: the angle at RELB between RSHO and the wrist mean.
  d.names.push_back("RWRA");
  d.xyz.push_back({{0.5, -1, 0}, {0, -1, 0}, {0, -1, 0}, {0, -1, 0}});
  armfit::ElbowAngleSpec pig;
  pig.shoulder.kind = pig.elbow.kind = JointCentreSpec::Kind::marker;
  pig.shoulder.markers = {"RSHO"};
  pig.elbow.markers = {"RELB"};
  pig.wrist.markers = {"RWRA"};
  const auto th = armfit::elbow_angle_series(d, pig);
  // Frame 1: A = RSHO - RELB = (1, 2, 3), B = RWRA - RELB = (0, -1, 0): A x B = (3, 0, -1).
  CHECK(th[1] == Approx(std::atan2(std::sqrt(10.0), -2.0)).epsilon(1e-12));
  CHECK(std::isnan(th[2]));
  CHECK(std::isnan(th[3]));
}

TEST_CASE("joint centres: the journal spec reproduces elbow_angle_trace bit for bit",
          "[joint_centres]") {
  armfit::Simulator sim;
  armfit_test::Rng rng(11);
  const armfit::PassiveParams<double> params{0.3, 150, 1, 150, 1, 10, 0.5};
  const auto m = armfit_test::model(1, params, 1, 1.0);
  armfit_test::TrialSpec spec;
  spec.experiment = *armfit::experiment_from_number(1);
  spec.theta0 = armfit::nominal_theta0(m.experiment, m.limits.theta_lim1);
  spec.release_s = 0.5;
  spec.duration_s = 2.0;
  spec.noise_m = 0.5e-3;
  spec.gaps = {{"ElbIn", 50, 53}, {"ShoRea", 300, 300}, {"WriB", 10, 10}};
  auto trial = armfit_test::make_trial(m, spec, rng, sim);
  const armfit::AngleTrace tr = armfit::elbow_angle_trace(trial.data, {});
  const std::vector<double> th = armfit::elbow_angle_series(trial.data, armfit::journal_angle_spec());
  REQUIRE(th.size() == tr.theta.size());
  std::size_t gaps = 0, differ = 0;
  for (std::size_t k = 0; k < th.size(); ++k) {
    if (std::isnan(tr.theta[k]) || std::isnan(th[k])) {
      gaps += std::isnan(tr.theta[k]) && std::isnan(th[k]);
      differ += std::isnan(tr.theta[k]) != std::isnan(th[k]);
    } else {
      differ += std::memcmp(&th[k], &tr.theta[k], sizeof(double)) != 0;
    }
  }
  CHECK(gaps == 6);
  CHECK(differ == 0);
  // Renamed markers: the map carries into the spec as into the trace.
  const std::size_t col = *trial.data.find("ElbIn");
  trial.data.names[col] = "RMEP";
  armfit::MarkerNameMap map;
  map.file_name_of["ElbIn"] = "RMEP";
  const auto th2 = armfit::elbow_angle_series(trial.data, armfit::journal_angle_spec(map));
  const auto tr2 = armfit::elbow_angle_trace(trial.data, map);
  CHECK(std::memcmp(&th2[200], &tr2.theta[200], sizeof(double)) == 0);
}
