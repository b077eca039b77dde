# Regenerates one demo dataset (data/demo/NAME, seed from the `gen NAME SEED` line of
# data/demo/generate.sh) into OUT and compares every recording and the manifest with the
# shipped files. Runs in the source folder: the manifest records the relative paths given.
file(STRINGS ${SOURCE}/data/demo/generate.sh gen_line REGEX "^gen ${NAME} [0-9]+$")
if(NOT gen_line)
  message(FATAL_ERROR "no line \"gen ${NAME} SEED\" in data/demo/generate.sh")
endif()
string(REGEX REPLACE "^gen ${NAME} ([0-9]+)$" "\\1" seed "${gen_line}")
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${SYNTH} --subject data/demo/${NAME}.yaml --truth data/demo/truth/${NAME}.truth.yaml
  --seed ${seed} --format angle --out ${OUT} --quiet
  WORKING_DIRECTORY ${SOURCE} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "armfit_synth failed (${rc}): ${out} ${err}")
endif()
file(GLOB shipped RELATIVE ${SOURCE}/data/demo/${NAME} ${SOURCE}/data/demo/${NAME}/*.csv)
list(LENGTH shipped n)
if(NOT n EQUAL 48)
  message(FATAL_ERROR "expected 48 shipped recordings in data/demo/${NAME}, found ${n}")
endif()
foreach(f ${shipped} generated.yaml)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/${f} ${SOURCE}/data/demo/${NAME}/${f}
    RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    message(FATAL_ERROR "${f} differs from the shipped data/demo/${NAME}/${f}")
  endif()
endforeach()
