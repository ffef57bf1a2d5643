# Small pieces every layer above may use: whole-or-nothing files, child processes
# started without a shell.
add_library(testbed_common atomic_file.cpp subprocess.cpp)
target_include_directories(testbed_common PUBLIC ${PROJECT_SOURCE_DIR})
