// armfit_bench's fitting benchmarks: objective evaluations with 1 and 2 threads, the
// thread pool's overhead, full fits (time, evaluations, peak memory), the choice of
// optimiser, and the convergence of the fitted MAE in the integration tolerance.
#pragma once

#include <string>

namespace armfit_bench {

struct FitBenchOptions {
  std::string subject_file = "data/P1.yaml";
  int batches = 7;          ///< timed batches; medians are reported
  int reps = 100;           ///< objective evaluations per batch
  bool compare_algorithms = true;  ///< Nelder-Mead vs Subplex on generated P1-P4 protocols
  bool tolerance_check = true;     ///< refit at a 10x tighter tolerance
};

/// Runs and prints them. Throws on bad input.
void run_fit_benchmarks(const FitBenchOptions& options);

}  // namespace armfit_bench
