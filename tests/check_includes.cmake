# Fails when HEADER, preprocessed alone with INCLUDES (a list of -I flags), pulls in a file
# whose path matches FORBIDDEN (a regular expression). Run with cmake -P; see CMakeLists.txt.
execute_process(
  COMMAND ${CXX} -std=c++20 -M -x c++ ${HEADER} ${INCLUDES}
  OUTPUT_VARIABLE deps ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cannot preprocess ${HEADER}:\n${err}")
endif()
if(deps MATCHES "${FORBIDDEN}")
  message(FATAL_ERROR "${HEADER} pulls in '${CMAKE_MATCH_0}' (forbidden: ${FORBIDDEN})")
endif()
message(STATUS "${HEADER} pulls in nothing matching ${FORBIDDEN}")
