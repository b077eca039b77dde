# The examples (examples/) built against the installed package, each run as a smoke test:
# fixture armfit_installed installs the build tree into a scratch prefix, armfit_examples
# configures and builds examples/ there, and one test per example runs it.
set(ARMFIT_EXAMPLES_WORK ${CMAKE_CURRENT_BINARY_DIR}/examples_check)
add_test(NAME examples_build
  COMMAND ${CMAKE_COMMAND}
    -DARMFIT_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DEXAMPLES_SOURCE_DIR=${PROJECT_SOURCE_DIR}/examples
    -DWORK_DIR=${ARMFIT_EXAMPLES_WORK}
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/build_examples.cmake)
set_tests_properties(examples_build PROPERTIES FIXTURES_SETUP armfit_examples LABELS "examples;no_asan")

# free_fall: the three experiments of P1 from the journal's Table 3 parameters; each CSV must
# be written whole (header + 401 samples at 200 Hz over 2 s).
add_test(NAME example_free_fall
  COMMAND ${CMAKE_COMMAND} -DEXE=${ARMFIT_EXAMPLES_WORK}/build/free_fall
    "-DARGS=${PROJECT_SOURCE_DIR}/data/P1.yaml;${PROJECT_SOURCE_DIR}/data/P1.table3.yaml;${ARMFIT_EXAMPLES_WORK}/free_fall"
    "-DEXPECT_FILES=${ARMFIT_EXAMPLES_WORK}/free_fall/free_fall_exp1.csv;${ARMFIT_EXAMPLES_WORK}/free_fall/free_fall_exp2.csv;${ARMFIT_EXAMPLES_WORK}/free_fall/free_fall_exp3.csv"
    -DEXPECT_LINES=402
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_example.cmake)
set_tests_properties(example_free_fall PROPERTIES FIXTURES_REQUIRED armfit_examples LABELS "examples;no_asan")
