cmake_minimum_required(VERSION 3.22)
# Every candidate term is named only by its own header and the registry: for each header of
# include/armfit/terms/ (other than the vocabulary, the dual numbers and the registry), the
# files of include/, src/ and apps/ containing the term's name are that header and
# terms/registry.hpp, apart from ALLOWED (documentation of a file format with examples).
#   cmake -DSOURCE_DIR=... -P terms_named_once.cmake
set(ALLOWED "src/synth/truth_file.hpp")
file(GLOB headers RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/include/armfit/terms/*.hpp)
file(GLOB_RECURSE files RELATIVE ${SOURCE_DIR}
  ${SOURCE_DIR}/include/*.hpp ${SOURCE_DIR}/src/*.hpp ${SOURCE_DIR}/src/*.cpp
  ${SOURCE_DIR}/apps/*.hpp ${SOURCE_DIR}/apps/*.cpp)
set(checked 0)
foreach(h IN LISTS headers)
  get_filename_component(name ${h} NAME_WE)
  if(name STREQUAL "term" OR name STREQUAL "dual" OR name STREQUAL "registry")
    continue()
  endif()
  math(EXPR checked "${checked} + 1")
  foreach(f IN LISTS files)
    if(f STREQUAL h OR f STREQUAL "include/armfit/terms/registry.hpp" OR f IN_LIST ALLOWED)
      continue()
    endif()
    file(READ ${SOURCE_DIR}/${f} text)
    string(FIND "${text}" "${name}" at)
    if(NOT at EQUAL -1)
      message(SEND_ERROR "${f} names the term ${name} (only ${h} and the registry may)")
    endif()
  endforeach()
endforeach()
if(checked LESS 11)
  message(FATAL_ERROR "found only ${checked} term headers in include/armfit/terms/")
endif()
message(STATUS "${checked} terms, each named only by its header and the registry")
