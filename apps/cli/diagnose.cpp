// armfit_cli diagnose: the fit with the diagnosis of model mismatch, without the MAE
// surfaces unless asked (the diagnosis does not need them; it is the quick way to "what does
// the model leave out?"). There is no separate diagnosis of an earlier fit: the diagnosis
// needs the fit's objective and trials, which a results folder does not hold whole.
#include "commands.hpp"

namespace armfit_cli {

void add_diagnose_options(CLI::App& app, FitCommandOptions& o) {
  add_subject_options(app, o, true,
             "Subject file listing its recordings (YAML, e.g. data/P1.yaml): fits, then diagnoses what "
             "the model leaves out; writes the results folder of `fit`, without the MAE surfaces");
  app.add_flag("--surfaces", o.surfaces, "Also compute and draw the MAE surfaces (as `fit` does)");
}

int run_diagnose_command(FitCommandOptions o) {
  o.no_diagnose = false;
  o.no_surfaces = !o.surfaces;
  return run_fit_command(o);
}

}  // namespace armfit_cli
