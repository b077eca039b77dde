// Inverse dynamics: the torque the model is missing, from the measured trajectory itself.
//
//   dM(t) = J theta''(t) - sum of the model's torques at (theta(t), theta'(t))
//
// (the moment deviation of Wojnicz et al., their eq. 11, with the model of armfit/model.hpp
// and its candidate terms). theta' and theta'' come from a local cubic least-squares fit
// (Savitzky-Golay) over +-half_window. The same smoothing applied to a trajectory that obeys
// the model exactly gives a small non-zero dM where the motion changes fast (a limit impact);
// each trial's dM is therefore taken relative to that of its own simulation, which removes
// the smoothing artefact to first order. The trials' scatter gives dM's noise.
#pragma once

#include <vector>

#include "records.hpp"
#include "residuals.hpp"

namespace armfit {

struct SmoothedTrajectory {
  std::vector<double> theta, omega, alpha;  ///< [rad, rad/s, rad/s^2]
};

/// Local cubic fits over +-half_window_s (one-sided windows at the ends).
SmoothedTrajectory smooth_derivatives(const std::vector<double>& t, const std::vector<double>& y,
                                      double half_window_s = 0.05);

/// g(t) = J (1 + c_J) theta'' - total torque at the model's state (the measured angle, velocity
/// and acceleration mapped back through the measurement terms, theta_m = theta + m(theta)), with the inputs of the
/// candidate terms (time since release, rest angle, delayed lengthening velocities) taken from
/// the trajectory itself [N m]. Zero for a trajectory of the model.
std::vector<double> missing_torque(const ArmModel<double>& model, double theta_rest,
                                   const std::vector<double>& t, const SmoothedTrajectory& s);

/// dM(t) of one configuration: the mean over trials of (missing torque of the trial - that of
/// its simulation), its noise from their scatter (smoothed over +-0.1 s), and the smoothed
/// averaged measurement.
MomentDeviation moment_deviation(const Subject& subject, const FitTarget& target,
                                 const TargetSimulations& sims, const ModelPoint& point,
                                 bool held_out);

}  // namespace armfit
