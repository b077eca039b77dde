# Fails unless FILE holds one complete JSON object (string(JSON) parses it).
file(READ ${FILE} text)
string(JSON type ERROR_VARIABLE err TYPE "${text}")
if(NOT type STREQUAL "OBJECT")
  message(FATAL_ERROR "${FILE} is not a complete JSON object: ${err}")
endif()
