# Small pieces every layer above may use: whole-or-nothing files, child processes
# started without a shell.
testbed_add_library(common atomic_file.cpp subprocess.cpp)
