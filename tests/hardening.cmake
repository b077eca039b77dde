# Hardening tests (docs/hardening.md): the bad-input catalogue, the kill test, the
# determinism test and the valgrind run. Included from tests/CMakeLists.txt with the apps.
set(ARMFIT_HARDENING_DIR ${CMAKE_CURRENT_BINARY_DIR}/hardening)
file(MAKE_DIRECTORY ${ARMFIT_HARDENING_DIR})

# The bad-input catalogue: one test per case of tests/data/catalogue/cases.txt.
set(ARMFIT_CATALOGUE ${CMAKE_CURRENT_SOURCE_DIR}/data/catalogue/cases.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ARMFIT_CATALOGUE})
file(STRINGS ${ARMFIT_CATALOGUE} catalogue_lines REGEX "^[A-Za-z0-9_]+ +\\|")
foreach(l IN LISTS catalogue_lines)
  string(REGEX MATCH "^[A-Za-z0-9_]+" case "${l}")
  add_test(NAME "catalogue: ${case}"
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_catalogue_case.sh $<TARGET_FILE:armfit_cli>
            ${ARMFIT_CATALOGUE} ${case} ${ARMFIT_HARDENING_DIR}/catalogue ${PROJECT_SOURCE_DIR})
  set_tests_properties("catalogue: ${case}" PROPERTIES LABELS catalogue)
endforeach()

# Killing or interrupting a run at any moment never loses or damages a complete result and
# never mixes two runs' files (tests/kill_test.sh): SIGKILL, and SIGINT (a Ctrl-C), SIGTERM
# and SIGHUP to the whole process group, gnuplot included, each at 20 moments (8 in a
# sanitizer build, whose runs are three times slower), 30 % of them while gnuplot draws. On
# the small subject without surfaces and diagnosis: about 3 s a run, 40-60 s a signal.
if(ARMFIT_SANITIZE)
  set(ARMFIT_KILLS 8)
else()
  set(ARMFIT_KILLS 20)
endif()
foreach(sig KILL INT TERM HUP)
  if(sig STREQUAL "KILL")
    set(name "hardening: SIGKILL at any moment leaves the earlier result or a complete new one")
  else()
    set(name "hardening: SIG${sig} to the process group at any moment keeps the earlier result, the interrupted one beside it")
  endif()
  add_test(NAME "${name}"
    COMMAND ${CMAKE_COMMAND} -E env CMAKE_COMMAND=${CMAKE_COMMAND}
            bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_test.sh $<TARGET_FILE:armfit_cli>
            ${CMAKE_CURRENT_SOURCE_DIR}/data/small/P1_small.yaml ${ARMFIT_HARDENING_DIR}/kill_${sig}
            ${ARMFIT_KILLS} ${sig})
  # Under the sanitizers only SIGINT: SIGTERM and SIGHUP take its path, SIGKILL none of armfit's.
  if(sig STREQUAL "INT")
    set_tests_properties("${name}" PROPERTIES LABELS hardening TIMEOUT 900)
  else()
    set_tests_properties("${name}" PROPERTIES LABELS "hardening;no_asan" TIMEOUT 900)
  endif()
endforeach()

# A full disk (a small tmpfs) at 7 sizes: exit 5, the earlier result intact, nothing left
# beside it. Needs to mount (root, as in CI); skipped with the reason elsewhere.
add_test(NAME "hardening: a full disk leaves the earlier result intact"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/disk_full_test.sh $<TARGET_FILE:armfit_cli>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/small/P1_small.yaml ${ARMFIT_HARDENING_DIR}/disk_full)
set_tests_properties("hardening: a full disk leaves the earlier result intact" PROPERTIES
  LABELS hardening TIMEOUT 600 SKIP_RETURN_CODE 77)

# The same inputs give byte-identical results across runs and thread counts.
add_test(NAME "hardening: identical results across runs and thread counts"
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:armfit_cli> -DSUBJECT=${PROJECT_SOURCE_DIR}/data/P1.yaml
          -DWORK=${ARMFIT_HARDENING_DIR}/determinism -P ${CMAKE_CURRENT_SOURCE_DIR}/determinism.cmake)
# Both determinism tests repeat runs that the rest of the suite already makes once; they are
# left out of the sanitizer run (label no_asan), whose time is CI's largest part.
set_tests_properties("hardening: identical results across runs and thread counts" PROPERTIES
  LABELS "hardening;no_asan" TIMEOUT 900)

# ... and with the diagnosis, on a demo dataset where it accepts a term (refits, screening,
# confidence intervals, figures): three runs of about 10 s.
add_test(NAME "hardening: identical diagnosis across runs and thread counts"
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:armfit_cli>
          -DSUBJECT=${PROJECT_SOURCE_DIR}/data/demo/thixotropy.yaml -DDIAGNOSE=ON
          -DWORK=${ARMFIT_HARDENING_DIR}/determinism_diagnosis -P ${CMAKE_CURRENT_SOURCE_DIR}/determinism.cmake)
set_tests_properties("hardening: identical diagnosis across runs and thread counts" PROPERTIES
  LABELS "hardening;demo;no_asan" TIMEOUT 900)

# valgrind memcheck on a small fit: no error, no definite or indirect leak. Slow (minutes),
# so only with -DARMFIT_VALGRIND_TESTS=ON (CI: .ci/run); not in a sanitizer build.
option(ARMFIT_VALGRIND_TESTS "Add the valgrind memcheck test (label valgrind)" OFF)
if(ARMFIT_VALGRIND_TESTS AND NOT ARMFIT_SANITIZE)
  find_program(ARMFIT_VALGRIND valgrind REQUIRED)
  add_test(NAME "valgrind: memcheck of a small fit"
    COMMAND ${CMAKE_COMMAND} -DVALGRIND=${ARMFIT_VALGRIND} -DCLI=$<TARGET_FILE:armfit_cli>
            -DSUBJECT=${CMAKE_CURRENT_SOURCE_DIR}/data/small/P1_small.yaml
            -DOUT=${ARMFIT_HARDENING_DIR}/valgrind -P ${CMAKE_CURRENT_SOURCE_DIR}/valgrind_fit.cmake)
  set_tests_properties("valgrind: memcheck of a small fit" PROPERTIES LABELS valgrind TIMEOUT 1200)
endif()

if(ARMFIT_SANITIZE)
  # The outside project links the installed, instrumented static engine with plain flags,
  # without the sanitizer runtime, so it cannot link; the installed package is tested in the
  # normal build.
  set_tests_properties(install_and_consume PROPERTIES LABELS no_asan)
endif()
