# Small pieces every layer above may use: whole-or-nothing files, reading a whole file, child processes
# started without a shell.
testbed_add_library(common atomic_file.cpp file_text.cpp subprocess.cpp)
