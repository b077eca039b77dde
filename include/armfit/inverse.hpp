// Inverse dynamics of the arm for feedforward control: the contractile forces of biceps and
// triceps, and their activations, that give a desired acceleration at a desired state under
// the (fitted) model of armfit/model.hpp.
//
// The equation of motion is linear in the two tensions, and each tension is the unclipped
// Hill force P_i + F_CE,i clipped at zero (eq. 3; P_i is the passive part, with the candidate
// muscle terms). The torque still needed from the contractile elements is
//   tau_need = J theta''_d - sum of all torques at (theta_d, theta'_d) with F_CE = 0,
// and F_CE,i changes muscle i's tension by dT_i = max(0, P_i + F_CE,i) - max(0, P_i) and the
// torque by r_i dT_i, r_i = muscle_torque(sign, 1, dl_i/dtheta) (biceps r_1 < 0, triceps
// r_2 > 0). Co-contraction: both muscles at least at the activation floor c; of the
// force pairs meeting tau_need with that floor, the one of least activation raises only the
// agonist (the muscle whose r_i has the sign of the torque still missing at the floor), a
// closed form.
#pragma once

#include <array>

#include "armfit/activation.hpp"
#include "armfit/model.hpp"

namespace armfit {

/// What the inverse model gives for one desired state.
template <typename T = double>
struct InverseSolution {
  std::array<T, 2> F_CE{T(0), T(0)};        ///< contractile forces [N], >= 0 (biceps, triceps)
  std::array<T, 2> activation{T(0), T(0)};  ///< activations giving them, a_i = F_CE,i / (F_max f_l f_v)
  T tau_needed = T(0);                      ///< torque the contractile elements must add [N m]
  /// The torque cannot be reproduced: an activation above 1 was needed (clipped to 1), or
  /// no muscle has a moment arm of the needed sign.
  bool saturated = false;
};

/// The contractile forces [N] and activations of the least total activation that give
/// theta'' = alpha [rad/s^2] at (theta [rad], omega [rad/s]) under eq. 2 with the tensions
/// of eq. 3 (tau_need = J alpha - sum of the torques with F_CE = 0; see the file comment),
/// with both activations at least co_contraction in [0, 1). `in` are the candidate terms'
/// inputs (time since release, rest angle, delayed state).
template <typename T>
InverseSolution<T> inverse_muscle_forces(const ArmModel<T>& m, const std::array<MuscleActiveParams<T>, 2>& muscles,
                                         const T& theta, const T& omega, const T& alpha,
                                         const T& co_contraction, const EffectInputs<T>& in = {}) {
  InverseSolution<T> s;
  const TorqueTerms<T> passive = torque_terms_from_state(m, theta, omega, ActiveForces<T>{}, in);
  s.tau_needed = effective_inertia(m) * alpha - passive.total();
  const std::array<Muscle, 2> mus{Muscle::biceps, Muscle::triceps};
  std::array<T, 2> P, r, unit_force, dT;
  for (int i = 0; i < 2; ++i) {
    const MusclePath<T> path = muscle_path(mus[i], m.arm, theta);
    P[i] = muscle_tension_unclipped(m, mus[i], path, omega, T(0), in);
    r[i] = muscle_torque(m.sign, T(1), path.dl);
    unit_force[i] = contractile_force_at(muscles[i].contraction, mus[i], m.arm, T(1), theta, omega);
  }
  auto tension_change = [&](int i, const T& F) {
    const T after = P[i] + F > T(0) ? T(P[i] + F) : T(0);
    const T before = P[i] > T(0) ? P[i] : T(0);
    return after - before;
  };
  T tau_floor = T(0);
  for (int i = 0; i < 2; ++i) {
    s.F_CE[i] = co_contraction * unit_force[i];
    dT[i] = tension_change(i, s.F_CE[i]);
    tau_floor += r[i] * dT[i];
  }
  const T missing = s.tau_needed - tau_floor;
  // The agonist: its torque per newton has the sign of the missing torque.
  int ag = -1;
  if (missing != T(0))
    for (int i = 0; i < 2; ++i)
      if ((r[i] > T(0) && missing > T(0)) || (r[i] < T(0) && missing < T(0))) ag = i;
  if (missing != T(0) && ag < 0) s.saturated = true;  // no moment arm of that sign
  if (ag >= 0) {
    const T dT_new = dT[ag] + missing / r[ag];         // > dT[ag] >= 0
    const T before = P[ag] > T(0) ? P[ag] : T(0);
    s.F_CE[ag] = dT_new + before - P[ag];              // P + F = dT_new + max(0, P)
  }
  for (int i = 0; i < 2; ++i) {
    if (unit_force[i] > T(0)) {
      s.activation[i] = s.F_CE[i] / unit_force[i];
    } else {
      s.activation[i] = s.F_CE[i] > T(0) ? T(2) : T(0);  // no force possible: saturated below
    }
    if (s.activation[i] > T(1)) {
      s.activation[i] = T(1);
      s.F_CE[i] = unit_force[i];
      s.saturated = true;
    }
  }
  return s;
}

}  // namespace armfit
