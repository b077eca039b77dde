# Fuzz targets of the input readers (docs/hardening.md). Each target is one source file
# with LLVMFuzzerTestOneInput:
#   fuzz_subject  io/subject_file.hpp load_subject
#   fuzz_params   io/subject_file.hpp load_params (+ the format_params_yaml round trip)
#   fuzz_vicon    recordings/vicon_csv.hpp, angle_csv.hpp, trc.hpp, opensim_storage.hpp and the dispatch
#                 recording_file.hpp + recordings/trial.hpp
#   fuzz_gnuplot  report/gnuplot.hpp gnuplot_quote (reads back through a model of gnuplot's lexer)
#   fuzz_c3d      recordings/c3d.hpp parse_c3d (+ the format_c3d round trip)
# With ARMFIT_BUILD_FUZZERS (clang; the "fuzz" preset) each becomes a libFuzzer binary; with
# the tests each also becomes a replay binary (any compiler) that a ctest test runs over its
# seed corpus, the bad-input files of tests/data and its regression corpus (every crash the
# fuzzers ever found, tests/fuzz/regressions/<target>/).
set(ARMFIT_FUZZ_TARGETS subject params vicon gnuplot c3d)
set(ARMFIT_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(ARMFIT_TESTDATA ${PROJECT_SOURCE_DIR}/tests/data)
# The seed corpora: the target's own folder plus the repository's good and bad files.
set(ARMFIT_FUZZ_SEEDS_subject ${ARMFIT_FUZZ_DIR}/corpus/subject ${ARMFIT_TESTDATA}/good ${ARMFIT_TESTDATA}/bad)
set(ARMFIT_FUZZ_SEEDS_params ${ARMFIT_FUZZ_DIR}/corpus/params ${ARMFIT_TESTDATA}/bad)
set(ARMFIT_FUZZ_SEEDS_vicon ${ARMFIT_FUZZ_DIR}/corpus/vicon ${ARMFIT_TESTDATA}/vicon/good
    ${ARMFIT_TESTDATA}/vicon/bad ${ARMFIT_TESTDATA}/vicon/angle/bad)
# Names as they reach the figures: the hostile names and the subject files (any bytes).
set(ARMFIT_FUZZ_SEEDS_gnuplot ${ARMFIT_FUZZ_DIR}/corpus/gnuplot ${ARMFIT_TESTDATA}/bad)
# C3D files written by format_c3d and by ezc3d, in each processor type.
set(ARMFIT_FUZZ_SEEDS_c3d ${ARMFIT_FUZZ_DIR}/corpus/c3d)

# fuzz_gnuplot needs only report/gnuplot.cpp and the two file helpers it calls: it builds in
# seconds, without the engine.
function(armfit_fuzz_link target t)
  if(t STREQUAL "gnuplot")
    target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src/report/gnuplot.cpp
      ${PROJECT_SOURCE_DIR}/src/io/complete_file.cpp ${PROJECT_SOURCE_DIR}/src/io/stale_files.cpp)
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(${target} PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
  else()
    target_link_libraries(${target} PRIVATE armfit::engine)
  endif()
endfunction()

foreach(t ${ARMFIT_FUZZ_TARGETS})
  if(ARMFIT_BUILD_FUZZERS)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    armfit_fuzz_link(fuzz_${t} ${t})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endif()
  if(ARMFIT_BUILD_TESTS)
    add_executable(fuzz_replay_${t} fuzz_${t}.cpp replay_main.cpp)
    armfit_fuzz_link(fuzz_replay_${t} ${t})
    add_test(NAME "fuzz: replay ${t} corpus and regressions"
      COMMAND fuzz_replay_${t} ${ARMFIT_FUZZ_SEEDS_${t}} ${ARMFIT_FUZZ_DIR}/regressions/${t})
    set_tests_properties("fuzz: replay ${t} corpus and regressions" PROPERTIES
      LABELS fuzz PASS_REGULAR_EXPRESSION "replayed [1-9][0-9]* inputs")
  endif()
endforeach()
