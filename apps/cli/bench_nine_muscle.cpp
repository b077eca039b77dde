#include "bench_nine_muscle.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "nine_muscle/muscle_data.hpp"
#include "nine_muscle/muscle_set.hpp"
#include "nine_muscle/simulator.hpp"

namespace armfit_bench {

namespace nm = armfit::nine_muscle;

void run_nine_muscle_benchmark(int runs) {
  runs = std::max(runs, 21);
  const nm::MuscleData data = nm::read_muscle_data(nm::default_muscle_data_path());
  const nm::NineMuscleModel model = nm::make_nine_muscle_model(data, nm::NinePassiveParams{}, 0.0, 0.0);
  const nm::Start start = nm::relaxed_start(model, 90.0 * M_PI / 180.0);
  std::vector<double> grid;
  for (int i = 0; i <= 400; ++i) grid.push_back(i / 200.0);

  nm::SimulationOptions tight;
  tight.rtol = 1e-11;
  tight.atol = 1e-13;
  tight.force_tol = 0;
  tight.max_steps = 10000000;
  const nm::SimulationResult ref = nm::simulate(model, start, grid, tight);

  fmt::print("nine-muscle 2-s free fall ({} muscles, {} states; arm26 forearm, phi 0, alpha0 90 deg, default "
             "parameters), 200 Hz outputs, median of {} runs, one thread\n",
             model.muscles.size(), model.state_size(), runs);
  fmt::print("reference rtol {:g} atol {:g}: {} steps, {} switches; alpha(2 s) = {:.6f} deg\n", tight.rtol,
             tight.atol, ref.steps, ref.switches, ref.y.back()[0] * 180 / M_PI);
  fmt::print("  {:>7} {:>7} {:>9} {:>3} {:>6} {:>10} {:>7} {:>7} {:>6} {:>7} {:>8} {:>12}\n", "rtol", "atol",
             "force_tol", "q", "solver", "us/run", "steps", "rhs", "jac", "setups", "switches", "max|da| rad");
  struct Choice {
    double rtol, atol, force_tol;
    int q;
    nm::LinearSolver solver;
  };
  // The default first; then the same with the dense solver (same steps, the linear algebra's
  // share), rtol for every state (force_tol 0), and tighter force tolerances.
  const nm::LinearSolver arrow = nm::LinearSolver::block_arrow, dense = nm::LinearSolver::dense;
  const Choice choices[] = {{1e-5, 1e-8, 1e-4, 5, arrow}, {1e-5, 1e-8, 1e-4, 5, dense}, {1e-6, 1e-8, 0, 3, arrow},
                            {1e-6, 1e-8, 0, 5, arrow},    {1e-6, 1e-8, 1e-5, 5, arrow}, {1e-7, 1e-9, 1e-6, 5, arrow}};
  for (const Choice& c : choices) {
    nm::SimulationOptions o;
    o.rtol = c.rtol;
    o.atol = c.atol;
    o.force_tol = c.force_tol;
    o.max_order = c.q;
    o.linear_solver = c.solver;
    nm::NineMuscleSimulator sim(o);
    nm::SimulationResult r = sim.simulate(model, start, grid);  // warm-up
    std::vector<double> us;
    for (int k = 0; k < runs; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      r = sim.simulate(model, start, grid);
      const std::chrono::duration<double, std::micro> dt = std::chrono::steady_clock::now() - t0;
      us.push_back(dt.count());
    }
    std::sort(us.begin(), us.end());
    double err = 0;
    for (std::size_t k = 0; k < grid.size(); ++k) err = std::max(err, std::fabs(r.y[k][0] - ref.y[k][0]));
    fmt::print("  {:>7g} {:>7g} {:>9g} {:>3} {:>6} {:>10.0f} {:>7} {:>7} {:>6} {:>7} {:>8} {:>12.2e}\n", c.rtol,
               c.atol, c.force_tol, c.q, c.solver == arrow ? "arrow" : "dense", us[us.size() / 2], r.steps,
               r.rhs_evals, r.jac_evals, r.linear_setups, r.switches, err);
  }
}

}  // namespace armfit_bench
