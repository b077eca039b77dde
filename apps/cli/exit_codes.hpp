// The exit statuses of armfit_cli (and its aliases armfit_synth, armfit_bench), and the one
// place that turns an exception into a status and a message. Documented in --help and
// docs/cli.md.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace armfit_cli {

enum ExitStatus : int {
  exit_ok = 0,
  exit_input = 1,           ///< a file or an option value is wrong (InputError)
  exit_usage = 2,           ///< the command line itself is wrong (UsageError, CLI11's parse errors)
  exit_simulation = 3,      ///< the solver could not simulate
  exit_folder_refused = 4,  ///< the results folder is locked by another run, or not armfit's
  exit_not_written = 5,     ///< the results could not be written (disk full); earlier ones kept
  exit_internal = 70,       ///< EX_SOFTWARE: a fault of armfit itself (a bug, or out of memory)
  exit_system = 74,         ///< EX_IOERR: the operating system refused a call (permissions, a vanished file)
};
// Interrupted (SIGINT, SIGTERM, SIGHUP): 128 + the signal, the shell's convention.

/// A command line that parses but makes no sense (e.g. --threads 0): exit_usage.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs `write`, which writes the output named by command-line option `option` atomically
/// (io/atomic_file.hpp): its failure (a folder that does not exist, a file where a folder
/// should be, a full disk) becomes an InputError of that option, exit_input (the bad-input
/// catalogue's status for it); an earlier file of that name is kept.
void write_output(const std::string& option, const std::function<void()>& write);

/// The solver could not simulate what was asked: exit_simulation.
class SimulationFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The statuses as one paragraph, for --help.
std::string exit_status_help();

/// Runs `command` and returns its status; an exception becomes a message
/// "PROGRAM: error: WHAT" on stderr and the status of its type: InputError 1, UsageError 2,
/// SimulationFailed 3, ResultsFolderRefused 4, ResultsNotWritten 5, std::system_error 74, and anything else
/// (std::logic_error, an unexpected std::exception, std::bad_alloc) 70 with a request to
/// report it: never 1, which would blame the user's input for armfit's fault.
int run_guarded(const std::string& program, const std::function<int()>& command);

}  // namespace armfit_cli
