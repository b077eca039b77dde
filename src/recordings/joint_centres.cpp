#include "recordings/joint_centres.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "io/input_error.hpp"
#include "recordings/elbow_angle.hpp"

namespace armfit {

namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
const Point3 gap{nan, nan, nan};

// Reference markers closer than this to a line leave the rotation about it undetermined.
constexpr double min_off_line_m = 0.005;
// A marker that hardly moves (path SD below this) gives no centre at all.
constexpr double min_path_sd_m = 0.001;
// Warnings: a cluster this far from rigid, moving markers this far off their sphere/circle.
constexpr double warn_reference_rms_m = 0.002;
constexpr double warn_fit_rms_m = 0.005;

Vec3 vec(const Point3& p) { return {p[0], p[1], p[2]}; }
Point3 point(const Vec3& v) { return {v[0], v[1], v[2]}; }
bool present(const Point3& p) {
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}
std::string fixed1(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f", x);
  return buf;
}
std::string mm(double m) { return fixed1(m * 1e3) + " mm"; }
std::string deg(double rad) { return fixed1(rad * 180 / M_PI) + " deg"; }

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i];
  return s.empty() ? "none" : s;
}

std::size_t column(const MarkerData& d, const std::string& name, const std::string& file,
                   const std::string& field) {
  if (const auto i = d.find(name)) return *i;
  throw InputError(file, 0, field,
                   "marker " + name + " is not in the file (markers in the file: " +
                       joined(d.names) + ")");
}

std::vector<std::size_t> columns(const MarkerData& d, const std::vector<std::string>& names,
                                 const std::string& file, const std::string& field) {
  std::vector<std::size_t> cols;
  cols.reserve(names.size());
  for (const auto& n : names) cols.push_back(column(d, n, file, field));
  return cols;
}

bool all_present(const MarkerData& d, const std::vector<std::size_t>& cols, std::size_t k) {
  for (const std::size_t c : cols)
    if (!present(d.xyz[c][k])) return false;
  return true;
}

void check_no_duplicates(const std::vector<std::string>& a, const std::vector<std::string>& b,
                         const std::string& what, const std::string& file,
                         const std::string& field) {
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      if ((&a != &b || i < j) && a[i] == b[j])
        throw InputError(file, 0, field, "marker " + a[i] + " named twice (" + what + ")");
}

/// Rotation R minimising sum |R a_j - b_j|^2 (a, b centred): Kabsch / orthogonal Procrustes.
Mat3 kabsch(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  Mat3 h = Mat3::Zero();
  for (std::size_t j = 0; j < a.size(); ++j) h += a[j] * b[j].transpose();
  Eigen::JacobiSVD<Mat3> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Mat3 u = svd.matrixU(), v = svd.matrixV();
  // A reflection would fit a mirrored cluster: force det R = +1.
  const double d = (v * u.transpose()).determinant() < 0 ? -1.0 : 1.0;
  return v * Eigen::Vector3d(1.0, 1.0, d).asDiagonal() * u.transpose();
}

std::vector<Vec3> centred(const std::vector<Vec3>& p, Vec3* mean_out = nullptr) {
  Vec3 m = Vec3::Zero();
  for (const auto& x : p) m += x;
  m /= static_cast<double>(p.size());
  std::vector<Vec3> c;
  c.reserve(p.size());
  for (const auto& x : p) c.push_back(x - m);
  if (mean_out) *mean_out = m;
  return c;
}

/// The pose of the reference cluster in one frame: lab = rotation * local + origin.
struct Pose {
  Mat3 rotation;
  Vec3 origin;
};

Pose fit_pose(const std::vector<Vec3>& shape, const std::vector<Vec3>& lab) {
  Pose p;
  const std::vector<Vec3> c = centred(lab, &p.origin);
  p.rotation = kabsch(shape, c);
  return p;
}

