# Runs `armfit_cli simulate` and checks the CSV it writes: header, sample count, start state.
file(REMOVE ${OUT})
execute_process(COMMAND ${CLI} simulate --subject ${SOURCE}/data/P1.yaml
  --params ${SOURCE}/data/P1.table3.yaml --experiment 3 --load 1 --out ${OUT}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "armfit_cli simulate failed (${rc}): ${out} ${err}")
endif()
file(STRINGS ${OUT} lines)
list(LENGTH lines n)
if(NOT n EQUAL 402)  # header + 2 s at 200 Hz including both ends
  message(FATAL_ERROR "expected 402 lines, got ${n}")
endif()
list(GET lines 0 header)
if(NOT header MATCHES "^t,theta,omega,")
  message(FATAL_ERROR "unexpected header: ${header}")
endif()
list(GET lines 1 first)
if(NOT first MATCHES "^0,0.785398163397448[0-9]*,0,")  # experiment 3 starts at 45 deg, at rest
  message(FATAL_ERROR "unexpected first sample: ${first}")
endif()
