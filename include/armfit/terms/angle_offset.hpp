// angle_offset: the measured angle is biased (marker placement), theta_measured = theta +
// delta. Not part of the dynamics: the simulation starts from the measured rest angle -
// delta, and the simulated angle + delta is compared with the recordings.
#pragma once

#include "armfit/terms/term.hpp"

namespace armfit::terms {

struct AngleOffset {
  static constexpr TermDescription info{
      "angle_offset", "the measured angle is biased (marker placement)", "theta_measured = theta + delta",
      "the model's stiffness times a constant angle error", Acts::measurement, needs_nothing};
  enum : std::size_t { delta };
  static constexpr std::array<ParamSpec, 1> params{{amplitude("delta", "rad", -0.35, 0.35, 0.01, 0.003, 0.08)}};

  template <typename T>
  static T value(const TermArgs<T>& a) {
    return a.p[delta];
  }
};

}  // namespace armfit::terms
