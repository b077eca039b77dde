#include "bench_fit.hpp"

#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "fit/fit_procedure.hpp"
#include "fit/objective.hpp"
#include "fit/thread_pool.hpp"
#include "io/subject_file.hpp"
#include "recordings/averaging.hpp"
#include "recordings/quality.hpp"
#include "recordings/session.hpp"
#include "recordings/trial.hpp"
#include "recordings/vicon_csv.hpp"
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

std::vector<armfit::FitTarget> journal_targets(const std::vector<armfit::ConfigurationAverage>& averages) {
  const armfit::FitSettings fs;
  return armfit::make_targets(averages, fs.experiments, fs.loads, fs.window_s, false);
}

// A generated protocol of a default truth, through the recordings path, in memory.
std::vector<armfit::ConfigurationAverage> generated_averages(const std::string& name, std::uint64_t seed,
                                                             armfit::Subject& subject,
                                                             armfit::PassiveParams<double>& truth_params) {
  const armfit::LoadedSubject s = armfit::load_subject("data/" + name + ".yaml");
  const armfit::SyntheticTruth truth = armfit::load_truth("data/synthetic/" + name + ".truth.yaml");
  armfit::GeneratorRun run;
  run.seed = seed;
  const armfit::GeneratedProtocol p =
      armfit::generate_protocol(s.subject, truth, run, armfit::protocol_options_for(s.subject));
  std::vector<armfit::ProcessedTrial> trials;
  for (std::size_t i = 0; i < p.trials.size(); ++i) {
    const auto& rec = p.trials[i];
    const auto f = std::find_if(p.files.begin(), p.files.end(), [&](const auto& x) { return x.name == rec.plan.file_name; });
    trials.push_back(armfit::process_trial(armfit::parse_vicon_csv(f->text, f->name), s.markers, rec.plan.experiment,
                                           rec.plan.load_kg, 2.0));
  }
  armfit::apply_quality_control(trials);
  subject = s.subject;
  truth_params = truth.params;
  return armfit::average_configurations(trials);
}

std::vector<armfit::Seed> journal_seeds() {
  return {{"physiological", armfit::physiological_seed()}, {"zeros", armfit::PassiveParams<double>{}}};
}

}  // namespace

