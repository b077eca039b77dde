// Exact-event simulation of the hybrid arm model with SUNDIALS CVODE.
//
// Between events the right-hand side of one fixed Mode is integrated. CVODE takes one step
// per call (CV_ONE_STEP, stopping exactly at the last grid time); after each step the
// switching functions (armfit/model.hpp) are checked at its end, and a sign change is
// located on CVODE's interpolating polynomial of that step with the secant-Illinois
// iteration CVODE's own root finder uses, to the same tolerance. The mode is updated there
// and the integrator is re-initialised at the root, so no accepted step is used across a
// switch. The output grid is sampled inside each step, from the Hermite polynomial through
// the segment's last three step ends (CVODE's own polynomial in the first steps after a
// restart); the grid does not change the steps taken.
//
// The SUNDIALS objects are of fixed size 2 (sundials_fixed2.hpp): the Debian build of
// SUNDIALS is unoptimised, and its generic vectors and solver modules cost more than the
// model on a two-state system.
//
// One Simulator owns one CVODE instance and is reused for any number of simulations: after
// the first, a simulation allocates nothing (CVodeReInit, preallocated buffers). It is not
// thread-safe; use one per thread.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "armfit/model.hpp"

namespace armfit {

/// Integration method of CVODE (chosen by measurement, see docs/solver-choice.md).
enum class IntegrationMethod {
  adams_fixed_point,  ///< Adams-Moulton with fixed-point iteration: no Jacobian, no matrix
  adams_newton,       ///< Adams-Moulton with Newton iteration and a dense 2x2 solve
  bdf_newton,         ///< BDF with Newton iteration, dense solve, analytic Jacobian
};

struct SolverOptions {
  double rtol = 1e-6;   ///< relative tolerance, > 0
  double atol = 1e-8;   ///< absolute tolerance on theta [rad] and theta' [rad/s], > 0
  IntegrationMethod method = IntegrationMethod::adams_fixed_point;
  long max_steps = 20000;  ///< steps allowed for one simulation, > 0
  int max_events = 1000;   ///< switching events allowed for one simulation, > 0
};

enum class SimStatus {
  ok,
  too_much_work,      ///< more than max_steps steps
  too_many_events,    ///< more than max_events switches (chattering)
  accuracy_failure,   ///< CVODE error-test or convergence failures (CV_ERR_FAILURE, CV_CONV_FAILURE, CV_TOO_MUCH_ACC)
  rhs_failure,        ///< the model returned a non-finite value or an active-force callback threw
  invalid_input,      ///< bad time grid or initial state
  solver_error,       ///< any other SUNDIALS error
};

const char* to_string(SimStatus s);

/// One located switching event.
struct SwitchEvent {
  double t;       ///< time of the root [s]
  int index;      ///< SwitchIndex of the function that crossed zero
  int direction;  ///< +1 increasing, -1 decreasing
};

/// Counters and outcome of one simulation. status != ok is an ordinary result, not an
/// exception: a fit must survive parameter sets on which the solver fails.
struct SimResult {
  SimStatus status = SimStatus::ok;
  std::string message;   ///< human-readable reason when status != ok (SUNDIALS' own text)
  long steps = 0;        ///< internal CVODE steps
  long rhs_evals = 0;    ///< right-hand-side evaluations by the integrator
  long root_evals = 0;   ///< switching-function evaluations (step ends and root searches)
  long events = 0;       ///< switching events located
  bool ok() const { return status == SimStatus::ok; }
};

/// Sampled trajectory: theta [rad], theta' [rad/s] at each grid time [s].
struct Trajectory {
  std::vector<double> t, theta, omega;
};

/// Active contractile forces as functions of time [N]; empty for passive movement.
using ActiveForceFunction = std::function<ActiveForces<double>(double t)>;

/// Active contractile forces as functions of time and state (theta [rad], theta' [rad/s]) [N]:
/// a contractile element whose force depends on muscle length and velocity, or a continuous
/// feedback controller. Called inside the integration (right-hand side, switching functions).
using StateForceFunction = std::function<ActiveForces<double>(double t, double theta, double omega)>;

/// Where simulate_from starts: any state, with the inputs of the candidate terms that read
/// the time since the release and the rest angle.
struct StartState {
  double theta = 0;       ///< elbow angle [rad]
  double omega = 0;       ///< angular velocity [rad/s]
  double t_release = 0;   ///< time of the release [s] (EffectInputs::t counts from it), <= t_grid[0]
  double theta_rest = 0;  ///< rest angle of the terms that read it [rad]
};

class Simulator {
 public:
  explicit Simulator(SolverOptions options = {});
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;
  Simulator(Simulator&&) noexcept;
  Simulator& operator=(Simulator&&) noexcept;

  /// Simulates from rest at theta0 [rad] at time t_grid[0] and samples theta, theta' at every
  /// time of t_grid (strictly increasing). `out` is resized to the grid (its storage reused).
  /// Never throws for solver trouble: see SimResult::status. Throws std::invalid_argument
  /// only for a programming error (empty grid).
  SimResult simulate(const ArmModel<double>& model, double theta0, const std::vector<double>& t_grid,
                     Trajectory& out, const ActiveForceFunction* active = nullptr);

  /// As simulate, from any state: theta, theta' at t_grid[0], with contractile forces that
  /// may depend on the state. Models with terms that read the delayed state are refused
  /// (invalid_input) unless the start is the release from rest (omega 0, t_release ==
  /// t_grid[0]): their history before t_grid[0] is not known.
  SimResult simulate_from(const ArmModel<double>& model, const StartState& start,
                          const std::vector<double>& t_grid, Trajectory& out,
                          const StateForceFunction* active = nullptr);

  /// The switching events located by the last simulate() call, in time order.
  const std::vector<SwitchEvent>& events() const;

  const SolverOptions& options() const;

 private:
  SimResult run(const ArmModel<double>& model, const StartState& start,
                const std::vector<double>& t_grid, Trajectory& out);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A uniform time grid 0, 1/rate, ..., up to and including duration [s].
std::vector<double> uniform_grid(double duration, double rate_hz);

}  // namespace armfit
