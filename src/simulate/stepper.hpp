// A stepping interface to the arm for closed-loop control (FES controller prototypes): the
// fitted passive model of armfit/model.hpp in any posture, driven by muscle forces or by
// stimulation through recruitment, activation dynamics and a Hill contractile element
// (armfit/activation.hpp), advanced interval by interval from any state.
//
// Each step integrates with the free-fall simulator's CVODE machinery (Simulator::
// simulate_from): one fixed mode between switching events, every joint-limit, limit-damper
// and tendon-slack event inside the step located and the integrator restarted there, so a
// step is exact over events like a whole free fall. A held excitation (a step's command, a
// ZeroOrderHold) gives the activation its exact exponential and only (theta, theta') are
// integrated; a continuous law commanding stimulation has the two activations integrated
// with them (Simulator::simulate_augmented, four states), the switch of each activation's
// time constant (u = a) located as an event. The contractile force, which depends on the
// muscle's length and velocity, is evaluated inside the integration. Terms reading the
// delayed state (stretch reflex) read a history of the accepted states kept across steps.
//
// Not thread-safe; one Stepper per thread. Internal to the engine (src/simulate).
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <vector>

#include "armfit/activation.hpp"
#include "armfit/model.hpp"
#include "armfit/subject.hpp"
#include "delay_history.hpp"
#include "simulator.hpp"

namespace armfit {

/// What drives the two muscles over one interval (biceps, triceps).
struct MuscleCommand {
  enum class Kind {
    force,        ///< contractile forces F_CE [N], >= 0, applied directly (activation not used)
    stimulation,  ///< stimulation through recruitment and activation dynamics
  };
  Kind kind = Kind::force;
  StimulationUnit unit = StimulationUnit::intensity;  ///< for stimulation
  std::array<double, 2> value{0.0, 0.0};  ///< forces [N] or stimulation ([0, 1] or [us])

  /// Contractile forces F_CE of biceps and triceps [N], >= 0.
  static MuscleCommand forces(double F_biceps, double F_triceps) {
    return {Kind::force, StimulationUnit::intensity, {F_biceps, F_triceps}};
  }
  /// Normalised stimulation intensities in [0, 1] (pulse width q pw_max, then recruitment).
  static MuscleCommand intensity(double q_biceps, double q_triceps) {
    return {Kind::stimulation, StimulationUnit::intensity, {q_biceps, q_triceps}};
  }
  /// Stimulation pulse widths [us], >= 0 (recruitment saturates above pw_saturation).
  static MuscleCommand pulse_width(double pw_biceps_us, double pw_triceps_us) {
    return {Kind::stimulation, StimulationUnit::pulse_width_us, {pw_biceps_us, pw_triceps_us}};
  }
};

/// The stepper's state.
struct StepperState {
  double t = 0;      ///< time [s]
  double theta = 0;  ///< elbow angle [rad]
  double omega = 0;  ///< angular velocity [rad/s]
  std::array<double, 2> activation{0.0, 0.0};  ///< biceps, triceps activation, [0, 1]
};

/// What one step reports, at its end.
struct StepOutput {
  StepperState state;
  MuscleCommand command;                    ///< the command in force at the end of the step
  std::array<double, 2> excitation{0, 0};   ///< recruitment u of a stimulation command (0 for forces)
  std::array<double, 2> F_CE{0, 0};         ///< contractile forces [N]
  TorqueTerms<double> torques{};            ///< every torque term [N m]; tensions F1, F2 [N]
  SimResult sim;                            ///< solver counters and status (over the whole step)
};

/// A continuous state-feedback law u = controller(t, state), or the law a sampled-data
/// controller evaluates at each sampling instant. Under a continuous law, state.activation
/// is the integrated activation (clamped to [0, 1]).
using Controller = std::function<MuscleCommand(double t, const StepperState& state)>;

/// A sampled-data controller: `law` evaluated at t0, t0 + period, t0 + 2 period, ... and its
/// command held in between (zero-order hold). Pass to Stepper::step, which splits its
/// interval at the sampling instants.
class ZeroOrderHold {
 public:
  /// period [s] > 0; the first sample is at the first step's start. Throws
  /// std::invalid_argument for a period that is not positive and finite.
  ZeroOrderHold(Controller law, double period);
  double period() const { return period_; }     ///< the control period [s]
  long samples() const { return evaluations_; }  ///< evaluations of the law so far
  const MuscleCommand& held() const { return held_; }  ///< the command held now

