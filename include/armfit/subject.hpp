// One subject as a subject file describes it: anthropometry, joint limits, listed moments of
// inertia and model options. Plain data; reading and checking files lives in the engine.
#pragma once

#include <cmath>
#include <map>
#include <string>

#include "armfit/inertia.hpp"
#include "armfit/muscle.hpp"
#include "armfit/parameters.hpp"

namespace armfit {

/// Standard value used throughout [m/s^2]; a subject file may set another (`model: gravity`).
inline constexpr double standard_gravity = 9.81;

struct Subject {
  std::string name;                     ///< e.g. "P1"
  double height = 0;                    ///< body height [m], > 0 (informational)
  double body_mass = 0;                 ///< body mass [kg], > 0 (informational)
  ArmGeometry<double> arm{};            ///< Table 2 anthropometry
  JointLimits<double> limits{};         ///< eqs. 8-9 limit angles
  std::map<double, double> J_listed;    ///< hand load [kg] -> measured J [kg m^2], optional
  MuscleTorqueSign sign = MuscleTorqueSign::consistent;  ///< `model: muscle_torque_sign`
  double gravity = standard_gravity;    ///< [m/s^2], > 0

  /// J used for a hand load [kg]: the listed value where the subject file gives one for that
  /// load, eq. 12 otherwise (the loader warns where the two differ by more than 5 %).
  double J(double m_load) const {
    const auto it = J_listed.find(m_load);
    return it != J_listed.end() ? it->second : inertia_eq12(arm, m_load);
  }
};

}  // namespace armfit
