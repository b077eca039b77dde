// Biceps and triceps: path geometry (journal eqs. 4-7) and the modified Hill force (eq. 3).
//
// Muscle i's path (bulk muscle + free tendon) has length l_i(theta); its bulk length is
// x_i = l_i - x_it and its lengthening rate x_i' = (dl_i/dtheta) theta'. The tension it
// carries is F_i = max(0, F_CE,i + b_mi x_i' + k_mi (x_i - x_i0)): the free tendon goes slack
// rather than push (sec. 3.3). By virtual work the tension gives the elbow torque
// -F_i dl_i/dtheta (see muscle_torque).
#pragma once

#include <cmath>

#include "armfit/parameters.hpp"

namespace armfit {

/// Which of the two muscle groups of the model.
enum class Muscle : int { biceps = 0, triceps = 1 };

/// Sign convention of the muscle torques.
enum class MuscleTorqueSign {
  consistent,  ///< tau_i = -F_i dl_i/dtheta (virtual work; a stretched muscle resists)
  as_printed,  ///< tau_1 = +F_1 d11 d12 sin(theta)/l_1, tau_2 = -F_2 d21 (eqs. 2, 10, 11 as printed)
};

/// Path length, its first two angle derivatives, for one muscle at one angle.
template <typename T>
struct MusclePath {
  T l;       ///< path length l_i (muscle + free tendon) [m]
  T dl;      ///< dl_i/dtheta [m/rad]: the signed moment arm
  T d2l;     ///< d^2 l_i/dtheta^2 [m/rad^2]
};

/// Biceps path, journal eq. 4: l_1 = sqrt(d11^2 + d12^2 - 2 d11 d12 cos(theta)) (law of
/// cosines); eq. 5 gives dl_1/dtheta = d11 d12 sin(theta) / l_1. From cos(theta) and
/// sin(theta), for a caller that needs them for something else too.
template <typename T>
MusclePath<T> biceps_path_cs(const ArmGeometry<T>& a, const T& cos_theta, const T& sin_theta) {
  using std::sqrt;
  const T c = a.d11 * a.d12;
  const T l = sqrt(a.d11 * a.d11 + a.d12 * a.d12 - T(2) * c * cos_theta);
  const T dl = c * sin_theta / l;
  const T d2l = c * cos_theta / l - dl * dl / l;
  return {l, dl, d2l};
}

/// Biceps path at elbow angle theta [rad] (eqs. 4-5, biceps_path_cs).
template <typename T>
MusclePath<T> biceps_path(const ArmGeometry<T>& a, const T& theta) {
  using std::cos;
  using std::sin;
  return biceps_path_cs(a, T(cos(theta)), T(sin(theta)));
}

/// Triceps path, journal eq. 6: l_2 = sqrt(d22^2 - d21^2) + d21 (pi - theta): a straight
/// tangent from the origin onto the wrap arc of radius d21, then the arc itself; eq. 7 gives
/// dl_2/dtheta = -d21.
template <typename T>
MusclePath<T> triceps_path(const ArmGeometry<T>& a, const T& theta) {
  using std::sqrt;
  const T l = sqrt(a.d22 * a.d22 - a.d21 * a.d21) + a.d21 * (T(M_PI) - theta);
  return {l, -a.d21, T(0)};
}

/// The path of muscle m at elbow angle theta [rad]: biceps_path (eqs. 4-5) or triceps_path
/// (eqs. 6-7).
template <typename T>
MusclePath<T> muscle_path(Muscle m, const ArmGeometry<T>& a, const T& theta) {
  return m == Muscle::biceps ? biceps_path(a, theta) : triceps_path(a, theta);
}

/// Bulk-muscle length x_i = l_i - x_it (eqs. 4, 6) [m].
template <typename T>
T bulk_length(Muscle m, const ArmGeometry<T>& a, const T& l) {
  return l - (m == Muscle::biceps ? a.x1t : a.x2t);
}

/// Natural bulk length x_i0 [m].
template <typename T>
T natural_length(Muscle m, const ArmGeometry<T>& a) {
  return m == Muscle::biceps ? a.x10 : a.x20;
}

/// Parallel spring k_mi of muscle i (eq. 3) [N/m].
template <typename T>
T muscle_spring(Muscle m, const PassiveParams<T>& p) { return m == Muscle::biceps ? p.k_m1 : p.k_m2; }
/// Parallel damper b_mi of muscle i (eq. 3) [N s/m].
template <typename T>
T muscle_damper(Muscle m, const PassiveParams<T>& p) { return m == Muscle::biceps ? p.b_m1 : p.b_m2; }

/// Unclipped Hill force F_CE,i + b_mi x_i' + k_mi (x_i - x_i0) (journal eq. 3, before the
/// slack clip). Its zero crossing is the slack/taut switching surface. [N]
template <typename T>
T muscle_force_unclipped(Muscle m, const ArmGeometry<T>& a, const PassiveParams<T>& p,
                         const MusclePath<T>& path, const T& omega, const T& F_CE) {
  const T x = bulk_length(m, a, path.l);
  const T xdot = path.dl * omega;
  return F_CE + muscle_damper(m, p) * xdot + muscle_spring(m, p) * (x - natural_length(m, a));
}

/// Elbow torque of a tension F along a path with moment arm dl/dtheta [N m].
/// Consistent sign: -F dl/dtheta (virtual work). As printed in eqs. 2, 10, 11: +F dl/dtheta,
/// which reads F_1 d11 d12 sin(theta)/l_1 and -F_2 d21.
template <typename T>
T muscle_torque(MuscleTorqueSign sign, const T& F, const T& dl) {
  return sign == MuscleTorqueSign::consistent ? T(-F * dl) : T(F * dl);
}

}  // namespace armfit
