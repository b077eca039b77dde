// armfit_cli bench (alias armfit_bench): speed of the simulator (a benchmark, not a test; nothing here asserts).
//
// Per experiment and load: the median wall time of a 2-s simulation on the 200 Hz grid over
// several batches, with CVODE's step, right-hand-side and root-function counts and the
// switching events, at the tolerance the fit uses; then the same totals for each
// integration method, so the choice of method rests on a measurement, and the accuracy
// bought: the largest angle error against a reference at rtol 1e-12 (Adams, same grid).
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "armfit/model.hpp"
#include "bench_diagnose.hpp"
#include "bench_stepper.hpp"
#include "bench_fit.hpp"
#include "bench_nine_muscle.hpp"
#include "bench_readers.hpp"
#include "bench_scaling.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "pipeline/pipeline.hpp"
#include "report/fit_report.hpp"
#include "simulate/simulator.hpp"

namespace armfit_cli {

namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

std::string today() {
  std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d", std::gmtime(&now));
  return buf;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Timing {
  double median_us = 0;
  armfit::SimResult last;
};

// Median over `batches` of the mean time of `reps` simulations.
Timing time_simulation(armfit::Simulator& sim, const armfit::ArmModel<double>& model, double theta0,
                       const std::vector<double>& grid, int batches, int reps) {
  armfit::Trajectory traj;
  Timing t;
  t.last = sim.simulate(model, theta0, grid, traj);  // warm-up
  std::vector<double> per_sim;
  for (int b = 0; b < batches; ++b) {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < reps; ++i) t.last = sim.simulate(model, theta0, grid, traj);
    const std::chrono::duration<double, std::micro> dt = std::chrono::steady_clock::now() - start;
    per_sim.push_back(dt.count() / reps);
  }
  t.median_us = median(per_sim);
  return t;
}

const char* method_name(armfit::IntegrationMethod m) {
  switch (m) {
    case armfit::IntegrationMethod::adams_fixed_point: return "Adams + fixed point";
    case armfit::IntegrationMethod::adams_newton: return "Adams + Newton (dense)";
    case armfit::IntegrationMethod::bdf_newton: return "BDF + Newton (dense, analytic J)";
  }
  return "?";
}

}  // namespace

void add_bench_options(CLI::App& app, BenchCommandOptions& o) {
  o.rtol = armfit::SolverOptions{}.rtol;
  o.atol = armfit::SolverOptions{}.atol;
  app.add_option("--subject", o.subject_file, "Subject file")->capture_default_str();
  app.add_option("--params", o.params_file, "Passive parameters file")->capture_default_str();
  app.add_option("--batches", o.batches, "Timed batches (the median is reported)")->capture_default_str();
  app.add_option("--reps", o.reps, "Simulations per batch")->capture_default_str();
  app.add_option("--rtol", o.rtol, "Relative tolerance")->capture_default_str();
  app.add_option("--atol", o.atol, "Absolute tolerance")->capture_default_str();
  app.add_flag("--fit", o.fit, "Also the fitting benchmarks: objective with 1 and 2 threads, full fits, peak memory");
  app.add_flag("--fit-full", o.fit_full,
               "--fit plus the optimiser comparison on generated P1-P4 protocols and the tolerance check");
  app.add_flag("--diagnose", o.diagnose,
               "Only the diagnosis benchmark: random draws with one hidden catalogue term (or none), "
               "confusion matrix, detection rate and false positives (about 20 s per draw)");
  app.add_option("--draws", o.diagnosis.draws_per_effect, "--diagnose: draws per catalogue term")->capture_default_str();
  app.add_option("--null-draws", o.diagnosis.null_draws, "--diagnose: draws without a hidden term")->capture_default_str();
  app.add_option("--draw-seed", o.diagnosis.seed, "--diagnose: seed of the draws")->capture_default_str();
  app.add_option("--only", o.diagnosis.only, "--diagnose: one catalogue term (or none) alone");
  app.add_option("--table", o.diagnosis.table_file, "--diagnose: also write the Markdown tables to this file");
  app.add_flag("--scaling", o.scaling,
               "Only the scaling benchmark: fit and diagnosis time against the number of trials, of fitted "
               "configurations and the recording length (1x, 2x, 4x; generated P1 protocols, a few minutes)");
  app.add_flag("--readers", o.readers,
               "Only the recording readers: a 10-s, 40-marker, 200 Hz trial parsed as C3D (each processor type, "
               "float and integer), Vicon CSV and TRC");
  app.add_flag("--nine-muscle", o.nine_muscle,
               "Only the nine-muscle simulator: a 2-s passive free fall at several tolerances (median of --batches "
               "runs, at least 21), with CVODE's counts and the error against a tight reference");
  app.add_flag("--stepper", o.stepper,
               "Only the stepper benchmarks: a 1-ms control step with stimulation and activation, a 10-s "
               "closed loop at 1 kHz, the continuous 4-state mode against the held mode, and the stepped free "
               "fall (without and with a stretch reflex) against the simulator");
}

