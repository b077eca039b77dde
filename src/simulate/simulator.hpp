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
// model on a two-state system. simulate_augmented integrates two more states with the arm
// (the muscles' activations under a continuous stimulation law) on a second CVODE instance
// of size 4, made at its first use.
//
// One Simulator owns one CVODE instance and is reused for any number of simulations: after
// the first, a simulation allocates nothing (CVodeReInit, preallocated buffers). It is not
// thread-safe; use one per thread.
#pragma once

#include <array>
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

/// Sampled trajectory: theta [rad], theta' [rad/s] at each grid time [s]; z, the augmented
/// states (simulate_augmented only, empty otherwise).
struct Trajectory {
  std::vector<double> t, theta, omega;
  std::array<std::vector<double>, 2> z;
};

/// Active contractile forces as functions of time [N]; empty for passive movement.
using ActiveForceFunction = std::function<ActiveForces<double>(double t)>;

/// Active contractile forces as functions of time and state (theta [rad], theta' [rad/s]) [N]:
/// a contractile element whose force depends on muscle length and velocity, or a continuous
/// feedback controller. Called inside the integration (right-hand side, switching functions).
using StateForceFunction = std::function<ActiveForces<double>(double t, double theta, double omega)>;

/// What an AugmentedFunction gives at one state.
struct AugmentedEval {
  ActiveForces<double> fce{};          ///< contractile forces [N]
  std::array<double, 2> rate{0, 0};    ///< dz_i/dt of the augmented states
  /// Switching functions of the augmented states: the integration is stopped where one
  /// crosses zero, the crossing located like the model's and recorded as an event of index
  /// switch_count + i, and CVODE restarted there (for a right-hand side that is continuous
  /// but not smooth across the surface, e.g. a time constant that switches).
  std::array<double, 2> switching{1, 1};
};

/// The contractile forces, the rates of two augmented states z and their switching
/// functions at time t [s] and state y = (theta [rad], theta' [rad/s], z_1, z_2). Called
/// inside the integration (right-hand side, switching functions); whatever it throws is
/// rethrown by simulate_augmented once CVODE has returned.
using AugmentedFunction = std::function<void(double t, const double* y, AugmentedEval& out)>;

namespace detail {
class DelayHistory;
}

/// Where simulate_from starts: any state, with the inputs of the candidate terms that read
/// the time since the release and the rest angle.
struct StartState {
  double theta = 0;       ///< elbow angle [rad]
  double omega = 0;       ///< angular velocity [rad/s]
  double t_release = 0;   ///< time of the release [s] (EffectInputs::t counts from it), <= t_grid[0]
  double theta_rest = 0;  ///< rest angle of the terms that read it [rad]
  std::array<double, 2> z{0, 0};  ///< augmented states at t_grid[0] (simulate_augmented)
  /// For terms reading the delayed state: the accepted states before t_grid[0], which the
  /// simulation reads and extends with its own (simulate/delay_history.hpp). Empty, it is
  /// started at t_grid[0] with the start state as the constant state before it (at rest
  /// for omega 0); otherwise its last node must be at t_grid[0]. nullptr: the simulation
  /// keeps its own, and the start must be the release from rest.
  detail::DelayHistory* history = nullptr;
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
  /// (invalid_input) unless start.history gives their history before t_grid[0] or the start
  /// is the release from rest (omega 0, t_release == t_grid[0]).
  SimResult simulate_from(const ArmModel<double>& model, const StartState& start,
                          const std::vector<double>& t_grid, Trajectory& out,
                          const StateForceFunction* active = nullptr);

  /// As simulate_from, with two more states z integrated with (theta, theta'): the state
  /// y = (theta, theta', z_1, z_2) obeys theta'' = eq. 1 with the contractile forces of `f`,
  /// z_i' = f's rate_i; f's switching functions are located as events besides the model's
  /// (index switch_count + i). The error weights of z are 1 / (rtol |z_i| + atol), as the
  /// mechanical states'. out.z holds z at every grid time. With the Newton methods the
  /// Jacobian is by forward differences (f is a black box). Throws what f throws.
  SimResult simulate_augmented(const ArmModel<double>& model, const StartState& start,
                               const std::vector<double>& t_grid, Trajectory& out,
                               const AugmentedFunction& f);

  /// The switching events located by the last simulate() call, in time order.
  const std::vector<SwitchEvent>& events() const;

  const SolverOptions& options() const;

 private:
  SimResult run(const ArmModel<double>& model, const StartState& start,
                const std::vector<double>& t_grid, Trajectory& out, bool augmented);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A uniform time grid 0, 1/rate, ..., up to and including duration [s].
std::vector<double> uniform_grid(double duration, double rate_hz);

}  // namespace armfit
