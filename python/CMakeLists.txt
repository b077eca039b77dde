# The Python module: the extension armfit._armfit (bindings.cpp) and the package armfit
# (armfit/*.py, *.pyi), assembled in <build>/python/armfit so that PYTHONPATH=<build>/python
# imports it; `cmake --install` puts it into the interpreter's site-packages (or, under
# scikit-build-core, `pip install .`, into the wheel).
# NO_EXTRAS: no link-time optimisation (the engine is not LTO-built, and gcc's serial LTRANS
# warning would greet every build); symbols hidden as pybind11 recommends.
pybind11_add_module(_armfit MODULE NO_EXTRAS bindings.cpp)
target_link_libraries(_armfit PRIVATE armfit::engine armfit_warnings)
set_target_properties(_armfit PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
set(ARMFIT_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/armfit)
set_target_properties(_armfit PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ARMFIT_PYTHON_PACKAGE_DIR})

set(ARMFIT_PYTHON_FILES __init__.py _armfit.pyi py.typed)
set(_copied)
foreach(f ${ARMFIT_PYTHON_FILES})
  add_custom_command(OUTPUT ${ARMFIT_PYTHON_PACKAGE_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/armfit/${f} ${ARMFIT_PYTHON_PACKAGE_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/armfit/${f})
  list(APPEND _copied ${ARMFIT_PYTHON_PACKAGE_DIR}/${f})
endforeach()
add_custom_target(armfit_python_package ALL DEPENDS ${_copied})
add_dependencies(_armfit armfit_python_package)

if(SKBUILD)
  set(_py_default ".")
else()
  set(_py_default "${Python3_SITEARCH}")
endif()
set(ARMFIT_PYTHON_INSTALL_DIR "${_py_default}" CACHE PATH "Where `cmake --install` puts the armfit package")
install(TARGETS _armfit LIBRARY DESTINATION ${ARMFIT_PYTHON_INSTALL_DIR}/armfit COMPONENT python)
foreach(f ${ARMFIT_PYTHON_FILES})
  install(FILES armfit/${f} DESTINATION ${ARMFIT_PYTHON_INSTALL_DIR}/armfit COMPONENT python)
endforeach()

# pytest tests (python/tests), one ctest test per file, label "python".
if(ARMFIT_BUILD_TESTS)
  set(_cli "")
  if(TARGET armfit_cli)
    set(_cli "ARMFIT_CLI=$<TARGET_FILE:armfit_cli>")
  endif()
  file(GLOB ARMFIT_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(t ${ARMFIT_PYTHON_TESTS})
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME python_${name}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python_${name} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;${_cli}")
  endforeach()
endif()
