// armfit_cli fit --model nine-muscle: the nine-muscle model's group parameters fitted to the
// subject's recordings (pipeline/nine_muscle_run.hpp).
#include <fmt/format.h>

#include <iostream>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "pipeline/nine_muscle_run.hpp"

namespace armfit_cli {

int run_nine_muscle_fit_command(const FitCommandOptions& o, const std::atomic<bool>* stop) {
  if (o.no_surfaces || o.no_diagnose)
    throw UsageError("--no-surfaces and --no-diagnose: only for --model two-muscle (the nine-muscle fit draws no "
                     "MAE surfaces and runs no diagnosis)");
  if (o.max_evaluations && (o.max_evaluations < 10 || o.max_evaluations > 100000))
    throw UsageError(fmt::format("--max-evaluations: {} is outside 10-100000", o.max_evaluations));
  armfit::NineMuscleRunOptions ro;
  if (o.max_evaluations) ro.max_evaluations = o.max_evaluations;
  ro.subject_file = o.subject;
  ro.out_dir = o.out;
  ro.muscle_data = o.muscle_data;
  ro.threads = o.threads;
  ro.stop = stop;
  ro.progress = &std::cout;
  const armfit::NineMuscleRunSummary s = armfit::run_nine_muscle_fit(ro);
  if (s.interrupted)
    fmt::print(stderr, "armfit_cli: interrupted; the best parameters reached are in {}/ (marked interrupted){}\n",
               s.out_dir.string(),
               s.beside_earlier ? fmt::format("; the earlier complete result in {}/ is kept", s.earlier.string())
                                : std::string());
  return exit_ok;
}

}  // namespace armfit_cli
