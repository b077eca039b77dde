// fading_muscle_tone: a muscle still active at release relaxes over a fade time; a force
// F_fade,i exp(-t / tau_fade) is added to its contractile force F_CE,i (eq. 3). Unlike a
// constant tone it is gone after the first swing. It declares no partials: the model
// differentiates value() itself (terms/dual.hpp).
#pragma once

#include <cmath>

#include "armfit/terms/term.hpp"

namespace armfit::terms {

struct FadingMuscleTone {
  static constexpr TermDescription info{
      "fading_muscle_tone", "a muscle is still active at release and relaxes over the first swing",
      "+ F_fade,i exp(-t/tau_fade) added to F_CE,i of eq. 3",
      "a muscle force times its moment arm that fades after release", Acts::muscle_activation, needs_time,
      /*draw_side=*/true};
  enum : std::size_t { F_fade1, F_fade2, tau_fade };
  static constexpr std::array<ParamSpec, 3> params{{
      amplitude("F_fade1", "N", 0, 200, 2, 1, 30, 0),
      amplitude("F_fade2", "N", 0, 200, 2, 1, 30, 1),
      // relaxation time after release: within the first swing to over several
      profiled_shape("tau_fade", "s", 0.3, 0.05, 2, 0.02, {0.1, 0.3, 0.8}),
  }};

  template <typename T>
  static T value(const TermArgs<T>& a) {
    using std::exp;
    return T(a.p[a.side == 0 ? F_fade1 : F_fade2] * exp(-a.in->t / a.p[tau_fade]));
  }
};

}  // namespace armfit::terms
