// inertia_error: the forearm's moment of inertia differs from eq. 12's cylinder,
// J -> J + c_J_forearm J_forearm with J_forearm = m_arm r_arm^2 / 4 + m_arm l_arm^2 / 3 (the
// hand load's part m_load d_load^2 is a known mass at a measured distance and stays exact).
#pragma once

#include "armfit/terms/term.hpp"

namespace armfit::terms {

struct InertiaError {
  static constexpr TermDescription info{
      "inertia_error", "the forearm's moment of inertia differs from eq. 12 (cylinder assumption)",
      "J -> J + c_J_forearm (m_arm r_arm^2 / 4 + m_arm l_arm^2 / 3) in eqs. 2, 10, 11",
      "a torque proportional to the angular acceleration, the same in newton-metres with every load",
      Acts::inertia, needs_nothing};
  enum : std::size_t { c_J_forearm };
  static constexpr std::array<ParamSpec, 1> params{
      {amplitude("c_J_forearm", "1", -0.5, 1, 0.05, 0.02, 0.3)}};

  template <typename T>
  static T value(const TermArgs<T>& a) {
    return a.p[c_J_forearm];
  }
};

}  // namespace armfit::terms
