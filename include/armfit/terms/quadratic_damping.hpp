// quadratic_damping: the damping grows with speed (fluid-like), tau = -b_q theta' |theta'|.
#pragma once

#include "armfit/terms/term.hpp"

namespace armfit::terms {

struct QuadraticDamping {
  static constexpr TermDescription info{
      "quadratic_damping", "the damping grows with speed (fluid-like)",
      "- b_q theta' |theta'| added to the torques of eq. 2",
      "a torque against the motion proportional to the squared speed", Acts::joint_damping, needs_nothing};
  enum : std::size_t { b_q };
  static constexpr std::array<ParamSpec, 1> params{{amplitude("b_q", "N m s^2/rad^2", 0, 2, 0.005, 0.002, 0.05)}};

  template <typename T>
  static T value(const TermArgs<T>& a) {
    const T speed = a.omega < T(0) ? T(-a.omega) : a.omega;
    return T(-(a.p[b_q] * a.omega * speed));
  }
  // d/dtheta' = -2 b_q |theta'|, as the hand-derived Jacobian had it.
  template <typename T>
  static TermPartials<T> partials(const TermArgs<T>& a) {
    const T speed = a.omega < T(0) ? T(-a.omega) : a.omega;
    return {T(0), T(-(T(2) * a.p[b_q] * speed))};
  }
};

}  // namespace armfit::terms
