// The nine-muscle elbow data (data/elbow-nine-muscles.yaml, docs/nine-muscle-data.md) as the
// engine reads it: each muscle's path, parameters and the file's own tabulated lengths and
// moment arms, the flexion axis and the two forearm-hand inertia sets.
#pragma once

#include <string>
#include <vector>

#include "armfit/nine_muscle/model.hpp"

namespace armfit::nine_muscle {

/// The data file's own straight-line MTU lengths and moment arms of one muscle (its
/// `computed` section), for checking the geometry against the file.
struct ComputedTable {
  std::vector<double> flexion_deg;   ///< flexion angles [deg]
  std::vector<double> mtu_length_m;  ///< path length at each angle [m]
  std::vector<double> moment_arm_m;  ///< r = -dl/dq at each angle [m] (flexor > 0)
};

/// Forearm-hand segment inertia as the data file gives it.
struct SegmentInertia {
  double mass_kg = 0;               ///< forearm + hand mass [kg], > 0
  Vec3<double> com_forearm_m{};     ///< centre of mass in the forearm frame [m]
  double J_about_axis_kgm2 = 0;     ///< moment of inertia about the flexion axis [kg m^2], > 0
};

/// Everything the engine takes from the data file.
struct MuscleData {
  std::vector<MuscleSpec> muscles;       ///< in file order; chain left zero (see muscle_set.hpp)
  std::vector<ComputedTable> computed;   ///< per muscle, same order
  Vec3<double> axis{};                   ///< unit flexion axis k (normalised, file within 1e-4 of unit)
  SegmentInertia arm26;                  ///< forearm_hand_segment.arm26
  SegmentInertia mobl;                   ///< forearm_hand_segment.MoBL_ARMS_composite_neutral
  std::string file;                      ///< the file read
};

/// Reads the data file. A point is on the forearm when its `frame` is `forearm` (its body
/// then must be the ulna, radius or hand), on the humerus side when `humerus_elbow`.
/// Throws InputError (file, line, dotted field, reason) for a missing field, a wrong type,
/// a non-positive F_max or l_opt, a negative l_ts, a path of fewer than 2 points, computed
/// lists of different lengths, an axis not within 1e-4 of unit length.
MuscleData read_muscle_data(const std::string& path);

/// The repository's data file: $ARMFIT_DATA_DIR/elbow-nine-muscles.yaml when that variable
/// is set, else the source tree's data/ when it exists (a build tree), else the installed
/// copy under PREFIX/share/armfit/ (the install prefix).
std::string default_muscle_data_path();

}  // namespace armfit::nine_muscle
