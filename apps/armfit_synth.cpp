// armfit_synth: `armfit_cli synth` under its own name (the tests, the catalogue and the
// shipped data's provenance call it so).
#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"

int main(int argc, char** argv) {
  using namespace armfit_cli;
  CLI::App app{"armfit_synth: writes synthetic Vicon recordings of the journal's free-fall protocol "
               "(3 experiments x 16 trials) from a hidden truth file, plus generated.yaml (the "
               "manifest; never read by the fit) and recordings.yaml (the recordings: list for the "
               "subject file). The same as `armfit_cli synth`.\n" +
               exit_status_help()};
  app.set_version_flag("--version", version_text(), "Print armfit's version and the libraries' it was built with");
  SynthCommandOptions o;
  add_synth_options(app, o);
  if (const auto status = parse_command_line(app, argc, argv, "armfit_synth")) return *status;
  return run_guarded("armfit_synth", [&] { return run_synth_command(o); });
}
