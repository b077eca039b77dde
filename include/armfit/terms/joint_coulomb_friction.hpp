// joint_coulomb_friction: dry friction in the joint, smoothed through zero speed,
//   tau = -tau_c tanh(theta' / omega_c).
#pragma once

#include <cmath>

#include "armfit/terms/term.hpp"

namespace armfit::terms {

struct JointCoulombFriction {
  static constexpr TermDescription info{
      "joint_coulomb_friction", "the joint has dry (Coulomb) friction",
      "- tau_c tanh(theta'/omega_c) added to the torques of eq. 2",
      "a constant-magnitude torque against the motion; swing amplitude decays linearly",
      Acts::joint_damping, needs_nothing};
  enum : std::size_t { tau_c, omega_c };
  static constexpr std::array<ParamSpec, 2> params{{
      amplitude("tau_c", "N m", 0, 2, 0.05, 0.005, 0.1),
      fixed_shape("omega_c", "rad/s", 0.05, 0.005, 0.5, 0.01),  // tanh smoothing of sign(theta')
  }};

  template <typename T>
  static T value(const TermArgs<T>& a) {
    using std::tanh;
    return -a.p[tau_c] * tanh(a.omega / a.p[omega_c]);
  }
  // d/dtheta' = -tau_c / (omega_c cosh^2), as the hand-derived Jacobian had it (same bits).
  template <typename T>
  static TermPartials<T> partials(const TermArgs<T>& a) {
    using std::cosh;
    const T c = cosh(a.omega / a.p[omega_c]);
    return {T(0), T(-(a.p[tau_c] / (a.p[omega_c] * c * c)))};
  }
};

}  // namespace armfit::terms
