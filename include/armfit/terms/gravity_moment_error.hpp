// gravity_moment_error: m_arm d_arm differs from the measured values, m_arm d_arm -> m_arm
// d_arm + dmd in the gravity torque.
#pragma once

#include "armfit/terms/term.hpp"

namespace armfit::terms {

struct GravityMomentError {
  static constexpr TermDescription info{
      "gravity_moment_error", "m_arm d_arm differs from the measured values",
      "m_arm d_arm -> m_arm d_arm + dmd in the gravity term",
      "a torque proportional to the gravity factor G(theta)", Acts::gravity_moment, needs_nothing};
  enum : std::size_t { dmd };
  static constexpr std::array<ParamSpec, 1> params{{amplitude("dmd", "kg m", -0.3, 0.3, 0.01, 0.002, 0.03)}};

  template <typename T>
  static T value(const TermArgs<T>& a) {
    return a.p[dmd];
  }
};

}  // namespace armfit::terms
