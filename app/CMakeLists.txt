# The `testbed` command line: engine runs, render/ frames and video. It lives outside
# engine/ because engine/ never includes render/.
add_library(testbed_app exit_code.cpp)
target_include_directories(testbed_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_app PUBLIC testbed_config)
add_executable(testbed main.cpp)
target_link_libraries(testbed PRIVATE testbed_app testbed_outputs testbed_render CLI11::CLI11)
target_compile_definitions(testbed PRIVATE TESTBED_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
# The README's commands call ./build/testbed.
set_target_properties(testbed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
