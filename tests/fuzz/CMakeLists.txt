# libFuzzer targets (clang: configure with -DCMAKE_CXX_COMPILER=clang++ -DTESTBED_FUZZ=ON
# -DTESTBED_SANITIZE=address,undefined; tools/fuzz.sh does). The libraries get coverage
# instrumentation; the target links libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TESTBED_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
add_executable(scene_loader_fuzz scene_loader_fuzz.cpp)
target_include_directories(scene_loader_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(scene_loader_fuzz PRIVATE testbed_engine)
target_link_options(scene_loader_fuzz PRIVATE -fsanitize=fuzzer)

add_executable(sweep_loader_fuzz sweep_loader_fuzz.cpp)
target_include_directories(sweep_loader_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sweep_loader_fuzz PRIVATE testbed_sweep)
target_link_options(sweep_loader_fuzz PRIVATE -fsanitize=fuzzer)
target_compile_definitions(sweep_loader_fuzz PRIVATE TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
