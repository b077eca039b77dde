// armfit_bench: `armfit_cli bench` under its own name (the docs' measurements and CI call it so).
#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"

int main(int argc, char** argv) {
  using namespace armfit_cli;
  CLI::App app{"armfit_bench: simulator speed per experiment and load, and per integration method; the "
               "fitting and diagnosis benchmarks. The same as `armfit_cli bench`.\n" +
               exit_status_help()};
  app.set_version_flag("--version", version_text(), "Print armfit's version and the libraries' it was built with");
  BenchCommandOptions o;
  add_bench_options(app, o);
  if (const auto status = parse_command_line(app, argc, argv, "armfit_bench")) return *status;
  return run_guarded("armfit_bench", [&] { return run_bench_command(o); });
}