int run_bench_command(const BenchCommandOptions& o) {
  if (o.stepper) return armfit_bench::run_stepper_benchmarks(o.subject_file, o.params_file);
  if (o.nine_muscle) {
    fmt::print("armfit_bench {} | {} | {} hardware threads | {}\n", today(), cpu_model(),
               std::thread::hardware_concurrency(), armfit::sundials_build());
    armfit_bench::run_nine_muscle_benchmark(std::max(o.batches, 21));
    return exit_ok;
  }
  if (o.readers) {
    fmt::print("armfit_bench {} | {} | {} hardware threads\n", today(), cpu_model(), std::thread::hardware_concurrency());
    armfit_bench::run_reader_benchmark();
    return exit_ok;
  }
  if (o.scaling) {
    fmt::print("armfit_bench {} | {} | {} hardware threads | {}\n", today(), cpu_model(),
               std::thread::hardware_concurrency(), armfit::sundials_build());
    armfit_bench::run_scaling_benchmark({});
    return exit_ok;
  }
  if (o.diagnose) {
    fmt::print("armfit_bench {} | {} | {} hardware threads\n", today(), cpu_model(), std::thread::hardware_concurrency());
    armfit_bench::run_diagnose_benchmark(o.diagnosis);
    return exit_ok;
  }
  // The subject as the fit reads it (its fit section's torque sign applied).
  const armfit::SubjectInput input = armfit::read_subject_input(o.subject_file);
  const armfit::LoadedSubject& loaded = input.loaded;
  const armfit::PassiveParams<double> params = armfit::load_params(o.params_file);
  const std::vector<double> grid = armfit::uniform_grid(2.0, 200.0);

  fmt::print("armfit_bench {} | {} | {} hardware threads | {} | {}\n", today(), cpu_model(),
             std::thread::hardware_concurrency(), o.subject_file, armfit::sundials_build());
  fmt::print("2-s simulations at 200 Hz, rtol {:g}, atol {:g}, median of {} batches x {} runs\n\n", o.rtol,
             o.atol, o.batches, o.reps);

  // The nine configurations, and the reference trajectories the accuracy is measured by.
  struct Config {
    int experiment;
    double load;
    armfit::ArmModel<double> model;
    double theta0;
    armfit::Trajectory reference;
  };
  std::vector<Config> configs;
  {
    armfit::SolverOptions tight;
    tight.rtol = 1e-12;
    tight.atol = 1e-14;
    tight.max_steps = 10000000;
    armfit::Simulator ref_sim(tight);
    for (int e = 1; e <= 3; ++e) {
      for (double load : {0.0, 1.0, 2.0}) {
        const auto exp = *armfit::experiment_from_number(e);
        Config c{e, load, armfit::make_model(loaded.subject, params, exp, load),
                 armfit::nominal_theta0(exp, loaded.subject.limits.theta_lim1), {}};
        const armfit::SimResult r = ref_sim.simulate(c.model, c.theta0, grid, c.reference);
        if (!r.ok())
          throw SimulationFailed(fmt::format("reference simulation of experiment {}, {} kg failed: {}", e,
                                               load, r.message));
        configs.push_back(std::move(c));
      }
    }
  }

  const std::vector<armfit::IntegrationMethod> methods = {
      armfit::IntegrationMethod::adams_fixed_point, armfit::IntegrationMethod::adams_newton,
      armfit::IntegrationMethod::bdf_newton};
  for (const auto method : methods) {
    armfit::SolverOptions opt;
    opt.rtol = o.rtol;
    opt.atol = o.atol;
    opt.method = method;
    armfit::Simulator sim(opt);
    fmt::print("{}\n", method_name(method));
    fmt::print("  {:>4} {:>5} {:>10} {:>7} {:>8} {:>8} {:>7}  {}\n", "exp", "load", "us/sim", "steps",
               "rhs", "g evals", "events", "status");
    double total_us = 0, max_error = 0;
    long total_steps = 0, total_rhs = 0, total_events = 0;
    armfit::Trajectory traj;
    for (const Config& c : configs) {
      const Timing t = time_simulation(sim, c.model, c.theta0, grid, o.batches, o.reps);
      fmt::print("  {:>4} {:>5.0f} {:>10.1f} {:>7} {:>8} {:>8} {:>7}  {}\n", c.experiment, c.load,
                 t.median_us, t.last.steps, t.last.rhs_evals, t.last.root_evals, t.last.events,
                 armfit::to_string(t.last.status));
      total_us += t.median_us;
      total_steps += t.last.steps;
      total_rhs += t.last.rhs_evals;
      total_events += t.last.events;
      if (sim.simulate(c.model, c.theta0, grid, traj).ok())
        for (std::size_t k = 0; k < grid.size(); ++k)
          max_error = std::max(max_error, std::fabs(traj.theta[k] - c.reference.theta[k]));
      else
        max_error = INFINITY;
    }
    fmt::print("  all nine configurations: {:.1f} us, {} steps, {} rhs evaluations\n", total_us,
               total_steps, total_rhs);
    fmt::print("  mean {:.1f} us per simulation, {:.2f} us per step, {} switching events; "
               "max |theta - reference| {:.2g} rad\n\n",
               total_us / static_cast<double>(configs.size()),
               total_steps > 0 ? total_us / static_cast<double>(total_steps) : 0.0, total_events, max_error);
  }
  if (o.fit || o.fit_full) {
    armfit_bench::FitBenchOptions fo;
    fo.subject_file = o.subject_file;
    fo.batches = o.batches;
    fo.compare_algorithms = o.fit_full;
    fo.tolerance_check = o.fit_full;
    armfit_bench::run_fit_benchmarks(fo);
  }
  return exit_ok;
}

}  // namespace armfit_cli
