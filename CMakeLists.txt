cmake_minimum_required(VERSION 3.22)
project(armfit VERSION 0.1.0 DESCRIPTION "Passive musculoskeletal elbow model fitting" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ARMFIT_BUILD_TESTS "Build the test suite" ON)
option(ARMFIT_BUILD_APPS "Build armfit_cli and armfit_bench" ON)
option(ARMFIT_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ARMFIT_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz/ (needs clang)" OFF)
option(ARMFIT_PYTHON "Build the Python module (python/) when Python 3 and pybind11 are found" ON)

# Sanitizers (the "asan" preset): every in-tree target, the apps and the tests. Debian's
# SUNDIALS, NLopt and yaml-cpp are not instrumented, which ASan tolerates (their own memory
# errors go unseen, calls into them are checked at the boundary).
if(ARMFIT_SANITIZE OR ARMFIT_BUILD_FUZZERS)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ARMFIT_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ARMFIT_BUILD_FUZZERS needs clang (libFuzzer): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++ or use the \"fuzz\" preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage feedback from the engine too
endif()

include(GNUInstallDirs)

# Dependencies: Debian 12 packages only (see README).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# CVODE: the optimised build of Debian's own source that .ci/install-deps makes
# (.ci/build-sundials) when present, else the system package, which is -O0 code.
set(ARMFIT_SUNDIALS_ROOT "${PROJECT_SOURCE_DIR}/.deps/sundials" CACHE PATH
    "Prefix of an optimised SUNDIALS build (made by .ci/build-sundials); the system package when absent")
set(ARMFIT_SUNDIALS_STAMP "${ARMFIT_SUNDIALS_ROOT}/armfit-sundials-build.txt")
# SUNDIALS_DIR is set each time (a cache entry from an earlier configure would otherwise win).
if(EXISTS "${ARMFIT_SUNDIALS_STAMP}")
  set(SUNDIALS_DIR "${ARMFIT_SUNDIALS_ROOT}/lib/cmake/sundials" CACHE PATH "SUNDIALS' CMake package" FORCE)
  find_package(SUNDIALS 6 REQUIRED CONFIG NO_DEFAULT_PATH)
  file(STRINGS "${ARMFIT_SUNDIALS_STAMP}" _stamp LIMIT_COUNT 1)
  string(REPLACE "debian-source " "" _stamp "${_stamp}")
  set(ARMFIT_SUNDIALS_BUILD "optimised build of Debian source ${_stamp}")
  set(ARMFIT_SUNDIALS_KIND static)
  message(STATUS "armfit: CVODE ${SUNDIALS_VERSION}, ${ARMFIT_SUNDIALS_BUILD} (${ARMFIT_SUNDIALS_ROOT})")
else()
  if(SUNDIALS_DIR MATCHES "^${ARMFIT_SUNDIALS_ROOT}")
    unset(SUNDIALS_DIR CACHE)
  endif()
  find_package(SUNDIALS 6 REQUIRED)
  set(ARMFIT_SUNDIALS_BUILD "Debian package, unoptimised")
  set(ARMFIT_SUNDIALS_KIND shared)
  message(WARNING "armfit: using the system CVODE (libsundials-dev), which Debian 12 builds without "
    "optimisation: simulation is about 1.7x slower (2-s simulation 238 us against 138 us, full P1 fit "
    "3.2 s against 1.9 s; docs/cvode-build.md). Run .ci/install-deps (or .ci/build-sundials) to "
    "build the optimised one into ${ARMFIT_SUNDIALS_ROOT}, then configure again.")
endif()
set(ARMFIT_SUNDIALS_LIBRARIES)
foreach(_lib cvode nvecserial sunlinsoldense sunmatrixdense sunnonlinsolfixedpoint sunnonlinsolnewton)
  list(APPEND ARMFIT_SUNDIALS_LIBRARIES SUNDIALS::${_lib}_${ARMFIT_SUNDIALS_KIND})
endforeach()
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(NLopt CONFIG REQUIRED)
find_package(Threads REQUIRED)
# libnlopt-dev and libnlopt-cxx-dev both install a package "NLopt"; either carries the C API.
if(TARGET NLopt::nlopt)
  set(ARMFIT_NLOPT NLopt::nlopt)
else()
  set(ARMFIT_NLOPT NLopt::nlopt_cxx)
endif()

# Warnings, as an INTERFACE target that in-tree targets link privately.
add_library(armfit_warnings INTERFACE)
target_compile_options(armfit_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>)

# Header-only dynamics: the model, no I/O, no SUNDIALS.
add_library(armfit_dynamics INTERFACE)
add_library(armfit::dynamics ALIAS armfit_dynamics)
set_target_properties(armfit_dynamics PROPERTIES EXPORT_NAME dynamics)
# armfit/version.hpp is generated from project(VERSION) into the build tree.
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/armfit/version.hpp @ONLY)
target_include_directories(armfit_dynamics INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(armfit_dynamics INTERFACE cxx_std_17)

# The compiled engine: simulation, file I/O.
file(GLOB ARMFIT_ENGINE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*/*.cpp)
file(GLOB ARMFIT_ENGINE_HEADERS CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/src/*/*.hpp)
add_library(armfit_engine ${ARMFIT_ENGINE_SOURCES})
add_library(armfit::engine ALIAS armfit_engine)
set_target_properties(armfit_engine PROPERTIES EXPORT_NAME engine OUTPUT_NAME armfit
  POSITION_INDEPENDENT_CODE ON)
target_include_directories(armfit_engine PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(armfit_engine
  # SUNDIALS public: engine headers (simulate/sundials_fixed2.hpp) include its headers, which
  # must be those of the library linked (an optimised build's, not /usr/include's).
  PUBLIC armfit::dynamics Threads::Threads ${ARMFIT_SUNDIALS_LIBRARIES}
  PRIVATE ${ARMFIT_NLOPT} Eigen3::Eigen $<BUILD_INTERFACE:armfit_warnings>
          yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(armfit_engine PRIVATE ARMFIT_VERSION="${PROJECT_VERSION}"
  ARMFIT_YAML_CPP_VERSION="${yaml-cpp_VERSION}" ARMFIT_SUNDIALS_BUILD="${ARMFIT_SUNDIALS_BUILD}")
# Where default_muscle_data_path (src/nine_muscle) finds data/elbow-nine-muscles.yaml: the
# source tree when it exists, else the installed copy (install(FILES ...) below).
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/nine_muscle/muscle_data.cpp PROPERTIES COMPILE_DEFINITIONS
  "ARMFIT_SOURCE_DATA_DIR=\"${PROJECT_SOURCE_DIR}/data\";ARMFIT_INSTALL_DATA_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/armfit\"")

if(ARMFIT_BUILD_APPS)
  add_subdirectory(apps)
endif()

if(ARMFIT_BUILD_TESTS)
  enable_testing()  # before python/, which adds its pytest tests
endif()

# The Python module (python/): not in the sanitizer and fuzz builds, whose instrumented code
# an uninstrumented interpreter cannot load.
if(ARMFIT_PYTHON AND NOT ARMFIT_SANITIZE AND NOT ARMFIT_BUILD_FUZZERS)
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "armfit: the Python module is not built (Python 3 development files: ${Python3_FOUND}, "
                   "pybind11: ${pybind11_FOUND}; Debian: python3-dev pybind11-dev)")
  endif()
endif()

if(ARMFIT_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# The fuzz targets: libFuzzer binaries with ARMFIT_BUILD_FUZZERS (clang), and with the tests a
# replay of their seed and regression corpora through the same entry points.
if(ARMFIT_BUILD_FUZZERS OR ARMFIT_BUILD_TESTS)
  add_subdirectory(tests/fuzz)
endif()

# Installation and the CMake package: find_package(armfit CONFIG [COMPONENTS dynamics engine])
# gives armfit::dynamics (header-only, needs no other package) and armfit::engine. Every
# header installs under armfit/: the dynamics as armfit/*.hpp, the engine's as
# armfit/engine/<room>/*.hpp (engine headers include each other by relative paths, so that
# no generic folder such as io/ is put on a consumer's include path).
install(DIRECTORY include/armfit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES data/elbow-nine-muscles.yaml data/elbow-nine-muscles.md DESTINATION ${CMAKE_INSTALL_DATADIR}/armfit)
install(FILES ${PROJECT_BINARY_DIR}/include/armfit/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/armfit)
foreach(h ${ARMFIT_ENGINE_HEADERS})
  get_filename_component(dir ${h} DIRECTORY)
  install(FILES src/${h} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/armfit/engine/${dir})
endforeach()
install(TARGETS armfit_dynamics EXPORT armfitDynamicsTargets)
install(TARGETS armfit_engine EXPORT armfitEngineTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT armfitDynamicsTargets NAMESPACE armfit:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/armfit)
install(EXPORT armfitEngineTargets NAMESPACE armfit:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/armfit)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/armfitConfig.cmake.in
  ${PROJECT_BINARY_DIR}/armfitConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/armfit)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/armfitConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/armfitConfig.cmake ${PROJECT_BINARY_DIR}/armfitConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/armfit)

# pkg-config files: armfit-dynamics (headers) and armfit (the static engine and what it links).
set(ARMFIT_PC_SUNDIALS_LIBS "")
if(ARMFIT_SUNDIALS_KIND STREQUAL "static")
  set(ARMFIT_PC_SUNDIALS_LIBS "-L${ARMFIT_SUNDIALS_ROOT}/lib")
endif()
foreach(lib cvode nvecserial sunlinsoldense sunmatrixdense sunnonlinsolfixedpoint sunnonlinsolnewton)
  string(APPEND ARMFIT_PC_SUNDIALS_LIBS " -lsundials_${lib}")
endforeach()
string(STRIP "${ARMFIT_PC_SUNDIALS_LIBS}" ARMFIT_PC_SUNDIALS_LIBS)
# The prefix relative to the .pc file's folder, so that an installed tree can be moved.
file(RELATIVE_PATH ARMFIT_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(cmake/armfit.pc.in ${PROJECT_BINARY_DIR}/armfit.pc @ONLY)
configure_file(cmake/armfit-dynamics.pc.in ${PROJECT_BINARY_DIR}/armfit-dynamics.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/armfit.pc ${PROJECT_BINARY_DIR}/armfit-dynamics.pc
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
