// armfit_cli fit (short form: armfit_cli --subject FILE): the main job.
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <iostream>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "pipeline/subject_fit.hpp"

namespace armfit_cli {

namespace {

std::atomic<bool> interrupt_requested{false};
std::atomic<int> interrupt_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "used in a signal handler");

// The first signal asks the run to stop; a second one ends it at once (the results folder
// is untouched then: the run only ever wrote into its staging folder, which the next run
// removes).
extern "C" void on_interrupt(int sig) {
  int none = 0;
  if (!interrupt_signal.compare_exchange_strong(none, sig)) ::_exit(128 + sig);
  interrupt_requested.store(true);
}

// A pool of thousands of threads is a typo, not a wish; 0 is the default's meaning, not a count.
void check_threads(const FitCommandOptions& o) {
  if (o.threads > 256) throw UsageError(fmt::format("--threads: {} threads requested; at most 256", o.threads));
  if (o.threads_option && o.threads_option->count() > 0 && o.threads == 0)
    throw UsageError("--threads: 0 threads requested; give 1-256 (leave the option out for the hardware's count)");
}

}  // namespace

void add_subject_options(CLI::App& app, FitCommandOptions& o, bool subject_required, const std::string& subject_help) {
  CLI::Option* subject = app.add_option("--subject", o.subject, subject_help);
  if (subject_required) subject->required();
  app.add_option("--out", o.out,
                 "Results folder (default results/<subject>/, the subject's name made one safe folder "
                 "name: no separators, no '..')");
  o.threads_option =
      app.add_option("--threads", o.threads, "Threads for the objective, 1-256 (default: the hardware's)");
}

void add_fit_options(CLI::App& app, FitCommandOptions& o, bool subject_required) {
  add_subject_options(app, o, subject_required,
             "Subject file listing its recordings (YAML, e.g. data/P1.yaml): processes the "
             "recordings, fits the seven passive parameters, predicts the held-out experiment, "
             "diagnoses what the model leaves out and writes params.yaml, result.json, "
             "diagnosis.md, CSVs and figures");
  app.add_option("--model", o.model,
                 "two-muscle: the journal's model (default); nine-muscle: the nine-muscle model of Wojnicz & "
                 "Wittbrodt, Part II (its group parameters; results/<subject>-nine-muscle/ by default)")
      ->check(CLI::IsMember({"two-muscle", "nine-muscle"}));
  app.add_option("--muscle-data", o.muscle_data,
                 "--model nine-muscle: the muscle data file (default: the shipped data/elbow-nine-muscles.yaml)");
  app.add_option("--max-evaluations", o.max_evaluations,
                 "--model nine-muscle: objective evaluations per local run, 10-100000 (default 400)");
  app.add_flag("--no-surfaces", o.no_surfaces, "Skip the MAE surfaces (21 pairs of parameters)");
  app.add_flag("--no-diagnose", o.no_diagnose,
               "Skip the diagnosis of model mismatch (locate, name and model missing physics)");
}

// Ctrl-C (or SIGTERM, SIGHUP) stops the fit at the next evaluation; what was reached is
// written, marked as interrupted, and the exit status is 128 + the signal.
int run_fit_command(const FitCommandOptions& o) {
  check_threads(o);
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sa.sa_flags = SA_RESTART;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
  if (o.model == "nine-muscle") {
    const int status = run_nine_muscle_fit_command(o, &interrupt_requested);
    if (status != exit_ok || !interrupt_requested.load()) return status;
    const int sig = interrupt_signal.load();
    return 128 + (sig ? sig : SIGINT);
  }
  if (!o.muscle_data.empty() || o.max_evaluations)
    throw UsageError("--muscle-data, --max-evaluations: only for --model nine-muscle");
  armfit::SubjectRunOptions ro;
  ro.subject_file = o.subject;
  ro.out_dir = o.out;
  ro.threads = o.threads;
  ro.surfaces = !o.no_surfaces;
  ro.diagnose = !o.no_diagnose;
  ro.stop = &interrupt_requested;
  ro.progress = &std::cout;
  const armfit::SubjectRunSummary s = armfit::run_subject_fit(ro);
  if (s.interrupted) {
    const int sig = interrupt_signal.load();
    fmt::print(stderr, "armfit_cli: interrupted{}; the best parameters reached are in {}/ (marked interrupted){}\n",
               sig ? fmt::format(" (SIG{})", sigabbrev_np(sig)) : std::string(), s.out_dir.string(),
               s.beside_earlier
                   ? fmt::format("; the earlier complete result in {}/ is kept", s.earlier.string())
                   : std::string());
    return 128 + (sig ? sig : SIGINT);
  }
  return exit_ok;
}

}  // namespace armfit_cli
