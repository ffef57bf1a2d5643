# Unit and property tests (GoogleTest), mirroring the source tree, plus one CTest
# entry per scene under scenes/ that carries an `expect:` block.
include(GoogleTest)

file(GLOB_RECURSE TESTBED_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(testbed_tests ${TESTBED_TEST_SOURCES})
target_include_directories(testbed_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_tests PRIVATE testbed_app testbed_engine testbed_render GTest::gtest GTest::gtest_main)
target_compile_definitions(testbed_tests PRIVATE
  TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TESTBED_CLI="$<TARGET_FILE:testbed>")
add_dependencies(testbed_tests testbed)
gtest_discover_tests(testbed_tests DISCOVERY_TIMEOUT 60)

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

# Configuration headers are plain structs: engine/scene.h, included by every engine and
# render file, pulls in neither the Riccati solver, Eigen/Dense, the schema machinery,
# yaml-cpp nor Bullet.
get_target_property(TESTBED_EIGEN_INCLUDES Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(TESTBED_HEADER_INCLUDES -I${PROJECT_SOURCE_DIR})
foreach(dir ${TESTBED_EIGEN_INCLUDES})
  list(APPEND TESTBED_HEADER_INCLUDES -I${dir})
endforeach()
add_test(NAME "headers:engine/scene.h is plain configuration"
         COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER}
                 -DHEADER=${PROJECT_SOURCE_DIR}/engine/scene.h
                 "-DINCLUDES=${TESTBED_HEADER_INCLUDES}"
                 "-DFORBIDDEN=care_solver\\.h|Eigen/Dense|config/schema\\.h|yaml-cpp|Bullet"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
