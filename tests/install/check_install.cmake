# The installed package works outside the source tree: installs the build into a fresh
# prefix, builds tests/install/consumer against it with find_package(testbed), and checks
# that the consumer's metrics of SCENE equal, byte for byte, the metrics.json of the
# installed `testbed run` (which must find its libraries and assets in the prefix alone).
#   cmake -DBUILD=<build dir> -DSOURCE=<repository> -DWORK=<scratch dir> -DSCENE=<yaml>
#         -DGENERATOR=<cmake generator> -P check_install.cmake
cmake_minimum_required(VERSION 3.25)
function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK}")
set(prefix "${WORK}/prefix")
run_step("cmake --install" ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${prefix}")
foreach(path bin/testbed include/testbed/scene/scene.h share/testbed/assets/chassis.obj)
  if(NOT EXISTS "${prefix}/${path}")
    message(FATAL_ERROR "the installation has no ${path}")
  endif()
endforeach()
if(EXISTS "${prefix}/include/testbed/engine/bullet_shapes.h")
  message(FATAL_ERROR "a header that includes Bullet was installed")
endif()

run_step("configuring the consumer" ${CMAKE_COMMAND} -S "${SOURCE}/tests/install/consumer"
         -B "${WORK}/consumer" -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=Release
         "-DCMAKE_PREFIX_PATH=${prefix}")
run_step("building the consumer" ${CMAKE_COMMAND} --build "${WORK}/consumer")
run_step("the consumer" "${WORK}/consumer/consumer" "${SCENE}")
set(consumer_json "${step_output}")

# The installed command line, with no hint where its libraries or assets are.
run_step("the installed testbed" ${CMAKE_COMMAND} -E env --unset=TESTBED_ASSETS
         "${prefix}/bin/testbed" run -q "${SCENE}" --out "${WORK}/run")
file(READ "${WORK}/run/metrics.json" cli_json)
if(NOT consumer_json STREQUAL cli_json)
  message(FATAL_ERROR "the consumer's metrics differ from the installed testbed's:\n"
                      "consumer: ${consumer_json}\ntestbed: ${cli_json}")
endif()
run_step("the installed testbed rendering" ${CMAKE_COMMAND} -E env --unset=TESTBED_ASSETS
         "${prefix}/bin/testbed" run -q "${SCENE}" --render --set output.render.fps=1
         --set output.render.width=64 --set output.render.height=64 --out "${WORK}/render")
if(NOT EXISTS "${WORK}/render/video.mp4")
  message(FATAL_ERROR "the installed testbed rendered no video")
endif()
message(STATUS "installed to ${prefix}; the consumer and the installed testbed agree on ${SCENE}")
