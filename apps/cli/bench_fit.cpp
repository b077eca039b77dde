#include "bench_fit.hpp"

#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

#include "io/subject_file.hpp"
#include "limit_integrator.hpp"
#include "pipeline/pipeline.hpp"
#include "synth/protocol.hpp"
#include "synth/truth_file.hpp"

namespace armfit_bench {

namespace {

using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// A generated protocol of a default truth, through the recordings path, in memory.
armfit::Recordings generated_recordings(const std::string& name, std::uint64_t seed, armfit::LoadedSubject& subject,
                                        armfit::PassiveParams<double>& truth_params) {
  subject = armfit::load_subject("data/" + name + ".yaml");
  const armfit::SyntheticTruth truth = armfit::load_truth("data/synthetic/" + name + ".truth.yaml");
  armfit::GeneratorRun run;
  run.seed = seed;
  const armfit::GeneratedProtocol p =
      armfit::generate_protocol(subject.subject, truth, run, armfit::protocol_options_for(subject.subject));
  truth_params = truth.params;
  return armfit::recordings_from_protocol(subject, p, armfit::recordings_window(subject.fit));
}

// The objective of the fit computed by the limit integrator (limit_integrator.hpp): the same
// targets, models and weighted MAE, one thread.
class LimitObjective {
 public:
  LimitObjective(const armfit::Subject& subject, const std::vector<armfit::FitTarget>& targets)
      : subject_(subject), targets_(targets), theta_(targets.size()) {}

  double operator()(const armfit::PassiveParams<double>& p) {
    double total = 0;
    for (std::size_t i = 0; i < targets_.size(); ++i) {
      const armfit::FitTarget& t = targets_[i];
      const armfit::ArmModel<double> model = armfit::make_model(subject_, p, t.experiment, t.load_kg);
      const LimitResult r = dp_.simulate(model, t.theta0, t.t, theta_[i]);
      total += r.ok ? armfit::configuration_mae(t, theta_[i]) : armfit::failed_simulation_mae;
    }
    return total / static_cast<double>(targets_.size());
  }

  // The largest |theta| difference between the limit's trajectories and the objective's.
  double max_difference(armfit::Objective& objective, const armfit::PassiveParams<double>& p) {
    (*this)(p);
    std::vector<armfit::ConfigurationFit> fits;
    objective.evaluate(p, fits);
    double d = 0;
    for (std::size_t i = 0; i < targets_.size(); ++i)
      for (std::size_t k = 0; k < theta_[i].size(); ++k)
        d = std::max(d, std::abs(theta_[i][k] - fits[i].trajectory.theta[k]));
    return d;
  }

