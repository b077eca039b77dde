# Smoke tests of the command-line programs: they run, write what they promise, and fail
# with the promised status and message on bad input.
set(ARMFIT_SMOKE_DIR ${CMAKE_CURRENT_BINARY_DIR}/smoke)
file(MAKE_DIRECTORY ${ARMFIT_SMOKE_DIR})

add_test(NAME "cli: --help lists the simulate subcommand" COMMAND armfit_cli --help)
set_tests_properties("cli: --help lists the simulate subcommand" PROPERTIES PASS_REGULAR_EXPRESSION "simulate")
add_test(NAME "cli: simulate --help lists its options" COMMAND armfit_cli simulate --help)
set_tests_properties("cli: simulate --help lists its options" PROPERTIES
  PASS_REGULAR_EXPRESSION "--theta0.*--duration.*--rate.*--sign")

add_test(NAME "cli: simulate writes the trajectory CSV"
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:armfit_cli> -DSOURCE=${PROJECT_SOURCE_DIR}
          -DOUT=${ARMFIT_SMOKE_DIR}/traj.csv -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_simulate.cmake)

# A final-model file (the diagnosis's params.final.yaml): the term's parameters are read.
add_test(NAME "cli: simulate reads a final-model file"
  COMMAND armfit_cli simulate --subject ${PROJECT_SOURCE_DIR}/data/P1.yaml
          --params ${CMAKE_CURRENT_SOURCE_DIR}/data/final_model.yaml --experiment 2 --out ${ARMFIT_SMOKE_DIR}/final.csv)
set_tests_properties("cli: simulate reads a final-model file" PROPERTIES PASS_REGULAR_EXPRESSION "P1: experiment 2")

add_test(NAME "cli: unknown experiment fails with its reason"
  COMMAND armfit_cli simulate --subject ${PROJECT_SOURCE_DIR}/data/P1.yaml
          --params ${PROJECT_SOURCE_DIR}/data/P1.table3.yaml --experiment 4 --out ${ARMFIT_SMOKE_DIR}/x.csv)
set_tests_properties("cli: unknown experiment fails with its reason" PROPERTIES
  PASS_REGULAR_EXPRESSION "unknown experiment 4 \\(expected 1, 2 or 3\\)")
add_test(NAME "cli: unknown experiment exits 1"
  COMMAND ${CMAKE_COMMAND} "-DARGS=$<TARGET_FILE:armfit_cli>|simulate|--subject|${PROJECT_SOURCE_DIR}/data/P1.yaml|--params|${PROJECT_SOURCE_DIR}/data/P1.table3.yaml|--experiment|4|--out|${ARMFIT_SMOKE_DIR}/x.csv"
          -DEXPECT_RC=1 "-DEXPECT_MSG=unknown experiment 4" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME "cli: a command-line error exits 2"
  COMMAND ${CMAKE_COMMAND} "-DARGS=$<TARGET_FILE:armfit_cli>|simulate|--experiment|2"
          -DEXPECT_RC=2 "-DEXPECT_MSG=required" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME "cli: missing subject file is named"
  COMMAND armfit_cli simulate --subject ${ARMFIT_SMOKE_DIR}/no_such.yaml
          --params ${PROJECT_SOURCE_DIR}/data/P1.table3.yaml --experiment 2 --out ${ARMFIT_SMOKE_DIR}/x.csv)
set_tests_properties("cli: missing subject file is named" PROPERTIES PASS_REGULAR_EXPRESSION "no_such.yaml")
add_test(NAME "cli: bad sign option is rejected"
  COMMAND armfit_cli simulate --subject ${PROJECT_SOURCE_DIR}/data/P1.yaml
          --params ${PROJECT_SOURCE_DIR}/data/P1.table3.yaml --experiment 2 --sign upside_down
          --out ${ARMFIT_SMOKE_DIR}/x.csv)
set_tests_properties("cli: bad sign option is rejected" PROPERTIES PASS_REGULAR_EXPRESSION "--sign.*consistent")

add_test(NAME "bench: runs one short batch"
  COMMAND armfit_bench --subject ${PROJECT_SOURCE_DIR}/data/P1.yaml
          --params ${PROJECT_SOURCE_DIR}/data/P1.table3.yaml --batches 1 --reps 1)
set_tests_properties("bench: runs one short batch" PROPERTIES PASS_REGULAR_EXPRESSION "all nine configurations")

# The main job on the shipped subject: recordings to decisions, averages and figures.
add_test(NAME "cli: --subject data/P1.yaml processes the recordings and fits"
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:armfit_cli> -DSOURCE=${PROJECT_SOURCE_DIR}
          -DOUT=${ARMFIT_SMOKE_DIR}/results_P1 -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_subject.cmake)
add_test(NAME "cli: a subject with no usable recording exits 1"
  COMMAND ${CMAKE_COMMAND} "-DARGS=$<TARGET_FILE:armfit_cli>|--subject|${PROJECT_SOURCE_DIR}/data/P2.yaml|--out|${ARMFIT_SMOKE_DIR}/results_P2"
          -DEXPECT_RC=1 "-DEXPECT_MSG=no recordings listed" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)

# The generator reproduces the shipped synthetic protocol byte for byte (seeded, portable
# random numbers), and says what it wrote.
add_test(NAME "synth: regenerating P1 gives the shipped files"
  COMMAND ${CMAKE_COMMAND} -DSYNTH=$<TARGET_FILE:armfit_synth> -DSOURCE=${PROJECT_SOURCE_DIR}
          -DOUT=${ARMFIT_SMOKE_DIR}/synth_P1 -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_synth.cmake)
