#include "exit_codes.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <new>
#include <system_error>

#include "io/input_error.hpp"
#include "pipeline/results_folder.hpp"

namespace armfit_cli {

std::string exit_status_help() {
  return "Exit status: 0 success, 1 bad input file or value, 2 bad command line, 3 simulation failed, 4 results "
         "folder in use by another run or not armfit's, 5 results not written (disk full; earlier results kept), "
         "70 internal error of armfit (please report it), 74 a system call failed (permissions, a vanished "
         "file), 128 + signal when interrupted (130 Ctrl-C, 143 SIGTERM, 129 SIGHUP; partial results written, "
         "an earlier complete result kept).";
}

void write_output(const std::string& option, const std::function<void()>& write) {
  try {
    write();
  } catch (const armfit::InputError&) {
    throw;
  } catch (const std::runtime_error& e) {  // std::filesystem's errors too
    throw armfit::InputError(option, 0, "", e.what());
  }
}

int run_guarded(const std::string& program, const std::function<int()>& command) {
  const auto fail = [&](int status, const std::string& what) {
    fmt::print(stderr, "{}: error: {}\n", program, what);
    return status;
  };
  try {
    return command();
  } catch (const armfit::InputError& e) {
    return fail(exit_input, e.what());
  } catch (const UsageError& e) {
    return fail(exit_usage, e.what());
  } catch (const SimulationFailed& e) {
    return fail(exit_simulation, e.what());
  } catch (const armfit::ResultsFolderRefused& e) {
    return fail(exit_folder_refused, e.what());
  } catch (const armfit::ResultsNotWritten& e) {
    return fail(exit_not_written, e.what());
  } catch (const std::system_error& e) {
    return fail(exit_system, e.what());
  } catch (const std::bad_alloc&) {
    return fail(exit_internal, "out of memory");
  } catch (const std::exception& e) {
    return fail(exit_internal, fmt::format("internal error, please report it: {}", e.what()));
  } catch (...) {
    return fail(exit_internal, "internal error, please report it: an exception of unknown type");
  }
}

}  // namespace armfit_cli
