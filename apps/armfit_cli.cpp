// armfit_cli: the command-line front end. It parses options and calls into the engine.
#include <CLI/CLI.hpp>
#include <signal.h>
#include <unistd.h>
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <atomic>
#include <exception>
#include <iostream>
#include <optional>
#include <string>

#include "armfit/model.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/subject_file.hpp"
#include "pipeline/results_folder.hpp"
#include "pipeline/subject_fit.hpp"
#include "report/trajectory_csv.hpp"
#include "simulate/simulator.hpp"

namespace {

// Exit statuses, stated in --help.
constexpr int exit_ok = 0;
constexpr int exit_input = 1;       // a file or an option value is wrong
constexpr int exit_usage = 2;       // the command line itself is wrong
constexpr int exit_simulation = 3;  // the solver could not simulate
constexpr int exit_folder_refused = 4;  // the results folder is locked by another run, or not armfit's
constexpr int exit_not_written = 5;     // the results could not be written (disk full); earlier ones kept
// Interrupted (SIGINT, SIGTERM, SIGHUP): 128 + the signal, the shell's convention (130 for Ctrl-C).

struct SimulateOptions {
  std::string subject, params, out;
  int experiment = 0;
  double load = 0;
  std::optional<double> theta0;
  double duration = 2.0;
  double rate = 200.0;
  std::string sign;
};

// An elbow angle [rad] lies in [0, pi] (pi: the straight arm). A number above pi but not
// above 180 is most likely degrees typed by habit: the message gives it in radians.
void check_theta0(double theta0) {
  if (!std::isfinite(theta0)) throw armfit::InputError("--theta0", 0, "", "initial angle must be finite");
  if (theta0 >= 0 && theta0 <= M_PI) return;
  std::string reason = fmt::format("{:g} is not a plausible elbow angle (in rad, within [0, pi] = [0, {:.4f}]; pi "
                                   "is the straight arm)",
                                   theta0, M_PI);
  if (theta0 > M_PI && theta0 <= 180)
    reason += fmt::format("; if {:g} is in degrees, give --theta0 {:.4f}", theta0, theta0 * M_PI / 180);
  throw armfit::InputError("--theta0", 0, "", reason);
}

int run_simulate(const SimulateOptions& o) {
  const auto experiment = armfit::experiment_from_number(o.experiment);
  if (!experiment)
    throw armfit::InputError("--experiment", 0, "",
                             fmt::format("unknown experiment {} (expected 1, 2 or 3)", o.experiment));
  if (!(o.load >= 0) || !std::isfinite(o.load))
    throw armfit::InputError("--load", 0, "", "hand load must be a finite number of kg >= 0");
  if (o.load > armfit::max_hand_load_kg)  // the limit of the subject files' loads too
    throw armfit::InputError("--load", 0, "",
                             fmt::format("{:g} is not a plausible value (a hand load in kg, at most {:g}; g or lb "
                                         "instead of kg?)",
                                         o.load, armfit::max_hand_load_kg));
  if (o.theta0) check_theta0(*o.theta0);
  if (!(o.duration > 0) || !std::isfinite(o.duration))
    throw armfit::InputError("--duration", 0, "", "duration must be a positive number of seconds");
  if (!(o.rate > 0) || !std::isfinite(o.rate))
    throw armfit::InputError("--rate", 0, "", "rate must be a positive number of Hz");
  if (o.duration * o.rate > 1e7)
    throw armfit::InputError("--duration", 0, "",
                             fmt::format("{:g} s at {:g} Hz is {:.3g} samples; at most 1e7 are written", o.duration,
                                         o.rate, o.duration * o.rate));

  armfit::LoadedSubject loaded = armfit::load_subject(o.subject);
  for (const auto& w : loaded.warnings) fmt::print(stderr, "warning: {}\n", w);
  if (!o.sign.empty()) {
    try {
      loaded.subject.sign = armfit::parse_muscle_torque_sign(o.sign);
    } catch (const std::invalid_argument& e) {
      throw armfit::InputError("--sign", 0, "", e.what());
    }
  }
  const armfit::ModelParams params = armfit::load_model_params(o.params);  // a final model's terms too
  const armfit::ArmModel<double> model =
      armfit::make_model(loaded.subject, params.passive, *experiment, o.load, params.effects);
  const double theta0 =
      o.theta0.value_or(armfit::nominal_theta0(*experiment, loaded.subject.limits.theta_lim1));

  armfit::Simulator sim;
  armfit::Trajectory traj;
  const armfit::SimResult r = sim.simulate(model, theta0, armfit::uniform_grid(o.duration, o.rate), traj);
  if (!r.ok()) {
    fmt::print(stderr, "armfit_cli: error: simulation failed ({}): {}\n", armfit::to_string(r.status),
               r.message);
    return exit_simulation;
  }
  armfit::write_file_atomically(o.out, armfit::format_simulation_csv(model, traj));
  fmt::print("{}: experiment {}, {} kg, J = {:.4g} kg m^2, theta0 = {:.4f} rad, {} samples, "
             "{} steps, {} switching events -> {}\n",
             loaded.subject.name, o.experiment, o.load, model.J, theta0, traj.t.size(), r.steps,
             r.events, o.out);
  return exit_ok;
}

struct MainOptions {
  std::string subject, out;
  unsigned threads = 0;
  bool no_surfaces = false;
  bool no_diagnose = false;
};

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

// The main job: recordings, fit, held-out prediction, results folder. Ctrl-C (or SIGTERM,
// SIGHUP) stops the fit at the next evaluation; what was reached is written, marked as
// interrupted, and exit status is 128 + the signal.
int run_subject(const MainOptions& o) {
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sa.sa_flags = SA_RESTART;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"armfit: fits a passive musculoskeletal elbow model (Yu & Wilson) to free-fall "
               "recordings of the forearm.\n"
               "Exit status: 0 success, 1 bad input file or value, 2 bad command line, "
               "3 simulation failed, 4 results folder in use by another run or not armfit's, 5 results "
               "not written (disk full; earlier results kept), 128 + signal when interrupted (130 Ctrl-C, "
               "143 SIGTERM, 129 SIGHUP; partial results written, an earlier complete result kept)."};
  app.require_subcommand(0, 1);
  MainOptions mo;
  app.add_option("--subject", mo.subject,
                 "Subject file listing its recordings (YAML, e.g. data/P1.yaml): processes the "
                 "recordings, fits the seven passive parameters, predicts the held-out experiment, "
                 "diagnoses what the model leaves out and writes params.yaml, result.json, "
                 "diagnosis.md, CSVs and figures");
  app.add_option("--out", mo.out,
                 "Results folder (default results/<subject>/, the subject's name made one safe folder "
                 "name: no separators, no '..')");
  CLI::Option* threads_option =
      app.add_option("--threads", mo.threads, "Threads for the objective, 1-256 (default: the hardware's)");
  app.add_flag("--no-surfaces", mo.no_surfaces, "Skip the MAE surfaces (21 pairs of parameters)");
  app.add_flag("--no-diagnose", mo.no_diagnose,
               "Skip the diagnosis of model mismatch (locate, name and model missing physics)");

