// joint_limit_stiffening: the limit spring stiffens with depth d beyond the limit (the
// ligaments), an exponential part added to eq. 8 (extension) or 9 (flexion):
//   tau = -k_lim_exp,j theta_s (exp(|d|/theta_s) - 1 - |d|/theta_s) sign(d).
#pragma once

#include <cmath>

#include "armfit/terms/term.hpp"

namespace armfit::terms {

struct JointLimitStiffening {
  static constexpr TermDescription info{
      "joint_limit_stiffening", "the joint limit stiffens with depth (ligaments)",
      "- k_lim_exp,j theta_s (exp(|d|/theta_s) - 1 - |d|/theta_s) sign(d) added to eq. 8 (j = 1) or 9 (j = 2), d the depth",
      "a restoring torque that grows steeply beyond a limit angle",
      Acts::limit_torque, needs_nothing};
  enum : std::size_t { k_lim_exp1, k_lim_exp2, theta_s };
  static constexpr std::array<ParamSpec, 3> params{{
      amplitude("k_lim_exp1", "N m/rad", 0, 1000, 20, 5, 300, 0),
      amplitude("k_lim_exp2", "N m/rad", 0, 1000, 20, 5, 300, 1),
      // exponential depth scale: ligaments stiffening within 2 to 12 deg of the limit
      profiled_shape("theta_s", "rad", 0.1, 0.01, 1, 0.01, {0.04, 0.1, 0.2}),
  }};

  template <typename T>
  static T value(const TermArgs<T>& a) {
    using std::exp;
    const T& k = a.p[a.side == 0 ? k_lim_exp1 : k_lim_exp2];
    if (k == T(0)) return T(0);
    const T& s = a.p[theta_s];
    const T u = (a.depth < T(0) ? T(-a.depth) : a.depth) / s;
    const T mag = k * s * (exp(u) - T(1) - u);
    return a.depth < T(0) ? mag : T(-mag);
  }
  // d/d depth = -k (exp(|d|/theta_s) - 1) on both sides, as the hand-derived Jacobian had it.
  template <typename T>
  static TermPartials<T> partials(const TermArgs<T>& a) {
    using std::exp;
    const T& k = a.p[a.side == 0 ? k_lim_exp1 : k_lim_exp2];
    if (k == T(0)) return {};
    const T d = a.depth;
    return {T(-(k * (exp((d < T(0) ? T(-d) : d) / a.p[theta_s]) - T(1)))), T(0)};
  }
};

}  // namespace armfit::terms
