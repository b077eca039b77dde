find_package(CLI11 REQUIRED)

add_executable(armfit_cli armfit_cli.cpp)
target_link_libraries(armfit_cli PRIVATE armfit::engine armfit_warnings CLI11::CLI11 fmt::fmt)

add_executable(armfit_bench armfit_bench.cpp bench_fit.cpp bench_diagnose.cpp bench_stepper.cpp)
target_link_libraries(armfit_bench PRIVATE armfit::engine armfit_warnings CLI11::CLI11 fmt::fmt)

add_executable(armfit_synth armfit_synth.cpp)
target_link_libraries(armfit_synth PRIVATE armfit::engine armfit_warnings CLI11::CLI11 fmt::fmt)

install(TARGETS armfit_cli armfit_bench armfit_synth RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
