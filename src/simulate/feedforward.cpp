#include "simulate/feedforward.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace armfit {

DesiredTrajectory minimum_jerk(double theta0, double theta1, double T, double t0) {
  if (!(T > 0) || !std::isfinite(T) || !std::isfinite(theta0) || !std::isfinite(theta1) || !std::isfinite(t0))
    throw std::invalid_argument("minimum_jerk: angles and start must be finite, the duration positive");
  const double d = theta1 - theta0;
  return [=](double t) {
    DesiredState s;
    const double x = (t - t0) / T;
    if (x <= 0) {
      s.theta = theta0;
      return s;
    }
    if (x >= 1) {
      s.theta = theta1;
      return s;
    }
    const double x2 = x * x, x3 = x2 * x;
    s.theta = theta0 + d * x3 * (10 - 15 * x + 6 * x2);
    s.omega = d / T * 30 * x2 * (1 - 2 * x + x2);
    s.alpha = d / (T * T) * 60 * x * (1 - 3 * x + 2 * x2);
    return s;
  };
}

FeedforwardController::FeedforwardController(const ArmModel<double>& model,
                                             const std::array<MuscleActiveParams<double>, 2>& muscles,
                                             DesiredTrajectory desired, FeedforwardOptions options)
    : model_(model), muscles_(muscles), desired_(std::move(desired)), opt_(options) {
  if (!(opt_.co_contraction >= 0 && opt_.co_contraction < 1))
    throw std::invalid_argument("FeedforwardController: co_contraction must be in [0, 1)");
  if (!desired_) throw std::invalid_argument("FeedforwardController: empty desired trajectory");
}

InverseSolution<double> FeedforwardController::inverse_at(double t) const {
  const DesiredState d = desired_(t);
  EffectInputs<double> in;
  in.t = t;
  return inverse_muscle_forces(model_, muscles_, d.theta, d.omega, d.alpha, opt_.co_contraction, in);
}

MuscleCommand FeedforwardController::command(double t, double h) {
  if (!(h > 0) || !std::isfinite(h)) throw std::invalid_argument("FeedforwardController: period must be > 0");
  const InverseSolution<double> target = inverse_at(t + h);
  bool clipped = target.saturated;
  MuscleCommand c;
  c.kind = MuscleCommand::Kind::stimulation;
  c.unit = opt_.unit;
  for (int i = 0; i < 2; ++i) {
    const ActivationParams<double>& act = muscles_[i].activation;
    double u = excitation_for_activation(act, a_[i], target.activation[i], h);
    if (u < 0 || u > 1) clipped = true;
    u = u < 0 ? 0.0 : u > 1 ? 1.0 : u;
    const RecruitmentParams<double>& rec = muscles_[i].recruitment;
    const double pw = pulse_width_for_recruitment(rec, u);
    c.value[i] = opt_.unit == StimulationUnit::pulse_width_us ? pw : pw / rec.pw_max;
    // The excitation the plant will see from that command (recruitment of the pulse width).
    const double u_applied = recruitment(rec, pw);
    a_[i] = activation_after(act, u_applied, a_[i], h);
  }
  if (clipped) ++saturated_;
  return c;
}

Controller FeedforwardController::law(double h) {
  return [this, h](double t, const StepperState&) { return command(t, h); };
}

}  // namespace armfit
