find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 binary for the unit and physics tests; every TEST_CASE becomes a ctest test.
file(GLOB ARMFIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(armfit_tests main.cpp ${ARMFIT_TEST_SOURCES})
target_link_libraries(armfit_tests PRIVATE armfit::engine armfit_warnings Catch2::Catch2 Eigen3::Eigen
  yaml-cpp)
target_compile_definitions(armfit_tests PRIVATE
  ARMFIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ARMFIT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
# Test cases tagged [no_asan] repeat, at many times the cost, paths that other tests take
# under the sanitizers; they get the label no_asan (CI's sanitizer run leaves them out).
catch_discover_tests(armfit_tests TEST_SPEC "~[no_asan]")
catch_discover_tests(armfit_tests TEST_SPEC "[no_asan]" PROPERTIES LABELS no_asan)

# The diagnosis on the demo datasets (data/demo): one test per dataset, label "demo" (each
# runs a full fit and diagnosis, 10-60 s); only those tagged [sanitized] run under the
# sanitizers, the others get the label demo_no_asan (label filters are regular expressions:
# -L demo selects all, -LE no_asan leaves these out).
add_executable(armfit_demo_tests main.cpp demo/test_demo_diagnosis.cpp demo/test_final_model.cpp)
target_link_libraries(armfit_demo_tests PRIVATE armfit::engine armfit_warnings Catch2::Catch2
  nlohmann_json::nlohmann_json)
target_compile_definitions(armfit_demo_tests PRIVATE ARMFIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(armfit_demo_tests TEST_SPEC "[sanitized]" TEST_PREFIX "demo: " PROPERTIES LABELS demo)
catch_discover_tests(armfit_demo_tests TEST_SPEC "~[sanitized]" TEST_PREFIX "demo: " PROPERTIES LABELS demo_no_asan)

# Allocation counting replaces global operator new, so it has a binary of its own.
add_executable(armfit_alloc_tests alloc/main.cpp)
target_link_libraries(armfit_alloc_tests PRIVATE armfit::engine armfit_warnings Catch2::Catch2)
# Not under ASan: its allocator and a replaced global operator new do not mix (ASan reports
# an alloc-dealloc mismatch inside SUNDIALS' vector destruction); label no_asan.
if(ARMFIT_SANITIZE)
  catch_discover_tests(armfit_alloc_tests TEST_PREFIX "alloc: " PROPERTIES LABELS no_asan)
else()
  catch_discover_tests(armfit_alloc_tests TEST_PREFIX "alloc: ")
endif()

if(ARMFIT_BUILD_APPS)
  include(${CMAKE_CURRENT_SOURCE_DIR}/apps_smoke.cmake)
  # The command line's exit-status layer (apps/cli/), label "cli".
  add_executable(armfit_cli_tests main.cpp cli/test_exit_codes.cpp)
  target_link_libraries(armfit_cli_tests PRIVATE armfit_commands armfit_warnings Catch2::Catch2)
  catch_discover_tests(armfit_cli_tests TEST_PREFIX "cli: " PROPERTIES LABELS cli)
endif()

# A candidate term is named by its own header and the registry only (armfit/terms/).
add_test(NAME terms_named_once
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/terms_named_once.cmake)

# Engine headers include each other by relative paths (they install under armfit/engine/).
add_test(NAME engine_includes_relative
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/engine_includes_relative.cmake)

# An outside project builds against the installed package (find_package(armfit CONFIG)).
add_test(NAME install_and_consume
  COMMAND ${CMAKE_COMMAND}
    -DARMFIT_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_check
    -DSUBJECT=${PROJECT_SOURCE_DIR}/data/P1.yaml
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)

# The API reference builds without a doxygen warning (docs/Doxyfile).
find_program(DOXYGEN_EXECUTABLE doxygen)
if(DOXYGEN_EXECUTABLE)
  add_test(NAME doxygen_no_warnings
    COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/doxygen -P ${CMAKE_CURRENT_SOURCE_DIR}/doxygen_no_warnings.cmake)
  set_tests_properties(doxygen_no_warnings PROPERTIES LABELS no_asan)
else()
  message(STATUS "doxygen not found: the test doxygen_no_warnings is left out")
endif()

# The examples, built against the installed package and run (tests/examples.cmake).
include(${CMAKE_CURRENT_SOURCE_DIR}/examples.cmake)

# The independent generator's physics checks and harness smoke run (label independent).
add_subdirectory(independent)

# The C3D reader against ezc3d (tests/c3d, label c3d).
add_subdirectory(c3d)

# Hardening: the bad-input catalogue, kill, determinism and valgrind tests.
if(ARMFIT_BUILD_APPS)
  include(${CMAKE_CURRENT_SOURCE_DIR}/hardening.cmake)
endif()

# The nine-muscle data (data/elbow-nine-muscles.yaml) against its own tabulated lengths and
# moment arms (path derivative and central differences, within 1e-4 m), and the reading of the
# rheological chain (docs/rheological-chain.md) against a direct integration: Python tools in
# tools/ (numpy, scipy, PyYAML from PyPI), label "tools", not under the sanitizers.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND NOT ARMFIT_SANITIZE)
  add_test(NAME "tools: nine-muscle data agrees with its own lengths and moment arms"
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/nine_muscle_check.py)
  add_test(NAME "tools: the rheological chain's state space gives eq. 7's form"
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/rheological_chain_check.py --no-sympy)
  set_tests_properties("tools: nine-muscle data agrees with its own lengths and moment arms"
    "tools: the rheological chain's state space gives eq. 7's form" PROPERTIES LABELS "tools;no_asan"
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endif()
