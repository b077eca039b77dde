// The elbow angle from the arm markers (journal sec. 4.5, eqs. 13-18).
//
//   SHO = (ShoTop + ShoFro + ShoRea) / 3       (eq. 13)
//   ELB = (ElbOut + ElbIn) / 2                 (eq. 14)
//   WRI = (WriA + WriB) / 2                    (eq. 15)
//   A = SHO - ELB  (upper arm, eq. 16),  B = WRI - ELB  (forearm, eq. 17)
//   theta = acos(A.B / (|A| |B|))              (eq. 18)
//
// Eq. 18 is evaluated as theta = atan2(|A x B|, A.B): the same angle in [0, pi], but
// accurate everywhere. acos loses half the digits near 0 and pi (d acos/dx is infinite at
// x = +-1: a rounding error of 1e-16 in the cosine gives 1e-8 rad at a straight arm), while
// atan2 keeps full relative precision at every angle.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "marker_data.hpp"
#include "../io/marker_names.hpp"

namespace armfit {

/// The seven markers eqs. 13-15 use, canonical names (journal Table 1), in the order
/// ShoTop, ShoFro, ShoRea, ElbOut, ElbIn, WriA, WriB.
const std::array<std::string, 7>& angle_marker_names();

/// Joint centres of eqs. 13-15 [m].
struct JointCentres {
  Point3 sho;  ///< shoulder centre, eq. 13
  Point3 elb;  ///< elbow centre, eq. 14
  Point3 wri;  ///< wrist centre, eq. 15
};

/// Eqs. 13-15 from the seven marker positions in the order of angle_marker_names().
JointCentres joint_centres(const std::array<Point3, 7>& markers);

/// Eqs. 16-18: the angle [rad, 0..pi] at ELB between SHO - ELB and WRI - ELB, computed as
/// atan2(|A x B|, A.B). NaN if any coordinate is NaN or if A or B has zero length.
double elbow_angle(const Point3& sho, const Point3& elb, const Point3& wri);

/// The elbow angle of every frame of a trial.
struct AngleTrace {
  std::string file;           ///< MarkerData::file, for messages
  double rate_hz = 0;         ///< frame rate [Hz]
  std::vector<long> frame;    ///< frame numbers (MarkerData::frame)
  std::vector<double> t;      ///< t[i] = (frame[i] - frame[0]) / rate_hz [s]
  std::vector<double> theta;  ///< elbow angle [rad]; NaN where any of the 7 markers is a gap
};

/// Column (index into MarkerData::names / xyz) of a canonical marker, looked up under the
/// name the map gives it. Throws InputError(file, 0, canonical, "missing marker column NAME
/// (markers in the file: ...)") when the file has no such column.
std::size_t marker_column(const MarkerData& data, const MarkerNameMap& names,
                          const std::string& canonical);

/// Columns of the seven markers of angle_marker_names(); throws as marker_column().
std::array<std::size_t, 7> angle_marker_columns(const MarkerData& data, const MarkerNameMap& names);

/// Eqs. 13-18 frame by frame. Throws InputError when a needed marker is not in the file.
AngleTrace elbow_angle_trace(const MarkerData& data, const MarkerNameMap& names);

}  // namespace armfit
