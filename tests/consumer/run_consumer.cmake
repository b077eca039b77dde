# Installs the build tree into a scratch prefix, then builds outside projects against it and
# runs them: the engine through find_package(armfit COMPONENTS engine), the dynamics through
# find_package(armfit COMPONENTS dynamics) (which must need no engine dependency), and both
# through pkg-config when it is present. Any failing step fails the test.
file(REMOVE_RECURSE ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message("${out}")
endfunction()
set(prefix ${WORK_DIR}/prefix)
# The C++ package only (component Unspecified): not the Python module, which goes to the
# interpreter's site-packages.
run(${CMAKE_COMMAND} --install ${ARMFIT_BINARY_DIR} --prefix ${prefix} --component Unspecified)

# No generic folder beside armfit/ in the installed include tree.
file(GLOB top RELATIVE ${prefix}/include ${prefix}/include/*)
if(NOT top STREQUAL "armfit")
  message(FATAL_ERROR "installed include/ holds ${top}; only armfit/ expected")
endif()

run(${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${WORK_DIR}/build -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer ${SUBJECT})

run(${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR}/dynamics -B ${WORK_DIR}/build-dynamics -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build-dynamics)
run(${WORK_DIR}/build-dynamics/consumer_dynamics_only)

find_program(PKG_CONFIG pkg-config)
if(PKG_CONFIG)
  file(GLOB_RECURSE pc_files ${prefix}/*/armfit.pc)
  list(GET pc_files 0 pc)
  get_filename_component(pc_dir ${pc} DIRECTORY)
  set(ENV{PKG_CONFIG_PATH} ${pc_dir})
  foreach(what "armfit-dynamics;--cflags" "armfit;--cflags;--libs")
    list(GET what 0 pkg)
    execute_process(COMMAND ${PKG_CONFIG} ${what} RESULT_VARIABLE rc OUTPUT_VARIABLE flags
                    ERROR_VARIABLE err OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "pkg-config ${what} failed: ${err}")
    endif()
    separate_arguments(flags_${pkg} UNIX_COMMAND "${flags}")
  endforeach()
  run(${CXX} -std=c++17 ${CONSUMER_SOURCE_DIR}/dynamics/dynamics_only.cpp ${flags_armfit-dynamics}
      -o ${WORK_DIR}/pc_dynamics)
  run(${WORK_DIR}/pc_dynamics)
  run(${CXX} -std=c++17 ${CONSUMER_SOURCE_DIR}/consumer.cpp ${flags_armfit} -o ${WORK_DIR}/pc_consumer)
  run(${WORK_DIR}/pc_consumer ${SUBJECT})
else()
  message("pkg-config not found: the .pc files were installed but not tried")
endif()
