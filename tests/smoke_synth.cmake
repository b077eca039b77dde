# Regenerates the shipped P1 protocol and compares every file with data/synthetic/P1.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${SYNTH} --subject ${SOURCE}/data/P1.yaml --truth ${SOURCE}/data/synthetic/P1.truth.yaml
  --seed 1 --out ${OUT} --quiet RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "armfit_synth failed (${rc}): ${out} ${err}")
endif()
file(GLOB shipped RELATIVE ${SOURCE}/data/synthetic/P1 ${SOURCE}/data/synthetic/P1/*.csv)
list(LENGTH shipped n)
if(NOT n EQUAL 48)
  message(FATAL_ERROR "expected 48 shipped recordings, found ${n}")
endif()
foreach(f ${shipped})
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/${f} ${SOURCE}/data/synthetic/P1/${f}
    RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    message(FATAL_ERROR "${f} differs from the shipped file")
  endif()
endforeach()
