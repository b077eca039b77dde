// Forward kinematics from the elbow angle to lab-frame marker positions, for synthetic
// recordings: the inverse of the journal's marker processing (eqs. 13-18).
//
// Lab frame: Z up, X horizontal in the plane of motion (sagittal), Y along the elbow axis.
// A direction in the XZ plane at angle phi from straight down: dir(phi) = (sin phi, 0, -cos phi).
// The upper arm points from shoulder to elbow along dir(alpha), alpha = 0 (experiment 1,
// vertical), -pi/2 (experiment 2, horizontal), -pi/4 (experiment 3, leaned 45 deg); the
// forearm then points along dir(pi + alpha - theta), so the elbow angle between SHO - ELB and
// WRI - ELB is theta, and the forearm centre of mass has height -d cos(pi + alpha - theta) =
// d cos(theta - alpha): the potentials cos(theta), -sin(theta), cos(theta + pi/4) of the
// gravity terms of eqs. 2, 10 and 11.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "armfit/experiment.hpp"
#include "../recordings/marker_data.hpp"

namespace armfit {

/// The canonical marker names of the journal's Table 1, then the trigger-block markers.
inline const std::array<std::string, 10>& canonical_marker_names() {
  static const std::array<std::string, 10> names = {"ShoTop", "ShoFro", "ShoRea", "ElbOut", "ElbIn",
                                                    "WriA",   "WriB",   "Hand",   "TrigA",  "TrigB"};
  return names;
}

/// Body dimensions that place the markers [m]; all > 0.
struct MarkerGeometry {
  Point3 shoulder{0.0, 0.0, 1.30};  ///< shoulder joint centre in the lab
  double upper_arm = 0.30;          ///< shoulder centre to elbow centre
  double forearm = 0.26;            ///< elbow centre to wrist centre
  double hand = 0.34;               ///< elbow centre to the Hand marker (2nd knuckle), l_arm
  double shoulder_marker = 0.05;    ///< ShoTop / ShoFro / ShoRea distance from the centre
  double elbow_half_width = 0.035;  ///< ElbOut / ElbIn distance from the elbow centre
  double wrist_half_width = 0.025;  ///< WriA / WriB distance from the wrist centre
};

/// Upper-arm direction angle alpha of an experiment (see the file comment) [rad].
double upper_arm_angle(Experiment e);

/// Unit vector dir(phi) in the XZ plane.
Point3 sagittal_direction(double phi);

/// The joint centres SHO, ELB, WRI at elbow angle theta [rad].
std::array<Point3, 3> joint_centres_at(Experiment e, const MarkerGeometry& g, double theta);

/// Positions of the eight arm markers of Table 1 at elbow angle theta, in the order of
/// canonical_marker_names(). The shoulder markers average to SHO, the elbow markers to ELB
/// and the wrist markers to WRI exactly (eqs. 13-15), so eq. 18 returns theta.
std::array<Point3, 8> arm_markers_at(Experiment e, const MarkerGeometry& g, double theta);

}  // namespace armfit
