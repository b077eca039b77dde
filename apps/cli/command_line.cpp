#include <fmt/format.h>

#include <cstdio>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "report/fit_report.hpp"

#ifndef ARMFIT_VERSION
#error "ARMFIT_VERSION (the CMake project's VERSION) must be defined by the build"
#endif

namespace armfit_cli {

std::string version_text() {
  // armfit_version() reads "armfit X; SUNDIALS Y; ...": the libraries are what follows.
  const std::string all = armfit::armfit_version();
  const std::size_t cut = all.find("; ");
  return fmt::format("armfit {}\nbuilt with {}", ARMFIT_VERSION, cut == std::string::npos ? all : all.substr(cut + 2));
}

std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, const std::string& program) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    fmt::print(stderr, "{}: error: {}\n", program, e.what());
    return exit_usage;
  }
  return std::nullopt;
}

}  // namespace armfit_cli
