// muscle_passive_nonlinear: the passive muscle force rises exponentially with stretch
// s = x_i - x_i0 > 0, added to the tension of eq. 3:
//   F_exp,i = k_ei s0 (exp(s/s0) - 1 - s/s0),  s0 = (s0/x0) x_i0.
#pragma once

#include <cmath>

#include "armfit/terms/term.hpp"

namespace armfit::terms {

struct MusclePassiveNonlinear {
  static constexpr TermDescription info{
      "muscle_passive_nonlinear", "the passive muscle force rises exponentially with stretch",
      "+ k_ei s0 (exp(s/s0) - 1 - s/s0) added to F_i of eq. 3, s = x_i - x_i0 > 0",
      "a muscle torque growing faster than linearly with stretch",
      Acts::muscle_passive, needs_nothing};
  enum : std::size_t { k_e1, k_e2, strain_scale };
  static constexpr std::array<ParamSpec, 3> params{{
      amplitude("k_e1", "N/m", 0, 5000, 100, 10, 300, 0),
      amplitude("k_e2", "N/m", 0, 5000, 100, 10, 300, 1),
      // s0 / x_i0: exponential strain scale, steep (5 %) to gradual (20 %)
      profiled_shape("s0_ratio", "1", 0.1, 0.02, 0.5, 0.01, {0.05, 0.1, 0.2}),
  }};

  template <typename T>
  static T value(const TermArgs<T>& a) {
    using std::exp;
    const T& k = a.p[a.side == 0 ? k_e1 : k_e2];
    if (!(a.stretch > T(0)) || k == T(0)) return T(0);
    const T s0 = a.p[strain_scale] * a.x0;
    const T u = a.stretch / s0;
    return k * s0 * (exp(u) - T(1) - u);
  }
  // dF/ds = k_e (exp(s/s0) - 1), dF/dx' = 0, as the hand-derived Jacobian had it.
  template <typename T>
  static TermPartials<T> partials(const TermArgs<T>& a) {
    using std::exp;
    const T& k = a.p[a.side == 0 ? k_e1 : k_e2];
    if (k == T(0) || !(a.stretch > T(0))) return {};
    return {T(k * (exp(a.stretch / (a.p[strain_scale] * a.x0)) - T(1))), T(0)};
  }
};

}  // namespace armfit::terms
