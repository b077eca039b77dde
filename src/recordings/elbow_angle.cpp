#include "recordings/elbow_angle.hpp"

#include <cmath>
#include <limits>

#include "io/input_error.hpp"

namespace armfit {

const std::array<std::string, 7>& angle_marker_names() {
  static const std::array<std::string, 7> names = {"ShoTop", "ShoFro", "ShoRea", "ElbOut",
                                                   "ElbIn",  "WriA",   "WriB"};
  return names;
}

namespace {

Point3 mean_of(std::initializer_list<const Point3*> ps) {
  Point3 m{0.0, 0.0, 0.0};
  for (const Point3* p : ps)
    for (int c = 0; c < 3; ++c) m[c] += (*p)[c];
  const double n = static_cast<double>(ps.size());
  for (int c = 0; c < 3; ++c) m[c] /= n;
  return m;
}

}  // namespace

JointCentres joint_centres(const std::array<Point3, 7>& m) {
  return {mean_of({&m[0], &m[1], &m[2]}), mean_of({&m[3], &m[4]}), mean_of({&m[5], &m[6]})};
}

double elbow_angle(const Point3& sho, const Point3& elb, const Point3& wri) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double ax = sho[0] - elb[0], ay = sho[1] - elb[1], az = sho[2] - elb[2];
  const double bx = wri[0] - elb[0], by = wri[1] - elb[1], bz = wri[2] - elb[2];
  const double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
  const double cross = std::sqrt(cx * cx + cy * cy + cz * cz);
  const double dot = ax * bx + ay * by + az * bz;
  if (!std::isfinite(cross) || !std::isfinite(dot)) return nan;
  if (cross == 0.0 && dot == 0.0) return nan;  // |A| = 0 or |B| = 0: no angle
  return std::atan2(cross, dot);
}

std::size_t marker_column(const MarkerData& data, const MarkerNameMap& names,
                          const std::string& canonical) {
  const std::string& in_file = names.in_file(canonical);
  if (const auto i = data.find(in_file)) return *i;
  std::string list;
  for (std::size_t i = 0; i < data.names.size(); ++i) list += (i ? ", " : "") + data.names[i];
  if (list.empty()) list = "none";
  std::string what = "missing marker column " + in_file;
  if (in_file != canonical) what += " (the subject file's name for " + canonical + ")";
  throw InputError(data.file, 0, canonical, what + " (markers in the file: " + list + ")");
}

std::array<std::size_t, 7> angle_marker_columns(const MarkerData& data, const MarkerNameMap& names) {
  std::array<std::size_t, 7> cols{};
  for (std::size_t i = 0; i < 7; ++i) cols[i] = marker_column(data, names, angle_marker_names()[i]);
  return cols;
}

AngleTrace elbow_angle_trace(const MarkerData& data, const MarkerNameMap& names) {
  const auto cols = angle_marker_columns(data, names);
  AngleTrace tr;
  tr.file = data.file;
  tr.rate_hz = data.rate_hz;
  const std::size_t n = data.frames();
  tr.frame = data.frame;
  tr.t.resize(n);
  tr.theta.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    tr.t[k] = static_cast<double>(data.frame[k] - data.frame[0]) / data.rate_hz;
    std::array<Point3, 7> m;
    for (std::size_t i = 0; i < 7; ++i) m[i] = data.xyz[cols[i]][k];
    const JointCentres c = joint_centres(m);
    tr.theta[k] = elbow_angle(c.sho, c.elb, c.wri);  // NaN propagates from any gap
  }
  return tr;
}

}  // namespace armfit
