// Soft-tissue torques at the ends of the range of motion (journal eqs. 8-9).
#pragma once

#include <array>

#include "armfit/parameters.hpp"

namespace armfit {

/// Which limit zone the elbow is in.
enum class LimitZone : int {
  none = 0,       ///< theta_lim2 <= theta <= theta_lim1
  extension = 1,  ///< theta > theta_lim1 (tau_lim1 acts)
  flexion = 2,    ///< theta < theta_lim2 (tau_lim2 acts)
};

/// Limit torque for a known zone and damper state (the integrator holds these fixed between
/// switching events, so the right-hand side is smooth inside a segment):
///   extension: -k_lim (theta - theta_lim1) - [damping] b_lim theta'     (eq. 8)
///   flexion:   -k_lim (theta - theta_lim2) - [damping] b_lim theta'     (eq. 9)
/// `damping` is true while the joint moves further into the zone (theta' > 0 in extension,
/// theta' < 0 in flexion). Returns [N m].
template <typename T>
T limit_torque(LimitZone zone, bool damping, const JointLimits<T>& lim, const PassiveParams<T>& p,
               const T& theta, const T& omega) {
  if (zone == LimitZone::none) return T(0);
  const T edge = zone == LimitZone::extension ? lim.theta_lim1 : lim.theta_lim2;
  T tau = -p.k_lim * (theta - edge);
  if (damping) tau -= p.b_lim * omega;
  return tau;
}

/// Eqs. 8 and 9 exactly as printed, deciding zone and damping from the state itself:
/// returns {tau_lim1, tau_lim2} [N m]. Used as a check of the mode logic and for output.
template <typename T>
std::array<T, 2> limit_torques_eq8_9(const JointLimits<T>& lim, const PassiveParams<T>& p,
                                     const T& theta, const T& omega) {
  T tau1 = T(0), tau2 = T(0);
  if (theta > lim.theta_lim1) {
    tau1 = -p.k_lim * (theta - lim.theta_lim1);
    if (omega > T(0)) tau1 -= p.b_lim * omega;
  }
  if (theta < lim.theta_lim2) {
    tau2 = -p.k_lim * (theta - lim.theta_lim2);
    if (omega < T(0)) tau2 -= p.b_lim * omega;
  }
  return {tau1, tau2};
}

}  // namespace armfit
