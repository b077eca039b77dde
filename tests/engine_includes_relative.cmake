cmake_policy(SET CMP0057 NEW)
# Every engine header (src/<room>/*.hpp) includes other engine headers by a path relative to
# itself ("../io/x.hpp", "x.hpp"), never as "io/x.hpp": installed under armfit/engine/, a
# root-relative include would need a generic folder such as io/ on the consumer's include
# path, where it can pick up the consumer's own io/x.hpp.
file(GLOB rooms LIST_DIRECTORIES true RELATIVE ${SOURCE_DIR}/src ${SOURCE_DIR}/src/*)
file(GLOB headers ${SOURCE_DIR}/src/*/*.hpp)
set(bad "")
foreach(h IN LISTS headers)
  file(STRINGS ${h} lines REGEX "^[ \t]*#[ \t]*include[ \t]+\"[A-Za-z_]+/")
  foreach(line IN LISTS lines)
    string(REGEX MATCH "\"([A-Za-z_]+)/" m "${line}")
    if(CMAKE_MATCH_1 IN_LIST rooms)
      string(APPEND bad "\n  ${h}: ${line}")
    endif()
  endforeach()
endforeach()
if(bad)
  message(FATAL_ERROR "engine headers including others by a root-relative path:${bad}")
endif()
message("all engine headers include each other by relative paths")
