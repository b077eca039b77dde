#include "simulate/stepper.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace armfit {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("Stepper: " + what);
}

const char* muscle_name(int i) { return i == 0 ? "biceps" : "triceps"; }

void check_active_params(const MuscleActiveParams<double>& p, int i) {
  const std::string m = std::string("muscles[") + muscle_name(i) + "].";
  const auto& r = p.recruitment;
  require(std::isfinite(r.pw_threshold) && r.pw_threshold >= 0, m + "recruitment.pw_threshold must be >= 0 [us]");
  require(std::isfinite(r.pw_saturation) && r.pw_saturation > r.pw_threshold,
          m + "recruitment.pw_saturation must exceed pw_threshold [us]");
  require(std::isfinite(r.pw_max) && r.pw_max >= r.pw_saturation, m + "recruitment.pw_max must be >= pw_saturation [us]");
  require(std::isfinite(p.activation.tau_act) && p.activation.tau_act > 0, m + "activation.tau_act must be > 0 [s]");
  require(std::isfinite(p.activation.tau_deact) && p.activation.tau_deact > 0, m + "activation.tau_deact must be > 0 [s]");
  const auto& c = p.contraction;
  require(std::isfinite(c.F_max) && c.F_max > 0, m + "contraction.F_max must be > 0 [N]");
  require(std::isfinite(c.l_opt) && c.l_opt > 0, m + "contraction.l_opt must be > 0 [m]");
  require(std::isfinite(c.gamma) && c.gamma > 0, m + "contraction.gamma must be > 0");
  require(std::isfinite(c.v_max) && c.v_max > 0, m + "contraction.v_max must be > 0 [l_opt/s]");
  require(std::isfinite(c.A_f) && c.A_f > 0, m + "contraction.A_f must be > 0");
  require(std::isfinite(c.f_len) && c.f_len > 1, m + "contraction.f_len must be > 1");
}

void check_command(const MuscleCommand& c) {
  for (int i = 0; i < 2; ++i) {
    const double v = c.value[i];
    const std::string m = std::string("command for the ") + muscle_name(i) + " ";
    if (c.kind == MuscleCommand::Kind::force)
      require(std::isfinite(v) && v >= 0, m + "must be a finite force >= 0 N (got " + std::to_string(v) + ")");
    else if (c.unit == StimulationUnit::intensity)
      require(std::isfinite(v) && v >= 0 && v <= 1, m + "must be an intensity in [0, 1] (got " + std::to_string(v) + ")");
    else
      require(std::isfinite(v) && v >= 0, m + "must be a pulse width >= 0 us (got " + std::to_string(v) + ")");
  }
}

}  // namespace

ZeroOrderHold::ZeroOrderHold(Controller law, double period) : law_(std::move(law)), period_(period) {
  if (!(period > 0) || !std::isfinite(period))
    throw std::invalid_argument("ZeroOrderHold: the control period must be positive and finite [s]");
  if (!law_) throw std::invalid_argument("ZeroOrderHold: empty control law");
}

Stepper::Stepper(const Subject& subject, const PassiveParams<double>& params, double upper_arm_angle,
                 StepperOptions options)
    : sim_(options.solver) {
  const auto v = params.as_array();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const ParamSpec& r = passive_parameters[i];
    require(std::isfinite(v[i]) && v[i] >= r.lower && v[i] <= r.upper,
            "passive parameter " + std::string(r.name) + " = " + std::to_string(v[i]) + " is outside [" +
                std::to_string(r.lower) + ", " + std::to_string(r.upper) + "] " + std::string(r.unit));
  }
  require(std::isfinite(upper_arm_angle), "upper_arm_angle must be finite [rad]");
  require(std::isfinite(options.m_load) && options.m_load >= 0, "m_load must be >= 0 [kg]");
  model_ = make_model(subject, params, options.experiment, options.m_load, options.effects);
  model_.upper_arm_angle = upper_arm_angle;
  require(model_.J > 0 && std::isfinite(model_.J), "the moment of inertia J must be positive");
  lag_ = delayed_state_lag(model_.effects);  // throws std::invalid_argument for a bad delay
  locate_switches_ = options.locate_activation_switches;
  muscles_ = options.muscles ? *options.muscles
                             : std::array<MuscleActiveParams<double>, 2>{
                                   default_active_params(Muscle::biceps, subject.arm),
                                   default_active_params(Muscle::triceps, subject.arm)};
  for (int i = 0; i < 2; ++i) check_active_params(muscles_[i], i);
  state_.theta = M_PI / 2;
  theta_rest_ = state_.theta;
  grid_.assign(2, 0.0);
  events_.reserve(16);
  // The contractile forces during an integration: a held command (its activation's exact
  // exponential, or its forces) or a continuous law on the current state.
  force_fn_ = [this](double t, double theta, double omega) {
    if (law_) {
      StepperState s;
      s.t = t;
      s.theta = theta;
      s.omega = omega;
      s.activation = a0_;
      const MuscleCommand c = (*law_)(t, s);
      if (c.kind != MuscleCommand::Kind::force)
        throw std::invalid_argument(
            "Stepper: a continuous control law changed its command from forces to stimulation within a step");
      check_command(c);
      return ActiveForces<double>{c.value[0], c.value[1]};
    }
    if (cmd_->kind == MuscleCommand::Kind::force) return ActiveForces<double>{cmd_->value[0], cmd_->value[1]};
    std::array<double, 2> a;
    for (int i = 0; i < 2; ++i) a[i] = activation_after(muscles_[i].activation, u_[i], a0_[i], t - t0_);
    return contractile_forces(a, theta, omega);
  };
  aug_fn_ = [this](double t, const double* y, AugmentedEval& out) { augmented_at(t, y, out, nullptr, nullptr); };
}