/// The mean shape of the reference markers over the given frames (each frame's markers,
/// in lab coordinates), in the local frame of JointCentreSpec::reference_shape. Generalised
/// Procrustes: align every frame to the current mean, average, repeat (the mean settles in
/// 2-3 rounds for a rigid cluster). Throws InputError when the markers are collinear.
std::vector<Vec3> mean_shape(const std::vector<std::vector<Vec3>>& frames,
                             const std::vector<std::string>& names, const std::string& file,
                             const std::string& field) {
  std::vector<std::vector<Vec3>> c;
  c.reserve(frames.size());
  for (const auto& f : frames) c.push_back(centred(f));
  const std::size_t m = names.size();
  std::vector<Vec3> shape = c.front();
  for (int round = 0; round < 5; ++round) {
    std::vector<Vec3> sum(m, Vec3::Zero());
    for (const auto& f : c) {
      const Mat3 r = kabsch(shape, f);
      for (std::size_t j = 0; j < m; ++j) sum[j] += r.transpose() * f[j];
    }
    for (auto& s : sum) s /= static_cast<double>(c.size());
    shape = centred(sum);
  }
  // Collinear markers leave the rotation about their line undetermined.
  Eigen::MatrixXd q(static_cast<Eigen::Index>(m), 3);
  for (std::size_t j = 0; j < m; ++j) q.row(static_cast<Eigen::Index>(j)) = shape[j].transpose();
  const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::MatrixXd>(q).singularValues();
  const double off_line = std::sqrt((sv[1] * sv[1] + sv[2] * sv[2]) / static_cast<double>(m));
  if (off_line < min_off_line_m)
    throw InputError(file, 0, field,
                     "the reference markers (" + joined(names) + ") are collinear: RMS " +
                         mm(off_line) + " off their common line, at least " +
                         mm(min_off_line_m) + " needed to fix the segment's rotation");
  // The local axes from the first three markers of the mean shape.
  const Vec3 e01 = shape[1] - shape[0], e02 = shape[2] - shape[0];
  const Vec3 n = e01.cross(e02);
  if (e01.norm() < min_off_line_m || n.norm() / e01.norm() < min_off_line_m)
    throw InputError(file, 0, field,
                     "the first three reference markers (" + names[0] + ", " + names[1] + ", " +
                         names[2] + ") are collinear (" + names[2] + " is " +
                         mm(e01.norm() < min_off_line_m ? 0.0 : n.norm() / e01.norm()) +
                         " off the line through the other two, at least " + mm(min_off_line_m) +
                         " needed): they fix the local frame's axes; list a non-collinear "
                         "triple first");
  const Vec3 x = e01.normalized(), z = n.normalized(), y = z.cross(x);
  Mat3 axes;
  axes << x, y, z;  // columns
  for (auto& s : shape) s = axes.transpose() * s;
  return shape;
}

/// Sphere (D = 3) or circle (D = 2) fit with one centre shared by several paths, each with
/// its own radius: the algebraic (linear) fit, then Gauss-Newton on the geometric residual
/// |p - c| - r_i.
template <int D>
struct SharedCentre {
  using V = Eigen::Matrix<double, D, 1>;
  V algebraic = V::Zero();
  V centre = V::Zero();
  std::vector<double> radius;
  double rms = 0;
  double se = 0;  // standard error of the centre, worst direction
};

