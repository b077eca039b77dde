#include "synth/marker_kinematics.hpp"

#include <cmath>

namespace armfit {

double upper_arm_angle(Experiment e) {
  switch (e) {
    case Experiment::extension_vertical: return 0.0;
    case Experiment::flexion_horizontal: return -M_PI / 2;
    case Experiment::extension_leaned: return -M_PI / 4;
  }
  return 0.0;
}

Point3 sagittal_direction(double phi) { return {std::sin(phi), 0.0, -std::cos(phi)}; }

namespace {
Point3 along(const Point3& p, const Point3& d, double s) {
  return {p[0] + s * d[0], p[1] + s * d[1], p[2] + s * d[2]};
}
}  // namespace

std::array<Point3, 3> joint_centres_at(Experiment e, const MarkerGeometry& g, double theta) {
  const double alpha = upper_arm_angle(e);
  const Point3 sho = g.shoulder;
  const Point3 elb = along(sho, sagittal_direction(alpha), g.upper_arm);
  const Point3 wri = along(elb, sagittal_direction(M_PI + alpha - theta), g.forearm);
  return {sho, elb, wri};
}

std::array<Point3, 8> arm_markers_at(Experiment e, const MarkerGeometry& g, double theta) {
  const auto [sho, elb, wri] = joint_centres_at(e, g, theta);
  const double alpha = upper_arm_angle(e);
  const Point3 fore = sagittal_direction(M_PI + alpha - theta);
  const Point3 axis{0.0, 1.0, 0.0};
  const double s = g.shoulder_marker;
  // Three shoulder markers whose offsets sum to zero: top, front, rear.
  const Point3 top{sho[0], sho[1], sho[2] + s};
  const Point3 front{sho[0] + s * std::sqrt(3.0) / 2, sho[1], sho[2] - s / 2};
  const Point3 rear{sho[0] - s * std::sqrt(3.0) / 2, sho[1], sho[2] - s / 2};
  return {top,
          front,
          rear,
          along(elb, axis, g.elbow_half_width),
          along(elb, axis, -g.elbow_half_width),
          along(wri, axis, g.wrist_half_width),
          along(wri, axis, -g.wrist_half_width),
          along(elb, fore, g.hand)};
}

}  // namespace armfit
