# Unit and property tests (GoogleTest), mirroring the source tree: one executable per
# layer, linking that layer alone (the math tests link no GL), plus one CTest entry per
# scene under scenes/ that carries an `expect:` block, and the layering checks.
include(GoogleTest)

# testbed_<layer>_tests from tests/<folder>/*_test.cpp for each folder, linking `libs`.
function(testbed_layer_tests layer)
  cmake_parse_arguments(ARG "" "" "FOLDERS;LIBS" ${ARGN})
  set(sources "")
  foreach(folder ${ARG_FOLDERS})
    file(GLOB_RECURSE found CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
    list(APPEND sources ${found})
  endforeach()
  set(target testbed_${layer}_tests)
  add_executable(${target} ${sources})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main testbed_warnings)
  target_compile_definitions(${target} PRIVATE TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
endfunction()

testbed_layer_tests(common FOLDERS common LIBS testbed_common)
testbed_layer_tests(config FOLDERS config LIBS testbed_config)
testbed_layer_tests(math FOLDERS math LIBS testbed_math)
testbed_layer_tests(controllers FOLDERS controllers LIBS testbed_controllers)
testbed_layer_tests(scene FOLDERS scene LIBS testbed_scene)
testbed_layer_tests(engine FOLDERS engine scenes LIBS testbed_engine)
testbed_layer_tests(outputs FOLDERS outputs LIBS testbed_outputs)
testbed_layer_tests(render FOLDERS render LIBS testbed_render)
testbed_layer_tests(sweep FOLDERS sweep LIBS testbed_sweep)
testbed_layer_tests(app FOLDERS app LIBS testbed_app testbed_outputs)
# outputs/ and render/ are siblings above the engine; gnuplot runs in the outputs tests.
# The command line's tests run the `testbed` binary, and know the version it reports.
target_compile_definitions(testbed_app_tests PRIVATE TESTBED_CLI="$<TARGET_FILE:testbed>"
  TESTBED_VERSION="${PROJECT_VERSION}")
add_dependencies(testbed_app_tests testbed)

# Plug-ins for the tests: tests/plugin/test_plugin.c compiled as C99 (the interface is C)
# in its variants, and the example plug-in of examples/controllers/pure_pursuit/ (its build
# against the installed package is the install test's). Tests find them by path.
enable_language(C)
set(TESTBED_PLUGIN_DEFINITIONS "")
foreach(variant "ok|" "abi2|TEST_ABI_MAJOR=2" "noentry|TEST_NO_ENTRY" "incomplete|TEST_INCOMPLETE")
  string(REPLACE "|" ";" fields "${variant}")
  list(GET fields 0 name)
  list(GET fields 1 definition)
  set(target testbed_test_plugin_${name})
  add_library(${target} MODULE plugin/test_plugin.c)
  target_link_libraries(${target} PRIVATE testbed_plugin m)
  set_target_properties(${target} PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF C_VISIBILITY_PRESET hidden)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  if(definition)
    target_compile_definitions(${target} PRIVATE ${definition})
  endif()
  string(TOUPPER ${name} upper)
  list(APPEND TESTBED_PLUGIN_DEFINITIONS TESTBED_TEST_PLUGIN_${upper}="$<TARGET_FILE:${target}>")
  list(APPEND TESTBED_PLUGIN_TARGETS ${target})
endforeach()
set(example ${PROJECT_SOURCE_DIR}/examples/controllers/pure_pursuit)
add_library(testbed_example_pure_pursuit MODULE ${example}/pure_pursuit_plugin.cpp)
target_link_libraries(testbed_example_pure_pursuit PRIVATE testbed_plugin nlohmann_json::nlohmann_json testbed_warnings)
set_target_properties(testbed_example_pure_pursuit PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(testbed_example_pure_pursuit PRIVATE "LINKER:--version-script=${example}/exports.map")
list(APPEND TESTBED_PLUGIN_DEFINITIONS TESTBED_EXAMPLE_PLUGIN="$<TARGET_FILE:testbed_example_pure_pursuit>")
list(APPEND TESTBED_PLUGIN_TARGETS testbed_example_pure_pursuit)
foreach(layer controllers engine sweep app)
  target_compile_definitions(testbed_${layer}_tests PRIVATE ${TESTBED_PLUGIN_DEFINITIONS})
  add_dependencies(testbed_${layer}_tests ${TESTBED_PLUGIN_TARGETS})
endforeach()

# Scene regression checks: every scene with expectations is one CTest test.
file(GLOB_RECURSE TESTBED_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.yaml)
foreach(scene ${TESTBED_SCENES})
  file(READ ${scene} scene_text)
  if(scene_text MATCHES "\nexpect:")
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${scene})
    add_test(NAME "scene:${rel}" COMMAND testbed check ${scene}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endif()
endforeach()

# The example plug-in's scene, with the plug-in built in this tree (its build against the
# installed package is the install test's).
add_test(NAME "scene:examples/controllers/pure_pursuit/crossing.yaml (the example plug-in)"
         COMMAND testbed check ${example}/crossing.yaml
                 --set controller.library=$<TARGET_FILE:testbed_example_pure_pursuit>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Configuration headers are plain structs: scene/scene.h, included by every engine and
# render file, pulls in neither the Riccati solver, Eigen/Dense, the schema machinery,
# yaml-cpp nor Bullet.
get_target_property(TESTBED_EIGEN_INCLUDES Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(TESTBED_HEADER_INCLUDES -I${PROJECT_SOURCE_DIR})
foreach(dir ${TESTBED_EIGEN_INCLUDES})
  list(APPEND TESTBED_HEADER_INCLUDES -I${dir})
endforeach()
add_test(NAME "headers:scene/scene.h is plain configuration"
         COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER}
                 -DHEADER=${PROJECT_SOURCE_DIR}/scene/scene.h
                 "-DINCLUDES=${TESTBED_HEADER_INCLUDES}"
                 "-DFORBIDDEN=care_solver\\.h|Eigen/Dense|config/schema\\.h|yaml-cpp|Bullet"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)

# No #include crosses the layers (tests/check_layers.cmake says which may include which).
add_test(NAME "headers:includes respect the layers"
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)

# Start-up without rendering: --version, check and a run without --render load no
# rendering library (render/ is dlopen()ed when a frame is drawn); a rendered run does.
set(TESTBED_RENDER_LIBS "OSMesa|LLVM|assimp|testbed_render")
set(TESTBED_SHORT_SCENE ${PROJECT_SOURCE_DIR}/scenes/regression/head-on-none.yaml)
foreach(case "version|NO|--version"
             "check|NO|check;${TESTBED_SHORT_SCENE}"
             "run|NO|run;-q;${TESTBED_SHORT_SCENE};--out;out"
             "run --no-plots|NO|run;-q;${TESTBED_SHORT_SCENE};--no-plots;--out;out"
             "run --render|YES|run;-q;${TESTBED_SHORT_SCENE};--render;--set;output.render.fps=1;--set;output.render.width=64;--set;output.render.height=64;--out;out")
  string(REPLACE "|" ";" fields "${case}")
  list(POP_FRONT fields name loaded)
  string(MAKE_C_IDENTIFIER "${name}" dir)
  add_test(NAME "startup:${name} loads rendering libraries: ${loaded}"
           COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:testbed> "-DARGS=${fields}"
                   "-DPATTERN=${TESTBED_RENDER_LIBS}" -DLOADED=${loaded}
                   -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/startup/${dir}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/app/check_loaded_libraries.cmake)
endforeach()

# The installed package: cmake --install into a scratch prefix, a project outside the tree
# built against it with find_package(testbed), and the installed command line. (Not in a
# sanitizer build: the consumer would need the sanitizer's flags too.)
if(NOT TESTBED_SANITIZE)
add_test(NAME "install:find_package(testbed) builds and runs a scene"
         COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install-check -DSCENE=${TESTBED_SHORT_SCENE}
                 "-DGENERATOR=${CMAKE_GENERATOR}" "-DPYTHON=$<IF:$<BOOL:${TESTBED_PYTHON_BUILT}>,${TESTBED_PYTHON_EXECUTABLE},>"
                 "-DPYTHON_DIR=${TESTBED_PYTHON_INSTALL_DIR}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.cmake)
endif()

# A newcomer's build prints no warning: tools/setup.sh's log of its build (skipped for a
# build it did not make).
add_test(NAME "build:tools/setup.sh's build printed no warning"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_setup_log.sh ${CMAKE_BINARY_DIR})
set_tests_properties("build:tools/setup.sh's build printed no warning" PROPERTIES SKIP_RETURN_CODE 77)

# A full disk (a small tmpfs; skipped where mounting is not allowed): exit 1, the device
# named, nothing left behind.
add_test(NAME "outputs:a full disk fails the run and leaves nothing"
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:testbed> -DSCENE=${TESTBED_SHORT_SCENE}
                 -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/full-disk
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/app/check_full_disk.cmake)
set_tests_properties("outputs:a full disk fails the run and leaves nothing" PROPERTIES SKIP_RETURN_CODE 77)

# The Slurm recipes on a real one-node cluster (tools/cluster/one_node_slurm.sh), labelled
# `slurm`: skipped without slurm-wlm and munge, a failure with TESTBED_REQUIRE_SLURM=1 (.ci/run
# installs them and sets it). Not in a sanitizer build: it tests shell recipes, not the code.
if(NOT TESTBED_SANITIZE)
  add_test(NAME "cluster:submit.sh on a one-node Slurm: shards, merge, a cancelled task recovered"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/cluster/slurm_test.sh $<TARGET_FILE:testbed>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm)
  set_tests_properties("cluster:submit.sh on a one-node Slurm: shards, merge, a cancelled task recovered"
                       PROPERTIES SKIP_RETURN_CODE 77 LABELS slurm TIMEOUT 1200
                       COST 1000)  # first: it runs about 2 minutes beside the others
endif()

# The Python module's tests (tests/python/test_*.py, python3 -m pytest), one CTest test per
# file, labelled `python`. The sanitizer build leaves the module out (tools/sanitize.sh):
# an ASan-instrumented extension in an uninstrumented python3 needs the runtime preloaded
# and reports the interpreter's own allocations.
if(TESTBED_PYTHON_BUILT)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(t ${python_tests})
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME "python:${name}" COMMAND ${TESTBED_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties("python:${name}" PROPERTIES LABELS python ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python:${CMAKE_CURRENT_SOURCE_DIR}/python;TESTBED_BUILD=${CMAKE_BINARY_DIR};TESTBED_SOURCE=${PROJECT_SOURCE_DIR};TESTBED_EXAMPLE_PLUGIN=$<TARGET_FILE:testbed_example_pure_pursuit>")
  endforeach()
endif()

# docs/tutorial.md runs as written: its blocks in order, in a scratch directory whose build/
# is this build (tests/docs/tutorial_test.sh says which blocks run and how), labelled `docs`.
# The page runs the Python module, so only when it is built; not in a sanitizer build (the
# page installs the build and builds the example plug-in against it, as the install test does).
if(NOT TESTBED_SANITIZE AND TESTBED_PYTHON_BUILT)
  add_test(NAME "docs:docs/tutorial.md runs as written"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/tutorial_test.sh $<TARGET_FILE:testbed>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/docs-tutorial)
  set_tests_properties("docs:docs/tutorial.md runs as written"
                       PROPERTIES LABELS docs TIMEOUT 600
                       COST 100)  # started early: 10-21 s, a third of it the plug-in's build
endif()
