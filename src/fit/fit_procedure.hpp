// The journal's two-stage fitting protocol (sec. 5, 6, 7.4): stage 1 runs the optimiser from
// three seeds (an earlier fit, the physiological seed of sec. 6, all zeros); stage 2 restarts
// it from the best point until the MAE stops changing.
//
// Departure from the journal: its stage 2 stops when the MAE is unchanged in 3 significant
// figures. On data that follow the model exactly that rule stops far above the noise floor
// (docs/model.md, "The journal's stopping rule"), so
// armfit restarts, alternating Nelder-Mead and Subplex, until two restarts in a row improve
// the MAE by less than `restart_rtol` (relative), and reports the restart at which the
// journal's rule would have stopped.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "objective.hpp"
#include "optimizer.hpp"

namespace armfit {

/// The physiological seed of the journal's sec. 6: b_arm = b_m2 = b_lim = 0.5, k_m1 = k_m2 = 90,
/// b_m1 = 0.3, k_lim = 0.2.
PassiveParams<double> physiological_seed();

struct Seed {
  std::string name;               ///< "earlier fit", "physiological", "zeros"
  PassiveParams<double> params{};
};

struct SeedOutcome {
  Seed seed;
  LocalRunResult run;
  /// The run ended more than `local_minimum_margin` above the best seed (the journal's P4 zero
  /// seed): a worse local minimum.
  bool local_minimum = false;
};

struct FitProcedureOptions {
  LocalRunOptions local;
  double restart_rtol = 1e-5;      ///< stage 2 ends when a restart improves the MAE by less
  int max_restarts = 30;
  /// Initial simplex step of the restarts (LocalRunOptions::initial_step): a restart searches
  /// near the best point. (5 %, fminsearch's simplex, ended higher on P1: 0.0081256 vs 0.0081173 rad.)
  double restart_step = 0.25;
  double local_minimum_margin = 0.01;  ///< relative, for SeedOutcome::local_minimum
};

/// Progress: stage (1 or 2), the seed's name or "restart N", evaluations of this run, best
/// MAE of this run.
using FitProgressFunction =
    std::function<void(int stage, const std::string& run, std::size_t evaluations, double best_mae)>;

struct FitOutcome {
  PassiveParams<double> params{};
  double mae = 0;
  std::vector<SeedOutcome> seeds;
  std::vector<LocalRunResult> restarts;
  /// The first restart after which the MAE rounded to 3 significant figures no longer
  /// changed (the journal's stopping rule); -1 if it never held.
  int journal_rule_restart = -1;
  bool interrupted = false;
};

/// Runs both stages. Deterministic for given inputs. When `stop` becomes true the current run
/// ends and the best point reached so far is returned with interrupted = true.
FitOutcome fit_parameters(Objective& objective, const std::vector<Seed>& seeds,
                          const FitProcedureOptions& options, const std::atomic<bool>* stop = nullptr,
                          const FitProgressFunction& progress = {});

/// x rounded to 3 significant figures.
double round_3sf(double x);

}  // namespace armfit
