// orientation_offset: the upper arm was not held at the nominal angle, G(theta) ->
// G(theta + phi), with one offset phi shared by the three experiments (a mounting or
// reference error that every posture inherits). An offset that differs per experiment, each
// posture set up separately, is a term of its own with one value per experiment.
#pragma once

#include "armfit/terms/term.hpp"

namespace armfit::terms {

struct OrientationOffset {
  static constexpr TermDescription info{
      "orientation_offset", "the upper arm was not held at the nominal angle",
      "G(theta) -> G(theta + phi) in eqs. 2, 10, 11",
      "a torque proportional to dG/dtheta, differing between experiments", Acts::gravity_angle, needs_nothing};
  enum : std::size_t { phi };
  static constexpr std::array<ParamSpec, 1> params{{
      amplitude("phi", "rad", -0.35, 0.35, 0.02, 0.005, 0.12),
  }};

  template <typename T>
  static T value(const TermArgs<T>& a) {
    return a.p[slot_of(params, phi)];
  }
};

}  // namespace armfit::terms
