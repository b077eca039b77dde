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

struct SimulationOptions {
  double rtol = 1e-8;       ///< relative tolerance, > 0
  /// Absolute tolerance, > 0, of alpha [rad] and alpha' [rad/s]; the chain states get
  /// atol * chain_atol_scale (u1..u4 [m], u1'..u4' [m/s]): a displacement of a moment arm
  /// (~1e-2 m/rad) times the angle tolerance.
  double atol = 1e-10;
  long max_steps = 200000;  ///< CVODE steps allowed for one simulation, > 0
  long max_switches = 100000;  ///< slack/taut switches allowed for one simulation, > 0
  double chain_atol_scale = 1e-2;  ///< [m/rad], > 0
  /// Largest BDF order, 1..5. 3: the default chains' tendon modes (damping ratio 0.1,
  /// eigenvalues 84 deg from the negative real axis) lie outside the stability sectors of
  /// BDF4 (73 deg) and BDF5 (52 deg) but inside BDF3's (86 deg); with 5, CVODE's error test
  /// keeps failing on them (docs/nine-muscle-model.md: 5090 against 2907 steps).
  int max_order = 3;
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
