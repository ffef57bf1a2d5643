# libFuzzer targets (clang: configure with -DCMAKE_CXX_COMPILER=clang++ -DTESTBED_FUZZ=ON
# -DTESTBED_SANITIZE=address,undefined; tools/fuzz.sh does). The libraries get coverage
# instrumentation; the target links libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TESTBED_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
add_executable(scene_loader_fuzz scene_loader_fuzz.cpp)
target_include_directories(scene_loader_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(scene_loader_fuzz PRIVATE testbed_engine testbed_warnings)
target_link_options(scene_loader_fuzz PRIVATE -fsanitize=fuzzer)

add_executable(sweep_loader_fuzz sweep_loader_fuzz.cpp)
target_include_directories(sweep_loader_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sweep_loader_fuzz PRIVATE testbed_sweep testbed_warnings)
target_link_options(sweep_loader_fuzz PRIVATE -fsanitize=fuzzer)
target_compile_definitions(sweep_loader_fuzz PRIVATE TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# results.csv read back: the check against sweep.json, the summary and the figure scripts;
# its seeds come from running tests/fuzz/results-sweep.yaml (results_seeds, by tools/fuzz.sh).
add_executable(results_summary_fuzz results_summary_fuzz.cpp)
target_include_directories(results_summary_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(results_summary_fuzz PRIVATE testbed_sweep testbed_warnings)
target_link_options(results_summary_fuzz PRIVATE -fsanitize=fuzzer)
target_compile_definitions(results_summary_fuzz PRIVATE TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(results_seeds results_seeds.cpp)
target_include_directories(results_seeds PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(results_seeds PRIVATE testbed_sweep testbed_warnings)
target_compile_definitions(results_seeds PRIVATE TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
