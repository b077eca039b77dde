// thixotropy: the joint is stiffer just after rest and loosens once it moves, a spring about
// the rest angle that fades after release: tau = -k_thix (theta - theta_rest) exp(-t/tau_thix).
#pragma once

#include <cmath>

#include "armfit/terms/term.hpp"

namespace armfit::terms {

struct Thixotropy {
  static constexpr TermDescription info{
      "thixotropy", "the joint is stiffer just after rest and loosens once it moves",
      "- k_thix (theta - theta_rest) exp(-t/tau_thix) added to the torques of eq. 2",
      "a spring about the rest angle that fades over the first swing", Acts::joint_torque,
      needs_time | needs_rest_angle};
  enum : std::size_t { k_thix, tau_thix };
  static constexpr std::array<ParamSpec, 2> params{{
      amplitude("k_thix", "N m/rad", 0, 50, 0.5, 0.2, 6),
      // fade time after release: loosening within a swing to over a few
      profiled_shape("tau_thix", "s", 0.2, 0.02, 2, 0.02, {0.08, 0.2, 0.5}),
  }};

  template <typename T>
  static T value(const TermArgs<T>& a) {
    using std::exp;
    return T(-a.p[k_thix] * (a.theta - a.in->theta_rest) * exp(-a.in->t / a.p[tau_thix]));
  }
  // d/dtheta = -k_thix exp(-t/tau_thix), as the hand-derived Jacobian had it.
  template <typename T>
  static TermPartials<T> partials(const TermArgs<T>& a) {
    using std::exp;
    return {T(-(a.p[k_thix] * exp(-a.in->t / a.p[tau_thix]))), T(0)};
  }
};

}  // namespace armfit::terms
