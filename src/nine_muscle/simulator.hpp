// Forward dynamics of the nine-muscle elbow (Wojnicz & Wittbrodt, Part II, eq. 3 with the
// chains of eqs. 7-10; armfit/nine_muscle/model.hpp) with SUNDIALS CVODE: BDF, Newton
// iteration, dense matrix and linear solver, the Jacobian by forward-mode automatic
// differentiation of the model's pieces (Eigen::AutoDiffScalar, fixed 10 directions per
// muscle block), CVODE's root finding on the muscles' unclipped tendon forces
// (slack_function) with a mode switch and CVodeReInit at each root.
// docs/nine-muscle-model.md gives the choices and the measured cost.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <vector>

#include "armfit/nine_muscle/model.hpp"

namespace armfit::nine_muscle {

/// The Newton matrix's solver: block elimination of its arrow structure (O(n) per
/// factorisation, block_arrow_solver.hpp) or SUNDIALS' dense LU (O(n^3); the cross-check).
enum class LinearSolver { block_arrow, dense };

/// Tolerances and limits of one simulation. The defaults are for fitting free falls: the
/// angle to about 1e-5 rad over 2 s (a tenth of the recordings' noise; docs/nine-muscle-model.md
/// measures it against a reference at rtol 1e-11).
struct SimulationOptions {
  double rtol = 1e-5;       ///< relative tolerance of alpha and alpha', > 0
  double atol = 1e-8;       ///< absolute tolerance of alpha [rad] and alpha' [rad/s], > 0
  /// The chain states' tolerance as the force its error puts on the elements a mass joins [N]:
  /// u_j gets force_tol / max(K_{j-1}, K_j), u_j' that times the element's rate
  /// sqrt(max(K)/m_j); pure absolute (CVodeWFtolerances). A state's error matters by the force
  /// it makes, and the stiff tendon turns 1e-9 m into 4e-4 N while a belly part needs 1e-6 m for
  /// the same. 0: the chain states get rtol with atol * chain_atol_scale (SVtolerances).
  double force_tol = 1e-4;
  long max_steps = 200000;  ///< CVODE steps allowed for one simulation, > 0
  long max_switches = 100000;  ///< slack/taut switches allowed for one simulation, > 0
  double chain_atol_scale = 1e-2;  ///< [m/rad], > 0: with force_tol = 0, atol of u1..u4 = atol * this
  double chain_velocity_atol_scale = 1e-2;  ///< [m/rad], > 0: with force_tol = 0, atol of u1'..u4' = atol * this
  /// Largest BDF order, 1..5. BDF4 and BDF5 are stable only within 73 and 52 deg of the negative
  /// real axis: fine for the default chains, whose tendon-mass modes are critically damped,
  /// not for lightly damped chains (with tendon damping ratio 0.1 the modes are 84 deg off the
  /// axis and order 3 is the highest that steps past them; docs/nine-muscle-model.md).
  int max_order = 5;
  LinearSolver linear_solver = LinearSolver::block_arrow;
};

struct ExternalInputs {
  std::function<double(double t)> M_ext;                                    ///< external moment [N m]; empty: 0
  std::function<void(double t, InternalForces<double>* P)> internal_forces;  ///< fills muscles.size() entries; empty: passive
};

struct SimulationResult {
  std::vector<double> t;                ///< the requested output times [s]
  std::vector<std::vector<double>> y;   ///< full state at each output time
  std::vector<std::vector<char>> taut;  ///< modes at each output time
  long steps = 0, rhs_evals = 0, jac_evals = 0, switches = 0;
  long linear_setups = 0;        ///< factorisations of the Newton matrix (CVODE's lsetup calls)
  long error_test_failures = 0;  ///< steps rejected by the local error test
  long newton_failures = 0;      ///< steps rejected because Newton's iteration did not converge
  long grazings = 0;                    ///< roots rejected as a grazing touch of zero (mode kept)
  std::vector<double> switch_times;     ///< time of each switch [s]
};

/// A failed simulation (CVODE error, too many steps or switches, a non-finite state, a
/// throwing input function): what() says which.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reusable simulator: keeps its CVODE memory between runs of models of the same state size
/// (CVodeReInit). Not thread-safe; one per thread.
class NineMuscleSimulator {
 public:
  explicit NineMuscleSimulator(const SimulationOptions& opt = {});
  ~NineMuscleSimulator();
  NineMuscleSimulator(const NineMuscleSimulator&) = delete;
  NineMuscleSimulator& operator=(const NineMuscleSimulator&) = delete;

  /// Integrates from start (time t_out[0], state start.y, modes start.taut, lengths
  /// start.l0) and samples the state at each of t_out (non-decreasing, >= 1 entry).
  /// Throws SimulationError or std::invalid_argument.
  SimulationResult simulate(const NineMuscleModel& m, const Start& start, const std::vector<double>& t_out,
                            const ExternalInputs& in = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One simulation with a fresh simulator.
SimulationResult simulate(const NineMuscleModel& m, const Start& start, const std::vector<double>& t_out,
                          const SimulationOptions& opt = {}, const ExternalInputs& in = {});

/// The Jacobian d(rhs)/dy at one state for inputs in (M_ext, internal forces; neither depends
/// on the state), by forward-mode AD of the model's pieces, block by block: muscle i's 8
/// chain rows and its part of the alpha'' row depend only on alpha, alpha' and its own 8
/// states (10 directions); the alpha'' row is assembled as d(N / J_eff) with N and J_eff sums
/// over muscles (as rhs() composes eq. 3), so the cost is O(muscles). Column-major into J
/// (n x n, n = m.state_size()); every entry is written.
void rhs_jacobian(const NineMuscleModel& m, const double* l0, const char* taut, const double* y,
                  const Inputs<double>& in, double* J);

}  // namespace armfit::nine_muscle