 private:
  const armfit::Subject& subject_;
  const std::vector<armfit::FitTarget>& targets_;
  std::vector<std::vector<double>> theta_;
  DormandPrinceLimit dp_{armfit::SolverOptions{}.rtol, armfit::SolverOptions{}.atol};
};

// Whether the machine gives two cores right now: a fixed amount of arithmetic (no shared
// memory) run on one thread, then on two threads at once; the ratio of the two times is the
// per-thread slowdown, 1.00 when both cores are free. On a shared VM the host can take the
// second vCPU for minutes, and every 2-thread figure of the run shrinks with it.
double two_thread_slowdown() {
  auto work = [] {
    double s = 0;
    for (int i = 0; i < 4000000; ++i) s += std::sin(i * 1e-3) * std::sqrt(i + 1.0);
    return s;
  };
  std::vector<double> ratio;
  for (int rep = 0; rep < 3; ++rep) {
    volatile double mine = 0, theirs = 0;  // each thread its own: the results are kept, not shared
    auto start = clock_type::now();
    mine = work();
    const double one = seconds_since(start);
    start = clock_type::now();
    std::thread other([&theirs, &work] { theirs = work(); });
    mine = work();
    other.join();
    ratio.push_back(seconds_since(start) / one);
    (void)(mine + theirs);  // read once both are done
  }
  return median(ratio);
}

}  // namespace

void run_fit_benchmarks(const FitBenchOptions& o) {
  // The subject's recordings, targets, seeds and fit options as `armfit_cli fit` has them.
  const armfit::SubjectInput input = armfit::read_subject_input(o.subject_file);
  const armfit::LoadedSubject& loaded = input.loaded;
  const armfit::Recordings rec = armfit::recordings_from_files(loaded);
  const armfit::TargetSet targets = armfit::make_target_set(rec, loaded);
  const std::vector<armfit::Seed> seeds = armfit::fit_seeds(input.earlier);
  const armfit::FitProcedureOptions fit_options = armfit::fit_procedure_options(loaded.fit);
  armfit::PassiveParams<double> p = armfit::physiological_seed();

  // 1. One objective evaluation (six 2-s simulations), 1 and 2 threads, alternating batches
  //    so that both see the same machine.
  const double slowdown_before = two_thread_slowdown();
  fmt::print("objective evaluation of {} ({} configurations), median of {} batches x {} evaluations\n",
             loaded.subject.name, targets.fitted.size(), o.batches, o.reps);
  armfit::FitProblem problem1(loaded.subject, targets, 1), problem2(loaded.subject, targets, 2);
  LimitObjective limit(loaded.subject, targets.fitted);
  std::vector<double> t1, t2, tl;
  problem1.objective(p);
  problem2.objective(p);
  limit(p);
  for (int b = 0; b < o.batches; ++b) {
    for (int which = 0; which < 3; ++which) {
      const auto start = clock_type::now();
      if (which < 2) {
        armfit::Objective& obj = which == 0 ? problem1.objective : problem2.objective;
        for (int i = 0; i < o.reps; ++i) obj(p);
      } else {
        for (int i = 0; i < o.reps; ++i) limit(p);
      }
      (which == 0 ? t1 : which == 1 ? t2 : tl).push_back(seconds_since(start) * 1e6 / o.reps);
    }
  }
  const double m1 = median(t1), m2 = median(t2), ml = median(tl);
  fmt::print("  1 thread : {:8.1f} us per evaluation, {:7.0f} simulations/s\n", m1,
             static_cast<double>(targets.fitted.size()) / m1 * 1e6);
  fmt::print("  2 threads: {:8.1f} us per evaluation, {:7.0f} simulations/s, speedup {:.2f}\n", m2,
             static_cast<double>(targets.fitted.size()) / m2 * 1e6, m1 / m2);
  {
    const double d = limit.max_difference(problem1.objective, p);
    fmt::print("  limit (Dormand-Prince 5(4), exact switches, no library, 1 thread): {:8.1f} us per evaluation, "
               "MAE {:.6g} vs {:.6g} rad, largest |theta difference| {:.1e} rad\n",
               ml, limit(p), problem1.objective(p), d);
    fmt::print("  2 threads / limit: {:.2f} (target <= 1.3); 1 thread / limit: {:.2f}\n", m2 / ml, m1 / ml);
    fmt::print("  machine: fixed arithmetic on 2 threads at once took {:.2f}x / {:.2f}x its 1-thread time "
               "before / after the batches (1.00: both cores free)\n",
               slowdown_before, two_thread_slowdown());
  }
  const armfit::PoolOverhead po = armfit::measure_pool_overhead(2, 6, 150.0, 200);
  fmt::print("  pool alone (6 busy tasks of 150 us): {:.1f} us vs {:.1f} us inline, overhead {:.1f} us per call, "
             "worker share {:.2f}\n\n",
             po.pool_us, po.inline_us, po.overhead_us(), po.worker_share);

  // 2. Full fits of the subject (both stages) with its own seeds, as armfit_cli runs them.
  for (unsigned threads : {2u, 1u}) {
    armfit::FitProblem problem(loaded.subject, targets, threads);
    const armfit::FitRun f = armfit::run_fit(problem, seeds, fit_options);
    fmt::print("full fit of {} on {} thread{}: {:.2f} s wall, {} evaluations, {} simulations, MAE {:.6g} rad, "
               "peak RSS so far {:.1f} MB\n",
               loaded.subject.name, threads, threads == 1 ? "" : "s", f.wall_s, problem.objective.counters().evaluations,
               problem.objective.counters().simulations, f.outcome.mae, peak_rss_mb());
  }

  // 3. The MAE of the fit converged in the integration tolerance: refit with rtol and atol
  //    ten times tighter.
  if (o.tolerance_check) {
    double mae[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      armfit::SolverOptions s;
      if (k == 1) {
        s.rtol /= 10;
        s.atol /= 10;
      }
      armfit::FitProblem problem(loaded.subject, targets, 2, s);
      mae[k] = armfit::run_fit(problem, seeds, fit_options).outcome.mae;
      fmt::print("fit at rtol {:g}, atol {:g}: MAE {:.8f} rad\n", s.rtol, s.atol, mae[k]);
    }
    fmt::print("  10x tighter tolerance changes the fitted MAE by {:.2e} rad\n\n", std::abs(mae[1] - mae[0]));
  }

  // 4. Nelder-Mead against Subplex on generated protocols of the four default truths, from
  //    the physiological and zero seeds (no earlier fit: the optimisers start alike).
  if (o.compare_algorithms) {
    fmt::print("optimiser comparison (generated protocols, seed 21, both stages, 2 threads)\n");
    fmt::print("  {:<8} {:>12} {:>12} {:>8} {:>12} {:>8} {:>8}\n", "subject", "MAE truth", "NM MAE", "NM evals",
               "Subplex MAE", "evals", "");
    for (const char* name : {"P1", "P2", "P3", "P4"}) {
      armfit::LoadedSubject subject;
      armfit::PassiveParams<double> truth{};
      const armfit::Recordings generated = generated_recordings(name, 21, subject, truth);
      const armfit::TargetSet generated_targets = armfit::make_target_set(generated, subject);
      double mae[2];
      std::size_t evals[2];
      for (int k = 0; k < 2; ++k) {
        armfit::FitProblem problem(subject.subject, generated_targets, 2);
        armfit::FitProcedureOptions fo = armfit::fit_procedure_options(subject.fit);
        fo.local.algorithm = k == 0 ? armfit::FitAlgorithm::nelder_mead : armfit::FitAlgorithm::subplex;
        mae[k] = armfit::run_fit(problem, armfit::fit_seeds(std::nullopt), fo).outcome.mae;
        evals[k] = problem.objective.counters().evaluations;
      }
      armfit::FitProblem at_truth(subject.subject, generated_targets, 2);
      fmt::print("  {:<8} {:>12.6g} {:>12.6g} {:>8} {:>12.6g} {:>8}\n", name, at_truth.objective(truth), mae[0],
                 evals[0], mae[1], evals[1]);
    }
  }
}

}  // namespace armfit_bench