  SimulateOptions so;
  CLI::App* simulate = app.add_subcommand(
      "simulate", "Simulate one free-fall experiment and write t,theta,omega, the muscle forces and "
                  "torque terms as CSV.");
  simulate->add_option("--subject", so.subject, "Subject file (YAML, e.g. data/P1.yaml)")->required();
  simulate->add_option("--params", so.params, "Passive parameters file (YAML, e.g. data/P1.table3.yaml)")
      ->required();
  simulate->add_option("--experiment", so.experiment,
                       "1: upper arm vertical, 2: horizontal (flexion), 3: leaned 45 deg")
      ->required();
  simulate->add_option("--load", so.load, "Hand load [kg], 0-10")->default_val(0.0);
  simulate->add_option("--out", so.out, "Output CSV file")->required();
  simulate->add_option("--theta0", so.theta0,
                       "Initial elbow angle [rad], 0-pi (pi: straight arm; default: 90 deg for "
                       "experiment 1, theta_lim1 for 2, 45 deg for 3)");
  simulate->add_option("--duration", so.duration, "Simulated time after release [s]")->default_val(2.0);
  simulate->add_option("--rate", so.rate, "Output sample rate [Hz]")->default_val(200.0);
  simulate->add_option("--sign", so.sign,
                       "Muscle torque sign: consistent (virtual work, default) or as_printed "
                       "(eqs. 2, 10, 11 as printed); overrides the subject file");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    fmt::print(stderr, "armfit_cli: error: {}\n", e.what());
    return exit_usage;
  }
  if (mo.threads > 256) {  // a pool of thousands of threads is a typo, not a wish
    fmt::print(stderr, "armfit_cli: error: --threads: {} threads requested; at most 256\n", mo.threads);
    return exit_usage;
  }
  if (threads_option->count() > 0 && mo.threads == 0) {  // 0 is the default's meaning, not a count
    fmt::print(stderr, "armfit_cli: error: --threads: 0 threads requested; give 1-256 (leave the option out "
                       "for the hardware's count)\n");
    return exit_usage;
  }
  try {
    if (*simulate) return run_simulate(so);
    if (!mo.subject.empty()) return run_subject(mo);
    fmt::print(stderr, "armfit_cli: error: give --subject FILE or a subcommand (see --help)\n");
    return exit_usage;
  } catch (const armfit::InputError& e) {
    fmt::print(stderr, "armfit_cli: error: {}\n", e.what());
    return exit_input;
  } catch (const armfit::ResultsFolderRefused& e) {
    fmt::print(stderr, "armfit_cli: error: {}\n", e.what());
    return exit_folder_refused;
  } catch (const armfit::ResultsNotWritten& e) {
    fmt::print(stderr, "armfit_cli: error: {}\n", e.what());
    return exit_not_written;
  } catch (const std::exception& e) {
    fmt::print(stderr, "armfit_cli: error: {}\n", e.what());
    return exit_input;
  }
  return exit_usage;
}