template <int D>
SharedCentre<D> fit_shared_centre(const std::vector<std::vector<Eigen::Matrix<double, D, 1>>>& paths) {
  using V = Eigen::Matrix<double, D, 1>;
  using M = Eigen::Matrix<double, D, D>;
  SharedCentre<D> out;
  // Algebraic: |p|^2 = 2 p.c + (r_i^2 - |c|^2); subtracting each path's mean removes the
  // per-path constant: 2 (p - pbar_i).c = |p|^2 - mean_i |p|^2. Coordinates about the mean
  // of all points, for rounding (the bias of this fit, which shrinks c towards the
  // coordinate origin by ~ noise^2 / path variance, is then negligible as well).
  V origin = V::Zero();
  std::size_t count = 0;
  for (const auto& path : paths)
    for (const auto& p : path) {
      origin += p;
      ++count;
    }
  origin /= static_cast<double>(count);
  M a = M::Zero();
  V b = V::Zero();
  for (const auto& path : paths) {
    V mean = V::Zero();
    double mean_sq = 0;
    for (const auto& p : path) {
      mean += p - origin;
      mean_sq += (p - origin).squaredNorm();
    }
    mean /= static_cast<double>(path.size());
    mean_sq /= static_cast<double>(path.size());
    for (const auto& p : path) {
      const V q = p - origin, dq = q - mean;
      a += dq * dq.transpose();
      b += 0.5 * (q.squaredNorm() - mean_sq) * dq;
    }
  }
  out.algebraic = origin + a.ldlt().solve(b);

  // Gauss-Newton, unknowns (c, r_1..r_m), with step halving should a step not lower the cost.
  const std::size_t m = paths.size();
  const auto n = static_cast<Eigen::Index>(D + m);
  V c = out.algebraic;
  std::vector<double> r(m);
  auto cost = [&](const V& cc, const std::vector<double>& rr) {
    double s = 0;
    for (std::size_t i = 0; i < m; ++i)
      for (const auto& p : paths[i]) {
        const double e = (p - cc).norm() - rr[i];
        s += e * e;
      }
    return s;
  };
  for (std::size_t i = 0; i < m; ++i) {
    double s = 0;
    for (const auto& p : paths[i]) s += (p - c).norm();
    r[i] = s / static_cast<double>(paths[i].size());
  }
  double f = cost(c, r);
  Eigen::MatrixXd normal(n, n);
  for (int iter = 0; iter < 100; ++iter) {
    normal.setZero();
    Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
    for (std::size_t i = 0; i < m; ++i) {
      const auto ri = static_cast<Eigen::Index>(D + i);
      for (const auto& p : paths[i]) {
        const V d = p - c;
        const double len = d.norm();
        if (len == 0) continue;
        const V jc = -d / len;  // d e / d c; d e / d r_i = -1
        const double e = len - r[i];
        normal.template topLeftCorner<D, D>() += jc * jc.transpose();
        normal.block(0, ri, D, 1) -= jc;
        normal(ri, ri) += 1;
        g.template head<D>() += jc * e;
        g[ri] -= e;
      }
    }
    normal.block(D, 0, n - D, D) = normal.block(0, D, D, n - D).transpose();
    const Eigen::VectorXd step = -normal.ldlt().solve(g);
    if (!step.allFinite()) break;
    double scale = 1;
    V c_new = c;
    std::vector<double> r_new = r;
    double f_new = f;
    for (int halving = 0; halving < 30; ++halving, scale /= 2) {
      c_new = c + scale * step.template head<D>();
      for (std::size_t i = 0; i < m; ++i) r_new[i] = r[i] + scale * step[static_cast<Eigen::Index>(D + i)];
      f_new = cost(c_new, r_new);
      if (f_new <= f) break;
    }
    if (!(f_new <= f)) break;
    const double moved = scale * step.norm();
    c = c_new;
    r = r_new;
    f = f_new;
    if (moved < 1e-14) break;
  }
  out.centre = c;
  out.radius = r;
  out.rms = std::sqrt(f / static_cast<double>(count));
  // Covariance of the estimate: sigma^2 (J'J)^-1, sigma^2 from the residual.
  if (count > static_cast<std::size_t>(n)) {
    const double s2 = f / static_cast<double>(count - static_cast<std::size_t>(n));
    const Eigen::MatrixXd cov = s2 * normal.ldlt().solve(Eigen::MatrixXd::Identity(n, n));
    const M cc = cov.template topLeftCorner<D, D>();
    const double worst = Eigen::SelfAdjointEigenSolver<M>(cc).eigenvalues().maxCoeff();
    out.se = std::sqrt(std::max(worst, 0.0));
  }
  return out;
}

/// Largest angle between two positions of one path seen from `centre` (a subsample of at
/// most 400 positions per path bounds the cost).
double largest_angle(const std::vector<std::vector<Vec3>>& paths, const Vec3& centre) {
  double best = 0;
  for (const auto& path : paths) {
    const std::size_t stride = std::max<std::size_t>(1, path.size() / 400);
    std::vector<Vec3> u;
    for (std::size_t k = 0; k < path.size(); k += stride) {
      const Vec3 d = path[k] - centre;
      if (d.norm() > 0) u.push_back(d.normalized());
    }
    for (std::size_t i = 0; i < u.size(); ++i)
      for (std::size_t j = i + 1; j < u.size(); ++j)
        best = std::max(best, std::atan2(u[i].cross(u[j]).norm(), u[i].dot(u[j])));
  }
  return best;
}

}  // namespace

ElbowAngleSpec journal_angle_spec(const MarkerNameMap& names) {
  const auto& n = angle_marker_names();  // ShoTop ShoFro ShoRea ElbOut ElbIn WriA WriB
  auto mean_of = [&](std::initializer_list<std::size_t> idx) {
    JointCentreSpec s;
    s.kind = JointCentreSpec::Kind::mean_of_markers;
    for (const std::size_t i : idx) s.markers.push_back(names.in_file(n[i]));
    return s;
  };
  return {mean_of({0, 1, 2}), mean_of({3, 4}), mean_of({5, 6})};
}

