// residual_muscle_tone: a muscle is not fully relaxed; a constant force F_tone,i is added
// to its contractile force F_CE,i (eq. 3).
#pragma once

#include "armfit/terms/term.hpp"

namespace armfit::terms {

struct ResidualMuscleTone {
  static constexpr TermDescription info{
      "residual_muscle_tone", "a muscle is not fully relaxed", "+ F_tone,i added to F_CE,i of eq. 3",
      "a constant muscle force times its moment arm", Acts::muscle_activation, needs_nothing,
      /*draw_side=*/true};
  enum : std::size_t { F_tone1, F_tone2 };
  static constexpr std::array<ParamSpec, 2> params{{
      amplitude("F_tone1", "N", 0, 100, 2, 0.3, 8, 0),
      amplitude("F_tone2", "N", 0, 100, 2, 0.3, 8, 1),
  }};

  template <typename T>
  static T value(const TermArgs<T>& a) {
    return a.p[a.side == 0 ? F_tone1 : F_tone2];
  }
};

}  // namespace armfit::terms
