// orientation_offset: the upper arm was not held at the nominal angle, G(theta) ->
// G(theta + phi + phi_e) with one offset phi shared by the experiments and one phi_e per
// experiment (held at zero: with free-fall recordings only the shared one is fitted).
#pragma once

#include "armfit/terms/term.hpp"

namespace armfit::terms {

struct OrientationOffset {
  static constexpr TermDescription info{
      "orientation_offset", "the upper arm was not held at the nominal angle",
      "G(theta) -> G(theta + phi) in eqs. 2, 10, 11",
      "a torque proportional to dG/dtheta, differing between experiments", Acts::gravity_angle,
      needs_experiment};
  enum : std::size_t { phi, phi_exp };
  static constexpr std::array<ParamSpec, 2> params{{
      amplitude("phi", "rad", -0.35, 0.35, 0.02, 0.005, 0.12),
      fixed_per_experiment("phi_exp", "rad", -0.35, 0.35, 0.02, 0.005, 0.12),
  }};

  template <typename T>
  static T value(const TermArgs<T>& a) {
    return a.p[slot_of(params, phi)] + a.p[slot_of(params, phi_exp) + a.experiment_slot()];
  }
};

}  // namespace armfit::terms