FunctionalCentreFit estimate_functional_centre(const MarkerData& cal, const JointCentreSpec& spec,
                                               const std::string& field) {
  const std::string& file = spec.calibration_file.empty() ? cal.file : spec.calibration_file;
  if (spec.kind != JointCentreSpec::Kind::functional)
    throw InputError(file, 0, field, "not a functional centre: nothing to estimate");
  if (spec.reference.size() < 3)
    throw InputError(file, 0, field,
                     "a functional centre needs at least 3 reference markers on the proximal "
                     "segment, got " + std::to_string(spec.reference.size()) + " (" +
                         joined(spec.reference) + ")");
  if (spec.moving.empty())
    throw InputError(file, 0, field,
                     "a functional centre needs at least 1 moving marker on the distal segment, "
                     "got none");
  check_no_duplicates(spec.reference, spec.reference, "reference", file, field);
  check_no_duplicates(spec.moving, spec.moving, "moving", file, field);
  check_no_duplicates(spec.reference, spec.moving, "both reference and moving", file, field);
  const auto ref = columns(cal, spec.reference, file, field);
  const auto mov = columns(cal, spec.moving, file, field);
  const auto axm = columns(cal, spec.axis_markers, file, field);

  std::vector<std::size_t> used;
  for (std::size_t k = 0; k < cal.frames(); ++k)
    if (all_present(cal, ref, k) && all_present(cal, mov, k)) used.push_back(k);
  if (used.size() < min_functional_frames)
    throw InputError(file, 0, field,
                     "only " + std::to_string(used.size()) + " of " +
                         std::to_string(cal.frames()) +
                         " frames have every reference and moving marker present, at least " +
                         std::to_string(min_functional_frames) + " needed");

  auto ref_at = [&](std::size_t k) {
    std::vector<Vec3> f;
    for (const std::size_t c : ref) f.push_back(vec(cal.xyz[c][k]));
    return f;
  };
  std::vector<std::vector<Vec3>> ref_frames;
  ref_frames.reserve(used.size());
  for (const std::size_t k : used) ref_frames.push_back(ref_at(k));
  const std::vector<Vec3> shape = mean_shape(ref_frames, spec.reference, file, field);

  FunctionalCentreFit fit;
  fit.frames_used = used.size();
  for (const auto& s : shape) fit.reference_shape.push_back(point(s));

  // The moving markers in the local frame, one path per marker.
  std::vector<std::vector<Vec3>> paths(mov.size());
  double ref_sq = 0;
  for (std::size_t u = 0; u < used.size(); ++u) {
    const Pose pose = fit_pose(shape, ref_frames[u]);
    for (std::size_t j = 0; j < shape.size(); ++j)
      ref_sq += (pose.rotation * shape[j] + pose.origin - ref_frames[u][j]).squaredNorm();
    for (std::size_t i = 0; i < mov.size(); ++i)
      paths[i].push_back(pose.rotation.transpose() * (vec(cal.xyz[mov[i]][used[u]]) - pose.origin));
  }
  fit.reference_rms_m = std::sqrt(ref_sq / static_cast<double>(used.size() * shape.size()));

  // Spread of the paths: the summed covariance about each path's own mean.
  Mat3 spread = Mat3::Zero();
  Vec3 centroid = Vec3::Zero();
  std::size_t points = 0;
  for (const auto& path : paths) {
    Vec3 mean = Vec3::Zero();
    for (const auto& p : path) mean += p;
    centroid += mean;
    points += path.size();
    mean /= static_cast<double>(path.size());
    for (const auto& p : path) spread += (p - mean) * (p - mean).transpose();
  }
  centroid /= static_cast<double>(points);
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(spread);  // ascending eigenvalues
  const Vec3 lambda = eig.eigenvalues().cwiseMax(0.0);
  const double largest_sd = std::sqrt(lambda[2] / static_cast<double>(points));
  if (largest_sd < min_path_sd_m)
    throw InputError(file, 0, field,
                     "the moving markers hardly move relative to the reference markers (path "
                     "SD " + mm(largest_sd) + "): range of motion too small for a centre, at least " +
                         deg(min_range_of_motion_rad) + " needed");
  fit.planarity = std::sqrt(lambda[0] / lambda[2]);
  fit.hinge = fit.planarity < hinge_planarity_limit;

  if (!fit.hinge) {
    const SharedCentre<3> s = fit_shared_centre<3>(paths);
    fit.local = point(s.centre);
    fit.algebraic_local = point(s.algebraic);
    fit.rms_m = s.rms;
    fit.centre_se_m = s.se;
    fit.range_of_motion_rad = largest_angle(paths, s.centre);
    fit.method = "ball joint: sphere fit with a shared centre to " + std::to_string(paths.size()) +
                 " moving marker(s) (algebraic, then Gauss-Newton on the geometric residual)";
    if (fit.planarity < 3 * hinge_planarity_limit)
      fit.warnings.push_back("the moving markers' paths are nearly planar (planarity " +
                             std::to_string(fit.planarity) +
                             "): the centre is poorly determined along their normal");
  } else {
    // Hinge: every path lies in a plane normal to the axis; the shared normal is the
    // direction of least spread. Sign: its largest component positive (deterministic).
    Vec3 axis = eig.eigenvectors().col(0).normalized();
    Eigen::Index big = 0;
    axis.cwiseAbs().maxCoeff(&big);
    if (axis[big] < 0) axis = -axis;
    const Vec3 e1 = eig.eigenvectors().col(2).normalized();
    const Vec3 e2 = axis.cross(e1);
    std::vector<std::vector<Eigen::Vector2d>> flat(paths.size());
    for (std::size_t i = 0; i < paths.size(); ++i)
      for (const auto& p : paths[i]) flat[i].emplace_back(p.dot(e1), p.dot(e2));
    const SharedCentre<2> s = fit_shared_centre<2>(flat);
    // The axis point: nearest to the axis markers' mean, else to the moving markers' centroid.
    Vec3 target = centroid;
    std::string rule = "nearest to the moving markers' centroid";
    if (!axm.empty()) {
      Vec3 sum = Vec3::Zero();
      std::size_t n = 0;
      for (std::size_t u = 0; u < used.size(); ++u) {
        if (!all_present(cal, axm, used[u])) continue;
        const Pose pose = fit_pose(shape, ref_frames[u]);
        for (const std::size_t c : axm) sum += pose.rotation.transpose() * (vec(cal.xyz[c][used[u]]) - pose.origin);
        n += axm.size();
      }
      if (n == 0)
        throw InputError(file, 0, field,
                         "the axis markers (" + joined(spec.axis_markers) +
                             ") are never all present in a frame used for the fit");
      target = sum / static_cast<double>(n);
      rule = "nearest to the mean of " + joined(spec.axis_markers);
    }
    auto on_axis = [&](const Eigen::Vector2d& c2) {
      const Vec3 perp = c2[0] * e1 + c2[1] * e2;
      return Vec3(perp + target.dot(axis) * axis);
    };
    fit.local = point(on_axis(s.centre));
    fit.algebraic_local = point(on_axis(s.algebraic));
    fit.axis = point(axis);
    fit.centre_se_m = s.se;
    // RMS residual: in-plane (radial) and out-of-plane parts together.
    double sq = 0;
    for (std::size_t i = 0; i < paths.size(); ++i) {
      double mean_h = 0;
      for (const auto& p : paths[i]) mean_h += p.dot(axis);
      mean_h /= static_cast<double>(paths[i].size());
      for (std::size_t k = 0; k < paths[i].size(); ++k) {
        const double e = (flat[i][k] - s.centre).norm() - s.radius[i];
        const double h = paths[i][k].dot(axis) - mean_h;
        sq += e * e + h * h;
      }
    }
    fit.rms_m = std::sqrt(sq / static_cast<double>(points));
    // Range of motion: the angle about the axis, unwrapped, from the first frame used, and
    // averaged over the moving markers (they turn together; the mean has less noise).
    std::vector<double> turned(used.size(), 0.0);
    for (const auto& path : flat) {
      double prev = 0, acc = 0;
      for (std::size_t k = 0; k < path.size(); ++k) {
        const Eigen::Vector2d d = path[k] - s.centre;
        const double a = std::atan2(d[1], d[0]);
        if (k > 0) acc += std::remainder(a - prev, 2 * M_PI);
        prev = a;
        turned[k] += acc / static_cast<double>(flat.size());
      }
    }
    const auto [lo, hi] = std::minmax_element(turned.begin(), turned.end());
    fit.range_of_motion_rad = *hi - *lo;
    fit.method = "hinge: circle fit with a shared axis to " + std::to_string(paths.size()) +
                 " moving marker(s) (algebraic, then Gauss-Newton on the geometric residual); "
                 "centre: the axis point " + rule;
  }
  if (fit.range_of_motion_rad < min_range_of_motion_rad)
    throw InputError(file, 0, field,
                     "range of motion " + deg(fit.range_of_motion_rad) +
                         " too small for a determined centre, at least " +
                         deg(min_range_of_motion_rad) + " needed");
  if (fit.reference_rms_m > warn_reference_rms_m)
    fit.warnings.push_back("the reference markers are not rigid: RMS shape residual " +
                           mm(fit.reference_rms_m));
  if (fit.rms_m > warn_fit_rms_m)
    fit.warnings.push_back("the moving markers fit their " +
                           std::string(fit.hinge ? "circles" : "spheres") + " badly: RMS " +
                           mm(fit.rms_m));
  return fit;
}

