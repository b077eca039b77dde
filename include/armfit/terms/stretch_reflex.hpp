// stretch_reflex: a stretched muscle answers with a delayed reflex force (spasticity), added
// to its contractile force: F_reflex,i = g_r max(0, x_i'(t - delay) - threshold), x_i' the
// lengthening velocity.
#pragma once

#include "armfit/terms/term.hpp"

namespace armfit::terms {

struct StretchReflex {
  static constexpr TermDescription info{
      "stretch_reflex", "a stretched muscle answers with a delayed reflex force (spasticity)",
      "+ g_r max(0, x_i'(t - 50 ms) - 0.05 m/s) added to F_CE,i of eq. 3",
      "a muscle torque after fast lengthening, delayed by the reflex latency", Acts::muscle_activation,
      needs_delayed_state};
  enum : std::size_t { g_r, delay, threshold };
  static constexpr std::array<ParamSpec, 3> params{{
      amplitude("g_r", "N s/m", 0, 2000, 20, 10, 300),
      // latency: short (spinal, 25-50 ms) to long-latency (75-150 ms) stretch reflexes
      profiled_shape("reflex_delay", "s", 0.05, 0.02, 0.2, 0.005, {0.03, 0.05, 0.075, 0.1, 0.15}),
      // lengthening-velocity threshold: from any stretch to fast stretch only (spasticity)
      profiled_shape("reflex_threshold", "m/s", 0.05, 0, 0.5, 0.01, {0, 0.025, 0.05, 0.1, 0.15}),
  }};
  /// The parameter that is the delay of the delayed state this term reads.
  static constexpr std::size_t delay_param = delay;

  template <typename T>
  static T value(const TermArgs<T>& a) {
    const T excess = a.in->v_delayed[a.side] - a.p[threshold];
    return excess > T(0) ? T(a.p[g_r] * excess) : T(0);
  }
};

}  // namespace armfit::terms
