// The subcommands of armfit_cli, one file each (fit.cpp, diagnose.cpp, simulate.cpp,
// synth.cpp, bench.cpp). Each adds its options to a CLI11 app (a subcommand, or the top
// level of a short form or an alias program) and runs from the parsed options, returning
// its exit status or throwing for run_guarded (exit_codes.hpp) to map.
#pragma once

#include <CLI/CLI.hpp>

#include <atomic>

#include <cstdint>
#include <optional>
#include <string>

#include "bench_diagnose.hpp"

namespace armfit_cli {

// ---- fit (and its short form `armfit_cli --subject FILE`) and diagnose -------------------

struct FitCommandOptions {
  std::string subject, out;
  std::string model = "two-muscle";  ///< fit: two-muscle (the journal's, default) or nine-muscle
  std::string muscle_data;           ///< nine-muscle: the muscle data file (empty: the shipped one)
  std::size_t max_evaluations = 0;   ///< nine-muscle: objective evaluations per local run (0: the default)
  unsigned threads = 0;
  CLI::Option* threads_option = nullptr;  ///< to tell "--threads 0" from the default
  bool no_surfaces = false;
  bool no_diagnose = false;
  bool surfaces = false;  ///< diagnose: draw the MAE surfaces (off by default there)
};

/// --subject (required when `subject_required`, described by `subject_help`), --out, --threads.
void add_subject_options(CLI::App& app, FitCommandOptions& o, bool subject_required, const std::string& subject_help);
/// Those and --model, --muscle-data, --no-surfaces, --no-diagnose.
void add_fit_options(CLI::App& app, FitCommandOptions& o, bool subject_required);
/// The main job: recordings, fit, prediction, diagnosis, results folder (pipeline/subject_fit.hpp).
/// Ctrl-C, SIGTERM, SIGHUP stop it cleanly: exit 128 + signal.
int run_fit_command(const FitCommandOptions& o);
/// fit --model nine-muscle (fit_nine_muscle.cpp): the nine-muscle model's group parameters
/// fitted to the same recordings (pipeline/nine_muscle_run.hpp); `stop` is the interrupt flag.
int run_nine_muscle_fit_command(const FitCommandOptions& o, const std::atomic<bool>* stop);

/// --subject, --out, --threads, --surfaces.
void add_diagnose_options(CLI::App& app, FitCommandOptions& o);
/// The fit with the diagnosis on and, unless --surfaces, without the MAE surfaces.
int run_diagnose_command(FitCommandOptions o);

// ---- simulate ------------------------------------------------------------------------

struct SimulateCommandOptions {
  std::string subject, params, out;
  std::string model = "two-muscle";  ///< two-muscle (default) or nine-muscle
  std::string muscle_data;           ///< nine-muscle: the muscle data file (empty: the shipped one)
  int experiment = 0;
  CLI::Option* experiment_option = nullptr;  ///< given or not
  std::optional<double> phi;                 ///< nine-muscle: upper-arm posture angle [rad] instead of --experiment
  double beta = 0;                           ///< nine-muscle: abduction out of the plane of motion [rad]
  double load = 0;
  std::optional<double> theta0;
  double duration = 2.0;
  double rate = 200.0;
  std::string sign;
  std::string coordinate = "elbow_flex";  ///< STO output: the OpenSim model's elbow coordinate
};

void add_simulate_options(CLI::App& app, SimulateCommandOptions& o);
int run_simulate_command(const SimulateCommandOptions& o);
/// The checks of --load, --theta0, --duration and --rate (InputError naming the option).
void check_simulate_options(const SimulateCommandOptions& o);
/// simulate --model nine-muscle (simulate_nine_muscle.cpp).
int run_nine_muscle_simulate_command(const SimulateCommandOptions& o);

// ---- synth ---------------------------------------------------------------------------

struct SynthCommandOptions {
  std::string subject, truth, out;
  std::uint64_t seed = 1;
  bool quiet = false;
  std::string format = "vicon";
  double angle_rest = 0.5, angle_after = 2.5;
};

void add_synth_options(CLI::App& app, SynthCommandOptions& o);
int run_synth_command(const SynthCommandOptions& o);

// ---- convert -------------------------------------------------------------------------

struct ConvertCommandOptions {
  std::string input, out, to, subject, release, clock = "release";
  std::string time_column, angle_column, time_unit, angle_unit;
};

void add_convert_options(CLI::App& app, ConvertCommandOptions& o);
int run_convert_command(const ConvertCommandOptions& o);

// ---- bench ---------------------------------------------------------------------------

struct BenchCommandOptions {
  std::string subject_file = "data/P1.yaml", params_file = "data/P1.table3.yaml";
  int batches = 7, reps = 200;
  double rtol = 0, atol = 0;  ///< set by add_bench_options to the fit's tolerances
  bool fit = false, fit_full = false, diagnose = false, stepper = false, scaling = false, readers = false;
  bool nine_muscle = false;  ///< --nine-muscle: only the nine-muscle simulator
  armfit_bench::DiagnoseBenchOptions diagnosis;
};

void add_bench_options(CLI::App& app, BenchCommandOptions& o);
int run_bench_command(const BenchCommandOptions& o);

// ---- shared --------------------------------------------------------------------------

/// "armfit 0.1.0" and the libraries' versions (the CMake project's VERSION).
std::string version_text();

/// Parses argv into `app`; --help prints and exits 0, a parse error prints
/// "PROGRAM: error: WHAT" and gives exit_usage. Returns nullopt when the command should run.
std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, const std::string& program);

}  // namespace armfit_cli
