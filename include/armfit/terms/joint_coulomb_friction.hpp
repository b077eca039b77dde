// joint_coulomb_friction: dry friction in the joint, smoothed through zero speed,
//   tau = -tau_c tanh(theta' / omega_c) (1 + (r_s - 1) exp(-(theta' / omega_s)^2)).
// r_s = tau_s / tau_c is the static friction over the kinetic one (a Stribeck curve): with
// r_s = 1 (the default) plain Coulomb friction. A joint that sticks is modelled by the smooth
// curve, not by stick-slip events: below omega_c the torque acts as a stiff damper
// tau_s / omega_c, so an arm whose other torques stay below tau_s creeps at a speed of order
// omega_c instead of stopping dead (docs/physics-terms.md).
#pragma once

#include <cmath>

#include "armfit/terms/term.hpp"

namespace armfit::terms {

struct JointCoulombFriction {
  static constexpr TermDescription info{
      "joint_coulomb_friction", "the joint has dry (Coulomb) friction",
      "- tau_c tanh(theta'/omega_c) (1 + (r_s - 1) exp(-(theta'/omega_s)^2)) added to the torques of eq. 2",
      "a constant-magnitude torque against the motion; swing amplitude decays linearly",
      Acts::joint_damping, needs_nothing};
  enum : std::size_t { tau_c, omega_c, stiction_ratio, omega_s };
  static constexpr std::array<ParamSpec, 4> params{{
      amplitude("tau_c", "N m", 0, 2, 0.05, 0.005, 0.1),
      // tanh smoothing of sign(theta'): from nearly sticking to a soft viscous-like turn
      profiled_shape("omega_c", "rad/s", 0.05, 0.005, 0.5, 0.01, {0.005, 0.015, 0.05, 0.15}),
      // tau_s / tau_c: Coulomb (1) to static friction twice the kinetic
      profiled_shape("stiction_ratio", "1", 1, 1, 3, 0.1, {1, 1.5, 2}),
      fixed_shape("omega_s", "rad/s", 0.1, 0.01, 1, 0.01),  // Stribeck velocity: where static turns kinetic
  }};

  template <typename T>
  static T value(const TermArgs<T>& a) {
    using std::exp;
    using std::tanh;
    const T coulomb = -a.p[tau_c] * tanh(a.omega / a.p[omega_c]);
    if (a.p[stiction_ratio] == T(1)) return coulomb;  // plain Coulomb, bit for bit as before
    const T v = a.omega / a.p[omega_s];
    return coulomb * (T(1) + (a.p[stiction_ratio] - T(1)) * exp(-(v * v)));
  }
  // d/dtheta' = -tau_c / (omega_c cosh^2), as the hand-derived Jacobian had it (same bits),
  // for plain Coulomb; with stiction the product rule on the Stribeck factor.
  template <typename T>
  static TermPartials<T> partials(const TermArgs<T>& a) {
    using std::cosh;
    using std::exp;
    using std::tanh;
    const T c = cosh(a.omega / a.p[omega_c]);
    const T d_coulomb = -(a.p[tau_c] / (a.p[omega_c] * c * c));
    if (a.p[stiction_ratio] == T(1)) return {T(0), T(d_coulomb)};
    const T v = a.omega / a.p[omega_s];
    const T g = (a.p[stiction_ratio] - T(1)) * exp(-(v * v));
    const T coulomb = -a.p[tau_c] * tanh(a.omega / a.p[omega_c]);
    return {T(0), T(d_coulomb * (T(1) + g) + coulomb * g * (T(-2) * v / a.p[omega_s]))};
  }
};

}  // namespace armfit::terms
