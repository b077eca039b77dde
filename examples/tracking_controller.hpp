// The controller of the tracking examples (track_minimum_jerk, robust_to_diagnosed_terms):
// inverse-model feedforward with a PID correction, sampled at a fixed period h with its
// command held (zero-order hold), commanding biceps and triceps stimulation as pulse widths.
//
// At each sampling instant t_k it measures the elbow angle and velocity only (never the
// plant's activations or terms) and asks the inverse model of its *design* model
// (armfit/inverse.hpp) for the activations that give, at the desired state of t_k + h, the
// acceleration
//   alpha = alpha_d(t_k + h) + K_p e + K_i int e dt + K_d e',   e = theta_d(t_k) - theta(t_k),
// that is the feedforward torque plus J times the PID output, shared between the muscles by
// their moment arms and force-length-velocity relations. It then commands the excitation that
// takes its own predicted activation to that target in one period (the exact inverse of the
// activation dynamics under a held excitation), as the pulse width that recruits it. With
// all gains zero this is FeedforwardController (src/simulate/feedforward.hpp) exactly.
//
// Integral anti-windup: the integral is not advanced in a period whose command saturated
// (an activation target above 1 or an excitation clipped to [0, 1]).
#pragma once

#include <algorithm>
#include <array>
#include <stdexcept>
#include <utility>

#include <armfit/activation.hpp>
#include <armfit/inverse.hpp>
#include <armfit/engine/simulate/feedforward.hpp>
#include <armfit/engine/simulate/stepper.hpp>

namespace examples {

/// PID gains on the angle error, as an acceleration: alpha += kp e + ki int e + kd e'.
struct PidGains {
  double kp = 0;  ///< [1/s^2]
  double ki = 0;  ///< [1/s^3]
  double kd = 0;  ///< [1/s]
  /// The gains placing the three closed-loop poles of the error (a double integrator under
  /// exact feedforward) at -p [rad/s]: (s + p)^3 = s^3 + kd s^2 + kp s + ki.
  static PidGains triple_pole(double p) { return {3 * p * p, p * p * p, 3 * p}; }
};

class TrackingController {
 public:
  /// For the design model and muscles (e.g. a Stepper's model() and muscles() without
  /// terms), the desired trajectory, the gains, the control period h [s] and the
  /// co-contraction (activation floor of both muscles, [0, 1)).
  TrackingController(const armfit::ArmModel<double>& design, const std::array<armfit::MuscleActiveParams<double>, 2>& muscles,
                     armfit::DesiredTrajectory desired, PidGains gains, double h, double co_contraction)
      : model_(design), muscles_(muscles), desired_(std::move(desired)), gains_(gains), h_(h), co_(co_contraction) {
    if (!(h_ > 0)) throw std::invalid_argument("TrackingController: the period must be > 0");
    if (!(co_ >= 0 && co_ < 1)) throw std::invalid_argument("TrackingController: co_contraction must be in [0, 1)");
  }

  /// The activations holding the desired state at time t (what the plant starts with).
  std::array<double, 2> holding_activation(double t) const { return target(t, 0.0).activation; }
  /// Aligns the controller's activation prediction with the plant's; clears the integral.
  void reset(const std::array<double, 2>& activation) {
    a_ = activation;
    integral_ = 0;
  }

  /// The pulse widths [us] to hold over [t, t + h], from the measured angle and velocity.
  armfit::MuscleCommand command(double t, double theta, double omega) {
    const armfit::DesiredState now = desired_(t);
    const double e = now.theta - theta, de = now.omega - omega;
    const double integral = integral_ + e * h_;
    const double correction = gains_.kp * e + gains_.ki * integral + gains_.kd * de;
    const armfit::InverseSolution<double> want = target(t + h_, correction);
    bool saturated = want.saturated;
    armfit::MuscleCommand c = armfit::MuscleCommand::pulse_width(0, 0);
    for (int i = 0; i < 2; ++i) {
      const armfit::MuscleActiveParams<double>& mu = muscles_[i];
      double u = armfit::excitation_for_activation(mu.activation, a_[i], want.activation[i], h_);
      if (u < 0 || u > 1) saturated = true;
      u = std::clamp(u, 0.0, 1.0);
      c.value[i] = armfit::pulse_width_for_recruitment(mu.recruitment, u);
      a_[i] = armfit::activation_after(mu.activation, armfit::recruitment(mu.recruitment, c.value[i]), a_[i], h_);
    }
    if (!saturated) integral_ = integral;
    else ++saturated_;
    return c;
  }

  /// A sampled-data law for armfit::ZeroOrderHold of the same period; reads only theta and
  /// omega of the state.
  armfit::Controller law() {
    return [this](double t, const armfit::StepperState& x) { return command(t, x.theta, x.omega); };
  }
  long saturated_commands() const { return saturated_; }

 private:
  armfit::InverseSolution<double> target(double t, double correction) const {
    const armfit::DesiredState d = desired_(t);
    armfit::EffectInputs<double> in;
    in.t = t;
    return armfit::inverse_muscle_forces(model_, muscles_, d.theta, d.omega, d.alpha + correction, co_, in);
  }

  armfit::ArmModel<double> model_;
  std::array<armfit::MuscleActiveParams<double>, 2> muscles_;
  armfit::DesiredTrajectory desired_;
  PidGains gains_;
  double h_, co_;
  std::array<double, 2> a_{0, 0};
  double integral_ = 0;
  long saturated_ = 0;
};

}  // namespace examples
