# Runs a command (ARGS, fields separated by "|") and checks its exit status (EXPECT_RC) and
# that its standard error contains EXPECT_MSG.
string(REPLACE "|" ";" cmd "${ARGS}")
execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT "${rc}" STREQUAL "${EXPECT_RC}")
  message(FATAL_ERROR "exit status ${rc}, expected ${EXPECT_RC}\nstdout: ${out}\nstderr: ${err}")
endif()
string(FIND "${err}" "${EXPECT_MSG}" pos)
if(pos EQUAL -1)
  message(FATAL_ERROR "stderr lacks '${EXPECT_MSG}':\n${err}")
endif()
