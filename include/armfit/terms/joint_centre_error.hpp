// joint_centre_error: the elbow centre the markers give (the mean of the two epicondyle
// markers, eq. 14) is off the true rotation axis by a few millimetres, so the measured angle
// at that point between the shoulder and wrist centres (eq. 18) errs by an amount that
// depends on the angle. Not part of the dynamics: like the constant offset it maps the simulated
// angle to the measured one.
//
// With the error e = e_u u + e_w w fixed in the upper arm (u: elbow to shoulder, w: its
// in-plane normal towards the forearm at theta = 0), L_w the elbow-wrist and L_s the
// elbow-shoulder distance, the forearm vector turns by (e_u sin theta - e_w cos theta) / L_w
// and the upper-arm vector by -e_w / L_s, to first order in e / L:
//
//   theta_measured = theta + c_u sin theta + c_w (r - cos theta),  c = e / L_w,  r = L_w / L_s
//
// r (r_ws) is held at 0.8 (Winter's segment lengths, forearm 0.146 H over upper arm 0.186 H):
// its part is a constant, which the constant angle offset models on its own. Departure: the exact
// geometry keeps terms of order (e/L)^2, about 1e-3 rad at e = 10 mm (tests/test_joint_centre_error.cpp).
#pragma once

#include <cmath>

#include "armfit/terms/term.hpp"

namespace armfit::terms {

struct JointCentreError {
  static constexpr TermDescription info{
      "joint_centre_error", "the elbow centre the markers give is off the rotation axis (epicondyle markers)",
      "theta_measured = theta + c_u sin(theta) + c_w (r - cos(theta))",
      "an angle error growing with the swing, largest where the stiffness is", Acts::measurement, needs_nothing};
  enum : std::size_t { c_u, c_w, r_ws };
  static constexpr std::array<ParamSpec, 3> params{{
      amplitude("c_u", "rad", -0.25, 0.25, 0.01, 0.004, 0.08),
      amplitude("c_w", "rad", -0.25, 0.25, 0.01, 0.004, 0.08),
      fixed_shape("r_ws", "1", 0.8, 0.5, 1.2, 0.1),
  }};

  template <typename T>
  static T value(const TermArgs<T>& a) {
    using std::cos;
    using std::sin;
    return a.p[c_u] * sin(a.theta) + a.p[c_w] * (a.p[r_ws] - cos(a.theta));
  }
};

}  // namespace armfit::terms
