# C3D reader and writer against an independent implementation (ezc3d, PyPI): the c3d_dump tool
# prints what recordings/c3d.hpp reads (and rewrites files with format_c3d); the pytest compares
# it with ezc3d (tests/c3d/test_c3d_ezc3d.py, docs/c3d.md). Label "c3d". The pytest is added
# only when ezc3d imports at configure time (python3 -m pip install ezc3d). Real sample files
# (c3d.org's sample01 set, not in the repository) are tested when ARMFIT_C3D_REAL_DIR names a
# folder holding them.
add_executable(c3d_dump c3d_dump.cpp)
target_link_libraries(c3d_dump PRIVATE armfit::engine armfit_warnings nlohmann_json::nlohmann_json)

set(ARMFIT_C3D_REAL_DIR "" CACHE PATH "Folder with real C3D sample files for the c3d cross-check (optional)")
find_package(Python3 COMPONENTS Interpreter)
set(_ezc3d_found FALSE)
if(Python3_Interpreter_FOUND)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import ezc3d, pytest"
    RESULT_VARIABLE _ezc3d_rc OUTPUT_QUIET ERROR_QUIET)
  if(_ezc3d_rc EQUAL 0)
    set(_ezc3d_found TRUE)
  endif()
endif()
if(_ezc3d_found)
  add_test(NAME "c3d: armfit against ezc3d (pytest)"
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_c3d_ezc3d.py)
  set_tests_properties("c3d: armfit against ezc3d (pytest)" PROPERTIES LABELS c3d
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;ARMFIT_C3D_DUMP=$<TARGET_FILE:c3d_dump>;ARMFIT_C3D_REAL_DIR=${ARMFIT_C3D_REAL_DIR}")
else()
  message(STATUS "armfit: ezc3d (or pytest) does not import in ${Python3_EXECUTABLE}: the C3D cross-check "
                 "against ezc3d is left out (python3 -m pip install ezc3d)")
endif()