void run_fit_benchmarks(const FitBenchOptions& o) {
  const armfit::LoadedSubject loaded = armfit::load_subject(o.subject_file);
  const armfit::RecordingsResult rec = armfit::process_recordings(loaded, 2.0);
  const std::vector<armfit::FitTarget> targets = journal_targets(rec.averages);
  armfit::PassiveParams<double> p = armfit::physiological_seed();

  // 1. One objective evaluation (six 2-s simulations), 1 and 2 threads, alternating batches
  //    so that both see the same machine.
  fmt::print("objective evaluation of {} ({} configurations), median of {} batches x {} evaluations\n",
             loaded.subject.name, targets.size(), o.batches, o.reps);
  armfit::ThreadPool pool1(1), pool2(2);
  armfit::Objective obj1(loaded.subject, targets, pool1), obj2(loaded.subject, targets, pool2);
  std::vector<double> t1, t2;
  obj1(p);
  obj2(p);
  for (int b = 0; b < o.batches; ++b) {
    for (int which = 0; which < 2; ++which) {
      armfit::Objective& obj = which == 0 ? obj1 : obj2;
      const auto start = clock_type::now();
      for (int i = 0; i < o.reps; ++i) obj(p);
      (which == 0 ? t1 : t2).push_back(seconds_since(start) * 1e6 / o.reps);
    }
  }
  const double m1 = median(t1), m2 = median(t2);
  fmt::print("  1 thread : {:8.1f} us per evaluation, {:7.0f} simulations/s\n", m1,
             static_cast<double>(targets.size()) / m1 * 1e6);
  fmt::print("  2 threads: {:8.1f} us per evaluation, {:7.0f} simulations/s, speedup {:.2f}\n", m2,
             static_cast<double>(targets.size()) / m2 * 1e6, m1 / m2);
  const armfit::PoolOverhead po = armfit::measure_pool_overhead(2, 6, 150.0, 200);
  fmt::print("  pool alone (6 busy tasks of 150 us): {:.1f} us vs {:.1f} us inline, overhead {:.1f} us per call, "
             "worker share {:.2f}\n\n",
             po.pool_us, po.inline_us, po.overhead_us(), po.worker_share);

  // 2. Full fits of the subject (both stages) with its own seeds, as armfit_cli runs them.
  std::vector<armfit::Seed> seeds = journal_seeds();
  if (loaded.fit.earlier_fit) seeds.insert(seeds.begin(), {"earlier fit", armfit::load_params(*loaded.fit.earlier_fit)});
  for (unsigned threads : {2u, 1u}) {
    armfit::ThreadPool pool(threads);
    armfit::Objective obj(loaded.subject, targets, pool);
    const auto start = clock_type::now();
    armfit::FitProcedureOptions fo;
    fo.local.algorithm = loaded.fit.algorithm;
    const armfit::FitOutcome f = armfit::fit_parameters(obj, seeds, fo);
    fmt::print("full fit of {} on {} thread{}: {:.2f} s wall, {} evaluations, {} simulations, MAE {:.6g} rad, "
               "peak RSS so far {:.1f} MB\n",
               loaded.subject.name, threads, threads == 1 ? "" : "s", seconds_since(start), obj.counters().evaluations,
               obj.counters().simulations, f.mae, peak_rss_mb());
  }

  // 3. The MAE of the fit converged in the integration tolerance: refit with rtol and atol
  //    ten times tighter.
  if (o.tolerance_check) {
    armfit::ThreadPool pool(2);
    double mae[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      armfit::SolverOptions s;
      if (k == 1) {
        s.rtol /= 10;
        s.atol /= 10;
      }
      armfit::Objective obj(loaded.subject, targets, pool, s);
      mae[k] = armfit::fit_parameters(obj, seeds, {}).mae;
      fmt::print("fit at rtol {:g}, atol {:g}: MAE {:.8f} rad\n", s.rtol, s.atol, mae[k]);
    }
    fmt::print("  10x tighter tolerance changes the fitted MAE by {:.2e} rad\n\n", std::abs(mae[1] - mae[0]));
  }

  // 4. Nelder-Mead against Subplex on generated protocols of the four default truths.
  if (o.compare_algorithms) {
    fmt::print("optimiser comparison (generated protocols, seed 21, both stages, 2 threads)\n");
    fmt::print("  {:<8} {:>12} {:>12} {:>8} {:>12} {:>8} {:>8}\n", "subject", "MAE truth", "NM MAE", "NM evals",
               "Subplex MAE", "evals", "");
    for (const char* name : {"P1", "P2", "P3", "P4"}) {
      armfit::Subject subject;
      armfit::PassiveParams<double> truth{};
      const auto averages = generated_averages(name, 21, subject, truth);
      armfit::ThreadPool pool(2);
      double mae[2];
      std::size_t evals[2];
      for (int k = 0; k < 2; ++k) {
        armfit::Objective obj(subject, journal_targets(averages), pool);
        armfit::FitProcedureOptions fo;
        fo.local.algorithm = k == 0 ? armfit::FitAlgorithm::nelder_mead : armfit::FitAlgorithm::subplex;
        mae[k] = armfit::fit_parameters(obj, journal_seeds(), fo).mae;
        evals[k] = obj.counters().evaluations;
      }
      armfit::Objective at_truth(subject, journal_targets(averages), pool);
      fmt::print("  {:<8} {:>12.6g} {:>12.6g} {:>8} {:>12.6g} {:>8}\n", name, at_truth(truth), mae[0], evals[0], mae[1],
                 evals[1]);
    }
  }
}

}  // namespace armfit_bench