JointCentreSpec with_fit(JointCentreSpec spec, const FunctionalCentreFit& fit) {
  spec.local = fit.local;
  spec.reference_shape = fit.reference_shape;
  return spec;
}

std::vector<Point3> centre_trajectory(const MarkerData& trial, const JointCentreSpec& spec,
                                      const std::string& field) {
  const std::string& file = trial.file;
  const std::size_t n = trial.frames();
  std::vector<Point3> out(n, gap);
  using Kind = JointCentreSpec::Kind;
  if (spec.kind == Kind::mean_of_markers || spec.kind == Kind::marker) {
    if (spec.markers.empty() || (spec.kind == Kind::marker && spec.markers.size() != 1))
      throw InputError(file, 0, field,
                       spec.kind == Kind::marker
                           ? "a marker centre names exactly 1 marker, got " +
                                 std::to_string(spec.markers.size()) + " (" +
                                 joined(spec.markers) + ")"
                           : std::string("a mean of markers needs at least 1 marker, got none"));
    const auto cols = columns(trial, spec.markers, file, field);
    const double count = static_cast<double>(cols.size());
    for (std::size_t k = 0; k < n; ++k) {
      // The same operations, in the same order, as eqs. 13-15 in elbow_angle.cpp.
      Point3 m{0.0, 0.0, 0.0};
      for (const std::size_t c : cols)
        for (int j = 0; j < 3; ++j) m[j] += trial.xyz[c][k][j];
      for (int j = 0; j < 3; ++j) m[j] /= count;
      out[k] = present(m) ? m : gap;
    }
    return out;
  }
  if (spec.reference.size() < 3)
    throw InputError(file, 0, field,
                     "a functional centre needs at least 3 reference markers, got " +
                         std::to_string(spec.reference.size()) + " (" + joined(spec.reference) +
                         ")");
  if (!spec.local)
    throw InputError(file, 0, field,
                     "functional centre not estimated (no local position): estimate it from "
                     "the calibration trial " +
                         (spec.calibration_file.empty() ? std::string("(none named)")
                                                        : spec.calibration_file) +
                         " first");
  if (!spec.reference_shape.empty() && spec.reference_shape.size() != spec.reference.size())
    throw InputError(file, 0, field,
                     "reference shape has " + std::to_string(spec.reference_shape.size()) +
                         " points for " + std::to_string(spec.reference.size()) +
                         " reference markers");
  check_no_duplicates(spec.reference, spec.reference, "reference", file, field);
  const auto ref = columns(trial, spec.reference, file, field);
  auto ref_at = [&](std::size_t k) {
    std::vector<Vec3> f;
    for (const std::size_t c : ref) f.push_back(vec(trial.xyz[c][k]));
    return f;
  };
  std::vector<Vec3> shape;
  for (const auto& s : spec.reference_shape) shape.push_back(vec(s));
  if (shape.empty()) {
    std::vector<std::vector<Vec3>> frames;
    for (std::size_t k = 0; k < n; ++k)
      if (all_present(trial, ref, k)) frames.push_back(ref_at(k));
    if (frames.empty()) return out;  // never seen: all NaN
    shape = mean_shape(frames, spec.reference, file, field);
  }
  const Vec3 local = vec(*spec.local);
  for (std::size_t k = 0; k < n; ++k) {
    if (!all_present(trial, ref, k)) continue;
    const Pose pose = fit_pose(shape, ref_at(k));
    out[k] = point(pose.rotation * local + pose.origin);
  }
  return out;
}

std::vector<double> elbow_angle_series(const MarkerData& trial, const ElbowAngleSpec& spec) {
  const auto sho = centre_trajectory(trial, spec.shoulder, "joint_centres.shoulder");
  const auto elb = centre_trajectory(trial, spec.elbow, "joint_centres.elbow");
  const auto wri = centre_trajectory(trial, spec.wrist, "joint_centres.wrist");
  std::vector<double> theta(trial.frames());
  for (std::size_t k = 0; k < theta.size(); ++k) theta[k] = elbow_angle(sho[k], elb[k], wri[k]);
  return theta;
}

}  // namespace armfit
