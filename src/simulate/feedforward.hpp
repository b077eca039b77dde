// Feedforward control of the stepper's arm from the inverse model (armfit/inverse.hpp): the
// stimulation pair of biceps and triceps that makes the model follow a desired theta(t).
//
// Sampled at a control period h with the command held (zero-order hold), the activation
// over [t_k, t_k + h] is the exact exponential of activation_after. The controller chooses
// the excitation u_k that takes its own prediction of the activation from a_k to the
// inverse model's activation at t_k + h exactly (excitation_for_activation), and the pulse
// width that recruits u_k (pulse_width_for_recruitment). Its activation prediction is its
// own (no measurement: pure feedforward); reset() aligns it with the plant.
#pragma once

#include <array>
#include <functional>

#include "armfit/inverse.hpp"
#include "stepper.hpp"

namespace armfit {

/// A desired elbow angle [rad] with its velocity [rad/s] and acceleration [rad/s^2].
struct DesiredState {
  double theta = 0, omega = 0, alpha = 0;
};

using DesiredTrajectory = std::function<DesiredState(double t)>;

/// The minimum-jerk movement from theta0 to theta1 [rad] in duration T [s] starting at t0
/// (Flash & Hogan 1985): theta0 + (theta1 - theta0)(10 s^3 - 15 s^4 + 6 s^5), s = (t - t0)/T,
/// held at the ends outside [t0, t0 + T].
DesiredTrajectory minimum_jerk(double theta0, double theta1, double T, double t0 = 0);

struct FeedforwardOptions {
  double co_contraction = 0;  ///< activation floor of both muscles, [0, 1)
  StimulationUnit unit = StimulationUnit::pulse_width_us;  ///< how commands are given
};

class FeedforwardController {
 public:
  /// For the model and muscles of a stepper (Stepper::model(), muscles()) or any other.
  /// Throws std::invalid_argument for a co-contraction outside [0, 1) or an empty trajectory.
  FeedforwardController(const ArmModel<double>& model, const std::array<MuscleActiveParams<double>, 2>& muscles,
                        DesiredTrajectory desired, FeedforwardOptions options = {});

  /// The stimulation to hold over [t, t + h] (h > 0): it brings the predicted activation to
  /// the inverse model's activation at t + h. Advances the prediction.
  MuscleCommand command(double t, double h);

  /// The inverse model at time t on the desired trajectory (the candidate terms that read
  /// the time since the release count it from t = 0).
  InverseSolution<double> inverse_at(double t) const;

  /// Sets the predicted activations (e.g. to the plant's at the start).
  void reset(const std::array<double, 2>& activation) { a_ = activation; }
  const std::array<double, 2>& predicted_activation() const { return a_; }
  /// Commands whose excitation had to be clipped to [0, 1], or whose inverse saturated.
  long saturated_commands() const { return saturated_; }

  /// A sampled-data law for a ZeroOrderHold of the same period h.
  Controller law(double h);

 private:
  ArmModel<double> model_;
  std::array<MuscleActiveParams<double>, 2> muscles_;
  DesiredTrajectory desired_;
  FeedforwardOptions opt_;
  std::array<double, 2> a_{0, 0};
  long saturated_ = 0;
};

}  // namespace armfit
