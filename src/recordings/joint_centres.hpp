// Joint centres defined by the lab's own marker set (docs/joint-centres.md).
//
// The journal's elbow angle (elbow_angle.hpp, eqs. 13-18) takes the shoulder, elbow and wrist
// centres as means of seven named markers. Other marker sets (Plug-in Gait's RSHO, RELB,
// RWRA, RWRB, ...; cluster-based sets) define each centre in one of three ways:
//   mean_of_markers  the mean of >= 1 named markers (the journal's eqs. 13-15);
//   marker           one named marker;
//   functional       a point fixed in the frame of >= 3 markers on the proximal segment (a
//                    "cluster"), estimated from a calibration trial in which markers on the
//                    distal segment move about the joint: a ball joint (sphere fit with a
//                    shared centre) or a hinge (circle fit with a shared axis).
// Pure functions on MarkerData; the caller reads the files.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "marker_data.hpp"
#include "../io/joint_centre_spec.hpp"
#include "../io/marker_names.hpp"

namespace armfit {

/// The journal's set: SHO = mean(ShoTop, ShoFro, ShoRea), ELB = mean(ElbOut, ElbIn),
/// WRI = mean(WriA, WriB) (eqs. 13-15), each name as `names` maps it into the file.
ElbowAngleSpec journal_angle_spec(const MarkerNameMap& names = {});

/// The outcome of a functional-centre estimate.
struct FunctionalCentreFit {
  Point3 local{};               ///< the centre in the local frame [m]
  Point3 algebraic_local{};     ///< the linear (algebraic) estimate before refinement [m]
  double rms_m = 0;             ///< RMS geometric residual of the moving markers [m]
  double reference_rms_m = 0;   ///< RMS residual of the reference markers' shape fit [m]
  std::size_t frames_used = 0;  ///< frames with every reference and moving marker present
  double range_of_motion_rad = 0;  ///< largest angle a moving marker sweeps about the centre
  bool hinge = false;           ///< the moving markers' paths were planar: circle fit
  Point3 axis{};                ///< hinge: unit axis direction in the local frame; else 0
  double planarity = 0;         ///< out-of-plane SD / largest in-plane SD of the paths
  double centre_se_m = 0;       ///< standard error of the centre, worst direction [m]
                                ///< (hinge: across the axis only; along it is the rule)
  std::string method;           ///< what was fitted, in words
  std::vector<std::string> warnings;  ///< doubtful but usable (e.g. a non-rigid cluster)
  std::vector<Point3> reference_shape;  ///< the reference markers' mean shape (local frame)
};

/// Paths with planarity (out-of-plane SD over largest in-plane SD) below this are a hinge.
constexpr double hinge_planarity_limit = 0.05;
/// The smallest range of motion that determines a centre [rad] (20 deg).
constexpr double min_range_of_motion_rad = 0.3490658503988659;
/// The fewest frames with every needed marker present that a functional fit accepts.
constexpr std::size_t min_functional_frames = 50;

/// Estimates a functional joint centre from a calibration trial (kind must be functional).
/// In every frame with all reference and moving markers present, the moving markers are
/// expressed in the reference frame (Procrustes fit of the reference markers' mean shape);
/// then the sphere fit with a shared centre (algebraic, refined by Gauss-Newton on the
/// geometric residual), or, when the paths are planar (planarity < hinge_planarity_limit),
/// the shared-axis circle fit and the axis point of JointCentreSpec::axis_markers' rule.
/// Units: metres, radians. Throws InputError(calibration file, 0, field, reason) for a spec
/// not functional, fewer than 3 reference or no moving markers, a marker not in the file,
/// collinear reference markers, fewer than min_functional_frames gap-free frames, or a range
/// of motion below min_range_of_motion_rad.
FunctionalCentreFit estimate_functional_centre(const MarkerData& calibration,
                                               const JointCentreSpec& spec,
                                               const std::string& field = "functional centre");

/// The same spec with the fit's centre and reference shape filled in.
JointCentreSpec with_fit(JointCentreSpec spec, const FunctionalCentreFit& fit);

/// The centre [m, lab frame] in each frame of `trial`; NaN in a frame where a needed marker
/// (for functional: any reference marker) is a gap. Throws InputError(trial.file, 0, field,
/// reason) for a marker not in the file (the message lists the file's markers), a malformed
/// spec, or a functional spec without `local`.
std::vector<Point3> centre_trajectory(const MarkerData& trial, const JointCentreSpec& spec,
                                      const std::string& field = "joint centre");

/// The elbow angle [rad, 0..pi] of each frame: elbow_angle() at the three centres of
/// centre_trajectory() (fields "joint_centres.shoulder", ".elbow", ".wrist"); NaN where a
/// centre is. With journal_angle_spec() it equals elbow_angle_trace(trial, {}).theta.
std::vector<double> elbow_angle_series(const MarkerData& trial, const ElbowAngleSpec& spec);

}  // namespace armfit