# A demo dataset with a hidden effect (the stretch reflex: the simulator's delay history)
# regenerates byte for byte from its truth and seed.
add_test(NAME "synth: regenerating a demo dataset gives the shipped files"
  COMMAND ${CMAKE_COMMAND} -DSYNTH=$<TARGET_FILE:armfit_synth> -DSOURCE=${PROJECT_SOURCE_DIR}
          -DNAME=stretch_reflex -DOUT=${ARMFIT_SMOKE_DIR}/synth_demo -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_demo.cmake)
add_test(NAME "synth: the angle format refuses a truth with marker gaps"
  COMMAND ${CMAKE_COMMAND} "-DARGS=$<TARGET_FILE:armfit_synth>|--subject|${PROJECT_SOURCE_DIR}/data/P1.yaml|--truth|${PROJECT_SOURCE_DIR}/data/synthetic/P1.truth.yaml|--format|angle|--out|${ARMFIT_SMOKE_DIR}/synth_gaps|--quiet"
          -DEXPECT_RC=1 "-DEXPECT_MSG=set gaps: 0" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME "synth: --help" COMMAND armfit_synth --help)
set_tests_properties("synth: --help" PROPERTIES PASS_REGULAR_EXPRESSION "--truth.*--seed.*--out")

# Each subcommand of the one command line (docs/cli.md), and --version.
add_test(NAME "cli: --version prints the project's version" COMMAND armfit_cli --version)
set_tests_properties("cli: --version prints the project's version" PROPERTIES
  PASS_REGULAR_EXPRESSION "^armfit ${PROJECT_VERSION}\nbuilt with SUNDIALS")
add_test(NAME "cli: the aliases print the same --version" COMMAND armfit_synth --version)
set_tests_properties("cli: the aliases print the same --version" PROPERTIES
  PASS_REGULAR_EXPRESSION "^armfit ${PROJECT_VERSION}\n")
add_test(NAME "cli: --help documents every exit status" COMMAND armfit_cli --help)
set_tests_properties("cli: --help documents every exit status" PROPERTIES
  PASS_REGULAR_EXPRESSION "0 success, 1 bad input.*2 bad command line.*3 simulation failed.*4 results.*5 results not written.*70 internal error.*74 a system call failed.*128 \\+ signal")
add_test(NAME "cli: fit writes the results folder"
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:armfit_cli> -DSOURCE=${PROJECT_SOURCE_DIR} -DSUBCOMMAND=fit
          -DOUT=${ARMFIT_SMOKE_DIR}/fit_small -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_fit_command.cmake)
add_test(NAME "cli: diagnose writes the diagnosis, without surfaces"
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:armfit_cli> -DSOURCE=${PROJECT_SOURCE_DIR} -DSUBCOMMAND=diagnose
          -DOUT=${ARMFIT_SMOKE_DIR}/diagnose_small -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_fit_command.cmake)
add_test(NAME "cli: fit --model nine-muscle writes its results folder"
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:armfit_cli> -DSOURCE=${PROJECT_SOURCE_DIR}
          -DOUT=${ARMFIT_SMOKE_DIR}/nine_muscle_small -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_nine_muscle_fit.cmake)
add_test(NAME "cli: fit --model bogus is a command-line error"
  COMMAND ${CMAKE_COMMAND} "-DARGS=$<TARGET_FILE:armfit_cli>|fit|--model|bogus|--subject|${PROJECT_SOURCE_DIR}/data/P1.yaml"
          -DEXPECT_RC=2 "-DEXPECT_MSG=--model: bogus not in {two-muscle,nine-muscle}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME "cli: simulate --model nine-muscle at a posture phi writes the CSV"
  COMMAND armfit_cli simulate --model nine-muscle --subject ${PROJECT_SOURCE_DIR}/data/P1.yaml --phi 0.7854 --beta 0.2
          --theta0 1.8 --duration 0.3 --out ${ARMFIT_SMOKE_DIR}/nine_phi.csv)
set_tests_properties("cli: simulate --model nine-muscle at a posture phi writes the CSV" PROPERTIES
  PASS_REGULAR_EXPRESSION "P1: nine-muscle model, phi = 0.7854 rad, beta = 0.2 rad")
add_test(NAME "cli: fit without --subject is a command-line error"
  COMMAND ${CMAKE_COMMAND} "-DARGS=$<TARGET_FILE:armfit_cli>|fit|--out|${ARMFIT_SMOKE_DIR}/x"
          -DEXPECT_RC=2 "-DEXPECT_MSG=--subject is required" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME "cli: synth regenerates the shipped P1 files"
  COMMAND ${CMAKE_COMMAND} "-DSYNTH=$<TARGET_FILE:armfit_cli>$<SEMICOLON>synth" -DSOURCE=${PROJECT_SOURCE_DIR}
          -DOUT=${ARMFIT_SMOKE_DIR}/cli_synth_P1 -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_synth.cmake)
add_test(NAME "cli: bench runs one short batch"
  COMMAND armfit_cli bench --subject ${PROJECT_SOURCE_DIR}/data/P1.yaml
          --params ${PROJECT_SOURCE_DIR}/data/P1.table3.yaml --batches 1 --reps 1)
set_tests_properties("cli: bench runs one short batch" PROPERTIES PASS_REGULAR_EXPRESSION "all nine configurations")
add_test(NAME "cli: a bench command-line error exits 2"
  COMMAND ${CMAKE_COMMAND} "-DARGS=$<TARGET_FILE:armfit_bench>|--batches|many"
          -DEXPECT_RC=2 "-DEXPECT_MSG=armfit_bench: error:" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)

add_test(NAME "cli: Ctrl-C during a fit writes what was reached, marked interrupted"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/smoke_interrupt.sh $<TARGET_FILE:armfit_cli>
          ${PROJECT_SOURCE_DIR}/data/P1.yaml ${ARMFIT_SMOKE_DIR}/interrupted)
