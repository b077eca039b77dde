#include "fit/fit_procedure.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace armfit {

PassiveParams<double> physiological_seed() {
  PassiveParams<double> p{};
  p.b_arm = 0.5;
  p.k_m1 = 90;
  p.b_m1 = 0.3;
  p.k_m2 = 90;
  p.b_m2 = 0.5;
  p.k_lim = 0.2;
  p.b_lim = 0.5;
  return p;
}

double round_3sf(double x) {
  if (x == 0 || !std::isfinite(x)) return x;
  const double e = std::floor(std::log10(std::abs(x))) - 2;
  const double f = std::pow(10.0, e);
  return std::round(x / f) * f;
}

FitOutcome fit_parameters(Objective& objective, const std::vector<Seed>& seeds,
                          const FitProcedureOptions& options, const std::atomic<bool>* stop,
                          const FitProgressFunction& progress) {
  if (seeds.empty()) throw std::invalid_argument("fit_parameters: no seed");
  FitOutcome out;
  auto stopped = [&] { return stop && stop->load(); };
  auto run_from = [&](int stage, const std::string& name, const PassiveParams<double>& start,
                      const LocalRunOptions& local) {
    const ProgressFunction report = [&](double best, std::size_t evals) {
      if (progress) progress(stage, name, evals, best);
    };
    LocalRunResult r = minimise(objective, start, local, stop, report);
    if (r.interrupted) out.interrupted = true;
    return r;
  };

  // Stage 1: every seed.
  std::size_t best = 0;
  for (const Seed& s : seeds) {
    SeedOutcome so{s, run_from(1, s.name, s.params, options.local), false};
    out.seeds.push_back(so);
    if (so.run.mae < out.seeds[best].run.mae) best = out.seeds.size() - 1;
    if (stopped()) break;
  }
  const double best_seed_mae = out.seeds[best].run.mae;
  for (SeedOutcome& so : out.seeds)
    so.local_minimum = so.run.mae > best_seed_mae * (1 + options.local_minimum_margin);
  out.params = out.seeds[best].run.params;
  out.mae = best_seed_mae;

  // Stage 2: restarts from the best point until the MAE stops improving. The restarts
  // alternate between the chosen algorithm and the other one (Nelder-Mead and Subplex
  // collapse their simplices differently, so one escapes where the other stalls); the stage
  // ends when two restarts in a row, one of each, improve by less than restart_rtol.
  double previous_3sf = round_3sf(out.mae);
  int stalled = 0;
  for (int k = 1; k <= options.max_restarts && !stopped(); ++k) {
    LocalRunOptions local = options.local;
    local.initial_step = options.restart_step;
    if (k % 2 == 0)
      local.algorithm = local.algorithm == FitAlgorithm::nelder_mead ? FitAlgorithm::subplex : FitAlgorithm::nelder_mead;
    LocalRunResult r = run_from(2, fmt::format("restart {}", k), out.params, local);
    const double before = out.mae;
    out.restarts.push_back(r);
    if (r.mae < out.mae) {
      out.mae = r.mae;
      out.params = r.params;
    }
    const double now_3sf = round_3sf(out.mae);
    if (out.journal_rule_restart < 0 && now_3sf == previous_3sf) out.journal_rule_restart = k;
    previous_3sf = now_3sf;
    stalled = before - out.mae <= options.restart_rtol * before ? stalled + 1 : 0;
    if (stalled >= 2) break;
  }
  return out;
}

}  // namespace armfit