 private:
  friend class Stepper;
  Controller law_;
  double period_;
  std::optional<double> t0_;  // time of sample 0
  long samples_ = 0;      // index of the next sampling instant
  long evaluations_ = 0;
  MuscleCommand held_{};
};

struct StepperOptions {
  double m_load = 0;                ///< hand load [kg], >= 0
  EffectParams<double> effects{};   ///< candidate terms of a diagnosed model (none: the journal's)
  /// Experiment whose per-experiment term parameters apply; the
  /// gravity direction is the posture's, not the experiment's.
  Experiment experiment = Experiment::extension_vertical;
  /// Active parameters of biceps and triceps; empty: default_active_params of the subject.
  std::optional<std::array<MuscleActiveParams<double>, 2>> muscles{};
  SolverOptions solver{};
  /// Under a continuous stimulation law, locate each muscle's u = a crossing (where the
  /// activation's time constant switches) as an event and restart the integrator there.
  /// da/dt is continuous across it (zero on the surface) with a kink; not locating it costs
  /// the integrator's order near the crossing, not the solution's continuity. At a steady
  /// state (a = u) the crossings are of the tolerance's size and each costs a restart.
  bool locate_activation_switches = true;
};

class Stepper {
 public:
  /// The arm of `subject` with the fitted passive parameters (eq. 1-3 of the journal, with
  /// the candidate terms of `options.effects`), the upper arm at `upper_arm_angle` [rad] to
  /// the vertical (0: hanging, pi/2: horizontal; any finite value; the experiments are
  /// posture_angle(Experiment)). Starts at t = 0 at rest at 90 deg, activations 0. Terms
  /// reading the delayed state (stretch reflex) read the states of earlier steps, kept by
  /// the stepper (see set_state). Throws std::invalid_argument naming the field for a
  /// parameter outside its range.
  Stepper(const Subject& subject, const PassiveParams<double>& params, double upper_arm_angle,
          StepperOptions options = {});
  ~Stepper();
  Stepper(const Stepper&) = delete;
  Stepper& operator=(const Stepper&) = delete;

  /// Sets the state (any time). The history of the delayed state is cleared: before s.t the
  /// arm is taken to have been in the state s (theta and theta' constant; at rest when
  /// s.omega = 0, as at a release), so the terms reading the delayed state see the muscles'
  /// lengthening velocities at s for one delay after s.t. Throws std::invalid_argument for a
  /// non-finite value or an activation outside [0, 1].
  void set_state(const StepperState& s);
  const StepperState& state() const { return state_; }

  /// The time and rest angle the candidate terms reading them count from:
  /// default the construction's start, t = 0 and theta = 90 deg; set_state does not move it.
  void set_release(double t_release, double theta_rest);

  /// Advances by dt [s] > 0 with the command held. Events inside are located exactly. On a
  /// solver failure (sim.status != ok) the state is not advanced. Throws
  /// std::invalid_argument for a bad dt or command (negative or non-finite force or
  /// stimulation).
  StepOutput step(double dt, const MuscleCommand& command);

  /// Advances by dt with the continuous feedback law evaluated inside the integration (at
  /// every right-hand side and switching-function evaluation). The kind of command the law
  /// gives at the step's start (one more evaluation there) holds for the step (a change
  /// throws std::invalid_argument):
  /// forces act directly (activations unchanged); stimulation drives the activation
  /// dynamics da_i/dt = (u_i - a_i) / tau(u_i, a_i) (activation_rate), integrated with
  /// (theta, theta') in one four-state system, each a_i = u_i crossing (where tau switches
  /// between tau_act and tau_deact and da/dt, continuous, has a kink) located as an event
  /// (SwitchEvent index switch_count + i) and the integrator restarted there. The error
  /// weights of the activations are 1 / (rtol |a| + atol). Their end values are clamped to
  /// [0, 1] (the excursions are of the order of the tolerance). Anything the law throws is
  /// rethrown here, never across the solver; the state is then not advanced.
  StepOutput step(double dt, const Controller& law);

  /// Advances by dt with a sampled-data controller: at every sampling instant in [t, t + dt)
  /// the law is evaluated on the state there and its command held until the next.
  StepOutput step(double dt, ZeroOrderHold& controller);

  /// The switching events located by the last step, in time order (index < switch_count:
  /// the model's SwitchIndex; switch_count + i: muscle i's activation time constant).
  const std::vector<SwitchEvent>& events() const { return events_; }

  const ArmModel<double>& model() const { return model_; }
  const std::array<MuscleActiveParams<double>, 2>& muscles() const { return muscles_; }

  /// Contractile forces [N] of activations a at (theta, omega).
  ActiveForces<double> contractile_forces(const std::array<double, 2>& a, double theta, double omega) const;
  /// Every torque term at a state with contractile forces fce [N m] (torque_terms_from_state
  /// of armfit/model.hpp), the delayed state from the stepper's history.
  TorqueTerms<double> torques_at(double t, double theta, double omega, const ActiveForces<double>& fce) const;

  /// Delay of the delayed state the model's terms read [s] (0: none).
  double delay() const { return lag_; }
  /// Nodes of the delayed-state history kept (0 after set_state and without delayed terms).
  std::size_t history_size() const { return history_.size(); }

 private:
  StepOutput advance(double dt, const MuscleCommand* held, const Controller* law);
  EffectInputs<double> inputs_at(double t) const;
  // Activations, rates, excitations and forces of the four-state system at (t, y).
  void augmented_at(double t, const double* y, AugmentedEval& out, MuscleCommand* command,
                    std::array<double, 2>* excitation) const;

  ArmModel<double> model_;
  std::array<MuscleActiveParams<double>, 2> muscles_;
  Simulator sim_;
  StepperState state_;
  double t_release_ = 0, theta_rest_ = 0;
  std::vector<SwitchEvent> events_, zoh_events_;
  std::vector<double> grid_;
  Trajectory traj_;
  double lag_ = 0;
  mutable detail::DelayHistory history_;  // look-ups move its search hint
  // What the force functions read during one integration.
  StateForceFunction force_fn_;
  AugmentedFunction aug_fn_;
  const MuscleCommand* cmd_ = nullptr;
  const Controller* law_ = nullptr;
  double t0_ = 0;
  std::array<double, 2> u_{0, 0}, a0_{0, 0};
  bool locate_switches_ = true;
};

}  // namespace armfit
