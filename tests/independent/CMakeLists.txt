# The independent generator (tests/independent, Python + NumPy + SciPy from PyPI): its physics
# checks (pytest) and a smoke run of its evaluation harness through armfit_cli. Label
# "independent"; skipped (exit 77) with the reason when the Python modules are missing.
# Not under ASan (label no_asan): nothing here exercises armfit's memory beyond one CLI run.
find_package(Python3 COMPONENTS Interpreter)
set(_indep_dir ${CMAKE_CURRENT_LIST_DIR})
if(Python3_Interpreter_FOUND)
  add_test(NAME "independent: generator physics (pytest)"
    COMMAND ${Python3_EXECUTABLE} ${_indep_dir}/ctest_driver.py pytest)
  set(_indep_tests "independent: generator physics (pytest)")
  if(ARMFIT_BUILD_APPS)
    add_test(NAME "independent: harness smoke (one clean protocol through armfit_cli)"
      COMMAND ${Python3_EXECUTABLE} ${_indep_dir}/ctest_driver.py smoke
              --armfit $<TARGET_FILE:armfit_cli> --work ${CMAKE_CURRENT_BINARY_DIR}/independent_smoke)
    list(APPEND _indep_tests "independent: harness smoke (one clean protocol through armfit_cli)")
    # 8 protocols of P1-P4 (seeds 5, 6: not among those the method was tuned on), 384 trials;
    # measured 95.1 % within one frame (docs/recording-formats.md), asserted >= 90 %.
    add_test(NAME "independent: release from motion alone within one frame (384 trials)"
      COMMAND ${Python3_EXECUTABLE} ${_indep_dir}/ctest_driver.py release
              --armfit $<TARGET_FILE:armfit_cli> --work ${CMAKE_CURRENT_BINARY_DIR}/independent_release
              --seeds 5 6 --subjects P1 P2 P3 P4 --min-share 0.90)
    list(APPEND _indep_tests "independent: release from motion alone within one frame (384 trials)")
  endif()
  set_tests_properties(${_indep_tests} PROPERTIES LABELS "independent;no_asan" SKIP_RETURN_CODE 77
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
else()
  add_test(NAME "independent: generator physics (pytest)"
    COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: no Python 3 interpreter found")
  set_tests_properties("independent: generator physics (pytest)" PROPERTIES LABELS "independent;no_asan"
    SKIP_REGULAR_EXPRESSION "SKIPPED")
endif()
