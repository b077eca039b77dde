// armfit_bench --diagnose: the diagnosis over many random draws of generated protocols, each
// with one hidden catalogue term (or none) at a random magnitude, on random subjects and
// seeds: the confusion matrix, the detection rate against magnitude and the false-positive
// rate on clean data. Minutes of work: a benchmark, not a test.
#pragma once

#include <string>

namespace armfit_bench {

struct DiagnoseBenchOptions {
  int draws_per_effect = 10;  ///< per catalogue term
  int null_draws = 20;        ///< without any hidden term
  unsigned seed = 1;          ///< of the draws (subjects, magnitudes, generator seeds)
  std::string table_file;     ///< when given, the Markdown tables are also written here
  std::string only;           ///< one catalogue name (or "none") to run alone; empty: all
};

void run_diagnose_benchmark(const DiagnoseBenchOptions& options);

}  // namespace armfit_bench
