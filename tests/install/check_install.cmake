# The installed package works outside the source tree: installs the build into a fresh
# prefix, builds tests/install/consumer against it with find_package(testbed), and checks
# that the consumer's metrics of SCENE equal, byte for byte, the metrics.json of the
# installed `testbed run` (which must find its libraries and assets in the prefix alone).
# Then the example plug-in (examples/controllers/pure_pursuit/) is built against the
# prefix as a user builds it and run by the installed testbed: its scene's expectations,
# and its methods sweep (cut to 30 samples) as three shards merged, byte for byte the
# sweep run whole.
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
foreach(path bin/testbed include/testbed/scene/scene.h include/testbed/plugin/controller_plugin.h
             share/testbed/assets/chassis.obj)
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

# A copy of examples/ and scenes/, so the example's relative paths hold as in a clone.
set(repo "${WORK}/repo")
file(COPY "${SOURCE}/examples" "${SOURCE}/scenes" DESTINATION "${repo}")
set(example "${repo}/examples/controllers/pure_pursuit")
file(REMOVE_RECURSE "${example}/build")
run_step("configuring the example plug-in" ${CMAKE_COMMAND} -S "${example}" -B "${example}/build" -G "${GENERATOR}"
         "-DCMAKE_PREFIX_PATH=${prefix}")
run_step("building the example plug-in" ${CMAKE_COMMAND} --build "${example}/build")
set(testbed "${prefix}/bin/testbed")
run_step("the example plug-in's scene" ${testbed} check "${example}/crossing.yaml")
file(READ "${example}/methods.yaml" methods)
string(REPLACE "samples: 1000" "samples: 30" methods "${methods}")
file(WRITE "${example}/methods.yaml" "${methods}")
run_step("the methods sweep whole" ${testbed} sweep run -q --no-plots -j 2 "${example}/methods.yaml"
         --out "${WORK}/sweep-whole")
set(shards "")
foreach(k 0 1 2)
  run_step("the methods sweep's shard ${k}/3" ${testbed} sweep run -q --no-plots -j 2 --shard ${k}/3
           "${example}/methods.yaml" --out "${WORK}/sweep-${k}")
  list(APPEND shards "${WORK}/sweep-${k}")
endforeach()
run_step("merging the shards" ${testbed} sweep merge -q --no-plots ${shards} --out "${WORK}/sweep-merged")
foreach(file results.csv summary.json)
  file(READ "${WORK}/sweep-whole/${file}" whole)
  file(READ "${WORK}/sweep-merged/${file}" merged)
  if(NOT whole STREQUAL merged)
    message(FATAL_ERROR "the merged shards' ${file} differs from the whole sweep's")
  endif()
endforeach()
file(READ "${WORK}/sweep-whole/results.csv" results)
if(NOT results MATCHES ",pure-pursuit,.*,success," OR NOT results MATCHES "plugin\\.braking_steps")
  message(FATAL_ERROR "the methods sweep has no successful run of the plug-in, or not its column:\n${results}")
endif()
# The Python package from the prefix alone (the build tree's is not on the path): it loads
# the prefix's libraries and gives the installed testbed's metrics for the scene.
if(PYTHON)
  set(site "${prefix}/${PYTHON_DIR}")
  run_step("the installed Python package" ${CMAKE_COMMAND} -E env "PYTHONPATH=${site}" --unset=TESTBED_ASSETS
           ${PYTHON} -c "import json, sys, testbed
assert testbed.__file__.startswith(sys.argv[1]), testbed.__file__
r = testbed.run(sys.argv[2])
print(json.dumps(r.metrics, indent=2))" "${site}" "${SCENE}")
  string(JSON python_steps GET "${step_output}" control_steps)
  string(JSON cli_steps GET "${cli_json}" control_steps)
  string(JSON python_hash GET "${step_output}" scene_hash)
  string(JSON cli_hash GET "${cli_json}" scene_hash)
  if(NOT python_steps STREQUAL cli_steps OR NOT python_hash STREQUAL cli_hash)
    message(FATAL_ERROR "the installed Python package's run differs from the installed testbed's:
${step_output}")
  endif()
endif()
message(STATUS "installed to ${prefix}; the consumer and the installed testbed agree on ${SCENE}; "
               "the example plug-in built against it passes its scene, and 3 merged shards equal the whole sweep")