void Stepper::augmented_at(double t, const double* y, AugmentedEval& out, MuscleCommand* command,
                           std::array<double, 2>* excitation) const {
  StepperState s;
  s.t = t;
  s.theta = y[0];
  s.omega = y[1];
  // The law and the contractile element see activations in [0, 1]; the rate is of the
  // integrated value, so an excursion of the order of the tolerance is pulled back.
  s.activation = {std::clamp(y[2], 0.0, 1.0), std::clamp(y[3], 0.0, 1.0)};
  const MuscleCommand c = (*law_)(t, s);
  if (c.kind != MuscleCommand::Kind::stimulation)
    throw std::invalid_argument(
        "Stepper: a continuous control law changed its command from stimulation to forces within a step");
  check_command(c);
  for (int i = 0; i < 2; ++i) {
    const RecruitmentParams<double>& r = muscles_[i].recruitment;
    const double u = recruitment(r, stimulation_pulse_width(r, c.unit, c.value[i]));
    out.rate[i] = activation_rate(muscles_[i].activation, u, y[2 + i]);
    // tau switches where u - a changes sign: da/dt is continuous there (zero) but not smooth.
    out.switching[i] = locate_switches_ ? u - y[2 + i] : 1.0;
    if (excitation) (*excitation)[i] = u;
  }
  out.fce = contractile_forces(s.activation, s.theta, s.omega);
  if (command) *command = c;
}

Stepper::~Stepper() = default;

void Stepper::set_state(const StepperState& s) {
  require(std::isfinite(s.t) && std::isfinite(s.theta) && std::isfinite(s.omega), "state must be finite");
  for (int i = 0; i < 2; ++i)
    require(s.activation[i] >= 0 && s.activation[i] <= 1,
            std::string("activation of the ") + muscle_name(i) + " must be in [0, 1]");
  state_ = s;
  if (t_release_ > s.t) t_release_ = s.t;  // the terms count from a release at or before now
  history_.clear();  // the next step starts it at s, held constant before
}

void Stepper::set_release(double t_release, double theta_rest) {
  require(std::isfinite(t_release) && t_release <= state_.t, "the release must be finite and not after the current time");
  require(std::isfinite(theta_rest), "the rest angle must be finite");
  t_release_ = t_release;
  theta_rest_ = theta_rest;
}

EffectInputs<double> Stepper::inputs_at(double t) const {
  EffectInputs<double> in;
  in.t = t - t_release_;
  in.theta_rest = theta_rest_;
  if (lag_ > 0) {
    if (history_.empty())  // just after set_state: the state held before it
      in.v_delayed = {biceps_path(model_.arm, state_.theta).dl * state_.omega,
                      triceps_path(model_.arm, state_.theta).dl * state_.omega};
    else
      in.v_delayed = history_.lengthening_velocities(model_.arm, t - lag_);
  }
  return in;
}

ActiveForces<double> Stepper::contractile_forces(const std::array<double, 2>& a, double theta, double omega) const {
  return {contractile_force_at(muscles_[0].contraction, Muscle::biceps, model_.arm, a[0], theta, omega),
          contractile_force_at(muscles_[1].contraction, Muscle::triceps, model_.arm, a[1], theta, omega)};
}

TorqueTerms<double> Stepper::torques_at(double t, double theta, double omega, const ActiveForces<double>& fce) const {
  return torque_terms_from_state(model_, theta, omega, fce, inputs_at(t));
}

StepOutput Stepper::step(double dt, const MuscleCommand& command) {
  check_command(command);
  return advance(dt, &command, nullptr);
}

StepOutput Stepper::step(double dt, const Controller& law) {
  require(static_cast<bool>(law), "empty control law");
  return advance(dt, nullptr, &law);
}

