// The exit-status layer of armfit_cli (apps/cli/exit_codes.hpp): each kind of failure gets
// its documented status and one line "PROGRAM: error: ..." on stderr, and an internal fault
// is never reported as bad input (1).
#include <catch2/catch.hpp>

#include <filesystem>
#include <new>
#include <stdexcept>
#include <string>
#include <system_error>

#include "exit_codes.hpp"
#include "io/input_error.hpp"
#include "pipeline/results_folder.hpp"

namespace {

using namespace armfit_cli;

template <class E>
int status_of(const E& e) {
  return run_guarded("armfit_cli", [&]() -> int { throw e; });
}

}  // namespace

TEST_CASE("exit codes: each kind of failure has its own status", "[cli]") {
  CHECK(run_guarded("armfit_cli", [] { return 0; }) == exit_ok);
  CHECK(run_guarded("armfit_cli", [] { return 130; }) == 130);  // the command's own status passes through
  CHECK(status_of(armfit::InputError("a.yaml", 3, "arm.d11", "must be > 0")) == 1);
  CHECK(status_of(UsageError("--threads: 0 threads requested")) == 2);
  CHECK(status_of(SimulationFailed("simulation failed (too_much_work)")) == 3);
  CHECK(status_of(armfit::ResultsFolderRefused("the results folder is in use")) == 4);
  CHECK(status_of(armfit::ResultsNotWritten("disk full")) == 5);
  CHECK(status_of(std::system_error(std::make_error_code(std::errc::permission_denied), "open")) == 74);
  CHECK(status_of(std::filesystem::filesystem_error("x", std::make_error_code(std::errc::io_error))) == 74);
}

TEST_CASE("exit codes: internal faults are 70, never 1 (bad input)", "[cli]") {
  CHECK(status_of(std::logic_error("broken invariant")) == exit_internal);
  CHECK(status_of(std::invalid_argument("Objective: no configuration to fit")) == exit_internal);
  CHECK(status_of(std::runtime_error("NLopt failed")) == exit_internal);
  CHECK(status_of(std::bad_alloc()) == exit_internal);
  CHECK(run_guarded("armfit_cli", []() -> int { throw 42; }) == exit_internal);
  CHECK(exit_internal == 70);
}

TEST_CASE("exit codes: a failed write of an option's output is that option's bad value", "[cli]") {
  const auto write_fails = [] { throw std::runtime_error("cannot write x/y.csv: Not a directory"); };
  try {
    write_output("--out", write_fails);
    FAIL("write_output swallowed the failure");
  } catch (const armfit::InputError& e) {
    CHECK(e.file() == "--out");
    CHECK(std::string(e.what()).find("cannot write x/y.csv: Not a directory") != std::string::npos);
  }
  // An input error inside stays what it is.
  CHECK_THROWS_AS(write_output("--out", [] { throw armfit::InputError("t.yaml", 1, "gaps", "x"); }),
                  armfit::InputError);
}

TEST_CASE("exit codes: --help documents every status", "[cli]") {
  const std::string help = exit_status_help();
  for (const char* s : {"0 success", "1 bad input", "2 bad command line", "3 simulation failed", "4 results",
                        "5 results not written", "70 internal error", "74 a system call failed", "128 + signal"})
    CHECK(help.find(s) != std::string::npos);
}
