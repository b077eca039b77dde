// How the shoulder, elbow and wrist centres of the elbow angle are found from a lab's own
// marker set: the subject file's `joint_centres:` (io/subject_file.hpp), used by
// recordings/joint_centres.hpp. Positions are metres.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace armfit {

/// How one joint centre is found.
struct JointCentreSpec {
  enum class Kind { mean_of_markers, marker, functional };
  Kind kind = Kind::mean_of_markers;
  /// mean_of_markers: >= 1 names, averaged in this order; marker: exactly 1 name.
  std::vector<std::string> markers;
  /// functional: >= 3 markers fixed on the proximal segment (not collinear). The first three
  /// fix the axes of the local frame (see reference_shape), so they must not be collinear.
  std::vector<std::string> reference;
  /// functional: >= 1 markers on the distal segment, moving about the joint in the calibration.
  std::vector<std::string> moving;
  /// functional, hinge only (optional): markers fixed to the proximal segment near the joint,
  /// e.g. the epicondyle markers ElbOut/ElbIn. The centre is the point of the hinge axis
  /// nearest to their mean; without them, the point nearest to the moving markers' centroid.
  std::vector<std::string> axis_markers;
  /// The calibration trial's file, for messages (the caller reads the file).
  std::string calibration_file;
  /// The centre in the local frame [m] (filled by estimate_functional_centre, or given).
  std::optional<std::array<double, 3>> local;
  /// The reference markers' mean shape in the local frame [m], one point per `reference`
  /// name (filled by estimate_functional_centre). The local frame: origin at the mean of the
  /// shape, x towards reference[1] from reference[0], z normal to the plane of the first
  /// three, y = z x x. Empty: centre_trajectory takes the trial's own mean shape.
  std::vector<std::array<double, 3>> reference_shape;
};

/// The three centres of the elbow angle (eqs. 16-18).
struct ElbowAngleSpec {
  JointCentreSpec shoulder, elbow, wrist;
};

/// The subject file's `joint_centres:`: each centre given, or absent (the journal's).
struct JointCentresSection {
  std::optional<JointCentreSpec> shoulder, elbow, wrist;
  bool any() const { return shoulder || elbow || wrist; }
};

}  // namespace armfit
