find_package(CLI11 REQUIRED)

# The subcommands of armfit_cli (apps/cli/, one file each) and the exit-status layer, shared
# by armfit_cli and its aliases armfit_synth and armfit_bench.
add_library(armfit_commands STATIC
  cli/bench.cpp cli/bench_diagnose.cpp cli/bench_fit.cpp cli/bench_nine_muscle.cpp cli/bench_readers.cpp cli/bench_scaling.cpp cli/bench_stepper.cpp cli/command_line.cpp cli/convert.cpp cli/diagnose.cpp
  cli/exit_codes.cpp cli/fit.cpp cli/fit_nine_muscle.cpp cli/simulate.cpp cli/simulate_nine_muscle.cpp cli/synth.cpp)
target_include_directories(armfit_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(armfit_commands PUBLIC armfit::engine CLI11::CLI11 fmt::fmt PRIVATE armfit_warnings)
# The version of --version: the CMake project's VERSION.
target_compile_definitions(armfit_commands PRIVATE ARMFIT_VERSION="${PROJECT_VERSION}")

add_executable(armfit_cli cli/main.cpp)
target_link_libraries(armfit_cli PRIVATE armfit_commands armfit_warnings)

add_executable(armfit_bench armfit_bench.cpp)
target_link_libraries(armfit_bench PRIVATE armfit_commands armfit_warnings)

add_executable(armfit_synth armfit_synth.cpp)
target_link_libraries(armfit_synth PRIVATE armfit_commands armfit_warnings)

install(TARGETS armfit_cli armfit_bench armfit_synth RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
