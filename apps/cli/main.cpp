// armfit_cli: the command-line front end. One subcommand per job (one file each in
// apps/cli/), one exit-status layer (exit_codes.hpp); `armfit_cli --subject FILE` is the
// short form of `armfit_cli fit --subject FILE`.
#include <string>

#include "commands.hpp"
#include "exit_codes.hpp"

int main(int argc, char** argv) {
  using namespace armfit_cli;
  CLI::App app{"armfit: fits a passive musculoskeletal elbow model (Yu & Wilson) to free-fall "
               "recordings of the forearm.\n"
               "Commands: fit (short form: armfit_cli --subject FILE), diagnose, simulate, convert, synth, bench; "
               "`armfit_cli COMMAND --help` lists a command's options.\n" +
               exit_status_help()};
  app.set_version_flag("--version", version_text(), "Print armfit's version and the libraries' it was built with");
  app.require_subcommand(0, 1);

  FitCommandOptions short_form;
  add_fit_options(app, short_form, false);

  FitCommandOptions fit_options;
  CLI::App* fit = app.add_subcommand(
      "fit", "Recordings to results: process the recordings, fit the seven passive parameters, predict the "
             "held-out experiment, diagnose what the model leaves out, write the results folder.");
  add_fit_options(*fit, fit_options, true);

  FitCommandOptions diagnose_options;
  CLI::App* diagnose = app.add_subcommand(
      "diagnose", "The fit with the diagnosis of model mismatch (locate, name and model missing physics), "
                  "without the MAE surfaces unless --surfaces; writes the results folder of fit.");
  add_diagnose_options(*diagnose, diagnose_options);

  SimulateCommandOptions simulate_options;
  CLI::App* simulate = app.add_subcommand(
      "simulate", "Simulate one free-fall experiment and write t,theta,omega, the muscle forces and "
                  "torque terms as CSV.");
  add_simulate_options(*simulate, simulate_options);

  ConvertCommandOptions convert_options;
  CLI::App* convert = app.add_subcommand(
      "convert", "Write any recording armfit reads (C3D, Vicon CSV, TRC, MOT/STO, angle CSV) as a Vicon-style CSV, "
                 "a t,theta CSV of the elbow angle from its release, TRC, C3D or an OpenSim storage.");
  add_convert_options(*convert, convert_options);

  SynthCommandOptions synth_options;
  CLI::App* synth = app.add_subcommand(
      "synth", "Write synthetic Vicon recordings of the journal's free-fall protocol from a hidden truth file "
               "(also installed as armfit_synth).");
  add_synth_options(*synth, synth_options);

  BenchCommandOptions bench_options;
  CLI::App* bench = app.add_subcommand(
      "bench", "Benchmarks (nothing is asserted): simulator speed per configuration and integration method; "
               "with --fit the fit, with --diagnose the diagnosis (also installed as armfit_bench).");
  add_bench_options(*bench, bench_options);

  if (const auto status = parse_command_line(app, argc, argv, "armfit_cli")) return *status;
  return run_guarded("armfit_cli", [&] {
    if (*fit) return run_fit_command(fit_options);
    if (*diagnose) return run_diagnose_command(diagnose_options);
    if (*simulate) return run_simulate_command(simulate_options);
    if (*convert) return run_convert_command(convert_options);
    if (*synth) return run_synth_command(synth_options);
    if (*bench) return run_bench_command(bench_options);
    if (!short_form.subject.empty()) return run_fit_command(short_form);
    throw UsageError("give --subject FILE or a subcommand (see --help)");
  });
}
