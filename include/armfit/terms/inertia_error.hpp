// inertia_error: the moment of inertia differs from eq. 12 (the cylinder assumption),
// J -> J (1 + c_J).
#pragma once

#include "armfit/terms/term.hpp"

namespace armfit::terms {

struct InertiaError {
  static constexpr TermDescription info{
      "inertia_error", "the moment of inertia differs from eq. 12 (cylinder assumption)",
      "J -> J (1 + c_J) in eqs. 2, 10, 11", "a torque proportional to the angular acceleration",
      Acts::inertia, needs_nothing};
  enum : std::size_t { c_J };
  static constexpr std::array<ParamSpec, 1> params{{amplitude("c_J", "1", -0.5, 1, 0.05, 0.02, 0.3)}};

  template <typename T>
  static T value(const TermArgs<T>& a) {
    return a.p[c_J];
  }
};

}  // namespace armfit::terms
