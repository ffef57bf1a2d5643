# Runs the testbed with LD_DEBUG=files and checks which shared libraries the dynamic
# loader opened: with -DLOADED=NO none may match PATTERN (commands that draw nothing never
# load OpenGL, LLVM or assimp), with -DLOADED=YES one must (the control: the check sees
# libraries that render/ pulls in when it is used).
#   cmake -DCLI=<testbed> -DARGS="run;scene.yaml;..." -DPATTERN=<regex> -DLOADED=YES|NO
#         -DWORKDIR=<dir> -P check_loaded_libraries.cmake
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}")
execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_DEBUG=files "${CLI}" ${ARGS}
                WORKING_DIRECTORY "${WORKDIR}" RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "testbed ${ARGS} exited ${rc}:\n${out}")
endif()
string(REGEX MATCHALL "file=[^ \n]+" opened "${log}")
list(REMOVE_DUPLICATES opened)
if(NOT opened)
  message(FATAL_ERROR "LD_DEBUG=files reported no library: the check cannot see loads here")
endif()
set(matches "")
foreach(entry ${opened})
  if(entry MATCHES "${PATTERN}")
    list(APPEND matches "${entry}")
  endif()
endforeach()
if(LOADED AND NOT matches)
  message(FATAL_ERROR "testbed ${ARGS} loaded nothing matching '${PATTERN}'; it loaded:\n${opened}")
elseif(NOT LOADED AND matches)
  message(FATAL_ERROR "testbed ${ARGS} loaded ${matches}, which it does not need")
endif()
list(LENGTH opened count)
message(STATUS "testbed ${ARGS}: ${count} libraries opened, matching '${PATTERN}': ${matches}")
