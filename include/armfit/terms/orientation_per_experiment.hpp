// orientation_per_experiment: the upper arm's orientation error differs between the
// experiments, each posture having been set up separately: G(theta) -> G(theta + phi_e) with
// one offset per experiment, phi_exp1, phi_exp2, phi_exp3, each fitted (held at zero for an
// experiment that is not fitted: its offset is seen in no fitted recording).
//
// Beside the shared offset rather than instead of it: when the three offsets are equal the
// shared term says so with one parameter instead of three, and it predicts an experiment the
// fit did not see; when they differ, this one removes what the shared one cannot, and the
// F-test (three parameters against one) decides between them. This term's values contain the
// shared one's (phi_e = phi), so the two are never fitted together (registry.hpp, Nested).
#pragma once

#include "armfit/terms/term.hpp"

namespace armfit::terms {

struct OrientationPerExperiment {
  static constexpr TermDescription info{
      "orientation_per_experiment",
      "the upper arm's orientation error differs between experiments (each posture set up separately)",
      "G(theta) -> G(theta + phi_e), one phi_e per experiment, in eqs. 2, 10, 11",
      "a torque proportional to dG/dtheta, with its own size and sign in each experiment", Acts::gravity_angle,
      needs_experiment};
  enum : std::size_t { phi_exp };
  static constexpr std::array<ParamSpec, 1> params{{
      per_experiment_amplitude("phi_exp", "rad", -0.35, 0.35, 0.02, 0.005, 0.12),
  }};

  template <typename T>
  static T value(const TermArgs<T>& a) {
    return a.p[slot_of(params, phi_exp) + a.experiment_slot()];
  }
};

}  // namespace armfit::terms
