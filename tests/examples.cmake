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

# The figures are checked where gnuplot is installed (the examples draw them through it and
# leave them out, with a warning, where it is not).
find_program(ARMFIT_GNUPLOT gnuplot)

# track_minimum_jerk: PID + feedforward tracking of a 60-deg minimum-jerk movement with
# stimulation at 1 kHz; the example exits non-zero when the RMS error exceeds its bound. The
# CSV: header + 2000 periods over 2 s.
set(example_out ${ARMFIT_EXAMPLES_WORK}/track_minimum_jerk)
set(example_png "")
if(ARMFIT_GNUPLOT)
  set(example_png ${example_out}/track_minimum_jerk.png)
endif()
add_test(NAME example_track_minimum_jerk
  COMMAND ${CMAKE_COMMAND} -DEXE=${ARMFIT_EXAMPLES_WORK}/build/track_minimum_jerk
    "-DARGS=${PROJECT_SOURCE_DIR}/data/P1.yaml;${PROJECT_SOURCE_DIR}/data/P1.table3.yaml;${example_out}"
    "-DEXPECT_FILES=${example_out}/track_minimum_jerk.csv" -DEXPECT_LINES=2001 "-DEXPECT_PNG=${example_png}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_example.cmake)
set_tests_properties(example_track_minimum_jerk PROPERTIES FIXTURES_REQUIRED armfit_examples LABELS "examples;no_asan")

# robust_to_diagnosed_terms: the same controller on a plant with diagnosed terms; the example
# exits non-zero unless the feedback keeps the error within its bound and feedforward alone
# does markedly worse.
set(example_out ${ARMFIT_EXAMPLES_WORK}/robust_to_diagnosed_terms)
set(example_png "")
if(ARMFIT_GNUPLOT)
  set(example_png ${example_out}/robust_to_diagnosed_terms.png)
endif()
add_test(NAME example_robust_to_diagnosed_terms
  COMMAND ${CMAKE_COMMAND} -DEXE=${ARMFIT_EXAMPLES_WORK}/build/robust_to_diagnosed_terms
    "-DARGS=${PROJECT_SOURCE_DIR}/data/P1.yaml;${PROJECT_SOURCE_DIR}/data/P1.table3.yaml;${example_out}"
    "-DEXPECT_FILES=${example_out}/robust_to_diagnosed_terms.csv" -DEXPECT_LINES=2001 "-DEXPECT_PNG=${example_png}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_example.cmake)
set_tests_properties(example_robust_to_diagnosed_terms PROPERTIES FIXTURES_REQUIRED armfit_examples
  LABELS "examples;no_asan")
