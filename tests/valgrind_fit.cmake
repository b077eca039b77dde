# valgrind memcheck of `armfit_cli --subject SUBJECT` (a small fit, no MAE surfaces, no
# diagnosis when armfit_cli has --no-diagnose): fails on any memory error and on definite or
# indirect leaks. -DVALGRIND= -DCLI= -DSUBJECT= -DOUT=
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${CLI} --help OUTPUT_VARIABLE help)
set(flags --no-surfaces --threads 2)
if(help MATCHES "--no-diagnose")
  list(APPEND flags --no-diagnose)
endif()
string(TIMESTAMP t0 "%s")
execute_process(
  COMMAND ${VALGRIND} --tool=memcheck --leak-check=full --error-exitcode=97
          --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect
          --track-origins=yes --num-callers=30
          ${CLI} --subject ${SUBJECT} --out ${OUT} ${flags}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(TIMESTAMP t1 "%s")
math(EXPR seconds "${t1} - ${t0}")
string(REGEX MATCH "ERROR SUMMARY: [0-9]+ errors" summary "${err}")
string(REGEX MATCH "in use at exit: [0-9,]+ bytes in [0-9,]+ blocks" in_use "${err}")
string(REGEX MATCH "definitely lost: [0-9,]+ bytes|All heap blocks were freed" definite "${err}")
string(REGEX MATCH "indirectly lost: [0-9,]+ bytes" indirect "${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "valgrind run failed (exit ${rc}: 97 means memcheck found errors or leaks)\n${err}\n${out}")
endif()
if(NOT EXISTS ${OUT}/result.json)
  message(FATAL_ERROR "the fit wrote no result.json:\n${out}")
endif()
string(REPLACE ";" " " flags "${flags}")
message("valgrind memcheck, ${seconds} s: ${summary}; ${in_use}; ${definite} ${indirect} (flags: ${flags})")
