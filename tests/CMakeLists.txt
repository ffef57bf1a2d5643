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