StepOutput Stepper::step(double dt, ZeroOrderHold& zoh) {
  require(dt > 0 && std::isfinite(dt), "the step dt must be positive and finite [s]");
  const double t_end = state_.t + dt;
  if (!zoh.t0_) zoh.t0_ = state_.t;
  // Instants within this fraction of a period of each other are one (rounding of k period).
  const double eps = 1e-9 * zoh.period_;
  StepOutput total;
  bool first = true;
  std::vector<SwitchEvent>& all_events = zoh_events_;  // capacity kept across steps
  all_events.clear();
  while (true) {
    const double t = state_.t;
    // Sample k is due at t0 + k period; a due sample is taken on the state now (instants
    // missed by a set_state that moved the time on are skipped, the law sampled once).
    if (t >= *zoh.t0_ + static_cast<double>(zoh.samples_) * zoh.period_ - eps) {
      zoh.held_ = zoh.law_(t, state_);
      ++zoh.evaluations_;
      check_command(zoh.held_);
      do ++zoh.samples_;
      while (t >= *zoh.t0_ + static_cast<double>(zoh.samples_) * zoh.period_ - eps);
    }
    const double t_next_sample = *zoh.t0_ + static_cast<double>(zoh.samples_) * zoh.period_;
    const double t_stop = t_next_sample < t_end - eps ? t_next_sample : t_end;
    StepOutput piece = advance(t_stop - t, &zoh.held_, nullptr);
    if (first) {
      total = piece;
      first = false;
    } else {
      SimResult sum = total.sim;
      sum.steps += piece.sim.steps;
      sum.rhs_evals += piece.sim.rhs_evals;
      sum.root_evals += piece.sim.root_evals;
      sum.events += piece.sim.events;
      sum.status = piece.sim.status;
      sum.message = piece.sim.message;
      total = piece;
      total.sim = sum;
    }
    all_events.insert(all_events.end(), events_.begin(), events_.end());
    if (!piece.sim.ok()) break;
    if (t_stop >= t_end) {
      state_.t = t_end;  // not a rounding away from the requested end
      total.state.t = t_end;
      break;
    }
  }
  events_.swap(all_events);
  return total;
}

StepOutput Stepper::advance(double dt, const MuscleCommand* held, const Controller* law) {
  require(dt > 0 && std::isfinite(dt), "the step dt must be positive and finite [s]");
  const double t0 = state_.t;
  const double t1 = t0 + dt;
  require(t1 > t0, "the step dt is below the time's resolution");
  // A continuous law commanding stimulation: the four-state system. The kind is the law's
  // at the step's start (the law is evaluated once more for it).
  bool augmented = false;
  if (law) {
    const MuscleCommand c0 = (*law)(t0, state_);
    check_command(c0);
    augmented = c0.kind == MuscleCommand::Kind::stimulation;
  }
  cmd_ = held;
  law_ = law;
  t0_ = t0;
  a0_ = state_.activation;
  const bool stim = held && held->kind == MuscleCommand::Kind::stimulation;
  for (int i = 0; i < 2; ++i)
    u_[i] = stim ? recruitment(muscles_[i].recruitment,
                               stimulation_pulse_width(muscles_[i].recruitment, held->unit, held->value[i]))
                 : 0.0;
  grid_[0] = t0;
  grid_[1] = t1;
  StartState start;
  start.theta = state_.theta;
  start.omega = state_.omega;
  start.t_release = t_release_;
  start.theta_rest = theta_rest_;
  start.z = state_.activation;
  // The delayed look-ups of this step are at t0 - lag or later: older nodes go. What the
  // step appends is taken back if it fails.
  if (lag_ > 0) {
    history_.forget_before(t0 - lag_);
    start.history = &history_;
  }
  const std::size_t history_kept = history_.size();
  StepOutput out;
  if (held) out.command = *held;
  out.excitation = u_;
  struct Reset {  // the force functions read these only during the integration
    Stepper& s;
    std::size_t kept;
    bool done = false;
    ~Reset() {
      s.cmd_ = nullptr;
      s.law_ = nullptr;
      if (!done) s.history_.truncate(kept);
    }
  } reset{*this, history_kept};
  out.sim = augmented ? sim_.simulate_augmented(model_, start, grid_, traj_, aug_fn_)
                      : sim_.simulate_from(model_, start, grid_, traj_, &force_fn_);
  events_.assign(sim_.events().begin(), sim_.events().end());
  if (!out.sim.ok()) {
    out.state = state_;
    return out;
  }
  StepperState next;
  next.t = t1;
  next.theta = traj_.theta[1];
  next.omega = traj_.omega[1];
  if (augmented)
    for (int i = 0; i < 2; ++i) next.activation[i] = std::clamp(traj_.z[i][1], 0.0, 1.0);
  else if (stim)
    for (int i = 0; i < 2; ++i) next.activation[i] = activation_after(muscles_[i].activation, u_[i], a0_[i], dt);
  else
    next.activation = a0_;
  ActiveForces<double> fce;
  if (augmented) {
    const double y[4] = {next.theta, next.omega, traj_.z[0][1], traj_.z[1][1]};
    AugmentedEval e;
    augmented_at(t1, y, e, &out.command, &out.excitation);
    fce = e.fce;
  } else {
    fce = force_fn_(t1, next.theta, next.omega);
  }
  reset.done = true;
  state_ = next;
  out.state = next;
  out.F_CE = {fce.F_CE1, fce.F_CE2};
  out.torques = torques_at(t1, next.theta, next.omega, fce);
  if (law && !augmented) out.command = MuscleCommand::forces(fce.F_CE1, fce.F_CE2);
  return out;
}

}  // namespace armfit
